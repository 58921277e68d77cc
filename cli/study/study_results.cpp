#include "study_results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "capi_call.h"
#include "fit_json.h"
#include "study/report_closure_check.h"
#include "study_bed.h"
#include "study_fits.h"
#include "study_model.h"
#include "util/atomic_file.h"
#include "util/number_text.h"

namespace pb::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string number(double v) {
  if (!std::isfinite(v)) return "nan";
  std::string text;
  pb::append_number(text, v);
  return text;
}

void write_text(const std::string& path, const std::string& text) {
  pb::write_file_atomically(path, [&](std::FILE* f) { std::fwrite(text.data(), 1, text.size(), f); });
}

void write_results_csv(const std::vector<nlohmann::json>& records, const std::string& path) {
  std::string text = "id,set,k,seed,sigma_mm";
  for (int32_t i = 0; i < PB_DIRECT_COUNT; ++i) text += std::string(",direct_") + pb_direct_property_key(i);
  for (int32_t i = 0; i < PB_BED_COUNT; ++i) text += std::string(",") + pb_bed_property_key(i);
  text += ",tau_mean,tau_sd,tau_core_mean,tau_core_sd,paths_failed,distinct_paths";
  for (const std::string& column : closure_check::columns()) text += "," + column;
  text += ",rem_steps,rem_seconds,ptm_seconds,permeability_seconds\n";
  for (const nlohmann::json& r : records) {
    text += r["id"].get<std::string>() + "," + r["set"].get<std::string>() + "," + number(r["k"].get<double>()) + "," +
            std::to_string(r["seed"].get<long long>()) + "," + number(r["sigma"].get<double>() * 1e3);
    for (int32_t i = 0; i < PB_DIRECT_COUNT; ++i) text += "," + number(record_value(r, "direct", pb_direct_property_key(i)));
    for (int32_t i = 0; i < PB_BED_COUNT; ++i) text += "," + number(record_value(r, "indirect", pb_bed_property_key(i)));
    for (const char* key : {"tau_mean", "tau_sd", "tau_core_mean", "tau_core_sd", "paths_failed", "distinct_paths"})
      text += "," + number(record_value(r, "ptm", key));
    for (double v : closure_check::values(r)) text += "," + number(v);
    text += "," + number(record_value(r, "rem", "steps")) + "," + number(record_value(r, "seconds", "rem")) + "," +
            number(record_value(r, "seconds", "ptm")) + "," + number(record_value(r, "seconds", "permeability")) + "\n";
  }
  write_text(path, text);
}

