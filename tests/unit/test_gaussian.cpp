// Gaussian and log-normal discretisation (docs/method.md#psd, the corrected paper Eqs. 3-4).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "psd/gaussian.h"
#include "util/error.h"

namespace {

pb::GaussianSpec paper_spec(double sigma) {
  pb::GaussianSpec s;
  s.d_mean = 6.072e-3;
  s.sigma = sigma;
  s.n_fractions = 101;
  s.n_particles = 10000;
  return s;
}

TEST(Gaussian, BinsSpanFourSigmaAtMidPoints) {
  const auto psd = pb::make_gaussian(paper_spec(0.6e-3));
  ASSERT_EQ(psd.bin_count(), 101u);
  // docs/method.md#psd: d_i = d_e + sigma (z_lo + z_hi)/2, z edges -4 + 8i/n_f.
  EXPECT_NEAR(psd.diameters().front(), 6.072e-3 - 0.6e-3 * 4.0 * 100.0 / 101.0, 1e-18);
  EXPECT_NEAR(psd.diameters()[50], 6.072e-3, 1e-18);
  EXPECT_NEAR(psd.diameters().back(), 6.072e-3 + 0.6e-3 * 4.0 * 100.0 / 101.0, 1e-18);
}

TEST(Gaussian, ProbabilitiesAreSymmetricAndSumToTheWindow) {
  const auto p = pb::standard_normal_bin_probabilities(101);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p[i], p[p.size() - 1 - i]) << i;
  const double total = std::accumulate(p.begin(), p.end(), 0.0);
  EXPECT_NEAR(total, std::erf(4.0 / std::sqrt(2.0)), 1e-14);  // 99.9937 % inside +-4 sigma
  const auto z = pb::standard_normal_bin_midpoints(101);
  for (std::size_t i = 0; i < z.size(); ++i) EXPECT_EQ(z[i], -z[z.size() - 1 - i]);
}

TEST(Gaussian, FlooredCountsDoNotDependOnSigmaAndSumBelowN) {
  // docs/method.md#psd: with floored counts the total for N = 10 000, n_f = 101 is below N and
  // the same for every sigma.
  const auto a = pb::make_gaussian(paper_spec(1e-7));
  const auto b = pb::make_gaussian(paper_spec(1.15e-3));
  EXPECT_EQ(a.counts(), b.counts());
  EXPECT_EQ(a.total_count(), 9951);
  EXPECT_EQ(a.requested_count(), 10000);
  for (double c : a.counts()) EXPECT_EQ(c, std::floor(c));
}

TEST(Gaussian, LargestRemainderHitsN) {
  auto spec = paper_spec(0.6e-3);
  spec.rounding = pb::CountRounding::LargestRemainder;
  EXPECT_EQ(pb::make_gaussian(spec).total_count(), 10000);
}

TEST(Gaussian, ZeroSigmaIsMonodisperse) {
  const auto psd = pb::make_gaussian(paper_spec(0.0));
  for (double d : psd.diameters()) EXPECT_EQ(d, 6.072e-3);
  EXPECT_EQ(psd.moments().sd, 0.0);
}

TEST(Gaussian, RejectsNonPositiveDiametersUnlessTruncating) {
  auto spec = paper_spec(2e-3);  // d_e - 4 sigma = -1.9 mm
  EXPECT_THROW(pb::make_gaussian(spec), pb::Error);
  spec.truncate = true;
  const auto psd = pb::make_gaussian(spec);
  EXPECT_LT(psd.bin_count(), 101u);
  for (double d : psd.diameters()) EXPECT_GT(d, 0.0);
}

TEST(Gaussian, ValidatesEveryArgument) {
  auto check = [](pb::GaussianSpec s) { EXPECT_THROW(pb::make_gaussian(s), pb::Error); };
  auto s = paper_spec(-1e-3); check(s);
  s = paper_spec(0.1e-3); s.d_mean = 0; check(s);
  s = paper_spec(0.1e-3); s.n_fractions = 0; check(s);
  s = paper_spec(0.1e-3); s.n_particles = 0; check(s);
  s = paper_spec(std::nan("")); check(s);
  s = paper_spec(INFINITY); check(s);
}

TEST(LogNormal, MomentsMatchTheRequestedMeanAndSd) {
  auto spec = paper_spec(0.6e-3);
  spec.rounding = pb::CountRounding::Real;
  spec.n_fractions = 2001;
  const auto m = pb::make_lognormal(spec).moments();
  // The +-4 s window and the discretisation bias the moments only slightly.
  EXPECT_NEAR(m.mean, 6.072e-3, 6.072e-3 * 1e-4);
  EXPECT_NEAR(m.sd, 0.6e-3, 0.6e-3 * 2e-3);
  EXPECT_GT(m.d_min, 0.0);
}

}  // namespace
