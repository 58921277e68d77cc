#include "direct_command.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "capi_call.h"
#include "units.h"

namespace pb::cli {
namespace {

// The paper's 25 standard deviations (section 3.1 and docs/method.md#study), in millimetres.
const std::vector<std::string> kPaperSigmas = {
    "0.0001mm", "0.001mm", "0.01mm", "0.10mm", "0.15mm", "0.20mm", "0.25mm", "0.30mm", "0.35mm",
    "0.40mm",   "0.45mm",  "0.50mm", "0.55mm", "0.60mm", "0.65mm", "0.70mm", "0.75mm", "0.80mm",
    "0.85mm",   "0.90mm",  "0.95mm", "1.00mm", "1.05mm", "1.10mm", "1.15mm"};

struct DirectOptions {
  std::vector<std::string> sigmas = kPaperSigmas;
  std::string d_mean = "6.072mm";
  long long n = 10000;
  int nf = 101;
  double porosity = 0.413;
  std::string distribution = "gaussian";
  std::string rounding = "floor";
  bool json = false;
};

int32_t rounding_code(const std::string& name) {
  if (name == "floor") return PB_COUNTS_FLOOR;
  if (name == "largest-remainder") return PB_COUNTS_LARGEST_REMAINDER;
  return PB_COUNTS_REAL;  // CLI11 has already restricted the choice
}

PsdPtr make_psd(const DirectOptions& o, double d_mean, double sigma) {
  pb_psd* raw = nullptr;
  if (o.distribution == "gaussian")
    check(pb_psd_create_gaussian(d_mean, sigma, o.nf, o.n, rounding_code(o.rounding), 0, &raw));
  else
    check(pb_psd_create_lognormal(d_mean, sigma, o.nf, o.n, rounding_code(o.rounding), &raw));
  return PsdPtr(raw);
}

void run(const DirectOptions& o) {
  const double d_mean = parse_length(o.d_mean, "--d-mean");
  nlohmann::json rows = nlohmann::json::array();
  std::vector<std::vector<double>> table;
  for (const std::string& text : o.sigmas) {
    const double sigma = parse_length(text, "--sigma");
    PsdPtr psd = make_psd(o, d_mean, sigma);
    std::vector<double> values(PB_DIRECT_COUNT);
    check(pb_direct_properties(psd.get(), o.porosity, PB_DIRECT_COUNT, values.data()));
    nlohmann::json row;
    row["sigma"] = sigma;
    for (int32_t i = 0; i < PB_DIRECT_COUNT; ++i) row[pb_direct_property_key(i)] = values[i];
    rows.push_back(row);
    values.insert(values.begin(), sigma);
    table.push_back(values);
  }
  if (o.json) {
    nlohmann::json units;
    units["sigma"] = "m";
    for (int32_t i = 0; i < PB_DIRECT_COUNT; ++i) units[pb_direct_property_key(i)] = pb_direct_property_unit(i);
    nlohmann::json out = {{"distribution", o.distribution}, {"d_mean", d_mean},
                          {"porosity_target", o.porosity},  {"n_requested", o.n},
                          {"n_fractions", o.nf},            {"rounding", o.rounding},
                          {"units", units},                 {"rows", rows}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("porebed direct: %s distribution, d_mean = %.6g mm, N = %lld, n_f = %d, porosity = %.6g\n",
              o.distribution.c_str(), d_mean * 1e3, o.n, o.nf, o.porosity);
  std::printf("%10s %9s %12s %12s %12s %10s %10s %11s %11s\n", "sigma[mm]", "n", "Vs[m3]", "Vp[m3]",
              "V[m3]", "lc[m]", "Sp[m2]", "S0_K[1/m]", "S0_C[1/m]");
  for (const auto& r : table)
    std::printf("%10.4g %9.0f %12.6e %12.6e %12.6e %10.6f %10.6f %11.4f %11.4f\n", r[0] * 1e3,
                r[1 + PB_DIRECT_N_PARTICLES], r[1 + PB_DIRECT_VS], r[1 + PB_DIRECT_VP],
                r[1 + PB_DIRECT_V], r[1 + PB_DIRECT_LC], r[1 + PB_DIRECT_SP],
                r[1 + PB_DIRECT_S0_KOZENY], r[1 + PB_DIRECT_S0_CARMAN]);
}

}  // namespace

void add_direct_command(CLI::App& app) {
  auto options = std::make_shared<DirectOptions>();
  CLI::App* cmd = app.add_subcommand(
      "direct", "Direct (analytical) properties of the bed per sigma (paper section 3.2, Table 3)");
  cmd->add_option("--sigma", options->sigmas,
                  "standard deviations (m, or with a unit: 0.6mm); default: the paper's 25 values")
      ->expected(1, -1);
  cmd->add_option("--d-mean", options->d_mean, "mean diameter (m or with unit)")->capture_default_str();
  cmd->add_option("--n", options->n, "requested number of particles N")->capture_default_str();
  cmd->add_option("--nf", options->nf, "number of fractions (bins) n_f")->capture_default_str();
  cmd->add_option("--porosity", options->porosity, "target porosity phi_e in (0, 1)")->capture_default_str();
  cmd->add_option("--distribution", options->distribution, "gaussian or lognormal")
      ->check(CLI::IsMember({"gaussian", "lognormal"}))->capture_default_str();
  cmd->add_option("--rounding", options->rounding, "floor (the paper's), largest-remainder or real")
      ->check(CLI::IsMember({"floor", "largest-remainder", "real"}))->capture_default_str();
  cmd->add_flag("--json", options->json, "print a JSON object instead of a table");
  cmd->callback([options] { run(*options); });
}

}  // namespace pb::cli
