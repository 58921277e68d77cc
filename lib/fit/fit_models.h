// Fit the six approximation functions of Table 2 to (x, y), rank them by AIC and test their
// residuals for whiteness (docs/method.md#fitting; paper section 2.2.4).
#pragma once

#include <vector>

#include "fit/fit_result.h"

namespace pb::fit {

constexpr int kAllModels = 63;  // bit (m - 1) selects model m

// `weights` empty means all 1; otherwise one weight > 0 per point (e.g. 1/variance). `mask`
// selects the models (1..63); a single bit fits one named family, as for the paper's printed
// functions. Throws pb::Error for bad input, and when no selected model can be fitted at all.
FitResult fit_models(const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<double>& weights, int mask);

}  // namespace pb::fit
