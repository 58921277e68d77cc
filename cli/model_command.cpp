#include "model_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "capi_call.h"
#include "fit_json.h"
#include "phi_model_source.h"
#include "units.h"

namespace pb::cli {
namespace {

struct ModelOptions {
  std::string model;
  std::string sigma, d_mean;
  bool extrapolate = false;
  bool json = false;
};

struct QuantityFunction {
  int32_t index = 0, model = 0, n_params = 0;
  double x_min = 0, x_max = 0;
  int64_t points = 0;
  std::vector<double> params, covariance;
};

std::vector<QuantityFunction> functions_of(const pb_phi_model* m) {
  std::vector<QuantityFunction> out;
  for (int32_t q = 0; q < pb_phi_quantity_count(); ++q) {
    QuantityFunction f;
    int32_t present = 0;
    check(pb_phi_model_quantity(m, q, &present, &f.model, &f.n_params, &f.x_min, &f.x_max, &f.points));
    if (present == 0) continue;
    f.index = q;
    f.params.resize(static_cast<std::size_t>(f.n_params));
    f.covariance.resize(static_cast<std::size_t>(f.n_params * f.n_params));
    check(pb_phi_model_params(m, q, f.n_params, f.params.data(), f.n_params * f.n_params, f.covariance.data()));
    out.push_back(f);
  }
  return out;
}

const int32_t kTextFields[] = {PB_PHI_FIELD_NAME,        PB_PHI_FIELD_DESCRIPTION, PB_PHI_FIELD_PRODUCER,
                               PB_PHI_FIELD_SOURCE,      PB_PHI_FIELD_SOURCE_SHA256, PB_PHI_FIELD_SET,
                               PB_PHI_FIELD_CONTAINER,   PB_PHI_FIELD_PTM_VARIANT, PB_PHI_FIELD_PORE_WALLS,
                               PB_PHI_FIELD_ORIGIN};
const char* const kTextKeys[] = {"name",      "description", "producer",    "source",     "source_sha256",
                                 "set",       "container",   "ptm_variant", "pore_walls", "origin"};

void run(const ModelOptions& o) {
  const PhiModelPtr model = open_phi_model(o.model);
  const pb_phi_model* m = model.get();
  int32_t version = 0, count = 0;
  double x_min = 0, x_max = 0;
  check(pb_phi_model_info(m, &version, &count, &x_min, &x_max));
  std::vector<double> setup(PB_PHI_SETUP_COUNT);
  check(pb_phi_model_get_setup(m, PB_PHI_SETUP_COUNT, setup.data()));
  const double d_mean = o.d_mean.empty() ? setup[PB_PHI_SETUP_D_MEAN] : parse_length(o.d_mean, "--d-mean");
  const std::vector<QuantityFunction> functions = functions_of(m);

  std::vector<double> values(PB_PHI_COUNT), sd(PB_PHI_COUNT);
  std::vector<int32_t> flags(PB_PHI_COUNT);
  const bool at_sigma = !o.sigma.empty();
  double sigma = 0;
  if (at_sigma) {
    sigma = parse_length(o.sigma, "--sigma");
    check(pb_phi_model_eval(m, d_mean, sigma, o.extrapolate ? PB_PHI_EXTRAPOLATE : 0, PB_PHI_COUNT, values.data(),
                            sd.data(), flags.data()));
  }
  if (o.json) {
    nlohmann::json out = {{"format_version", version}, {"range", {finite_or_null(x_min), finite_or_null(x_max)}}};
    for (std::size_t i = 0; i < std::size(kTextFields); ++i) out[kTextKeys[i]] = pb_phi_model_text(m, kTextFields[i]);
    for (int32_t i = 0; i < PB_PHI_SETUP_COUNT; ++i) out["setup"][pb_phi_setup_key(i)] = finite_or_null(setup[i]);
    for (const QuantityFunction& f : functions) {
      nlohmann::json q = {{"unit", pb_phi_quantity_unit(f.index)},
                          {"model", "M" + std::to_string(f.model)},
                          {"formula", pb_model_formula(f.model)},
                          {"range", {f.x_min, f.x_max}},
                          {"points", f.points}};
      for (double p : f.params) q["params"].push_back(finite_or_null(p));
      for (double c : f.covariance) q["covariance"].push_back(finite_or_null(c));
      out["quantities"][pb_phi_quantity_key(f.index)] = q;
    }
    if (at_sigma) {
      out["d_mean"] = d_mean;
      out["sigma"] = sigma;
      for (const QuantityFunction& f : functions)
        out["values"][pb_phi_quantity_key(f.index)] = {
            {"value", values[f.index]},
            {"sd", finite_or_null(sd[f.index])},
            {"extrapolated", (flags[f.index] & PB_PHI_VALUE_EXTRAPOLATED) != 0}};
    }
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("Phi model %s, format_version %d\n", phi_model_label(m).c_str(), version);
  for (std::size_t i = 0; i < std::size(kTextFields); ++i) {
    const std::string text = pb_phi_model_text(m, kTextFields[i]);
    if (!text.empty() && kTextFields[i] != PB_PHI_FIELD_NAME && kTextFields[i] != PB_PHI_FIELD_ORIGIN)
      std::printf("  %-14s %s\n", kTextKeys[i], text.c_str());
  }
  std::printf("  setup:");
  for (int32_t i = 0; i < PB_PHI_SETUP_COUNT; ++i)
    if (std::isfinite(setup[i])) std::printf(" %s = %g%s", pb_phi_setup_key(i), setup[i],
                                             std::string(pb_phi_setup_unit(i)) == "1" ? "" : pb_phi_setup_unit(i));
  std::printf("\n  sigma/d_mean in [%.6g, %.6g]: sigma in [%.6g, %.6g] mm at d_mean = %.6g mm\n", x_min, x_max,
              x_min * d_mean * 1e3, x_max * d_mean * 1e3, d_mean * 1e3);
  if (!at_sigma) {
    std::printf("  %d functions of x = sigma/d_mean (y = Q / d_mean^p, SI):\n", count);
    for (const QuantityFunction& f : functions) {
      std::printf("    %-28s M%d %-30s p =", pb_phi_quantity_key(f.index), f.model, pb_model_formula(f.model));
      for (double p : f.params) std::printf(" %.6g", p);
      if (f.points > 0)
        std::printf("  (%lld points)\n", static_cast<long long>(f.points));
      else
        std::printf("  (published)\n");
    }
    return;
  }
  std::printf("  at d_mean = %.6g mm, sigma = %.6g mm (sigma/d_mean = %.6g):\n", d_mean * 1e3, sigma * 1e3,
              sigma / d_mean);
  for (const QuantityFunction& f : functions) {
    const int32_t q = f.index;
    std::printf("    %-28s = %-14.8g", pb_phi_quantity_key(q), values[q]);
    if (std::isfinite(sd[q])) std::printf(" +- %-11.4g", sd[q]); else std::printf("    %-11s", "");
    std::printf(" %s%s\n", pb_phi_quantity_unit(q),
                (flags[q] & PB_PHI_VALUE_EXTRAPOLATED) != 0 ? "  EXTRAPOLATED" : "");
  }
  std::printf("  (+- one standard deviation of the fit, delta method; docs/runtime.md)\n");
}

}  // namespace

void add_model_command(CLI::App& app) {
  auto o = std::make_shared<ModelOptions>();
  CLI::App* cmd = app.add_subcommand(
      "model", "What a Phi model holds (a study's model.json, or paper-A / paper-B), or its values at one sigma");
  cmd->add_option("model", o->model, "model file or built-in name")->required();
  cmd->add_option("--sigma", o->sigma, "evaluate every quantity at this standard deviation (m, or with a unit)");
  cmd->add_option("--d-mean", o->d_mean, "mean diameter (default: the model's own d_mean)");
  cmd->add_flag("--extrapolate", o->extrapolate, "allow sigma/d_mean outside the fitted range (flagged)");
  cmd->add_flag("--json", o->json, "print a JSON object instead of text");
  cmd->callback([o] { run(*o); });
}

}  // namespace pb::cli
