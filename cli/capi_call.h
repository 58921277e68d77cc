// Small C++ helpers for the CLI over the C API: a status check that throws with the library's
// own message, and owning pointers for handles.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "porebed/porebed.h"

namespace pb::cli {

inline void check(pb_status status) {
  if (status != PB_OK) throw std::runtime_error(pb_last_error());
}

// Applies each "key=value" of a repeated --set option through `set(key, value)`.
template <class Setter>
void apply_settings(const std::vector<std::string>& settings, Setter&& set) {
  for (const std::string& kv : settings) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--set: '" + kv + "' is not key=value");
    double value = 0;
    try {
      value = std::stod(kv.substr(eq + 1));
    } catch (const std::exception&) {
      throw std::invalid_argument("--set: '" + kv + "' has no number after '='");
    }
    set(kv.substr(0, eq), value);
  }
}

struct PsdDeleter {
  void operator()(pb_psd* psd) const { pb_psd_destroy(psd); }
};
using PsdPtr = std::unique_ptr<pb_psd, PsdDeleter>;

struct BedDeleter {
  void operator()(pb_bed* bed) const { pb_bed_destroy(bed); }
};
using BedPtr = std::unique_ptr<pb_bed, BedDeleter>;

struct RemOptionsDeleter {
  void operator()(pb_rem_options* o) const { pb_rem_options_destroy(o); }
};
using RemOptionsPtr = std::unique_ptr<pb_rem_options, RemOptionsDeleter>;

// REM options with the expansion factor, seed and thread count every caller sets.
inline RemOptionsPtr new_rem_options(double expansion_factor, long long seed, int threads) {
  pb_rem_options* raw = nullptr;
  check(pb_rem_options_create(&raw));
  RemOptionsPtr options(raw);
  check(pb_rem_options_set(options.get(), "expansion_factor", expansion_factor));
  check(pb_rem_options_set(options.get(), "seed", static_cast<double>(seed)));
  check(pb_rem_options_set(options.get(), "threads", threads));
  return options;
}

struct PtmOptionsDeleter {
  void operator()(pb_ptm_options* o) const { pb_ptm_options_destroy(o); }
};
using PtmOptionsPtr = std::unique_ptr<pb_ptm_options, PtmOptionsDeleter>;

struct FitDeleter {
  void operator()(pb_fit* f) const { pb_fit_destroy(f); }
};
using FitPtr = std::unique_ptr<pb_fit, FitDeleter>;

struct PtmResultDeleter {
  void operator()(pb_ptm_result* r) const { pb_ptm_result_destroy(r); }
};
using PtmResultPtr = std::unique_ptr<pb_ptm_result, PtmResultDeleter>;

struct PoreOptionsDeleter {
  void operator()(pb_pore_options* o) const { pb_pore_options_destroy(o); }
};
using PoreOptionsPtr = std::unique_ptr<pb_pore_options, PoreOptionsDeleter>;

struct PoreResultDeleter {
  void operator()(pb_pore_result* r) const { pb_pore_result_destroy(r); }
};
using PoreResultPtr = std::unique_ptr<pb_pore_result, PoreResultDeleter>;

struct PhiModelDeleter {
  void operator()(pb_phi_model* m) const { pb_phi_model_destroy(m); }
};
using PhiModelPtr = std::unique_ptr<pb_phi_model, PhiModelDeleter>;

}  // namespace pb::cli
