#include "psd/gaussian.h"

#include <cmath>
#include <string>

#include "util/check.h"
#include "util/error.h"

namespace pb {
namespace {

constexpr double kHalfWidth = 4.0;  // bins span +-4 sigma (docs/method.md#psd)
constexpr std::int32_t kMaxFractions = 1000000;
constexpr std::int64_t kMaxParticles = 1000000000000LL;

// z of bin edge `k` (0..n_f): (2k - n_f) * 4 / n_f, written so that edge n_f - k is exactly the
// negative of edge k.
double edge_z(std::int64_t k, std::int32_t n_fractions) {
  return static_cast<double>(2 * k - n_fractions) * kHalfWidth / n_fractions;
}

// P(a < Z < b) for the standard normal Z, accurate in both tails: uses erfc of |z| on the side
// of zero where both edges lie, so no difference of two numbers near 1 is ever formed.
double normal_probability(double a, double b) {
  const double s = 1.0 / std::sqrt(2.0);
  if (b <= 0) return 0.5 * (std::erfc(-b * s) - std::erfc(-a * s));
  if (a >= 0) return 0.5 * (std::erfc(a * s) - std::erfc(b * s));
  return 1.0 - 0.5 * std::erfc(-a * s) - 0.5 * std::erfc(b * s);
}

void validate(const GaussianSpec& spec) {
  require_positive("d_mean", spec.d_mean, "metres");
  require_non_negative("sigma", spec.sigma, "metres");
  require_integer_range("n_fractions", spec.n_fractions, 1, kMaxFractions);
  require_integer_range("n_particles", spec.n_particles, 1, kMaxParticles);
}

}  // namespace

std::vector<double> standard_normal_bin_midpoints(std::int32_t n_fractions) {
  std::vector<double> z(static_cast<std::size_t>(n_fractions));
  for (std::int32_t i = 0; i < n_fractions; ++i)
    z[static_cast<std::size_t>(i)] = static_cast<double>(2 * i + 1 - n_fractions) * kHalfWidth / n_fractions;
  return z;
}

std::vector<double> standard_normal_bin_probabilities(std::int32_t n_fractions) {
  std::vector<double> p(static_cast<std::size_t>(n_fractions));
  for (std::int32_t i = 0; i < n_fractions; ++i)
    p[static_cast<std::size_t>(i)] = normal_probability(edge_z(i, n_fractions), edge_z(i + 1, n_fractions));
  return p;
}

SizeDistribution make_gaussian(const GaussianSpec& spec) {
  validate(spec);
  const double lowest = spec.d_mean - kHalfWidth * spec.sigma;
  if (lowest <= 0 && !spec.truncate)
    throw Error(ErrorKind::OutOfRange,
                "sigma = " + format_number(spec.sigma) + " is out of range for d_mean = " +
                    format_number(spec.d_mean) + ": the bins reach d_mean - 4 sigma = " +
                    format_number(lowest) + " <= 0; sigma must be < d_mean/4 = " +
                    format_number(spec.d_mean / 4) + " (metres), or pass PB_PSD_TRUNCATE");
  const std::vector<double> z = standard_normal_bin_midpoints(spec.n_fractions);
  const std::vector<double> p = standard_normal_bin_probabilities(spec.n_fractions);
  std::vector<double> diameters, kept_p;
  diameters.reserve(z.size());
  kept_p.reserve(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double d = spec.d_mean + spec.sigma * z[i];
    if (d <= 0) continue;  // only reachable with truncate
    diameters.push_back(d);
    kept_p.push_back(p[i]);
  }
  return SizeDistribution(std::move(diameters),
                          counts_from_probabilities(kept_p, spec.n_particles, spec.rounding),
                          spec.n_particles);
}

SizeDistribution make_lognormal(const GaussianSpec& spec) {
  validate(spec);
  const double ratio = spec.sigma / spec.d_mean;
  const double s = std::sqrt(std::log1p(ratio * ratio));
  const double mu = std::log(spec.d_mean) - 0.5 * s * s;
  const std::vector<double> z = standard_normal_bin_midpoints(spec.n_fractions);
  std::vector<double> diameters(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) diameters[i] = std::exp(mu + s * z[i]);
  return SizeDistribution(
      std::move(diameters),
      counts_from_probabilities(standard_normal_bin_probabilities(spec.n_fractions),
                                spec.n_particles, spec.rounding),
      spec.n_particles);
}

}  // namespace pb
