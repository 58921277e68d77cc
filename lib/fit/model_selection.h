// Akaike ranking of the fitted models (docs/method.md#fitting).
#pragma once

#include "fit/fit_result.h"

namespace pb::fit {

// Fills aic, aicc, delta_aic and akaike_weight of every Ok model and sets result.best:
// AIC = n ln(RSS/n) + 2k with RSS floored at n (100 eps rms y)^2 so that exact fits do not rank by
// round-off; |dAIC| < 2 is a tie, broken by fewer parameters, then by the lower model number.
void rank_models(FitResult& result);

}  // namespace pb::fit
