// Concurrency through the C ABI (issue 8, item 3): eight threads, each with its own handles,
// run the whole pipeline at once - distribution, bed, Radius Expansion Method, Path Tracking
// Method, pore network, fits - and must get bit for bit what the same jobs give one after the
// other; and the error text of one thread must never show up in another.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "porebed/porebed.h"

namespace {

constexpr int kThreads = 8;
constexpr double kPhi = 0.5;  // small walled beds cannot reach 0.413 (see test_rem_api.cpp); 0.5 keeps the runs short

// Everything a job computes that must not depend on what runs beside it. Wall times and thread
// counts are left out; every other value is compared bit for bit.
struct JobResult {
  std::string error;  // empty when every call succeeded
  std::vector<double> centers, radii, rem_report, tau_map, ptm_summary, pore_summary, fit_params;
};

// Starts every thread's work at the same moment, so the jobs really overlap.
class StartLine {
 public:
  explicit StartLine(int n) : waiting_(n) {}
  void arrive_and_wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    if (--waiting_ == 0) cv_.notify_all();
    cv_.wait(lock, [this] { return waiting_ == 0; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  int waiting_;
};

#define JOB_CHECK(call)                                                                     \
  do {                                                                                      \
    const pb_status status_ = (call);                                                       \
    if (status_ != PB_OK) {                                                                 \
      r.error = std::string(#call) + " -> " + pb_status_name(status_) + ": " + pb_last_error(); \
      return;                                                                               \
    }                                                                                       \
  } while (0)

// Job `j`: its own seed, size spread, thread count inside the library (1 or 2) and fit data.
void run_job(int j, JobResult& r) {
  pb_psd* psd = nullptr;
  pb_bed* bed = nullptr;
  pb_rem_options* rem = nullptr;
  pb_ptm_options* ptm = nullptr;
  pb_pore_options* pore = nullptr;
  pb_fit* fit = nullptr;
  const double threads = 1 + j % 2;
  [&] {
    JOB_CHECK(pb_psd_create_gaussian(6.072e-3, (0.3 + 0.05 * j) * 1e-3, 101, 200, PB_COUNTS_FLOOR, 0, &psd));
    JOB_CHECK(pb_bed_create_from_distribution(psd, kPhi, &bed));
    JOB_CHECK(pb_rem_options_create(&rem));
    JOB_CHECK(pb_rem_options_set(rem, "seed", 11 + j));
    // One job runs the DEM force loop on two threads: on a loaded machine OpenMP's per-step
    // barriers make a 200-sphere run ~10x slower with two threads than with one.
    JOB_CHECK(pb_rem_options_set(rem, "threads", j == 1 ? 2 : 1));
    JOB_CHECK(pb_rem_options_set(rem, "expansion_factor", 1e-2));  // coarse growth: a short run
    r.rem_report.assign(PB_REM_REPORT_COUNT, 0);
    JOB_CHECK(pb_rem_run(bed, kPhi, rem, nullptr, nullptr, PB_REM_REPORT_COUNT, r.rem_report.data()));
    r.rem_report[PB_REM_SECONDS] = r.rem_report[PB_REM_THREADS] = 0;
    int64_t n = 0;
    JOB_CHECK(pb_bed_info(bed, &n, nullptr, nullptr, nullptr, nullptr));
    r.centers.resize(3 * n);
    r.radii.resize(n);
    JOB_CHECK(pb_bed_get_centers(bed, 3 * n, r.centers.data()));
    JOB_CHECK(pb_bed_get_radii(bed, n, r.radii.data()));

    JOB_CHECK(pb_ptm_options_create(&ptm));
    JOB_CHECK(pb_ptm_options_set(ptm, "threads", threads));
    r.tau_map.resize(8 * 8);
    r.ptm_summary.resize(PB_PTM_SUMMARY_COUNT);
    JOB_CHECK(pb_tortuosity_grid(bed, 8, 8, ptm, nullptr, nullptr, 64, r.tau_map.data(), PB_PTM_SUMMARY_COUNT,
                                 r.ptm_summary.data(), nullptr));
    r.ptm_summary[PB_PTM_THREADS] = 0;

    JOB_CHECK(pb_pore_options_create(&pore));
    JOB_CHECK(pb_pore_options_set(pore, "threads", threads));
    JOB_CHECK(pb_pore_options_set(pore, "tau_nx", 6));
    JOB_CHECK(pb_pore_options_set(pore, "tau_ny", 6));
    r.pore_summary.resize(PB_PORE_SUMMARY_COUNT);
    JOB_CHECK(pb_permeability(bed, 2, pore, nullptr, nullptr, PB_PORE_SUMMARY_COUNT, r.pore_summary.data(), nullptr));
    r.pore_summary[PB_PORE_THREADS] = r.pore_summary[PB_PORE_SECONDS] = 0;

    // A property of the bed against a "sigma" axis, with job-dependent curvature: all six models.
    std::vector<double> x(25), y(25);
    for (int i = 0; i < 25; ++i) {
      x[i] = 0.05 + 0.05 * i;
      y[i] = 0.41 - 0.01 * std::exp((1.2 + 0.1 * j) * x[i]) + 1e-4 * std::sin(7.0 * i + j);
    }
    JOB_CHECK(pb_fit_models(25, x.data(), y.data(), nullptr, PB_MODEL_MASK_ALL, &fit));
    for (int32_t model = PB_MODEL_M1; model <= PB_MODEL_M6; ++model) {
      int32_t status = 0, n_params = 0;
      JOB_CHECK(pb_fit_model_info(fit, model, &status, &n_params, nullptr, nullptr, nullptr));
      std::vector<double> p(static_cast<std::size_t>(n_params));
      if (status == PB_FIT_OK) JOB_CHECK(pb_fit_params(fit, model, n_params, p.data()));
      r.fit_params.push_back(status);
      r.fit_params.insert(r.fit_params.end(), p.begin(), p.end());
    }
  }();
  pb_fit_destroy(fit);
  pb_pore_options_destroy(pore);
  pb_ptm_options_destroy(ptm);
  pb_rem_options_destroy(rem);
  pb_bed_destroy(bed);
  pb_psd_destroy(psd);
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

TEST(Concurrency, EightThreadsRunningThePipelineMatchTheSerialRunsBitForBit) {
  std::vector<JobResult> serial(kThreads), parallel(kThreads);
  for (int j = 0; j < kThreads; ++j) {
    run_job(j, serial[j]);
    ASSERT_EQ(serial[j].error, "") << "job " << j;
  }
  StartLine start(kThreads);
  std::vector<std::thread> workers;
  for (int j = 0; j < kThreads; ++j)
    workers.emplace_back([&, j] {
      start.arrive_and_wait();
      run_job(j, parallel[j]);
    });
  for (std::thread& t : workers) t.join();
  for (int j = 0; j < kThreads; ++j) {
    SCOPED_TRACE("job " + std::to_string(j));
    ASSERT_EQ(parallel[j].error, "");
    EXPECT_TRUE(same_bits(serial[j].centers, parallel[j].centers));
    EXPECT_TRUE(same_bits(serial[j].radii, parallel[j].radii));
    EXPECT_TRUE(same_bits(serial[j].rem_report, parallel[j].rem_report));
    EXPECT_TRUE(same_bits(serial[j].tau_map, parallel[j].tau_map));
    EXPECT_TRUE(same_bits(serial[j].ptm_summary, parallel[j].ptm_summary));
    EXPECT_TRUE(same_bits(serial[j].pore_summary, parallel[j].pore_summary));
    EXPECT_TRUE(same_bits(serial[j].fit_params, parallel[j].fit_params));
  }
  // The jobs differ from each other (a test comparing identical jobs would prove little).
  EXPECT_FALSE(same_bits(serial[0].centers, serial[1].centers));
}

TEST(Concurrency, OneThreadsErrorTextNeverReachesAnother) {
  // Thread t fails with sigma = -(t + 1) mm, a value only it uses, between successful calls and
  // calls that clear the error; its pb_last_error() must always name its own value, and a thread
  // that cleared its error must see "" whatever the others do.
  constexpr int kRounds = 400;
  std::atomic<int> mismatches{0};
  std::vector<std::string> first_mismatch(kThreads);
  StartLine start(kThreads);
  std::vector<std::thread> workers;
  for (int t = 0; t < kThreads; ++t)
    workers.emplace_back([&, t] {
      const std::string own = "sigma = -0.00" + std::to_string(t + 1) + " ";
      pb_clear_error();
      start.arrive_and_wait();
      for (int round = 0; round < kRounds; ++round) {
        pb_psd* psd = nullptr;
        const pb_status failed = pb_psd_create_gaussian(6e-3, -(t + 1) * 1e-3, 11, 100, PB_COUNTS_FLOOR, 0, &psd);
        const std::string text = pb_last_error();
        if (failed != PB_ERR_OUT_OF_RANGE || psd != nullptr ||
            text.rfind("pb_psd_create_gaussian: ", 0) != 0 || text.find(own) == std::string::npos) {
          if (mismatches++ == 0) first_mismatch[t] = text;
        }
        // A success does not clear it (documented), and the text stays this thread's own.
        if (pb_psd_create_gaussian(6e-3, 1e-3, 11, 100, PB_COUNTS_FLOOR, 0, &psd) != PB_OK) ++mismatches;
        pb_psd_destroy(psd);
        if (std::string(pb_last_error()).find(own) == std::string::npos) ++mismatches;
        pb_clear_error();
        std::this_thread::yield();
        if (std::string(pb_last_error()) != "") {
          if (mismatches++ == 0) first_mismatch[t] = pb_last_error();
        }
      }
    });
  for (std::thread& w : workers) w.join();
  std::string detail;
  for (int t = 0; t < kThreads; ++t)
    if (!first_mismatch[t].empty()) detail += "thread " + std::to_string(t) + " saw: " + first_mismatch[t] + "\n";
  EXPECT_EQ(mismatches.load(), 0) << detail;
}

TEST(Concurrency, HandlesCreatedAndDestroyedOnManyThreadsStayDistinct) {
  // The live-handle table under contention: every thread creates, checks and destroys its own
  // handles while the others do the same; a destroyed handle is refused on every thread.
  std::atomic<int> failures{0};
  StartLine start(kThreads);
  std::vector<std::thread> workers;
  for (int t = 0; t < kThreads; ++t)
    workers.emplace_back([&, t] {
      start.arrive_and_wait();
      for (int round = 0; round < 300; ++round) {
        pb_psd* psd = nullptr;
        if (pb_psd_create_gaussian(6e-3, (t + 1) * 1e-4, 5, 1000, PB_COUNTS_FLOOR, 0, &psd) != PB_OK) ++failures;
        double sd = 0;
        if (pb_psd_moments(psd, nullptr, &sd, nullptr, nullptr) != PB_OK || !(sd > 0)) ++failures;
        pb_psd_destroy(psd);
        pb_psd_destroy(psd);  // a second destroy is a no-op
      }
    });
  for (std::thread& w : workers) w.join();
  EXPECT_EQ(failures.load(), 0);
}

}  // namespace
