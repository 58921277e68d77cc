#include "closure_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "capi_call.h"
#include "openfoam_file.h"
#include "phi_model_source.h"
#include "units.h"

namespace pb::cli {
namespace {

struct ClosureOptions {
  std::string law = "ergun";
  double porosity = 0.413;
  std::string diameter, d_mean, sigma;
  double tau = 0;
  double mu = 1.0e-3;   // water at 20 C [Pa s]
  double rho = 998.2;   // [kg/m^3]
  double velocity = 0.01;
  bool openfoam = false;
  std::string zone = "porosity1", cell_zone = "porousZone";
  bool json = false;
  std::string model;    // a Phi model file or built-in name (docs/runtime.md)
  std::string zones;    // "name:sigma,name:sigma,...": one porosityProperties entry per cell zone
  bool extrapolate = false;
  std::string out;      // --openfoam: write a whole porosityProperties file here
};

const std::map<std::string, int32_t> kLaws = {
    {"ergun", PB_LAW_ERGUN},
    {"macdonald", PB_LAW_MACDONALD_SMOOTH},
    {"macdonald-rough", PB_LAW_MACDONALD_ROUGH},
    {"kozeny-carman", PB_LAW_KOZENY_CARMAN},
    {"kozeny-carman-paper", PB_LAW_KOZENY_CARMAN_PAPER},
    {"network-ergun", PB_LAW_NETWORK_ERGUN},
    {"network-macdonald", PB_LAW_NETWORK_MACDONALD_SMOOTH},
    {"network-macdonald-rough", PB_LAW_NETWORK_MACDONALD_ROUGH}};

// One zone of a bed: its name (an OpenFOAM cell zone with --openfoam) and its distribution.
struct Zone {
  std::string name;
  double sigma = 0;
  std::vector<double> values;  // pb_closure_value order
  bool extrapolated = false;
};

// A single bin of the given diameter: the closure of monodisperse spheres of that size.
PsdPtr monodisperse(double d) {
  pb_psd* raw = nullptr;
  const double count = 1;
  check(pb_psd_create_bins(1, &d, &count, &raw));
  return PsdPtr(raw);
}

std::vector<Zone> parse_zones(const std::string& text) {
  std::vector<Zone> zones;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == item.size())
      throw std::invalid_argument("--zones: '" + item + "' is not name:sigma (e.g. upstream:0.2mm)");
    zones.push_back({item.substr(0, colon), parse_length(item.substr(colon + 1), "--zones"), {}, false});
    start = end + 1;
  }
  return zones;
}

std::string openfoam_entry(const std::vector<double>& v, const std::string& zone, const std::string& cell_zone) {
  int64_t length = 0;
  check(pb_closure_openfoam_entry(v[PB_CLOSURE_A], v[PB_CLOSURE_B], zone.c_str(), cell_zone.c_str(), 0, nullptr,
                                  &length));
  std::string text(static_cast<std::size_t>(length), '\0');
  check(pb_closure_openfoam_entry(v[PB_CLOSURE_A], v[PB_CLOSURE_B], zone.c_str(), cell_zone.c_str(), length,
                                  text.data(), &length));
  text.resize(static_cast<std::size_t>(length - 1));
  return text;
}

nlohmann::json values_json(const std::vector<double>& v) {
  nlohmann::json out;
  for (int32_t i = 0; i < PB_CLOSURE_COUNT; ++i) out[pb_closure_value_key(i)] = v[static_cast<std::size_t>(i)];
  return out;
}

nlohmann::json units_json() {
  nlohmann::json units;
  for (int32_t i = 0; i < PB_CLOSURE_COUNT; ++i) units[pb_closure_value_key(i)] = pb_closure_value_unit(i);
  return units;
}

// The JSON object's fluid and unit keys, shared by the outputs with and without a model.
void print_json(nlohmann::json out, const ClosureOptions& o) {
  out["law"] = o.law;
  out["mu"] = o.mu;
  out["rho"] = o.rho;
  out["velocity"] = o.velocity;
  out["units"] = units_json();
  std::cout << out.dump(2) << "\n";
}

std::string format_tau(double tau) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", tau);
  return text;
}

