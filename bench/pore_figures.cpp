// Timing of the pore-network permeability through the C API, printing the figures issue 7 asks
// for: wall seconds of one pb_permeability call (triangulation, geometry, solve and the 100 x 100
// shortest-path map included), the peak resident memory of the process, and the result, as the
// median of REPEATS runs, and the seconds spent in each stage the progress callback names
// (triangulation, geometry, solve, shortest paths) in the median run.
//   porebed_bench_pore BED.csv [THREADS] [REPEATS] [AXIS]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "porebed/porebed.h"

namespace {

// Seconds per stage: each callback closes the stage that was running and opens the one named.
struct StageClock {
  std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
  std::string stage = "setup";
  std::map<std::string, double> seconds;
};

int32_t time_stage(void* user, double, const char* stage) {
  auto* clock = static_cast<StageClock*>(user);
  const auto now = std::chrono::steady_clock::now();
  clock->seconds[clock->stage] += std::chrono::duration<double>(now - clock->last).count();
  clock->last = now;
  clock->stage = stage;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s BED.csv [THREADS] [REPEATS] [AXIS]\n", argv[0]);
    return 2;
  }
  const int threads = argc > 2 ? std::atoi(argv[2]) : 0;
  const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
  const int axis = argc > 4 ? std::atoi(argv[4]) : 2;
  pb_bed* bed = nullptr;
  pb_pore_options* options = nullptr;
  if (pb_bed_read_csv(argv[1], &bed) != PB_OK || pb_pore_options_create(&options) != PB_OK ||
      pb_pore_options_set(options, "threads", threads) != PB_OK) {
    std::fprintf(stderr, "%s\n", pb_last_error());
    return 1;
  }
  int64_t n = 0;
  pb_bed_info(bed, &n, nullptr, nullptr, nullptr, nullptr);
  std::vector<double> s(PB_PORE_SUMMARY_COUNT), seconds;
  std::vector<std::pair<double, StageClock>> runs;
  for (int r = 0; r < repeats; ++r) {
    StageClock clock;
    const auto start = clock.last;
    const pb_status status = pb_permeability(bed, axis, options, time_stage, &clock, PB_PORE_SUMMARY_COUNT, s.data(), nullptr);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    time_stage(&clock, 1, "done");
    runs.emplace_back(seconds.back(), clock);
    if (status != PB_OK) {
      std::fprintf(stderr, "%s\n", pb_last_error());
      return 1;
    }
  }
  std::sort(seconds.begin(), seconds.end());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("spheres=%lld threads=%.0f median_seconds=%.3f min=%.3f max=%.3f (of %d) peak_MB=%.0f pores=%.0f "
              "iterations=%.0f K=%.4e K/Ergun=%.3f K/KC=%.3f K_core/Ergun=%.3f K_interior/Ergun=%.3f "
              "porosity=%.4f tau_shortest=%.4f fluid_volume_error=%.1e\n",
              static_cast<long long>(n), s[PB_PORE_THREADS], seconds[seconds.size() / 2], seconds.front(), seconds.back(),
              repeats, usage.ru_maxrss / 1024.0, s[PB_PORE_PORES], s[PB_PORE_ITERATIONS], s[PB_PORE_K],
              s[PB_PORE_K_OVER_ERGUN], s[PB_PORE_K_OVER_KOZENY_CARMAN], s[PB_PORE_K_CORE] / s[PB_PORE_K_ERGUN],
              s[PB_PORE_K_INTERIOR] / s[PB_PORE_K_ERGUN], s[PB_PORE_POROSITY], s[PB_PORE_TAU_SHORTEST],
              s[PB_PORE_FLUID_VOLUME_ERROR]);
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::printf("  stages of the median run [s]:");
  for (const auto& [stage, t] : runs[runs.size() / 2].second.seconds) std::printf(" %s=%.3f", stage.c_str(), t);
  std::printf("\n");
  pb_pore_options_destroy(options);
  pb_bed_destroy(bed);
  return 0;
}
