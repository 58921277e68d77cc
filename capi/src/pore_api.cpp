// C entry points for the pore-network permeability and shortest-path tortuosity (lib/pore).
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "array_args.h"
#include "guard.h"
#include "handle_registry.h"
#include "handles.h"
#include "pore/network_vtk.h"

namespace {
#include "generated_lists.inc"

using pb::capi::guarded;
using pb::capi::require_capacity;
using pb::capi::require_pointer;
using pb::pore::PermeabilityResult;

void fill_summary(const pb::pore::PermeabilitySummary& s, double* out) {
  // Same order as capi/lists/pore_summary.txt (checked by tests/capi).
  const double values[PB_PORE_SUMMARY_COUNT] = {
      s.K, s.K_interior, s.K_core, s.K_wall, s.porosity, s.d32, s.K_ergun, s.K_kozeny_carman, s.K_over_ergun,
      s.K_over_kozeny_carman, s.tau_shortest, s.tau_shortest_sd, s.tau_shortest_min, s.tau_shortest_max, s.length,
      s.area, s.network_fluid_volume, s.fluid_volume_error, static_cast<double>(s.spheres),
      static_cast<double>(s.hidden_spheres), static_cast<double>(s.pores), static_cast<double>(s.throats),
      static_cast<double>(s.inlet_pores), static_cast<double>(s.outlet_pores), static_cast<double>(s.iterations),
      s.residual, static_cast<double>(s.threads), s.seconds, s.porosity_core, s.K_core_over_ergun_core};
  std::copy(values, values + PB_PORE_SUMMARY_COUNT, out);
}

const PermeabilityResult& result_of(const pb_pore_result* result) {
  pb::capi::require_handle(result, "result");
  return result->result;
}

void require_axis(int32_t axis) {
  if (axis < 0 || axis > 2)
    throw pb::Error(pb::ErrorKind::OutOfRange,
                    "axis = " + std::to_string(axis) + " is out of range; it must be 0 (x), 1 (y) or 2 (z)");
}

}  // namespace

