// Small C++ helpers for the CLI over the C API: a status check that throws with the library's
// own message, and owning pointers for handles.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "porebed/porebed.h"

namespace pb::cli {

inline void check(pb_status status) {
  if (status != PB_OK) throw std::runtime_error(pb_last_error());
}

struct PsdDeleter {
  void operator()(pb_psd* psd) const { pb_psd_destroy(psd); }
};
using PsdPtr = std::unique_ptr<pb_psd, PsdDeleter>;

struct BedDeleter {
  void operator()(pb_bed* bed) const { pb_bed_destroy(bed); }
};
using BedPtr = std::unique_ptr<pb_bed, BedDeleter>;

}  // namespace pb::cli