// Which tortuosity the law used, said with every closure (docs/method.md#tortuosity-decision):
// only the paper's literal Kozeny-Carman takes tau; from a model it is the model's tau(sigma),
// the PTM whole-bed mean tau of the model's rule set (the paper's measure), never tau_core.
std::string tau_source(int32_t law, const ClosureOptions& o, const pb_phi_model* model) {
  if (law != PB_LAW_KOZENY_CARMAN_PAPER) return "none (this law takes no tortuosity)";
  if (model != nullptr) {
    const std::string variant = pb_phi_model_text(model, PB_PHI_FIELD_PTM_VARIANT);
    return "the model's tau(sigma): the PTM whole-bed mean tau of rule set " +
           (variant.empty() ? std::string("(not recorded)") : variant) + ", the paper's measure";
  }
  if (o.tau > 0) return "--tau " + format_tau(o.tau) + " (given)";
  return "the paper's Eq. 20 at this sigma (PTM whole-bed mean tau, rule set S0)";
}

void print_table(const std::vector<double>& v) {
  for (int32_t i = 0; i < PB_CLOSURE_COUNT; ++i)
    std::printf("  %-18s = %-14.8g %s\n", pb_closure_value_key(i), v[static_cast<std::size_t>(i)],
                pb_closure_value_unit(i));
}

// The closure from the distribution's own direct properties (no model): pb_closure_runtime or,
// for a single diameter, pb_closure_for_distribution.
void run_without_model(const ClosureOptions& o, int32_t law) {
  if (law >= PB_LAW_NETWORK_ERGUN)
    throw std::invalid_argument("--law " + o.law + " takes A = 1/K(sigma) from a Phi model's pore-network "
                                "permeability: give --model (a study's model.json)");
  if (!o.zones.empty()) throw std::invalid_argument("--zones needs --model (the zones' closures come from a Phi model)");
  std::vector<double> v(PB_CLOSURE_COUNT);
  if (!o.sigma.empty()) {
    if (o.d_mean.empty()) throw std::invalid_argument("--sigma needs --d-mean (the Gaussian's mean), or --model");
    check(pb_closure_runtime(law, parse_length(o.d_mean, "--d-mean"), parse_length(o.sigma, "--sigma"),
                             o.porosity, o.tau, o.mu, o.rho, o.velocity, PB_CLOSURE_COUNT, v.data()));
  } else {
    if (o.diameter.empty()) throw std::invalid_argument("give --diameter, or --d-mean with --sigma, or --model");
    const PsdPtr psd = monodisperse(parse_length(o.diameter, "--diameter"));
    check(pb_closure_for_distribution(psd.get(), law, o.porosity, o.tau, o.mu, o.rho, o.velocity,
                                      PB_CLOSURE_COUNT, v.data()));
  }
  if (o.openfoam) {
    const std::string entry = openfoam_entry(v, o.zone, o.cell_zone);
    char comment[160];
    std::snprintf(comment, sizeof comment, "porebed %s: %s, porosity %g, d32 %.8g m", pb_version_string(),
                  o.law.c_str(), o.porosity, v[PB_CLOSURE_D32]);
    const std::string tau_line = "tau: " + tau_source(law, o, nullptr);
    if (!o.out.empty()) {
      write_porosity_properties(o.out, std::string(comment) + "\n" + tau_line, entry);
    } else {
      std::cout << "// " << comment << "\n// " << tau_line << "\n" << entry;
    }
    return;
  }
  if (o.json) {
    nlohmann::json out = values_json(v);
    out["tau_source"] = tau_source(law, o, nullptr);
    print_json(out, o);
    return;
  }
  std::printf("porebed closure: %s, porosity %.6g, d32 = %.6g mm\n", o.law.c_str(), o.porosity,
              v[PB_CLOSURE_D32] * 1e3);
  std::printf("  tau: %s\n", tau_source(law, o, nullptr).c_str());
  print_table(v);
  std::printf("  (pressure gradient and Reynolds number for mu = %g Pa s, rho = %g kg/m^3, v = %g m/s)\n",
              o.mu, o.rho, o.velocity);
}

