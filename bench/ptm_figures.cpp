// Timing of the Path Tracking Method through the C API, printing the figures issue 4 asks for:
// wall seconds of one pb_tortuosity_grid call (KD-tree build, duplicate check and all paths
// included), paths per second, threads, and the result, as the median of REPEATS runs.
//   porebed_bench_ptm BED.csv NX NY [THREADS] [REPEATS] [VARIANT]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "porebed/porebed.h"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s BED.csv NX NY [THREADS] [REPEATS] [VARIANT]\n", argv[0]);
    return 2;
  }
  const int nx = std::atoi(argv[2]), ny = std::atoi(argv[3]);
  const int threads = argc > 4 ? std::atoi(argv[4]) : 0;
  const int repeats = argc > 5 ? std::max(1, std::atoi(argv[5])) : 5;
  const char* variant = argc > 6 ? argv[6] : "S0";
  pb_bed* bed = nullptr;
  pb_ptm_options* options = nullptr;
  if (pb_bed_read_csv(argv[1], &bed) != PB_OK || pb_ptm_options_create(&options) != PB_OK ||
      pb_ptm_options_set(options, "threads", threads) != PB_OK ||
      pb_ptm_options_set_variant(options, variant) != PB_OK) {
    std::fprintf(stderr, "%s\n", pb_last_error());
    return 1;
  }
  int64_t n = 0;
  pb_bed_info(bed, &n, nullptr, nullptr, nullptr, nullptr);
  std::vector<double> summary(PB_PTM_SUMMARY_COUNT), seconds;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const pb_status status = pb_tortuosity_grid(bed, nx, ny, options, nullptr, nullptr, 0, nullptr,
                                                PB_PTM_SUMMARY_COUNT, summary.data(), nullptr);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (status != PB_OK) {
      std::fprintf(stderr, "%s\n", pb_last_error());
      return 1;
    }
  }
  std::sort(seconds.begin(), seconds.end());
  const double median = seconds[seconds.size() / 2];
  std::printf("spheres=%lld grid=%dx%d variant=%s threads=%.0f median_seconds=%.4f min=%.4f max=%.4f (of %d) "
              "paths_per_s=%.3g distinct_paths=%.0f tau_mean=%.4f tau_core=%.4f failed=%.0f\n",
              static_cast<long long>(n), nx, ny, variant, summary[PB_PTM_THREADS], median, seconds.front(),
              seconds.back(), repeats, static_cast<double>(nx) * ny / median, summary[PB_PTM_DISTINCT_PATHS],
              summary[PB_PTM_TAU_MEAN], summary[PB_PTM_TAU_CORE_MEAN], summary[PB_PTM_PATHS_FAILED]);
  pb_ptm_options_destroy(options);
  pb_bed_destroy(bed);
  return 0;
}
