#include "util/memory_limit.h"

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <string>
#include "util/error.h"

namespace pb {
namespace {

// -1: not yet resolved (the environment is read once, on first use).
std::atomic<std::int64_t> g_limit{-1};

std::int64_t parse_limit(const char* text) {
  if (text == nullptr || *text == '\0') return 0;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  double scale = 1;
  if (end != nullptr && *end != '\0') {
    switch (std::toupper(static_cast<unsigned char>(*end))) {
      case 'K': scale = 1024.0; break;
      case 'M': scale = 1024.0 * 1024; break;
      case 'G': scale = 1024.0 * 1024 * 1024; break;
      default: return 0;
    }
    ++end;
    if (*end == 'B' || *end == 'b') ++end;
    if (*end != '\0') return 0;
  }
  const double bytes = value * scale;
  if (!std::isfinite(bytes) || bytes < static_cast<double>(kMinMemoryLimit) ||
      bytes > static_cast<double>(kMaxMemoryLimit))
    return 0;
  return static_cast<std::int64_t>(bytes);
}

std::string human_bytes(double bytes) {
  char text[64];
  if (bytes >= 1024.0 * 1024 * 1024)
    std::snprintf(text, sizeof text, "%.3g GiB", bytes / (1024.0 * 1024 * 1024));
  else
    std::snprintf(text, sizeof text, "%.3g MiB", bytes / (1024.0 * 1024));
  return text;
}

}  // namespace

std::int64_t default_memory_limit() noexcept {
  if (const std::int64_t from_env = parse_limit(std::getenv("PB_MEMORY_LIMIT")); from_env > 0) return from_env;
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return std::int64_t{8} << 30;
  const double physical = static_cast<double>(pages) * static_cast<double>(page);
  return static_cast<std::int64_t>(std::fmin(physical * 0.75, static_cast<double>(kMaxMemoryLimit)));
}

std::int64_t memory_limit() noexcept {
  std::int64_t limit = g_limit.load(std::memory_order_relaxed);
  if (limit < 0) {
    std::int64_t unresolved = -1;
    const std::int64_t resolved = default_memory_limit();
    // Another thread may have set a limit meanwhile; theirs wins.
    if (!g_limit.compare_exchange_strong(unresolved, resolved)) return g_limit.load();
    return resolved;
  }
  return limit;
}

void set_memory_limit(std::int64_t bytes) {
  if (bytes != 0 && (bytes < kMinMemoryLimit || bytes > kMaxMemoryLimit))
    throw Error(ErrorKind::OutOfRange, "bytes = " + std::to_string(bytes) +
                                           " is out of range; it must be 0 (the default) or 1048576 (1 MiB) .. "
                                           "1125899906842624 (2^50)");
  g_limit.store(bytes == 0 ? default_memory_limit() : bytes);
}

void require_memory(double bytes, const std::string& what) {
  const std::int64_t limit = memory_limit();
  if (!(bytes <= static_cast<double>(limit)))
    throw Error(ErrorKind::ResourceLimit,
                what + " needs about " + human_bytes(bytes) + " of memory, more than the memory limit of " +
                    human_bytes(static_cast<double>(limit)) +
                    " (raise it with pb_set_memory_limit() or the environment variable PB_MEMORY_LIMIT)");
}

}  // namespace pb
