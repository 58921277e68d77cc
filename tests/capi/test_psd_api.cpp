// The distribution entry points: results, and the bad-input matrix of issue 2 (status, message
// naming the argument, process and handles survive). Structure after Ceres's c_api_test.cc.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "porebed/porebed.h"

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

class PsdApi : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(pb_psd_create_gaussian(6.072e-3, 0.6e-3, 101, 10000, PB_COUNTS_FLOOR, 0, &psd_), PB_OK);
  }
  void TearDown() override { pb_psd_destroy(psd_); }

  // The fixture's handle must keep working after any failed call.
  void expect_handle_usable() {
    int64_t n = 0;
    ASSERT_EQ(pb_psd_info(psd_, &n, nullptr, nullptr), PB_OK);
    EXPECT_EQ(n, 101);
  }

  void expect_failure(pb_status got, pb_status want, const char* argument) {
    EXPECT_EQ(got, want) << pb_status_name(got) << ": " << pb_last_error();
    EXPECT_NE(std::string(pb_last_error()).find(argument), std::string::npos)
        << "message does not name '" << argument << "': " << pb_last_error();
    expect_handle_usable();
  }

  pb_psd* psd_ = nullptr;
};

TEST_F(PsdApi, InfoAndBins) {
  int64_t n_bins = 0, n_requested = 0;
  double total = 0;
  ASSERT_EQ(pb_psd_info(psd_, &n_bins, &n_requested, &total), PB_OK);
  EXPECT_EQ(n_bins, 101);
  EXPECT_EQ(n_requested, 10000);
  EXPECT_EQ(total, 9951);
  std::vector<double> d(n_bins), c(n_bins);
  ASSERT_EQ(pb_psd_get_diameters(psd_, n_bins, d.data()), PB_OK);
  ASSERT_EQ(pb_psd_get_counts(psd_, n_bins, c.data()), PB_OK);
  EXPECT_NEAR(d[50], 6.072e-3, 1e-18);
  EXPECT_EQ(c[0], c[100]);
  double mean = 0, sd = 0, lo = 0, hi = 0;
  ASSERT_EQ(pb_psd_moments(psd_, &mean, &sd, &lo, &hi), PB_OK);
  EXPECT_NEAR(mean, 6.072e-3, 1e-15);
  EXPECT_NEAR(sd, 0.6e-3, 0.6e-3 * 0.02);  // discretised +-4 sigma Gaussian
  EXPECT_LT(lo, hi);
}

TEST_F(PsdApi, OtherConstructors) {
  pb_psd* p = nullptr;
  ASSERT_EQ(pb_psd_create_lognormal(6.072e-3, 0.6e-3, 101, 10000, PB_COUNTS_LARGEST_REMAINDER, &p), PB_OK);
  double total = 0;
  pb_psd_info(p, nullptr, nullptr, &total);
  EXPECT_EQ(total, 10000);
  pb_psd_destroy(p);

  const double d[] = {1e-3, 2e-3}, c[] = {10, 5};
  ASSERT_EQ(pb_psd_create_bins(2, d, c, &p), PB_OK);
  pb_psd_destroy(p);

  const double sieve[] = {1e-3, 2e-3, 3e-3}, passing[] = {0, 0.4, 1};
  ASSERT_EQ(pb_psd_create_cumulative(3, sieve, passing, PB_CUMULATIVE_BY_MASS, 1000,
                                     PB_COUNTS_FLOOR, &p), PB_OK);
  pb_psd_destroy(p);
  pb_psd_destroy(nullptr);  // accepted
}

