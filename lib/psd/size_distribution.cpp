#include "psd/size_distribution.h"

#include <cmath>
#include <limits>
#include <string>

#include "util/check.h"
#include "util/compensated_sum.h"
#include "util/error.h"

namespace pb {

SizeDistribution::SizeDistribution(std::vector<double> diameters, std::vector<double> counts,
                                   std::int64_t n_requested)
    : diameters_(std::move(diameters)), counts_(std::move(counts)), n_requested_(n_requested) {
  if (diameters_.size() != counts_.size())
    throw Error(ErrorKind::InvalidArgument, "diameters and counts differ in length");
  if (diameters_.empty()) throw Error(ErrorKind::OutOfRange, "the distribution has no bins");
  CompensatedSum total;
  for (std::size_t i = 0; i < diameters_.size(); ++i) {
    // Name the element only on failure: formatting it for every bin would dominate the cost.
    if (!(std::isfinite(diameters_[i]) && diameters_[i] > 0))
      require_positive(("diameters[" + std::to_string(i) + "]").c_str(), diameters_[i], "metres");
    if (!(std::isfinite(counts_[i]) && counts_[i] >= 0))
      require_non_negative(("counts[" + std::to_string(i) + "]").c_str(), counts_[i], "particles");
    total.add(counts_[i]);
  }
  total_count_ = total.value();
  // First: an overflowing compensated sum is NaN, which is not "no particles".
  if (!std::isfinite(total_count_))
    throw Error(ErrorKind::NumericalFailure, "the total count overflows a double");
  if (!(total_count_ > 0))
    throw Error(ErrorKind::OutOfRange,
                "the distribution has no particles; at least one count must be > 0");
}

DistributionMoments SizeDistribution::moments() const {
  DistributionMoments m;
  CompensatedSum first;
  m.d_min = std::numeric_limits<double>::infinity();
  m.d_max = -m.d_min;
  double c_max = 0;
  for (std::size_t i = 0; i < diameters_.size(); ++i) {
    if (counts_[i] <= 0) continue;
    first.add(counts_[i] * diameters_[i]);
    m.d_min = std::fmin(m.d_min, diameters_[i]);
    m.d_max = std::fmax(m.d_max, diameters_[i]);
    c_max = std::fmax(c_max, counts_[i]);
  }
  m.mean = first.value() / total_count_;
  // Second pass about the mean: no cancellation for narrow distributions (sigma = 1e-7 m).
  CompensatedSum second;
  for (std::size_t i = 0; i < diameters_.size(); ++i) {
    const double deviation = diameters_[i] - m.mean;
    second.add(counts_[i] * deviation * deviation);
  }
  m.sd = std::sqrt(second.value() / total_count_);
  if (std::isfinite(m.mean) && std::isfinite(m.sd) && c_max * m.d_min > 1e-250) return m;

  // count x diameter (or its square) overflowed a double, or may have underflowed into the
  // denormals (counts like 1e-310 are valid expected counts), although the moments lie between
  // d_min and d_max: again with weights count/total <= 1 and diameters in units of a power of two
  // near d_max, so that every term stays <= 4. (Only then: the usual case keeps its digits.)
  const double scale = std::ldexp(1.0, std::ilogb(m.d_max));
  CompensatedSum scaled_first, scaled_second;
  for (std::size_t i = 0; i < diameters_.size(); ++i)
    if (counts_[i] > 0) scaled_first.add(counts_[i] / total_count_ * (diameters_[i] / scale));
  const double mean = scaled_first.value();
  for (std::size_t i = 0; i < diameters_.size(); ++i) {
    const double deviation = diameters_[i] / scale - mean;
    scaled_second.add(counts_[i] / total_count_ * deviation * deviation);
  }
  m.mean = mean * scale;
  m.sd = std::sqrt(scaled_second.value()) * scale;
  return m;
}

}  // namespace pb
