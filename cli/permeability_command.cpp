#include "permeability_command.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "bed_file_options.h"
#include "capi_call.h"
#include "progress.h"
#include "units.h"

namespace pb::cli {
namespace {

struct PermeabilityOptions {
  std::string file;
  BedFileOptions bed_file;  // --format, --length-unit, --frame, --periodic
  std::string axis = "z";
  std::string tau_grid;  // NXxNY; empty: the library's default
  std::string margin;    // a length; empty: the library's default
  int threads = 0;
  std::vector<std::string> settings;  // key=value
  std::string vtk;
  bool json = false, quiet = false;
};

int axis_of(const std::string& name) {
  const std::string axes = "xyz";
  if (name.size() != 1 || axes.find(name[0]) == std::string::npos)
    throw std::invalid_argument("--axis: '" + name + "' must be x, y or z");
  return static_cast<int>(axes.find(name[0]));
}

// "NXxNY" as two integers; their range is the library's to check.
void parse_tau_grid(const std::string& text, int& nx, int& ny) {
  char separator = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &nx, &separator, &ny, &rest) != 3 ||
      (separator != 'x' && separator != 'X') || text.find_first_of(" \t+") != std::string::npos)
    throw std::invalid_argument("--tau-grid: '" + text + "' is not NXxNY (e.g. 100x100, or 0x0 for no tau map)");
}

PoreOptionsPtr make_options(const PermeabilityOptions& o) {
  pb_pore_options* raw = nullptr;
  check(pb_pore_options_create(&raw));
  PoreOptionsPtr options(raw);
  const auto set = [&](const std::string& key, double value) {
    check(pb_pore_options_set(options.get(), key.c_str(), value));
  };
  set("threads", o.threads);
  if (!o.margin.empty()) set("margin", parse_length(o.margin, "--margin"));
  if (!o.tau_grid.empty()) {
    int nx = 0, ny = 0;
    parse_tau_grid(o.tau_grid, nx, ny);
    set("tau_nx", nx);
    set("tau_ny", ny);
  }
  // --option comes last: a key=value overrides the dedicated flags.
  try {
    apply_settings(o.settings, set);
  } catch (const std::invalid_argument& e) {
    // apply_settings names its usual flag, --set (an alias here); say the one this command documents.
    const std::string message = e.what();
    throw std::invalid_argument(message.rfind("--set", 0) == 0 ? "--option" + message.substr(5) : message);
  }
  return options;
}

void run(const PermeabilityOptions& o) {
  const int axis = axis_of(o.axis);
  PoreOptionsPtr options = make_options(o);
  BedPtr bed = read_bed_file(o.file, o.bed_file).bed;

  // Progress only on a terminal: a log or a pipe gets the result alone.
  const bool progress = !o.quiet && isatty(STDERR_FILENO) != 0;
  int last = -1;
  std::vector<double> summary(PB_PORE_SUMMARY_COUNT);
  pb_pore_result* raw_result = nullptr;
  const pb_status status = pb_permeability(bed.get(), axis, options.get(), progress ? show_progress : nullptr, &last,
                                           PB_PORE_SUMMARY_COUNT, summary.data(), &raw_result);
  if (progress) end_progress();
  check(status);
  PoreResultPtr result(raw_result);
  int32_t tau_nx = 0, tau_ny = 0;
  check(pb_pore_result_info(result.get(), nullptr, nullptr, nullptr, &tau_nx, &tau_ny));
  if (!o.vtk.empty()) check(pb_pore_result_write_vtk(result.get(), o.vtk.c_str()));

  if (o.json) {
    nlohmann::json out = {{"file", o.file}, {"axis", o.axis}, {"tau_grid", {tau_nx, tau_ny}}};
    nlohmann::json units;
    for (int32_t i = 0; i < PB_PORE_SUMMARY_COUNT; ++i) {
      out[pb_pore_summary_key(i)] = summary[static_cast<std::size_t>(i)];  // NaN (no tau map) -> null
      units[pb_pore_summary_key(i)] = pb_pore_summary_unit(i);
    }
    out["units"] = units;
    if (!o.vtk.empty()) out["vtk"] = o.vtk;
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("porebed permeability: %s, flow along %s, tau map %d x %d, %.3f s\n", o.file.c_str(), o.axis.c_str(),
              tau_nx, tau_ny, summary[PB_PORE_SECONDS]);
  for (int32_t i = 0; i < PB_PORE_SUMMARY_COUNT; ++i)
    std::printf("  %-22s = %-16.10g %s\n", pb_pore_summary_key(i), summary[static_cast<std::size_t>(i)],
                pb_pore_summary_unit(i));
  if (!o.vtk.empty()) std::printf("network written to %s\n", o.vtk.c_str());
}

}  // namespace

void add_permeability_command(CLI::App& app) {
  auto o = std::make_shared<PermeabilityOptions>();
  CLI::App* p = app.add_subcommand(
      "permeability",
      "Permeability of a bed file from its pore network (regular triangulation, Stokes flow in the throats) and "
      "the shortest-path tortuosity over it");
  p->add_option("file", o->file, "bed file: porebed CSV (x,y,z,r in metres), LAMMPS/LIGGGHTS dump or data, XYZR/XYZD, YADE text in a walled box")->required();
  add_bed_file_options(p, o->bed_file);
  p->add_option("--axis", o->axis, "flow direction: x, y or z")->capture_default_str();
  p->add_option("--tau-grid", o->tau_grid, "start cells NXxNY of the shortest-path tau map (0x0: none) [100x100]");
  p->add_option("--margin", o->margin, "start cells keep this far from the lateral walls (m or with a unit) [0]");
  p->add_option("--threads", o->threads, "threads (0 = OpenMP default)")->capture_default_str();
  p->add_option("--option,--set", o->settings,
                "pore-network option key=value, applied last (see pb_pore_options_set: hydraulic_radius, "
                "interior_fraction, core_band, tolerance, max_iterations, ...)");
  p->add_option("--vtk", o->vtk, "write the network (pores, throats, pressures, fluxes) as VTK for ParaView");
  p->add_flag("--json", o->json, "print a JSON object");
  p->add_flag("--quiet", o->quiet, "no progress on stderr (it is shown only on a terminal anyway)");
  p->callback([o] { run(*o); });
}

}  // namespace pb::cli