TEST_F(PsdApi, BadGaussianArguments) {
  pb_psd* p = nullptr;
  auto gauss = [&](double d, double s, int32_t nf, int64_t n, int32_t r = PB_COUNTS_FLOOR,
                   int32_t flags = 0) { return pb_psd_create_gaussian(d, s, nf, n, r, flags, &p); };
  expect_failure(gauss(6e-3, -1e-4, 101, 10000), PB_ERR_OUT_OF_RANGE, "sigma");
  expect_failure(gauss(0, 1e-4, 101, 10000), PB_ERR_OUT_OF_RANGE, "d_mean");
  expect_failure(gauss(-6e-3, 1e-4, 101, 10000), PB_ERR_OUT_OF_RANGE, "d_mean");
  expect_failure(gauss(6e-3, 1e-4, 0, 10000), PB_ERR_OUT_OF_RANGE, "n_fractions");
  expect_failure(gauss(6e-3, 1e-4, 101, 0), PB_ERR_OUT_OF_RANGE, "n_particles");
  expect_failure(gauss(6e-3, 1e-4, 101, -5), PB_ERR_OUT_OF_RANGE, "n_particles");
  expect_failure(gauss(kNaN, 1e-4, 101, 10000), PB_ERR_INVALID_ARGUMENT, "d_mean");
  expect_failure(gauss(6e-3, kNaN, 101, 10000), PB_ERR_INVALID_ARGUMENT, "sigma");
  expect_failure(gauss(6e-3, kInf, 101, 10000), PB_ERR_INVALID_ARGUMENT, "sigma");
  expect_failure(gauss(6e-3, 2e-3, 101, 10000), PB_ERR_OUT_OF_RANGE, "PB_PSD_TRUNCATE");
  expect_failure(gauss(6e-3, 1e-4, 101, 10000, 7), PB_ERR_OUT_OF_RANGE, "rounding");
  expect_failure(gauss(6e-3, 1e-4, 101, 10000, PB_COUNTS_FLOOR, 4), PB_ERR_OUT_OF_RANGE, "flags");
  EXPECT_EQ(p, nullptr);  // never written on failure
  expect_failure(pb_psd_create_gaussian(6e-3, 1e-4, 101, 10000, 0, 0, nullptr),
                 PB_ERR_NULL_POINTER, "out");
  // Truncation on request succeeds.
  ASSERT_EQ(gauss(6e-3, 2e-3, 101, 10000, PB_COUNTS_FLOOR, PB_PSD_TRUNCATE), PB_OK);
  pb_psd_destroy(p);
}

TEST_F(PsdApi, BadUserArrays) {
  pb_psd* p = nullptr;
  const double d[] = {1e-3, 2e-3}, c[] = {1, -1}, ok[] = {1, 1};
  expect_failure(pb_psd_create_bins(2, d, c, &p), PB_ERR_OUT_OF_RANGE, "counts[1]");
  expect_failure(pb_psd_create_bins(0, d, ok, &p), PB_ERR_OUT_OF_RANGE, "n_bins");
  expect_failure(pb_psd_create_bins(2, nullptr, ok, &p), PB_ERR_NULL_POINTER, "diameters");
  expect_failure(pb_psd_create_bins(2, d, nullptr, &p), PB_ERR_NULL_POINTER, "counts");
  const double falling[] = {0, 0.6, 0.5};
  const double sieve[] = {1e-3, 2e-3, 3e-3};
  expect_failure(pb_psd_create_cumulative(3, sieve, falling, 0, 100, 0, &p), PB_ERR_OUT_OF_RANGE,
                 "cumulative[2]");
  expect_failure(pb_psd_create_cumulative(1, sieve, falling, 0, 100, 0, &p), PB_ERR_OUT_OF_RANGE,
                 "n_points");
  expect_failure(pb_psd_create_cumulative(3, sieve, ok, 5, 100, 0, &p), PB_ERR_OUT_OF_RANGE, "basis");
  EXPECT_EQ(p, nullptr);
}

TEST_F(PsdApi, NullHandlesAndSmallBuffers) {
  double buffer[5];
  expect_failure(pb_psd_get_diameters(psd_, 5, buffer), PB_ERR_BUFFER_TOO_SMALL, "capacity");
  expect_failure(pb_psd_get_counts(psd_, -1, buffer), PB_ERR_BUFFER_TOO_SMALL, "capacity");
  expect_failure(pb_psd_get_counts(psd_, 101, nullptr), PB_ERR_NULL_POINTER, "counts is NULL");
  expect_failure(pb_psd_get_diameters(nullptr, 5, buffer), PB_ERR_NULL_POINTER, "psd");
  expect_failure(pb_psd_info(nullptr, nullptr, nullptr, nullptr), PB_ERR_NULL_POINTER, "psd");
  expect_failure(pb_psd_moments(nullptr, nullptr, nullptr, nullptr, nullptr), PB_ERR_NULL_POINTER, "psd");
}

}  // namespace
