// The run-time Phi model's figures (issue 15, docs/runtime.md): loading a model file, and the
// closure of 10^6 cells with their own d_mean and sigma on one core (pb_phi_model_closure_cells),
// per law; also one pb_phi_model_eval call with uncertainties. Medians of repeated runs.
// Usage: porebed_bench_runtime [MODEL.json] - without a file, paper-A is written to a temporary
// file and used (it has no K, so the network laws are skipped).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include "porebed/porebed.h"

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int fail(const char* what) {
  std::fprintf(stderr, "porebed_bench_runtime: %s: %s\n", what, pb_last_error());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string path = argc > 1 ? argv[1] : "";
  std::string temporary;
  if (path.empty()) {
    pb_phi_model* a = nullptr;
    temporary = "/tmp/porebed_bench_runtime_" + std::to_string(::getpid()) + ".json";
    if (pb_phi_model_builtin("paper-A", &a) != PB_OK || pb_phi_model_write(a, temporary.c_str()) != PB_OK)
      return fail("paper-A");
    pb_phi_model_destroy(a);
    path = temporary;
  }
  std::vector<double> load;
  pb_phi_model* model = nullptr;
  for (int r = 0; r < 101; ++r) {
    pb_phi_model_destroy(model);
    const double t0 = now();
    if (pb_phi_model_load(path.c_str(), &model) != PB_OK) return fail(path.c_str());
    load.push_back(now() - t0);
  }
  if (!temporary.empty()) std::remove(temporary.c_str());
  int32_t n_quantities = 0;
  double x_min = 0, x_max = 0;
  pb_phi_model_info(model, nullptr, &n_quantities, &x_min, &x_max);
  std::printf("model %s (%s): %d quantities, sigma/d_mean in [%.4g, %.4g]\n", path.c_str(),
              pb_phi_model_text(model, PB_PHI_FIELD_NAME), n_quantities, x_min, x_max);
  std::printf("  load: median_ms=%.3f (101 loads)\n", 1e3 * median(load));

  // 10^6 cells: d_mean 1..10 mm, sigma/d_mean uniform over the fitted range.
  const int64_t n = 1000000;
  std::vector<double> d(n), s(n), out_d(n), out_f(n);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  for (int64_t i = 0; i < n; ++i) {
    d[static_cast<std::size_t>(i)] = 1e-3 + 9e-3 * u(rng);
    s[static_cast<std::size_t>(i)] = d[static_cast<std::size_t>(i)] * (x_min + (x_max - x_min) * u(rng));
  }
  const std::pair<int32_t, const char*> laws[] = {{PB_LAW_ERGUN, "ergun"},
                                                  {PB_LAW_KOZENY_CARMAN, "kozeny_carman"},
                                                  {PB_LAW_KOZENY_CARMAN_PAPER, "kozeny_carman_paper"},
                                                  {PB_LAW_NETWORK_ERGUN, "network_ergun"}};
  for (const auto& [law, name] : laws) {
    std::vector<double> times;
    pb_status status = PB_OK;
    for (int r = 0; r < 11 && status == PB_OK; ++r) {
      const double t0 = now();
      status = pb_phi_model_closure_cells(model, law, n, d.data(), s.data(), 0, out_d.data(), out_f.data(), nullptr,
                                          nullptr);
      times.push_back(now() - t0);
    }
    if (status != PB_OK)
      std::printf("  closure_cells %-20s skipped: %s\n", name, pb_last_error());
    else
      std::printf("  closure_cells %-20s cells=%lld median_ms=%.2f (%.1f ns/cell, 1 thread, median of 11)\n", name,
                  static_cast<long long>(n), 1e3 * median(times), 1e9 * median(times) / static_cast<double>(n));
  }
  std::vector<double> v(PB_PHI_COUNT), sd(PB_PHI_COUNT), eval;
  for (int r = 0; r < 11; ++r) {
    const double t0 = now();
    for (int i = 0; i < 10000; ++i)
      pb_phi_model_eval(model, d[static_cast<std::size_t>(i)], s[static_cast<std::size_t>(i)], 0, PB_PHI_COUNT,
                        v.data(), sd.data(), nullptr);
    eval.push_back((now() - t0) / 10000);
  }
  std::printf("  eval (every quantity with its sd): median_us=%.2f per call\n", 1e6 * median(eval));
  pb_phi_model_destroy(model);
  return 0;
}
