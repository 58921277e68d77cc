// C entry points for the direct properties (lib/props).
#include "guard.h"
#include "handle_registry.h"
#include "handles.h"
#include "props/direct_properties.h"

namespace {
#include "generated_lists.inc"
}  // namespace

extern "C" {

pb_status pb_direct_properties(const pb_psd* psd, double porosity, int32_t capacity,
                               double* values) {
  return pb::capi::guarded(__func__, [&] {
    pb::capi::require_handle(psd, "psd");
    pb::capi::require_capacity("capacity", capacity, PB_DIRECT_COUNT);
    pb::capi::require_pointer(values, "values");
    const pb::DirectProperties p = pb::direct_properties(psd->distribution, porosity);
    // Same order as capi/lists/direct_properties.txt (checked by tests/capi).
    const double ordered[PB_DIRECT_COUNT] = {p.n_particles, p.Vs,        p.Vp,        p.V,
                                             p.lc,          p.porosity,  p.packing,   p.void_ratio,
                                             p.Sp,          p.S0_kozeny, p.S0_carman, p.d32,
                                             p.d_mean,      p.d_sd};
    std::copy(ordered, ordered + PB_DIRECT_COUNT, values);
  });
}

int32_t pb_direct_property_count(void) { return PB_DIRECT_COUNT; }

const char* pb_direct_property_key(int32_t index) {
  return index >= 0 && index < PB_DIRECT_COUNT ? kDirectPropertyRows[index].key : nullptr;
}

const char* pb_direct_property_unit(int32_t index) {
  return index >= 0 && index < PB_DIRECT_COUNT ? kDirectPropertyRows[index].unit : nullptr;
}

}  // extern "C"