extern "C" {

pb_status pb_pore_options_create(pb_pore_options** out) {
  return guarded(__func__, [&] {
    require_pointer(out, "out");
    *out = pb::capi::adopt(std::make_unique<pb_pore_options_s>());
  });
}

void pb_pore_options_destroy(pb_pore_options* options) { pb::capi::destroy_handle(options); }

pb_status pb_pore_options_set(pb_pore_options* options, const char* key, double value) {
  return guarded(__func__, [&] {
    pb::capi::require_handle(options, "options");
    require_pointer(key, "key");
    pb::pore::set_option(options->options, key, value);
  });
}

pb_status pb_pore_options_get(const pb_pore_options* options, const char* key, double* value) {
  return guarded(__func__, [&] {
    pb::capi::require_handle(options, "options");
    require_pointer(key, "key");
    require_pointer(value, "value");
    *value = pb::pore::get_option(options->options, key);
  });
}

int32_t pb_pore_option_count(void) { return static_cast<int32_t>(pb::pore::option_keys().size()); }

const char* pb_pore_option_key(int32_t index) {
  static const std::vector<std::string> keys = pb::pore::option_keys();
  return index >= 0 && static_cast<std::size_t>(index) < keys.size() ? keys[static_cast<std::size_t>(index)].c_str()
                                                                      : nullptr;
}

pb_status pb_permeability(const pb_bed* bed, int32_t axis, const pb_pore_options* options, pb_progress_fn progress,
                          void* user, int32_t summary_capacity, double* summary, pb_pore_result** result) {
  return guarded(__func__, [&] {
    if (result != nullptr) *result = nullptr;
    pb::capi::require_handle(bed, "bed");
    pb::capi::require_handle_or_null(options, "options");
    require_axis(axis);
    if (summary != nullptr) require_capacity("summary_capacity", summary_capacity, PB_PORE_SUMMARY_COUNT);
    const pb::pore::PoreOptions defaults;
    pb::Progress callback;
    if (progress != nullptr)
      callback = [&](double fraction, const char* stage) { return progress(user, fraction, stage) != 0; };
    auto handle = std::make_unique<pb_pore_result_s>(
        pb::pore::permeability(bed->bed, axis, options != nullptr ? options->options : defaults, callback));
    if (summary != nullptr) fill_summary(handle->result.summary, summary);
    if (result != nullptr) *result = pb::capi::adopt(std::move(handle));
  });
}

void pb_pore_result_destroy(pb_pore_result* result) { pb::capi::destroy_handle(result); }

pb_status pb_pore_result_info(const pb_pore_result* result, int32_t* axis, int64_t* pores, int64_t* throats,
                              int32_t* tau_nx, int32_t* tau_ny) {
  return guarded(__func__, [&] {
    const PermeabilityResult& r = result_of(result);
    if (axis != nullptr) *axis = r.axis;
    if (pores != nullptr) *pores = static_cast<int64_t>(r.pores.size());
    if (throats != nullptr) *throats = static_cast<int64_t>(r.throats.size());
    if (tau_nx != nullptr) *tau_nx = r.tau_nx;
    if (tau_ny != nullptr) *tau_ny = r.tau_ny;
  });
}

pb_status pb_pore_result_get_summary(const pb_pore_result* result, int32_t capacity, double* summary) {
  return guarded(__func__, [&] {
    const PermeabilityResult& r = result_of(result);
    require_capacity("capacity", capacity, PB_PORE_SUMMARY_COUNT);
    require_pointer(summary, "summary");
    fill_summary(r.summary, summary);
  });
}

pb_status pb_pore_result_get_tau_map(const pb_pore_result* result, int64_t capacity, double* tau_map) {
  return guarded(__func__, [&] { pb::capi::copy_to_caller(result_of(result).tau_map, capacity, tau_map, "tau_map"); });
}

pb_status pb_pore_result_get_pores(const pb_pore_result* result, int64_t capacity, double* centres,
                                   double* fluid_volume, double* pressure, int32_t* boundary) {
  return guarded(__func__, [&] {
    const PermeabilityResult& r = result_of(result);
    require_capacity("capacity", capacity, static_cast<long long>(r.pores.size()));
    for (std::size_t i = 0; i < r.pores.size(); ++i) {
      const pb::pore::PoreRecord& p = r.pores[i];
      if (centres != nullptr) std::copy(p.centre, p.centre + 3, centres + 3 * i);
      if (fluid_volume != nullptr) fluid_volume[i] = p.fluid_volume;
      if (pressure != nullptr) pressure[i] = p.pressure;
      if (boundary != nullptr) boundary[i] = p.boundary;
    }
  });
}

pb_status pb_pore_result_get_throats(const pb_pore_result* result, int64_t capacity, int64_t* pores,
                                     double* fluid_area, double* hydraulic_radius, double* conductance,
                                     double* flux) {
  return guarded(__func__, [&] {
    const PermeabilityResult& r = result_of(result);
    require_capacity("capacity", capacity, static_cast<long long>(r.throats.size()));
    for (std::size_t i = 0; i < r.throats.size(); ++i) {
      const pb::pore::ThroatRecord& t = r.throats[i];
      if (pores != nullptr) std::copy(t.pore, t.pore + 2, pores + 2 * i);
      if (fluid_area != nullptr) fluid_area[i] = t.fluid_area;
      if (hydraulic_radius != nullptr) hydraulic_radius[i] = t.hydraulic_radius;
      if (conductance != nullptr) conductance[i] = t.conductance;
      if (flux != nullptr) flux[i] = t.flux;
    }
  });
}

pb_status pb_pore_result_write_vtk(const pb_pore_result* result, const char* path) {
  return guarded(__func__, [&] {
    const PermeabilityResult& r = result_of(result);
    require_pointer(path, "path");
    if (*path == '\0') throw pb::capi::StatusError(PB_ERR_INVALID_ARGUMENT, "path is empty; it must name a file");
    pb::pore::write_network_vtk(r, path);
  });
}

int32_t pb_pore_summary_value_count(void) { return PB_PORE_SUMMARY_COUNT; }

const char* pb_pore_summary_key(int32_t index) {
  return index >= 0 && index < PB_PORE_SUMMARY_COUNT ? kPoreSummaryRows[index].key : nullptr;
}

const char* pb_pore_summary_unit(int32_t index) {
  return index >= 0 && index < PB_PORE_SUMMARY_COUNT ? kPoreSummaryRows[index].unit : nullptr;
}

}  // extern "C"
