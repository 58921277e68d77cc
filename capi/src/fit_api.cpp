// C entry points for the approximation functions (lib/fit).
#include <cmath>
#include <string>

#include "array_args.h"
#include "guard.h"
#include "handle_registry.h"
#include "handles.h"
#include "fit/fit_models.h"
#include "fit/sensitivity.h"
#include "util/memory_limit.h"

namespace {
#include "generated_lists.inc"

using pb::capi::guarded;
using pb::capi::input_array;
using pb::capi::require_pointer;
using pb::fit::ModelFit;
using pb::fit::ModelStatus;

constexpr int64_t kMaxPoints = 10000000;
constexpr int64_t kMaxEval = 1000000000;

const pb::fit::FitResult& result_of(const pb_fit* fit) {
  pb::capi::require_handle(fit, "fit");
  return fit->result;
}

// Resolves PB_MODEL_BEST and checks the model number.
int resolve_model(const pb::fit::FitResult& r, int32_t model) {
  if (model == PB_MODEL_BEST) {
    if (r.best == 0)
      throw pb::capi::StatusError(PB_ERR_NOT_CONVERGED,
                                  "model = PB_MODEL_BEST, but no selected model was fitted");
    return r.best;
  }
  pb::fit::require_model(model);
  return model;
}

const ModelFit& fitted_model(const pb_fit* fit, int32_t model) {
  const auto& r = result_of(fit);
  const ModelFit& m = r.models[static_cast<std::size_t>(resolve_model(r, model) - 1)];
  if (m.status != ModelStatus::Ok && m.status != ModelStatus::Degenerate)
    throw pb::Error(pb::ErrorKind::OutOfRange,
                    "model = M" + std::to_string(m.model) + " was not fitted" +
                        (m.note.empty() ? std::string() : ": " + m.note));
  return m;
}

int32_t status_code(ModelStatus s) {
  switch (s) {
    case ModelStatus::Ok: return PB_FIT_OK;
    case ModelStatus::NotRequested: return PB_FIT_NOT_REQUESTED;
    case ModelStatus::NotApplicable: return PB_FIT_NOT_APPLICABLE;
    case ModelStatus::Failed: return PB_FIT_FAILED;
    case ModelStatus::Degenerate: return PB_FIT_DEGENERATE;
  }
  return PB_FIT_FAILED;
}

int32_t whiteness_code(pb::fit::WhitenessVerdict v) {
  switch (v) {
    case pb::fit::WhitenessVerdict::White: return PB_WHITENESS_WHITE;
    case pb::fit::WhitenessVerdict::NotWhite: return PB_WHITENESS_NOT_WHITE;
    case pb::fit::WhitenessVerdict::ExactFit: return PB_WHITENESS_EXACT_FIT;
    case pb::fit::WhitenessVerdict::TooFewPoints: return PB_WHITENESS_TOO_FEW_POINTS;
  }
  return PB_WHITENESS_TOO_FEW_POINTS;
}


// f(x) of a fitted model at every point; a non-finite x is named (formatted only on failure).
std::vector<double> evaluate_points(const pb::fit::FitResult& r, int model, const std::vector<double>& xs) {
  std::vector<double> ys(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (!std::isfinite(xs[i])) pb::require_finite(("x[" + std::to_string(i) + "]").c_str(), xs[i]);
    ys[i] = pb::fit::evaluate_fit(r, model, xs[i]);
  }
  return ys;
}

}  // namespace

