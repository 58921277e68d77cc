// C entry points for the Path Tracking Method on a regular grid (lib/ptm).
#include <cmath>
#include <memory>
#include <string>

#include "array_args.h"
#include "guard.h"
#include "handle_registry.h"
#include "handles.h"
#include "ptm/tortuosity_files.h"

namespace {
#include "generated_lists.inc"

using pb::capi::guarded;
using pb::capi::require_capacity;
using pb::capi::require_pointer;
using pb::ptm::GridResult;

void fill_summary(const pb::ptm::GridSummary& s, double* out) {
  // Same order as capi/lists/ptm_summary.txt (checked by tests/capi).
  const double values[PB_PTM_SUMMARY_COUNT] = {
      s.tau_mean, s.tau_sd, s.tau_min, s.tau_max, s.tau_median, s.tau_factor, s.tau_core_mean, s.tau_core_sd,
      static_cast<double>(s.paths), static_cast<double>(s.paths_ok), static_cast<double>(s.paths_failed),
      static_cast<double>(s.failed_by_status[PB_PATH_START_FAILURE]),
      static_cast<double>(s.failed_by_status[PB_PATH_NO_CANDIDATE]),
      static_cast<double>(s.failed_by_status[PB_PATH_DEGENERATE]),
      static_cast<double>(s.failed_by_status[PB_PATH_STEP_GUARD]), static_cast<double>(s.distinct_paths),
      s.length_mean, s.depth, s.z_bottom, s.z_top, s.steps_mean, static_cast<double>(s.threads)};
  std::copy(values, values + PB_PTM_SUMMARY_COUNT, out);
}

void fill_map(const GridResult& r, double* out) {
  for (std::size_t s = 0; s < r.starts(); ++s) out[s] = r.tau(s);
}

const GridResult& result_of(const pb_ptm_result* result) {
  pb::capi::require_handle(result, "result");
  return result->result;
}

void require_path(const char* path) {
  require_pointer(path, "path");
  if (*path == '\0') throw pb::capi::StatusError(PB_ERR_INVALID_ARGUMENT, "path is empty; it must name a file");
}

}  // namespace

