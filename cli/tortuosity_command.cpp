#include "tortuosity_command.h"

#include <chrono>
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


struct TortuosityOptions {
  std::string file;
  BedFileOptions bed_file;  // --format, --length-unit, --frame, --periodic
  std::string grid = "100x100";
  std::string axis = "z";
  std::string variant = "S0";
  std::string margin = "0";
  int threads = 0;
  std::vector<std::string> sets;  // key=value
  std::string map, heatmap, paths;
  bool json = false, quiet = false;
};

void parse_grid(const std::string& text, int32_t& nx, int32_t& ny) {
  const auto x = text.find_first_of("xX");
  std::size_t used_x = 0, used_y = 0;
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    nx = std::stoi(text.substr(0, x), &used_x);
    ny = std::stoi(text.substr(x + 1), &used_y);
  } catch (const std::exception&) {
    throw std::invalid_argument("--grid: '" + text + "' is not NXxNY (e.g. 100x100)");
  }
  if (used_x != x || used_y != text.size() - x - 1)
    throw std::invalid_argument("--grid: '" + text + "' is not NXxNY (e.g. 100x100)");
}

int axis_index(const std::string& axis) {
  if (axis == "x") return PB_AXIS_X;
  if (axis == "y") return PB_AXIS_Y;
  if (axis == "z") return PB_AXIS_Z;
  throw std::invalid_argument("--axis: '" + axis + "' must be x, y or z");
}

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

void run(const TortuosityOptions& o) {
  int32_t nx = 0, ny = 0;
  parse_grid(o.grid, nx, ny);
  if (!o.heatmap.empty() && !ends_with(o.heatmap, ".svg"))
    throw std::invalid_argument("--heatmap: '" + o.heatmap + "' must end in .svg (heat maps are written as SVG)");
  pb_ptm_options* raw_options = nullptr;
  check(pb_ptm_options_create(&raw_options));
  PtmOptionsPtr options(raw_options);
  check(pb_ptm_options_set_variant(options.get(), o.variant.c_str()));
  check(pb_ptm_options_set(options.get(), "axis", axis_index(o.axis)));
  check(pb_ptm_options_set(options.get(), "margin", parse_length(o.margin, "--margin")));
  check(pb_ptm_options_set(options.get(), "threads", o.threads));
  check(pb_ptm_options_set(options.get(), "polylines", o.paths.empty() ? 0 : 1));
  apply_settings(o.sets, [&](const std::string& key, double value) {
    check(pb_ptm_options_set(options.get(), key.c_str(), value));
  });

  BedPtr bed = read_bed_file(o.file, o.bed_file).bed;
  std::vector<double> summary(PB_PTM_SUMMARY_COUNT);
  pb_ptm_result* raw_result = nullptr;
  int last = -1;
  const auto start = std::chrono::steady_clock::now();
  const pb_status status = pb_tortuosity_grid(bed.get(), nx, ny, options.get(), o.quiet ? nullptr : show_progress,
                                              &last, 0, nullptr, PB_PTM_SUMMARY_COUNT, summary.data(), &raw_result);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.quiet) end_progress();
  check(status);
  PtmResultPtr result(raw_result);
  if (!o.map.empty()) check(pb_ptm_result_write_map_csv(result.get(), o.map.c_str()));
  if (!o.heatmap.empty()) check(pb_ptm_result_write_heatmap_svg(result.get(), o.heatmap.c_str()));
  if (!o.paths.empty()) check(pb_ptm_result_write_paths_vtk(result.get(), o.paths.c_str()));

  const std::string variant = pb_ptm_options_variant(options.get());
  if (o.json) {
    nlohmann::json out = {{"file", o.file}, {"grid", {nx, ny}}, {"axis", o.axis}, {"variant", variant},
                          {"seconds", seconds}};
    nlohmann::json units;
    for (int32_t i = 0; i < PB_PTM_SUMMARY_COUNT; ++i) {
      out[pb_ptm_summary_key(i)] = summary[static_cast<std::size_t>(i)];
      units[pb_ptm_summary_key(i)] = pb_ptm_summary_unit(i);
    }
    out["units"] = units;
    for (const auto& [key, file] : {std::pair<const char*, const std::string&>{"map", o.map},
                                    {"heatmap", o.heatmap}, {"paths", o.paths}})
      if (!file.empty()) out[key] = file;
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("porebed tortuosity: %s, %d x %d paths along %s, rule set %s, %.3f s\n", o.file.c_str(), nx, ny,
              o.axis.c_str(), variant.c_str(), seconds);
  for (int32_t i = 0; i < PB_PTM_SUMMARY_COUNT; ++i)
    std::printf("  %-22s = %-16.10g %s\n", pb_ptm_summary_key(i), summary[static_cast<std::size_t>(i)],
                pb_ptm_summary_unit(i));
  for (const std::string* file : {&o.map, &o.heatmap, &o.paths})
    if (!file->empty()) std::printf("written to %s\n", file->c_str());
}

}  // namespace

void add_tortuosity_command(CLI::App& app) {
  auto o = std::make_shared<TortuosityOptions>();
  CLI::App* t = app.add_subcommand(
      "tortuosity", "Geometric tortuosity of a bed file: Path Tracking Method on a regular grid (paper section 3.5)");
  t->add_option("file", o->file, "bed file: porebed CSV (x,y,z,r in metres), LAMMPS/LIGGGHTS dump or data, XYZR/XYZD, YADE text")->required();
  add_bed_file_options(t, o->bed_file);
  t->add_option("--grid", o->grid, "start points NXxNY")->capture_default_str();
  t->add_option("--axis", o->axis, "direction of the paths: x, y or z")->capture_default_str();
  t->add_option("--variant", o->variant, "rule set: S0, S2, S4 or V3 (docs/ptm.md)")->capture_default_str();
  t->add_option("--margin", o->margin, "lateral margin of the start grid (m or with a unit)")->capture_default_str();
  t->add_option("--threads", o->threads, "threads (0 = OpenMP default)")->capture_default_str();
  t->add_option("--set", o->sets, "further PTM option key=value (see pb_ptm_options_set)");
  t->add_option("--map", o->map, "write the tau map as CSV");
  t->add_option("--heatmap", o->heatmap, "write the tau map as an SVG heat map");
  t->add_option("--paths", o->paths, "write the paths as VTK polylines for ParaView");
  t->add_flag("--json", o->json, "print a JSON object");
  t->add_flag("--quiet", o->quiet, "no progress on stderr");
  t->callback([o] { run(*o); });
}

}  // namespace pb::cli
