// Checks shared by entry points that take caller-owned arrays.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "guard.h"
#include "util/check.h"

namespace pb::capi {

// Copies n doubles from a caller array after checking the pointer (n may be 0 with NULL).
inline std::vector<double> input_array(const double* data, int64_t n, const char* name) {
  if (n == 0) return {};
  require_pointer(data, name);
  return std::vector<double>(data, data + n);
}

// Copies `values` into the caller array `name` of `capacity` elements (PB_ERR_BUFFER_TOO_SMALL
// when it is shorter; the pointer may be NULL only when there is nothing to copy).
inline void copy_to_caller(const std::vector<double>& values, int64_t capacity, double* out, const char* name) {
  require_capacity("capacity", capacity, static_cast<long long>(values.size()));
  if (!values.empty()) require_pointer(out, name);
  std::copy(values.begin(), values.end(), out);
}

// Checks the length argument of an array pair.
inline void require_length(const char* name, int64_t n, int64_t lo, int64_t hi) {
  pb::require_integer_range(name, n, lo, hi);
}

}  // namespace pb::capi