// The closure of each zone from a Phi model: porosity, S0 (d32 = 6/S0), tau and K are the
// model's functions of sigma/d_mean (pb_phi_model_closure).
void run_with_model(const ClosureOptions& o, int32_t law) {
  const PhiModelPtr model = open_phi_model(o.model);
  double d_mean = 0;
  if (!o.d_mean.empty()) {
    d_mean = parse_length(o.d_mean, "--d-mean");
  } else {
    std::vector<double> setup(PB_PHI_SETUP_COUNT);
    check(pb_phi_model_get_setup(model.get(), PB_PHI_SETUP_COUNT, setup.data()));
    d_mean = setup[PB_PHI_SETUP_D_MEAN];  // the beds' own mean diameter
  }
  std::vector<Zone> zones;
  if (!o.zones.empty()) {
    if (!o.sigma.empty()) throw std::invalid_argument("give --sigma or --zones, not both");
    zones = parse_zones(o.zones);
  } else {
    if (o.sigma.empty()) throw std::invalid_argument("--model needs --sigma (or --zones name:sigma,...)");
    zones.push_back({o.zone, parse_length(o.sigma, "--sigma"), {}, false});
  }
  const int32_t flags = o.extrapolate ? PB_PHI_EXTRAPOLATE : 0;
  for (Zone& z : zones) {
    z.values.assign(PB_CLOSURE_COUNT, 0.0);
    int32_t value_flags = 0;
    if (pb_phi_model_closure(model.get(), law, d_mean, z.sigma, flags, o.mu, o.rho, o.velocity, PB_CLOSURE_COUNT,
                             z.values.data(), &value_flags) != PB_OK) {
      const std::string message = pb_last_error();
      throw std::runtime_error(message + (message.find("PB_PHI_EXTRAPOLATE") != std::string::npos
                                              ? " (on the command line: --extrapolate)"
                                              : ""));
    }
    z.extrapolated = (value_flags & PB_PHI_VALUE_EXTRAPOLATED) != 0;
  }
  const std::string label = phi_model_label(model.get());
  if (o.openfoam) {
    std::string entries, comment = "porebed " + std::string(pb_version_string()) + ": law " + o.law +
                                   " from the Phi model " + label + ", d_mean " + std::to_string(d_mean) + " m" +
                                   "\ntau: " + tau_source(law, o, model.get());
    for (const Zone& z : zones) {
      // With --zones each entry is named after its cell zone; a single --sigma keeps --zone/--cell-zone.
      entries += openfoam_entry(z.values, z.name, o.zones.empty() ? o.cell_zone : z.name);
      char line[200];
      std::snprintf(line, sizeof line, "\n%s: sigma %.6g m, porosity %.6g, d32 %.8g m%s", z.name.c_str(), z.sigma,
                    z.values[PB_CLOSURE_POROSITY], z.values[PB_CLOSURE_D32],
                    z.extrapolated ? " (EXTRAPOLATED beyond the fitted sigma range)" : "");
      comment += line;
    }
    if (!o.out.empty()) {
      write_porosity_properties(o.out, comment, entries);
    } else {
      std::string commented;
      std::size_t start = 0;
      while (start < comment.size()) {
        const std::size_t end = std::min(comment.find('\n', start), comment.size());
        commented += "// " + comment.substr(start, end - start) + "\n";
        start = end + 1;
      }
      std::cout << commented << entries;
    }
    return;
  }
  if (o.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const Zone& z : zones) {
      nlohmann::json entry = values_json(z.values);
      entry["zone"] = z.name;
      entry["sigma"] = z.sigma;
      entry["extrapolated"] = z.extrapolated;
      list.push_back(entry);
    }
    nlohmann::json out = o.zones.empty() ? list[0] : nlohmann::json{{"zones", list}};
    out["model"] = pb_phi_model_text(model.get(), PB_PHI_FIELD_NAME);
    out["model_origin"] = pb_phi_model_text(model.get(), PB_PHI_FIELD_ORIGIN);
    out["d_mean"] = d_mean;
    out["tau_source"] = tau_source(law, o, model.get());
    print_json(out, o);
    return;
  }
  std::printf("porebed closure: %s from the Phi model %s at d_mean = %.6g mm\n", o.law.c_str(), label.c_str(),
              d_mean * 1e3);
  std::printf("  tau: %s\n", tau_source(law, o, model.get()).c_str());
  for (const Zone& z : zones) {
    std::printf("zone %s: sigma = %.6g mm (sigma/d_mean = %.6g)%s\n", z.name.c_str(), z.sigma * 1e3, z.sigma / d_mean,
                z.extrapolated ? "  EXTRAPOLATED beyond the fitted range" : "");
    print_table(z.values);
  }
  std::printf("  (pressure gradient and Reynolds number for mu = %g Pa s, rho = %g kg/m^3, v = %g m/s)\n", o.mu,
              o.rho, o.velocity);
}

