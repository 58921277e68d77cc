// Indirect properties: what a generated (or imported) bed actually is, measured from its spheres
// (docs/method.md#indirect-properties, paper section 3.4). The fields are capi/lists/indirect_properties.txt, in
// its order and with its names; keep them in step.
#pragma once

#include <cstdint>
#include <vector>

#include "bed/bed.h"

namespace pb {

struct IndirectProperties {
  double n;                     // number of spheres
  double Vs;                    // solid volume sum 4/3 pi r^3, overlaps ignored as the paper does [m^3]
  double Sp;                    // inner surface sum pi d^2 [m^2]
  double V_box;                 // volume of the container [m^3]
  double porosity_box;          // 1 - Vs / V_box
  double V_bbox;                // volume of the bounding box of the sphere surfaces (PathFinder) [m^3]
  double porosity_bbox;         // 1 - Vs / V_bbox
  double solid_fraction;        // solid fraction inside the container, overlaps and wall clipping
                                // counted once (stratified Monte Carlo)
  double solid_fraction_error;  // its binomial standard error sqrt(p (1 - p) / samples)
  double S0_kozeny;             // Sp / V_box [1/m]
  double S0_carman;             // Sp / Vs [1/m]
  double d_mean;                // number-weighted mean diameter [m]
  double d_sd;                  // number-weighted (population) standard deviation of the diameter [m]
  double d32;                   // Sauter diameter 6 Vs / Sp [m]
  double coordination;          // 2 x contacts / n; a contact is a pair with r_i + r_j - |x_i - x_j| > 0
  double overlap_mean;          // mean of r_i + r_j - |x_i - x_j| over contacts / mean radius (0 if none)
  double overlap_max;           // largest such overlap / mean radius (0 if none)
  double wall_penetration_max;  // max over spheres and walls of (r - distance to the wall) / mean
                                // radius, 0 when no sphere crosses a wall; periodic axes have none
};

// Needs at least one sphere. `monte_carlo_samples` (1 .. 10^12) points estimate solid_fraction
// (props/solid_fraction.h: stratified, so the true error is well below the binomial one reported);
// the same `seed` gives the same estimate. On periodic axes, spheres are wrapped into the box and
// their images count, for contacts too (a contact of a sphere with its own image, possible only
// when 2 r exceeds the period, is ignored); a radius above 32 periods is rejected (OutOfRange).
// Cost: O(n) through a cell grid, plus O(samples) for the estimate.
IndirectProperties indirect_properties(const Bed& bed, std::int64_t monte_carlo_samples = 1'000'000,
                                       std::uint64_t seed = 1);

// Number of spheres whose diameter falls in [edges[k], edges[k+1]) for each k; the last bin is
// closed, so a diameter equal to the last edge counts. Diameters outside the edges are not
// counted. `edges` must be finite, strictly increasing, and at least 2.
std::vector<double> diameter_histogram(const Bed& bed, const std::vector<double>& edges);

}  // namespace pb
