// Shared by the fuzz targets: the oracle (what counts as a finding) and a tiny byte decoder.
// A finding prints what went wrong and aborts, so that libFuzzer saves the input as a crash and a
// replay (replay_main.cpp) fails.
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "porebed/porebed.h"

namespace pb_fuzz {

[[noreturn]] inline void finding(const char* format, ...) {
  std::va_list args;
  va_start(args, format);
  std::fputs("porebed fuzz finding: ", stderr);
  std::vfprintf(stderr, format, args);
  std::fputc('\n', stderr);
  va_end(args);
  std::abort();
}

// The status conventions of porebed.h: a failing call returns a known status other than
// PB_ERR_INTERNAL and leaves "<function>: <message>" in pb_last_error().
inline pb_status checked(pb_status status, const char* function) {
  if (status == PB_OK) return status;
  if (std::strcmp(pb_status_name(status), "PB_UNKNOWN_STATUS") == 0)
    finding("%s returned the unknown status %d", function, static_cast<int>(status));
  const char* message = pb_last_error();
  if (status == PB_ERR_INTERNAL) finding("%s returned PB_ERR_INTERNAL: %s", function, message);
  const std::size_t n = std::strlen(function);
  if (message == nullptr || std::strncmp(message, function, n) != 0 || std::strncmp(message + n, ": ", 2) != 0 ||
      message[n + 2] == '\0')
    finding("%s returned %s but pb_last_error() is '%s' (it must be '%s: <message>')", function,
            pb_status_name(status), message ? message : "(NULL)", function);
  return status;
}

// PB_CALL(pb_x, args...): clears the last error, calls, checks the status conventions.
#define PB_CALL(function, ...) (pb_clear_error(), ::pb_fuzz::checked(function(__VA_ARGS__), #function))

// Requires an exact status (e.g. a NULL pointer must give PB_ERR_NULL_POINTER).
inline void expect_status(pb_status got, pb_status want, const char* what) {
  if (got != want) finding("%s: expected %s, got %s (%s)", what, pb_status_name(want), pb_status_name(got), pb_last_error());
}

inline bool finite(double v) { return std::isfinite(v); }

// Paths of per-process temporary files, "<TMPDIR or /tmp>/porebed-fuzz-<target>-<pid>-<suffix>"
// (libFuzzer's -fork/-jobs run several processes at once); each is removed when this goes.
class TempFiles {
 public:
  explicit TempFiles(const std::string& target) {
    const char* dir = std::getenv("TMPDIR");
    base_ = std::string(dir && *dir ? dir : "/tmp") + "/porebed-fuzz-" + target + "-" + std::to_string(::getpid());
  }
  ~TempFiles() {
    for (const std::string& p : paths_) std::remove(p.c_str());
  }
  TempFiles(const TempFiles&) = delete;
  TempFiles& operator=(const TempFiles&) = delete;
  std::string path(const std::string& suffix) {
    paths_.push_back(base_ + "-" + suffix);
    return paths_.back();
  }

 private:
  std::string base_;
  std::vector<std::string> paths_;
};

// Consumes the fuzz input front to back; reads past the end give zeros, so every input decodes.
class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::size_t remaining() const { return size_ - used_; }
  bool empty() const { return used_ >= size_; }

  std::uint8_t byte() { return used_ < size_ ? data_[used_++] : 0; }
  std::uint64_t bits(int bytes) {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v = v << 8 | byte();
    return v;
  }
  bool flag() { return (byte() & 1) != 0; }
  // 0..n-1
  int pick(int n) { return n <= 1 ? 0 : static_cast<int>(bits(n > 255 ? 2 : 1) % static_cast<unsigned>(n)); }
  // lo..hi (a small range)
  long long in_range(long long lo, long long hi) {
    const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<long long>(bits(span > 65536 ? 4 : span > 256 ? 2 : 1) % span);
  }

  // A double that is often a special value: NaN, +-Inf, +-huge, +-0, denormals, negative.
  double real() {
    const std::uint8_t kind = byte();
    switch (kind % 20) {
      case 0: return 0.0;
      case 1: return -0.0;
      case 2: return std::numeric_limits<double>::quiet_NaN();
      case 3: return std::numeric_limits<double>::infinity();
      case 4: return -std::numeric_limits<double>::infinity();
      case 5: return std::numeric_limits<double>::max();
      case 6: return -std::numeric_limits<double>::max();
      case 7: return std::numeric_limits<double>::min();
      case 8: return std::numeric_limits<double>::denorm_min();
      case 9: return -1.0;
      case 10: return 1.0;
      case 11: return 1e300;
      case 12: return 1e-300;
      case 13: {  // any bit pattern
        const std::uint64_t b = bits(8);
        double v;
        std::memcpy(&v, &b, sizeof v);
        return v;
      }
      default: return plausible(kind >= 200);
    }
  }
  // A value of an everyday size, m * 10^e with e in -8..3 (negative when asked).
  double plausible(bool negative = false) {
    const double mantissa = 1.0 + static_cast<double>(bits(2)) / 65536.0 * 9.0;
    const double v = mantissa * std::pow(10.0, static_cast<double>(pick(12)) - 8.0);
    return negative ? -v : v;
  }
  // In [0, 1] with 16 bits of resolution.
  double unit() { return static_cast<double>(bits(2)) / 65535.0; }

  std::string text(std::size_t max_length) {
    std::string s;
    const std::size_t n = static_cast<std::size_t>(pick(static_cast<int>(max_length) + 1));
    for (std::size_t i = 0; i < n && !empty(); ++i) s += static_cast<char>(byte());
    return s;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t used_ = 0;
};

// A caller-owned output array of exactly `real` elements on the heap (so ASan sees an overrun),
// filled with a canary; `declared` <= real is the capacity passed to the library.
template <class T>
struct OutArray {
  std::vector<T> storage;
  T canary;
  bool null;
  OutArray(std::size_t real, bool is_null, T canary_value) : storage(real, canary_value), canary(canary_value), null(is_null) {}
  T* ptr() { return null ? nullptr : storage.data(); }
  // Elements at and after `from` must still hold the canary (nothing written past the capacity,
  // or nothing at all after a failure).
  bool untouched_from(std::size_t from) const {
    for (std::size_t i = from; i < storage.size(); ++i)
      if (std::memcmp(&storage[i], &canary, sizeof(T)) != 0) return false;
    return true;
  }
};

inline double canary_double() {
  const std::uint64_t b = 0x7ff4dead7ff4beefULL;  // a signalling NaN payload no computation makes
  double v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

}  // namespace pb_fuzz