// Closures from the fitted phi(sigma), S0(sigma), tau(sigma) and K(sigma) at the study's sigmas,
// computed from the fits directly (pb_fit_eval, pb_closure_coefficients): the study's own record
// of what its model.json must give (docs/runtime.md).
std::string closure_rows(const StudyConfig& c, const SetFits& s) {
  const pb_fit* phi_fit = s.find("porosity");
  const pb_fit* s0_fit = s.find("S0_carman");
  const pb_fit* tau_fit = s.find("tau");
  const pb_fit* k_fit = s.find("K");
  if (phi_fit == nullptr || s0_fit == nullptr || tau_fit == nullptr) return "";
  std::string rows;
  for (double sigma : c.sigmas) {
    const double x = sigma * 1e3;
    double phi = kNaN, s0 = kNaN, tau = kNaN, K = kNaN;
    pb_fit_eval(phi_fit, PB_MODEL_BEST, 1, &x, &phi);
    pb_fit_eval(s0_fit, PB_MODEL_BEST, 1, &x, &s0);
    pb_fit_eval(tau_fit, PB_MODEL_BEST, 1, &x, &tau);
    if (k_fit != nullptr) pb_fit_eval(k_fit, PB_MODEL_BEST, 1, &x, &K);
    for (const auto& [law, law_name] : {std::pair<int32_t, const char*>{PB_LAW_KOZENY_CARMAN, "kozeny_carman"},
                                        {PB_LAW_KOZENY_CARMAN_PAPER, "kozeny_carman_paper"},
                                        {PB_LAW_ERGUN, "ergun"},
                                        {PB_LAW_NETWORK_ERGUN, "network_ergun"}}) {
      double A = kNaN, B = kNaN, gradient = kNaN;
      if (law == PB_LAW_NETWORK_ERGUN) {
        // A = 1/K(sigma) of the pore network, B of Ergun at the fitted porosity and d32.
        if (k_fit == nullptr) continue;
        double ergun_A = kNaN;
        if (K > 0 && pb_closure_coefficients(PB_LAW_ERGUN, phi, 6 / s0, 1, &ergun_A, &B) == PB_OK) A = 1 / K;
      } else {
        pb_closure_coefficients(law, phi, 6 / s0, std::max(1.0, tau), &A, &B);
      }
      if (A > 0) pb_closure_pressure_gradient(A, B, c.mu, c.rho, c.velocity, &gradient);
      // Which tau the law used: only the paper's literal Kozeny-Carman takes one, and it is the fitted
      // whole-bed mean of the study's PTM rule set (tau_mean, the paper's measure), never tau_core.
      const std::string tau_measure = law == PB_LAW_KOZENY_CARMAN_PAPER ? c.ptm_variant + " tau_mean" : "none";
      rows += s.set + "," + number(x) + "," + number(phi) + "," + number(s0) + "," + number(tau) + "," + law_name +
              "," + number(A) + "," + number(B) + "," + number(A > 0 ? 1 / A : kNaN) + "," + number(A) + "," +
              number(2 * B) + "," + number(gradient) + "," + tau_measure + "\n";
    }
  }
  return rows;
}

// Sensitivity (paper Eqs. 21-24) of each tabulated quantity with its selected model.
std::string sensitivity_rows(const StudyConfig& c, const SetFits& s) {
  std::vector<double> at_mm;
  for (double sigma : c.sensitivity_sigmas) at_mm.push_back(sigma * 1e3);
  const double base_mm = c.sigma_base * 1e3;
  std::string rows;
  for (const auto& [name, fit] : s.fitted) {
    if (std::find(s.tabulated.begin(), s.tabulated.end(), name) == s.tabulated.end()) continue;
    int32_t best = 0;
    if (pb_fit_best(fit.get(), &best) != PB_OK) continue;
    std::vector<double> indicator(at_mm.size(), kNaN);
    if (pb_fit_sensitivity(fit.get(), best, base_mm, static_cast<int64_t>(at_mm.size()), at_mm.data(),
                           indicator.data()) != PB_OK)
      std::fill(indicator.begin(), indicator.end(), kNaN);
    for (std::size_t i = 0; i < at_mm.size(); ++i)
      rows += s.set + "," + name + ",M" + std::to_string(best) + "," + number(base_mm) + "," + number(at_mm[i]) +
              "," + number(indicator[i]) + "\n";
  }
  return rows;
}

}  // namespace

void write_study_results(const StudyConfig& c, const std::vector<BedSpec>& beds, const std::string& out) {
  const std::vector<nlohmann::json> records = read_study_records(beds, out);
  write_results_csv(records, out + "/results.csv");
  const std::vector<SetFits> sets = fit_study_sets(c, records);
  nlohmann::json fits = {{"x", "sigma_mm"}, {"sets", nlohmann::json::object()}};
  std::string sensitivity = "set,quantity,model,sigma_base_mm,sigma_mm,indicator\n";
  std::string closures = "set,sigma_mm,porosity,S0_carman,tau,law,A,B,K,d,f,pressure_gradient,tau_measure\n";
  for (const SetFits& s : sets) {
    fits["sets"][s.set] = s.json;
    sensitivity += sensitivity_rows(c, s);
    closures += closure_rows(c, s);
  }
  write_text(out + "/fits.json", fits.dump(1) + "\n");
  write_text(out + "/sensitivity.csv", sensitivity);
  write_text(out + "/closures.csv", closures);
  write_study_models(c, sets, out);
}

}  // namespace pb::cli
