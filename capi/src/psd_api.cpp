// C entry points for particle size distributions (lib/psd).
#include <string>
#include <vector>

#include "array_args.h"
#include "guard.h"
#include "handle_registry.h"
#include "handles.h"
#include "psd/gaussian.h"
#include "psd/user_distribution.h"
#include "util/check.h"

namespace {

using pb::capi::guarded;
using pb::capi::require_pointer;

constexpr int64_t kMaxInputBins = 100000000;  // 10^8 bins = 1.6 GB of input; refuse beyond

// Takes ownership of a new distribution and hands it out; reports a floored total below N.
void hand_out(pb::SizeDistribution distribution, pb_psd** out, const char* function) {
  const double total = distribution.total_count();
  const auto requested = distribution.requested_count();
  *out = pb::capi::adopt(std::make_unique<pb_psd_s>(std::move(distribution)));
  if (requested > 0 && total < static_cast<double>(requested))
    pb::capi::log_message(PB_LOG_INFO, std::string(function) + ": the bin counts sum to " +
                                           pb::format_number(total) + " of the " +
                                           std::to_string(requested) + " particles requested");
}

std::vector<double> copy_array(const double* data, int64_t n, const char* name) {
  require_pointer(data, name);
  return std::vector<double>(data, data + n);
}

pb::GaussianSpec gaussian_spec(double d_mean, double sigma, int32_t n_fractions,
                               int64_t n_particles, int32_t rounding) {
  pb::GaussianSpec spec;
  spec.d_mean = d_mean;
  spec.sigma = sigma;
  spec.n_fractions = n_fractions;
  spec.n_particles = n_particles;
  spec.rounding = pb::count_rounding_from_int(rounding);
  return spec;
}

const pb::SizeDistribution& distribution_of(const pb_psd* psd) {
  pb::capi::require_handle(psd, "psd");
  return psd->distribution;
}


}  // namespace

extern "C" {

pb_status pb_psd_create_gaussian(double d_mean, double sigma, int32_t n_fractions,
                                 int64_t n_particles, int32_t rounding, int32_t flags,
                                 pb_psd** out) {
  return guarded(__func__, [&] {
    require_pointer(out, "out");
    if ((flags & ~PB_PSD_TRUNCATE) != 0)
      throw pb::Error(pb::ErrorKind::OutOfRange,
                      "flags = " + std::to_string(flags) +
                          " is out of range; it must be 0 or PB_PSD_TRUNCATE (1)");
    pb::GaussianSpec spec = gaussian_spec(d_mean, sigma, n_fractions, n_particles, rounding);
    spec.truncate = (flags & PB_PSD_TRUNCATE) != 0;
    hand_out(pb::make_gaussian(spec), out, __func__);
  });
}

pb_status pb_psd_create_lognormal(double d_mean, double sigma, int32_t n_fractions,
                                  int64_t n_particles, int32_t rounding, pb_psd** out) {
  return guarded(__func__, [&] {
    require_pointer(out, "out");
    hand_out(pb::make_lognormal(gaussian_spec(d_mean, sigma, n_fractions, n_particles, rounding)),
             out, __func__);
  });
}

pb_status pb_psd_create_bins(int64_t n_bins, const double* diameters, const double* counts,
                             pb_psd** out) {
  return guarded(__func__, [&] {
    require_pointer(out, "out");
    pb::require_integer_range("n_bins", n_bins, 1, kMaxInputBins);
    hand_out(pb::make_user_bins(copy_array(diameters, n_bins, "diameters"),
                                copy_array(counts, n_bins, "counts")),
             out, __func__);
  });
}

pb_status pb_psd_create_cumulative(int64_t n_points, const double* diameters,
                                   const double* cumulative, int32_t basis, int64_t n_particles,
                                   int32_t rounding, pb_psd** out) {
  return guarded(__func__, [&] {
    require_pointer(out, "out");
    pb::require_integer_range("n_points", n_points, 2, kMaxInputBins);
    hand_out(pb::make_from_cumulative(copy_array(diameters, n_points, "diameters"),
                                      copy_array(cumulative, n_points, "cumulative"),
                                      pb::cumulative_basis_from_int(basis), n_particles,
                                      pb::count_rounding_from_int(rounding)),
             out, __func__);
  });
}

void pb_psd_destroy(pb_psd* psd) { pb::capi::destroy_handle(psd); }

pb_status pb_psd_info(const pb_psd* psd, int64_t* n_bins, int64_t* n_requested,
                      double* total_count) {
  return guarded(__func__, [&] {
    const pb::SizeDistribution& d = distribution_of(psd);
    if (n_bins != nullptr) *n_bins = static_cast<int64_t>(d.bin_count());
    if (n_requested != nullptr) *n_requested = d.requested_count();
    if (total_count != nullptr) *total_count = d.total_count();
  });
}

pb_status pb_psd_moments(const pb_psd* psd, double* mean, double* sd, double* d_min,
                         double* d_max) {
  return guarded(__func__, [&] {
    const pb::DistributionMoments m = distribution_of(psd).moments();
    if (mean != nullptr) *mean = m.mean;
    if (sd != nullptr) *sd = m.sd;
    if (d_min != nullptr) *d_min = m.d_min;
    if (d_max != nullptr) *d_max = m.d_max;
  });
}

pb_status pb_psd_get_diameters(const pb_psd* psd, int64_t capacity, double* diameters) {
  return guarded(__func__, [&] { pb::capi::copy_to_caller(distribution_of(psd).diameters(), capacity, diameters, "diameters"); });
}

pb_status pb_psd_get_counts(const pb_psd* psd, int64_t capacity, double* counts) {
  return guarded(__func__, [&] { pb::capi::copy_to_caller(distribution_of(psd).counts(), capacity, counts, "counts"); });
}

}  // extern "C"