extern "C" {

pb_status pb_fit_models(int64_t n, const double* x, const double* y, const double* weights,
                        int32_t model_mask, pb_fit** out) {
  return guarded(__func__, [&] {
    require_pointer(out, "out");
    pb::capi::require_length("n", n, 3, kMaxPoints);
    // x, y, weights, and per model the residuals, the Jacobian (4 parameters) and Ceres's copies.
    pb::require_memory(static_cast<double>(n) * 512, "a fit of n = " + std::to_string(n) + " points");
    auto result = pb::fit::fit_models(input_array(x, n, "x"), input_array(y, n, "y"),
                                      weights != nullptr ? input_array(weights, n, "weights")
                                                         : std::vector<double>{},
                                      model_mask);
    *out = pb::capi::adopt(std::make_unique<pb_fit_s>(std::move(result)));
  });
}

void pb_fit_destroy(pb_fit* fit) { pb::capi::destroy_handle(fit); }

pb_status pb_fit_best(const pb_fit* fit, int32_t* model) {
  return guarded(__func__, [&] {
    require_pointer(model, "model");
    *model = resolve_model(result_of(fit), PB_MODEL_BEST);
  });
}

pb_status pb_fit_model_info(const pb_fit* fit, int32_t model, int32_t* status, int32_t* n_params,
                            int32_t* converged, int32_t* whiteness, int32_t* exact_fit) {
  return guarded(__func__, [&] {
    const auto& r = result_of(fit);
    const ModelFit& m = r.models[static_cast<std::size_t>(resolve_model(r, model) - 1)];
    if (status != nullptr) *status = status_code(m.status);
    if (n_params != nullptr) *n_params = pb::fit::param_count(m.model);
    if (converged != nullptr) *converged = m.converged ? 1 : 0;
    if (whiteness != nullptr) *whiteness = whiteness_code(m.whiteness.verdict);
    if (exact_fit != nullptr) *exact_fit = m.exact_fit ? 1 : 0;
  });
}

const char* pb_fit_model_note(const pb_fit* fit, int32_t model) {
  const char* note = nullptr;
  const pb_status s = guarded(__func__, [&] {
    const auto& r = result_of(fit);
    note = r.models[static_cast<std::size_t>(resolve_model(r, model) - 1)].note.c_str();
  });
  return s == PB_OK ? note : nullptr;
}

pb_status pb_fit_params(const pb_fit* fit, int32_t model, int32_t capacity, double* params) {
  return guarded(__func__, [&] { pb::capi::copy_to_caller(fitted_model(fit, model).params, capacity, params, "params"); });
}

pb_status pb_fit_stderrs(const pb_fit* fit, int32_t model, int32_t capacity, double* stderrs) {
  return guarded(__func__, [&] { pb::capi::copy_to_caller(fitted_model(fit, model).stderrs, capacity, stderrs, "stderrs"); });
}

pb_status pb_fit_covariance(const pb_fit* fit, int32_t model, int32_t capacity, double* covariance) {
  return guarded(__func__, [&] {
    const ModelFit& m = fitted_model(fit, model);
    const std::size_t k = m.params.size();
    pb::capi::copy_to_caller(m.covariance.empty() ? std::vector<double>(k * k, NAN) : m.covariance, capacity,
                             covariance, "covariance");
  });
}

pb_status pb_fit_statistics(const pb_fit* fit, int32_t model, int32_t capacity, double* values) {
  return guarded(__func__, [&] {
    const ModelFit& m = fitted_model(fit, model);
    const auto& w = m.whiteness;
    // Same order as capi/lists/fit_statistics.txt (checked by tests/capi).
    pb::capi::copy_to_caller({m.rss, m.rss_floored, m.aic, m.aicc, m.delta_aic, m.akaike_weight, w.zeta,
              w.zeta_critical, static_cast<double>(w.lags), w.ljung_box_q, w.ljung_box_p, w.band,
              static_cast<double>(w.lags_outside_band), static_cast<double>(fit->result.n),
              static_cast<double>(m.params.size()), static_cast<double>(m.iterations)},
             capacity, values, "values");
  });
}

pb_status pb_fit_residuals(const pb_fit* fit, int32_t model, int64_t capacity, double* residuals) {
  return guarded(__func__, [&] { pb::capi::copy_to_caller(fitted_model(fit, model).residuals, capacity, residuals, "residuals"); });
}

pb_status pb_fit_eval(const pb_fit* fit, int32_t model, int64_t n, const double* x, double* y) {
  return guarded(__func__, [&] {
    const int m = fitted_model(fit, model).model;
    pb::capi::require_length("n", n, 0, kMaxEval);
    const std::vector<double> xs = input_array(x, n, "x");
    if (n > 0) require_pointer(y, "y");
    const std::vector<double> ys = evaluate_points(fit->result, m, xs);
    std::copy(ys.begin(), ys.end(), y);  // only after every point succeeded
  });
}

pb_status pb_fit_sensitivity(const pb_fit* fit, int32_t model, double x_base, int64_t n,
                             const double* x, double* indicator) {
  return guarded(__func__, [&] {
    const int m = fitted_model(fit, model).model;
    pb::capi::require_length("n", n, 0, kMaxEval);
    const std::vector<double> xs = input_array(x, n, "x");
    if (n > 0) require_pointer(indicator, "indicator");
    pb::require_finite("x_base", x_base);
    const std::vector<double> ys = evaluate_points(fit->result, m, xs);
    const double y_base = pb::fit::evaluate_fit(fit->result, m, x_base);
    const auto out = pb::fit::sensitivity_indicator(x_base, y_base, xs, ys);
    std::copy(out.begin(), out.end(), indicator);
  });
}

int32_t pb_fit_statistic_count(void) { return PB_FIT_STAT_COUNT; }

const char* pb_fit_statistic_key(int32_t index) {
  return index >= 0 && index < PB_FIT_STAT_COUNT ? kFitStatisticRows[index].key : nullptr;
}

int32_t pb_model_param_count(int32_t model) {
  return model >= 1 && model <= pb::fit::kModelCount ? pb::fit::param_count(model) : 0;
}

const char* pb_model_formula(int32_t model) {
  return model >= 1 && model <= pb::fit::kModelCount ? pb::fit::formula(model) : nullptr;
}

pb_status pb_model_eval(int32_t model, int32_t n_params, const double* params, int64_t n,
                        const double* x, double* y) {
  return guarded(__func__, [&] {
    pb::fit::require_model(model);
    const int k = pb::fit::param_count(model);
    if (n_params != k)
      throw pb::Error(pb::ErrorKind::OutOfRange, "n_params = " + std::to_string(n_params) +
                                                     " is out of range; M" + std::to_string(model) +
                                                     " has " + std::to_string(k) + " parameters");
    const std::vector<double> p = input_array(params, k, "params");
    for (int j = 0; j < k; ++j) pb::require_finite(("params[" + std::to_string(j) + "]").c_str(), p[static_cast<std::size_t>(j)]);
    pb::capi::require_length("n", n, 0, kMaxEval);
    const std::vector<double> xs = input_array(x, n, "x");
    if (n > 0) require_pointer(y, "y");
    std::vector<double> ys(xs.size());
    for (std::size_t i = 0; i < xs.size(); ++i) {
      pb::require_finite(("x[" + std::to_string(i) + "]").c_str(), xs[i]);
      if (pb::fit::needs_positive_x(model) && !(xs[i] > 0))
        throw pb::Error(pb::ErrorKind::OutOfRange, "x[" + std::to_string(i) + "] = " +
                                                       pb::format_number(xs[i]) +
                                                       " is out of range; M5 and M6 need x > 0");
      ys[i] = pb::fit::evaluate_public(model, p, xs[i]);
    }
    std::copy(ys.begin(), ys.end(), y);
  });
}

pb_status pb_sensitivity(double x_base, double y_base, int64_t n, const double* x, const double* y,
                         double* indicator) {
  return guarded(__func__, [&] {
    pb::capi::require_length("n", n, 0, kMaxEval);
    const auto xs = input_array(x, n, "x");
    const auto ys = input_array(y, n, "y");
    if (n > 0) require_pointer(indicator, "indicator");
    const auto out = pb::fit::sensitivity_indicator(x_base, y_base, xs, ys);
    std::copy(out.begin(), out.end(), indicator);
  });
}

}  // extern "C"