void run(const ClosureOptions& o) {
  const int32_t law = kLaws.at(o.law);
  if (!o.out.empty() && !o.openfoam) throw std::invalid_argument("--out writes a porosityProperties file: give --openfoam");
  if (o.model.empty())
    run_without_model(o, law);
  else
    run_with_model(o, law);
}

}  // namespace

void add_closure_command(CLI::App& app) {
  auto o = std::make_shared<ClosureOptions>();
  CLI::App* cmd = app.add_subcommand("closure", "Closure coefficients -dp/dx = A mu v + B rho v^2 (paper Eq. 1)");
  std::vector<std::string> names;
  for (const auto& [name, code] : kLaws) names.push_back(name);
  cmd->add_option("--law", o->law, "closure law (network-*: A = 1/K(sigma) of a --model's pore network)")
      ->check(CLI::IsMember(names))
      ->capture_default_str();
  CLI::Option* model = cmd->add_option(
      "--model", o->model,
      "a Phi model: a study's model.json, or paper-A / paper-B (the paper's published functions); porosity, S0, tau "
      "and K then come from its functions of sigma/d_mean (docs/runtime.md)");
  CLI::Option* porosity = cmd->add_option("--porosity", o->porosity, "porosity in (0, 1)")->capture_default_str();
  CLI::Option* diameter =
      cmd->add_option("--diameter", o->diameter, "particle (Sauter) diameter, m or with a unit (6.072mm)");
  cmd->add_option("--d-mean", o->d_mean,
                  "mean of a Gaussian size distribution (with --sigma; with --model: default the model's d_mean)");
  cmd->add_option("--sigma", o->sigma, "standard deviation of the Gaussian; d32 is computed from it");
  CLI::Option* tau =
      cmd->add_option("--tau", o->tau, "geometric tortuosity for kozeny-carman-paper; 0 = the paper's Eq. 20")
          ->capture_default_str();
  cmd->add_option("--zones", o->zones,
                  "with --model: zones of a layered or segregated bed, name:sigma,... (e.g. upstream:0.2mm,"
                  "downstream:1.0mm); with --openfoam one porosityProperties entry per cell zone of that name");
  cmd->add_flag("--extrapolate", o->extrapolate,
                "with --model: allow sigma/d_mean outside the model's fitted range (flagged in the output)");
  cmd->add_option("--mu", o->mu, "dynamic viscosity [Pa s]")->capture_default_str();
  cmd->add_option("--rho", o->rho, "density [kg/m^3]")->capture_default_str();
  cmd->add_option("--velocity", o->velocity, "superficial velocity [m/s] for -dp/dx")->capture_default_str();
  cmd->add_flag("--openfoam", o->openfoam, "print a porosityProperties entry for DarcyForchheimer instead");
  cmd->add_option("--out", o->out, "with --openfoam: write a complete constant/porosityProperties file here (atomic)");
  cmd->add_option("--zone", o->zone, "name of the OpenFOAM entry")->capture_default_str();
  cmd->add_option("--cell-zone", o->cell_zone, "OpenFOAM cell zone")->capture_default_str();
  cmd->add_flag("--json", o->json, "print a JSON object instead of a table");
  // With a model the bed's porosity, diameter and tortuosity are the model's.
  model->excludes(porosity)->excludes(diameter)->excludes(tau);
  cmd->callback([o] { run(*o); });
}

}  // namespace pb::cli
