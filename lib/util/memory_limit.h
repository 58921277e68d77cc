// The process-wide memory limit (pb_set_memory_limit in the C API): requests whose memory can be
// estimated before anything is allocated - spheres of a bed or a DEM run, start points of a PTM
// grid, pores of a network, points of a fit - are refused with ErrorKind::ResourceLimit when the
// estimate exceeds it, instead of thrashing the machine or dying in the allocator half-way.
#pragma once

#include <cstdint>
#include <string>

namespace pb {

constexpr std::int64_t kMinMemoryLimit = std::int64_t{1} << 20;  // 1 MiB
constexpr std::int64_t kMaxMemoryLimit = std::int64_t{1} << 50;  // 1 PiB

// The limit in force, in bytes.
std::int64_t memory_limit() noexcept;

// 0 restores the default; otherwise kMinMemoryLimit..kMaxMemoryLimit (OutOfRange, naming `bytes`).
void set_memory_limit(std::int64_t bytes);

// PB_MEMORY_LIMIT from the environment (bytes, or with a K/M/G suffix) when it is set and valid,
// else 3/4 of the physical memory (8 GiB when that cannot be read).
std::int64_t default_memory_limit() noexcept;

// Throws ResourceLimit "<what> needs about <X> of memory, more than the memory limit of <Y> ..."
// when `bytes` (an estimate; a double so that huge products cannot overflow) exceeds the limit.
void require_memory(double bytes, const std::string& what);

}  // namespace pb
