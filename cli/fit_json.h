// A six-model fit as JSON, the shape `porebed fit --json` prints and the study's fits.json keeps.
#pragma once

#include <nlohmann/json.hpp>

#include "porebed/porebed.h"

namespace pb::cli {

// One entry per requested model: model, formula, status, note, params, stderr, the
// pb_fit_statistics keys, white, whiteness, converged, exact_fit.
nlohmann::json fit_models_json(const pb_fit* fit);

// "M<k>" of the AIC-selected model, or null when none was fitted.
nlohmann::json fit_best_json(const pb_fit* fit);

nlohmann::json finite_or_null(double v);

}  // namespace pb::cli
