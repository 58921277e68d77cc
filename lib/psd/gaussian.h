// Gaussian and log-normal distributions discretised the paper's way (docs/method.md#psd, the
// corrected reading of the paper's Eqs. 3-4).
#pragma once

#include <cstdint>
#include <vector>

#include "psd/count_rounding.h"
#include "psd/size_distribution.h"

namespace pb {

struct GaussianSpec {
  double d_mean = 0;           // mean diameter d_e [m]
  double sigma = 0;            // standard deviation of the diameter [m]
  std::int32_t n_fractions = 0;  // number of equal bins n_f
  std::int64_t n_particles = 0;  // requested N
  CountRounding rounding = CountRounding::Floor;
  bool truncate = false;       // drop bins with d <= 0 instead of failing (Gaussian only)
};

// The n_f equal bins of z in [-4, 4] (units of sigma): mid-points (z_lo + z_hi)/2 and
// probabilities Phi(z_hi) - Phi(z_lo). Both are exactly mirror-symmetric, so the floored counts
// of bins i and n_f - 1 - i are equal.
std::vector<double> standard_normal_bin_midpoints(std::int32_t n_fractions);
std::vector<double> standard_normal_bin_probabilities(std::int32_t n_fractions);

SizeDistribution make_gaussian(const GaussianSpec& spec);

// `d_mean` and `sigma` are the arithmetic mean and sd of the diameter; bins are equal in ln d.
SizeDistribution make_lognormal(const GaussianSpec& spec);

}  // namespace pb
