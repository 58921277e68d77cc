#include "fit_json.h"

#include <cmath>
#include <string>
#include <vector>

#include "capi_call.h"

namespace pb::cli {
namespace {

const char* status_word(int32_t s) {
  switch (s) {
    case PB_FIT_OK: return "ok";
    case PB_FIT_NOT_REQUESTED: return "not requested";
    case PB_FIT_NOT_APPLICABLE: return "not applicable";
    case PB_FIT_DEGENERATE: return "degenerate";
    default: return "failed";
  }
}

const char* whiteness_word(int32_t w) {
  switch (w) {
    case PB_WHITENESS_WHITE: return "white";
    case PB_WHITENESS_NOT_WHITE: return "not white";
    case PB_WHITENESS_EXACT_FIT: return "exact fit";
    default: return "too few points";
  }
}

}  // namespace

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json fit_models_json(const pb_fit* fit) {
  nlohmann::json models = nlohmann::json::array();
  for (int32_t m = PB_MODEL_M1; m <= PB_MODEL_M6; ++m) {
    int32_t status = 0, k = 0, converged = 0, white = 0, exact = 0;
    check(pb_fit_model_info(fit, m, &status, &k, &converged, &white, &exact));
    if (status == PB_FIT_NOT_REQUESTED) continue;
    nlohmann::json row = {{"model", "M" + std::to_string(m)}, {"formula", pb_model_formula(m)},
                          {"status", status_word(status)}, {"note", pb_fit_model_note(fit, m)}};
    if (status == PB_FIT_OK || status == PB_FIT_DEGENERATE) {
      std::vector<double> p(k), se(k), st(PB_FIT_STAT_COUNT);
      check(pb_fit_params(fit, m, k, p.data()));
      check(pb_fit_stderrs(fit, m, k, se.data()));
      nlohmann::json params = nlohmann::json::array(), errors = nlohmann::json::array();
      for (int j = 0; j < k; ++j) {
        params.push_back(finite_or_null(p[j]));
        errors.push_back(finite_or_null(se[j]));
      }
      row["params"] = params;
      row["stderr"] = errors;
      if (status == PB_FIT_OK) {
        check(pb_fit_statistics(fit, m, PB_FIT_STAT_COUNT, st.data()));
        for (int32_t i = 0; i < PB_FIT_STAT_COUNT; ++i) row[pb_fit_statistic_key(i)] = finite_or_null(st[i]);
      }
      row["white"] = white == PB_WHITENESS_WHITE;
      row["whiteness"] = whiteness_word(white);
      row["converged"] = converged == 1;
      row["exact_fit"] = exact == 1;
    }
    models.push_back(row);
  }
  return models;
}

nlohmann::json fit_best_json(const pb_fit* fit) {
  int32_t best = 0;
  return pb_fit_best(fit, &best) == PB_OK ? nlohmann::json("M" + std::to_string(best)) : nlohmann::json();
}

}  // namespace pb::cli