extern "C" {

pb_status pb_ptm_options_create(pb_ptm_options** out) {
  return guarded(__func__, [&] {
    require_pointer(out, "out");
    *out = pb::capi::adopt(std::make_unique<pb_ptm_options_s>());
  });
}

void pb_ptm_options_destroy(pb_ptm_options* options) { pb::capi::destroy_handle(options); }

pb_status pb_ptm_options_set(pb_ptm_options* options, const char* key, double value) {
  return guarded(__func__, [&] {
    pb::capi::require_handle(options, "options");
    require_pointer(key, "key");
    pb::ptm::set_option(options->options, key, value);
  });
}

pb_status pb_ptm_options_get(const pb_ptm_options* options, const char* key, double* value) {
  return guarded(__func__, [&] {
    pb::capi::require_handle(options, "options");
    require_pointer(key, "key");
    require_pointer(value, "value");
    *value = pb::ptm::get_option(options->options, key);
  });
}

pb_status pb_ptm_options_set_variant(pb_ptm_options* options, const char* variant) {
  return guarded(__func__, [&] {
    pb::capi::require_handle(options, "options");
    require_pointer(variant, "variant");
    pb::ptm::apply_variant(options->options, variant);
  });
}

const char* pb_ptm_options_variant(const pb_ptm_options* options) {
  if (!pb::capi::is_live(options, pb::capi::HandleName<pb_ptm_options_s>::value)) return nullptr;
  static const std::vector<std::string> names = [] {
    auto v = pb::ptm::variant_names();
    v.emplace_back("custom");
    return v;
  }();
  const std::string name = pb::ptm::variant_of(options->options);
  for (const std::string& n : names)
    if (n == name) return n.c_str();
  return nullptr;
}

int32_t pb_ptm_option_count(void) { return static_cast<int32_t>(pb::ptm::option_keys().size()); }

const char* pb_ptm_option_key(int32_t index) {
  static const std::vector<std::string> keys = pb::ptm::option_keys();
  return index >= 0 && static_cast<std::size_t>(index) < keys.size() ? keys[static_cast<std::size_t>(index)].c_str()
                                                                      : nullptr;
}

int32_t pb_ptm_variant_count(void) { return static_cast<int32_t>(pb::ptm::variant_names().size()); }

const char* pb_ptm_variant_name(int32_t index) {
  static const std::vector<std::string> names = pb::ptm::variant_names();
  return index >= 0 && static_cast<std::size_t>(index) < names.size()
             ? names[static_cast<std::size_t>(index)].c_str()
             : nullptr;
}

pb_status pb_tortuosity_grid(const pb_bed* bed, int32_t nx, int32_t ny, const pb_ptm_options* options,
                             pb_progress_fn progress, void* user, int64_t map_capacity, double* tau_map,
                             int32_t summary_capacity, double* summary, pb_ptm_result** result) {
  return guarded(__func__, [&] {
    if (result != nullptr) *result = nullptr;
    pb::capi::require_handle(bed, "bed");
    pb::capi::require_handle_or_null(options, "options");
    pb::require_integer_range("nx", nx, 1, 100000);
    pb::require_integer_range("ny", ny, 1, 100000);
    if (tau_map != nullptr) require_capacity("map_capacity", map_capacity, static_cast<long long>(nx) * ny);
    if (summary != nullptr) require_capacity("summary_capacity", summary_capacity, PB_PTM_SUMMARY_COUNT);
    const pb::ptm::PtmOptions defaults;
    pb::Progress callback;
    if (progress != nullptr)
      callback = [&](double fraction, const char* stage) { return progress(user, fraction, stage) != 0; };
    auto handle = std::make_unique<pb_ptm_result_s>(
        pb::ptm::tortuosity_grid(bed->bed, nx, ny, options != nullptr ? options->options : defaults, callback));
    if (tau_map != nullptr) fill_map(handle->result, tau_map);
    if (summary != nullptr) fill_summary(handle->result.summary, summary);
    if (result != nullptr) *result = pb::capi::adopt(std::move(handle));
  });
}

void pb_ptm_result_destroy(pb_ptm_result* result) { pb::capi::destroy_handle(result); }

pb_status pb_ptm_result_info(const pb_ptm_result* result, int32_t* nx, int32_t* ny, int64_t* traced_paths,
                             int32_t* has_polylines) {
  return guarded(__func__, [&] {
    const GridResult& r = result_of(result);
    if (nx != nullptr) *nx = r.nx;
    if (ny != nullptr) *ny = r.ny;
    if (traced_paths != nullptr) *traced_paths = static_cast<int64_t>(r.paths.size());
    if (has_polylines != nullptr) *has_polylines = r.has_polylines ? 1 : 0;
  });
}

pb_status pb_ptm_result_get_map(const pb_ptm_result* result, int64_t capacity, double* tau_map) {
  return guarded(__func__, [&] {
    const GridResult& r = result_of(result);
    require_capacity("capacity", capacity, static_cast<long long>(r.starts()));
    require_pointer(tau_map, "tau_map");
    fill_map(r, tau_map);
  });
}

pb_status pb_ptm_result_get_summary(const pb_ptm_result* result, int32_t capacity, double* summary) {
  return guarded(__func__, [&] {
    const GridResult& r = result_of(result);
    require_capacity("capacity", capacity, PB_PTM_SUMMARY_COUNT);
    require_pointer(summary, "summary");
    fill_summary(r.summary, summary);
  });
}

pb_status pb_ptm_result_get_paths(const pb_ptm_result* result, int64_t capacity, int32_t* status, int64_t* path_id,
                                  double* tau, double* length, int64_t* steps, int64_t* triangles,
                                  double* start_points, double* end_points) {
  return guarded(__func__, [&] {
    const GridResult& r = result_of(result);
    require_capacity("capacity", capacity, static_cast<long long>(r.starts()));
    for (std::size_t s = 0; s < r.starts(); ++s) {
      const std::int32_t p = r.path_of_start[s];
      const pb::ptm::PathResult* path = p >= 0 ? &r.paths[static_cast<std::size_t>(p)] : nullptr;
      const pb::ptm::Point origin = r.start_point(s);
      if (status != nullptr) status[s] = static_cast<int32_t>(r.status(s));
      if (path_id != nullptr) path_id[s] = p;
      if (tau != nullptr) tau[s] = r.tau(s);
      if (length != nullptr) length[s] = path != nullptr ? path->length : 0.0;
      if (steps != nullptr) steps[s] = path != nullptr ? path->steps : 0;
      for (std::size_t k = 0; k < 3; ++k) {
        if (triangles != nullptr)
          triangles[3 * s + k] = p >= 0 ? static_cast<int64_t>(r.triangles[static_cast<std::size_t>(p)][k]) : -1;
        if (start_points != nullptr) start_points[3 * s + k] = path != nullptr ? path->start[k] : origin[k];
        if (end_points != nullptr) end_points[3 * s + k] = path != nullptr ? path->end[k] : origin[k];
      }
    }
  });
}

pb_status pb_ptm_result_get_polyline(const pb_ptm_result* result, int64_t start, int64_t capacity, double* points,
                                     int64_t* n_points) {
  return guarded(__func__, [&] {
    const GridResult& r = result_of(result);
    pb::require_integer_range("start", start, 0, static_cast<std::int64_t>(r.starts()) - 1);
    require_pointer(n_points, "n_points");
    if (!r.has_polylines)
      throw pb::capi::StatusError(PB_ERR_UNSUPPORTED,
                                  "the grid was run without polylines; set the option polylines = 1 to keep them");
    const std::int32_t p = r.path_of_start[static_cast<std::size_t>(start)];
    static const std::vector<pb::ptm::Point> none;
    const std::vector<pb::ptm::Point>& line = p >= 0 ? r.paths[static_cast<std::size_t>(p)].polyline : none;
    *n_points = static_cast<int64_t>(line.size());
    if (points == nullptr) return;
    require_capacity("capacity", capacity, static_cast<long long>(line.size()));
    for (std::size_t k = 0; k < line.size(); ++k)
      for (std::size_t c = 0; c < 3; ++c) points[3 * k + c] = line[k][c];
  });
}

pb_status pb_ptm_result_write_map_csv(const pb_ptm_result* result, const char* path) {
  return guarded(__func__, [&] {
    const GridResult& r = result_of(result);
    require_path(path);
    pb::ptm::write_tau_map_csv(r, path);
  });
}

pb_status pb_ptm_result_write_heatmap_svg(const pb_ptm_result* result, const char* path) {
  return guarded(__func__, [&] {
    const GridResult& r = result_of(result);
    require_path(path);
    pb::ptm::write_tau_heatmap_svg(r, path);
  });
}

pb_status pb_ptm_result_write_paths_vtk(const pb_ptm_result* result, const char* path) {
  return guarded(__func__, [&] {
    const GridResult& r = result_of(result);
    require_path(path);
    pb::ptm::write_paths_vtk(r, path);
  });
}

int32_t pb_ptm_summary_value_count(void) { return PB_PTM_SUMMARY_COUNT; }

const char* pb_ptm_summary_key(int32_t index) {
  return index >= 0 && index < PB_PTM_SUMMARY_COUNT ? kPtmSummaryRows[index].key : nullptr;
}

const char* pb_ptm_summary_unit(int32_t index) {
  return index >= 0 && index < PB_PTM_SUMMARY_COUNT ? kPtmSummaryRows[index].unit : nullptr;
}

}  // extern "C"
