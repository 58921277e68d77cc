// Indirect properties of a bed (docs/method.md#indirect-properties, paper section 3.4), by hand for one and two
// spheres, the Monte Carlo solid fraction against exact volumes (walls clip, overlaps count once),
// and the O(N) contact search against a brute-force one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "bed/bed.h"
#include "props/indirect_properties.h"
#include "props/solid_fraction.h"
#include "util/error.h"
#include "util/random.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

pb::Bed bed_of(pb::Container box, std::vector<std::vector<double>> spheres) {
  pb::Bed bed;
  bed.box = box;
  for (const auto& s : spheres) {
    bed.x.push_back(s[0]);
    bed.y.push_back(s[1]);
    bed.z.push_back(s[2]);
    bed.r.push_back(s[3]);
  }
  return bed;
}

const pb::Container kUnitBox{1, 1, 1, false, false};

double ball(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

// |estimate - exact| within 4 reported standard errors, and the error is the binomial one.
void expect_solid_fraction(const pb::IndirectProperties& p, double exact, std::int64_t samples) {
  EXPECT_NEAR(p.solid_fraction, exact, 4 * p.solid_fraction_error + 1e-15);
  EXPECT_DOUBLE_EQ(p.solid_fraction_error,
                   std::sqrt(p.solid_fraction * (1 - p.solid_fraction) / static_cast<double>(samples)));
}

TEST(IndirectProperties, SingleSphereByHand) {
  const auto p = pb::indirect_properties(bed_of({1, 1, 2, false, false}, {{0.5, 0.5, 0.5, 0.1}}), 100000);
  const double vs = 4.0 / 3.0 * kPi * 1e-3, sp = kPi * 0.2 * 0.2;
  EXPECT_EQ(p.n, 1);
  EXPECT_DOUBLE_EQ(p.Vs, vs);
  EXPECT_DOUBLE_EQ(p.Sp, sp);
  EXPECT_DOUBLE_EQ(p.V_box, 2.0);
  EXPECT_DOUBLE_EQ(p.porosity_box, 1 - vs / 2);
  EXPECT_NEAR(p.V_bbox, 0.008, 1e-17);  // (2 r)^3, up to the rounding of 0.6 - 0.4
  EXPECT_NEAR(p.porosity_bbox, 1 - kPi / 6, 1e-14);
  EXPECT_DOUBLE_EQ(p.S0_kozeny, sp / 2);
  EXPECT_DOUBLE_EQ(p.S0_carman, 3 / 0.1);  // 3 / r
  EXPECT_DOUBLE_EQ(p.d_mean, 0.2);
  EXPECT_EQ(p.d_sd, 0);
  EXPECT_DOUBLE_EQ(p.d32, 0.2);
  EXPECT_EQ(p.coordination, 0);
  EXPECT_EQ(p.overlap_mean, 0);
  EXPECT_EQ(p.overlap_max, 0);
  EXPECT_EQ(p.wall_penetration_max, 0);
  expect_solid_fraction(p, vs / 2, 100000);
}

TEST(IndirectProperties, TwoOverlappingSpheresByHand) {
  // r = 0.1 and 0.2, centres 0.25 apart: overlap 0.05, mean radius 0.15.
  const auto p = pb::indirect_properties(bed_of(kUnitBox, {{0.3, 0.5, 0.5, 0.1}, {0.55, 0.5, 0.5, 0.2}}), 1000);
  const double vs = ball(0.1) + ball(0.2), sp = kPi * (0.04 + 0.16);
  EXPECT_EQ(p.n, 2);
  EXPECT_DOUBLE_EQ(p.Vs, vs);  // overlap ignored, as the paper does
  EXPECT_DOUBLE_EQ(p.Sp, sp);
  EXPECT_DOUBLE_EQ(p.porosity_box, 1 - vs);
  EXPECT_DOUBLE_EQ(p.V_bbox, (0.75 - 0.2) * 0.4 * 0.4);  // x from 0.2 to 0.75, y and z the big sphere
  EXPECT_DOUBLE_EQ(p.porosity_bbox, 1 - vs / p.V_bbox);
  EXPECT_DOUBLE_EQ(p.d_mean, 0.3);
  EXPECT_DOUBLE_EQ(p.d_sd, 0.1);  // population: diameters 0.2 and 0.4
  EXPECT_DOUBLE_EQ(p.d32, 0.36);  // (0.2^3 + 0.4^3) / (0.2^2 + 0.4^2)
  EXPECT_DOUBLE_EQ(p.coordination, 1);  // 2 x 1 pair / 2 spheres
  EXPECT_NEAR(p.overlap_mean, 0.05 / 0.15, 1e-14);
  EXPECT_NEAR(p.overlap_max, 0.05 / 0.15, 1e-14);
  EXPECT_EQ(p.wall_penetration_max, 0);
}

TEST(IndirectProperties, TouchingIsNotAContact) {
  const auto p = pb::indirect_properties(bed_of(kUnitBox, {{0.25, 0.5, 0.5, 0.25}, {0.75, 0.5, 0.5, 0.25}}), 10);
  EXPECT_EQ(p.coordination, 0);
}

TEST(IndirectProperties, OverlapStatisticsOverSeveralContacts) {
  // A chain of three: overlaps 0.02 and 0.06 with r = 0.1 everywhere.
  const auto p = pb::indirect_properties(
      bed_of(kUnitBox, {{0.2, 0.5, 0.5, 0.1}, {0.38, 0.5, 0.5, 0.1}, {0.52, 0.5, 0.5, 0.1}}), 10);
  EXPECT_DOUBLE_EQ(p.coordination, 4.0 / 3.0);
  EXPECT_NEAR(p.overlap_mean, 0.4, 1e-12);
  EXPECT_NEAR(p.overlap_max, 0.6, 1e-12);
}

TEST(IndirectProperties, WallPenetration) {
  // Bottom wall: r - z = 0.05; side wall x = 1: r - (1 - 0.97) = 0.07; mean radius 0.1.
  auto bed = bed_of(kUnitBox, {{0.5, 0.5, 0.05, 0.1}, {0.97, 0.5, 0.5, 0.1}});
  EXPECT_NEAR(pb::indirect_properties(bed, 10).wall_penetration_max, 0.7, 1e-12);
  bed.box.periodic_x = true;  // no walls in x
  EXPECT_NEAR(pb::indirect_properties(bed, 10).wall_penetration_max, 0.5, 1e-12);
  bed.z[0] = 1 - 0.1 + 0.01;  // the top is a wall too
  EXPECT_NEAR(pb::indirect_properties(bed, 10).wall_penetration_max, 0.1, 1e-12);
}

TEST(IndirectProperties, MonteCarloSphereInsideTheBox) {
  const std::int64_t m = 1'000'000;
  const auto p = pb::indirect_properties(bed_of(kUnitBox, {{0.5, 0.5, 0.5, 0.25}}), m, 7);
  expect_solid_fraction(p, ball(0.25), m);
  // Stratified sampling is far better than the (conservative) error it reports.
  EXPECT_NEAR(p.solid_fraction, ball(0.25), p.solid_fraction_error);
}

TEST(IndirectProperties, MonteCarloClipsAtTheWalls) {
  const std::int64_t m = 1'000'000;
  const auto half = pb::indirect_properties(bed_of(kUnitBox, {{0.5, 0.5, 0.0, 0.25}}), m);
  expect_solid_fraction(half, ball(0.25) / 2, m);
  const auto eighth = pb::indirect_properties(bed_of(kUnitBox, {{1.0, 0.0, 1.0, 0.25}}), m);
  expect_solid_fraction(eighth, ball(0.25) / 8, m);
  // A sphere wholly outside the box adds nothing.
  const auto outside = pb::indirect_properties(bed_of(kUnitBox, {{0.5, 0.5, 0.5, 0.25}, {0.5, 0.5, -0.3, 0.25}}), m);
  expect_solid_fraction(outside, ball(0.25), m);
}

TEST(IndirectProperties, MonteCarloCountsOverlapsOnce) {
  const std::int64_t m = 1'000'000;
  const auto p = pb::indirect_properties(bed_of(kUnitBox, {{0.5, 0.5, 0.5, 0.25}, {0.5, 0.5, 0.5, 0.25}}), m);
  expect_solid_fraction(p, ball(0.25), m);
  EXPECT_DOUBLE_EQ(p.Vs, 2 * ball(0.25));  // Vs does not
  EXPECT_DOUBLE_EQ(p.overlap_max, 2.0);    // coincident: overlap 2 r
  // Two spheres r apart: union = 2 V - lens, lens = pi (4 r + d)(2 r - d)^2 / 12 with d = r.
  const double r = 0.2, lens = kPi * 5 * r * r * r / 12;
  const auto q = pb::indirect_properties(bed_of(kUnitBox, {{0.4, 0.5, 0.5, r}, {0.6, 0.5, 0.5, r}}), m);
  expect_solid_fraction(q, 2 * ball(r) - lens, m);
}

TEST(IndirectProperties, MonteCarloWrapsPeriodicAxes) {
  const std::int64_t m = 1'000'000;
  // Centred on the x = 0 face of a box periodic in x: both halves are inside.
  auto bed = bed_of({1, 1, 1, true, false}, {{0.0, 0.5, 0.5, 0.25}});
  expect_solid_fraction(pb::indirect_properties(bed, m), ball(0.25), m);
  // On the x = y = 0 edge, periodic in both: the whole sphere; centre given outside the box.
  bed = bed_of({1, 1, 1, true, true}, {{-1.0, 2.0, 0.5, 0.25}});
  expect_solid_fraction(pb::indirect_properties(bed, m), ball(0.25), m);
  // Periodic in x only: the quarter beyond y = 0 is clipped.
  bed.box.periodic_y = false;
  bed.y[0] = 0.0;
  expect_solid_fraction(pb::indirect_properties(bed, m), ball(0.25) / 2, m);
  // A period p = 0.3 shorter than the diameter: the images overlap and each point counts once.
  // Around the axis, radii rho < sqrt(r^2 - (p/2)^2) = 0.2 are solid all along; beyond, each image
  // covers 2 sqrt(r^2 - rho^2) of the period alone, which integrates to 4/3 pi (r^2 - 0.2^2)^1.5.
  const auto wide = pb::indirect_properties(bed_of({0.3, 1, 1, true, false}, {{0.1, 0.5, 0.5, 0.25}}), m);
  const double union_per_period = kPi * 0.04 * 0.3 + 4.0 / 3.0 * kPi * std::pow(0.0625 - 0.04, 1.5);
  expect_solid_fraction(wide, union_per_period / 0.3, m);
}

TEST(IndirectProperties, MonteCarloIsReproducibleAndAnySampleCountWorks) {
  const auto bed = bed_of(kUnitBox, {{0.5, 0.5, 0.5, 0.25}, {0.2, 0.3, 0.1, 0.15}});
  const auto a = pb::indirect_properties(bed, 54321, 42);
  const auto b = pb::indirect_properties(bed, 54321, 42);
  const auto c = pb::indirect_properties(bed, 54321, 43);
  EXPECT_EQ(a.solid_fraction, b.solid_fraction);
  EXPECT_EQ(a.solid_fraction_error, b.solid_fraction_error);
  EXPECT_NE(a.solid_fraction, c.solid_fraction);
  // The small sphere reaches z = -0.05: its cap of height h = 0.05 beyond the wall is clipped,
  // V(cap) = pi h^2 (3 r - h) / 3; the two spheres do not touch.
  const double cap = kPi * 0.05 * 0.05 * (3 * 0.15 - 0.05) / 3;
  const double truth = ball(0.25) + ball(0.15) - cap;
  // Sample counts that are not a product of three equal factors, and very small ones.
  for (std::int64_t m : {std::int64_t{1000003}, std::int64_t{999}, std::int64_t{7}, std::int64_t{1}}) {
    const auto p = pb::indirect_properties(bed, m);
    EXPECT_GE(p.solid_fraction, 0);
    EXPECT_LE(p.solid_fraction, 1);
    if (m > 100) expect_solid_fraction(p, truth, m);
  }
}

TEST(IndirectProperties, MonteCarloInAFlatBox) {
  // One axis much shorter than the others: the strata adapt, the estimate is still right.
  const std::int64_t m = 200000;
  const auto p = pb::indirect_properties(bed_of({1, 1, 0.01, false, false}, {{0.5, 0.5, 0.005, 0.2}}), m);
  // The slab of the sphere between z = 0 and 0.01 is nearly a cylinder of radius 0.2.
  const double slab = kPi * (0.04 * 0.01 - (std::pow(0.005, 3) * 2) / 3);
  expect_solid_fraction(p, slab / 0.01, m);
}

// Brute-force contacts for comparison: all pairs, nearest periodic images in x and y.
void brute_force(const pb::Bed& bed, double& coordination, double& mean, double& max) {
  std::int64_t count = 0;
  double sum = 0;
  max = 0;
  for (std::size_t i = 0; i < bed.size(); ++i)
    for (std::size_t j = i + 1; j < bed.size(); ++j) {
      double dx = bed.x[i] - bed.x[j], dy = bed.y[i] - bed.y[j];
      const double dz = bed.z[i] - bed.z[j];
      if (bed.box.periodic_x) dx -= bed.box.lx * std::round(dx / bed.box.lx);
      if (bed.box.periodic_y) dy -= bed.box.ly * std::round(dy / bed.box.ly);
      const double overlap = bed.r[i] + bed.r[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
      if (overlap > 0) {
        ++count;
        sum += overlap;
        max = std::max(max, overlap);
      }
    }
  double r_mean = 0;
  for (double r : bed.r) r_mean += r / static_cast<double>(bed.size());
  coordination = 2.0 * static_cast<double>(count) / static_cast<double>(bed.size());
  mean = count ? sum / static_cast<double>(count) / r_mean : 0;
  max /= r_mean;
}

TEST(IndirectProperties, ContactSearchMatchesBruteForce) {
  for (int variant = 0; variant < 4; ++variant) {
    pb::Random random(100 + variant);
    pb::Bed bed;
    bed.box = {0.1, 0.12, 0.2, (variant & 1) != 0, (variant & 2) != 0};
    for (int i = 0; i < 3000; ++i) {
      // Some centres a little outside the box, as DEM beds have.
      bed.x.push_back(random.uniform(-0.005, 0.105));
      bed.y.push_back(random.uniform(-0.005, 0.125));
      bed.z.push_back(random.uniform(-0.002, 0.202));
      bed.r.push_back(random.uniform(2e-3, 6e-3));
    }
    const auto p = pb::indirect_properties(bed, 1000);
    double coordination, mean, max;
    brute_force(bed, coordination, mean, max);
    EXPECT_GT(coordination, 1.0) << variant;  // a meaningful number of contacts
    EXPECT_DOUBLE_EQ(p.coordination, coordination) << variant;
    EXPECT_NEAR(p.overlap_mean, mean, 1e-12) << variant;
    EXPECT_NEAR(p.overlap_max, max, 1e-12) << variant;
  }
}

TEST(IndirectProperties, ContactAcrossAPeriodicBoundary) {
  auto bed = bed_of(kUnitBox, {{0.05, 0.5, 0.5, 0.06}, {0.95, 0.5, 0.5, 0.06}});
  EXPECT_EQ(pb::indirect_properties(bed, 10).coordination, 0);
  bed.box.periodic_x = true;
  const auto p = pb::indirect_properties(bed, 10);
  EXPECT_EQ(p.coordination, 1);
  EXPECT_NEAR(p.overlap_max, 0.02 / 0.06, 1e-12);
}

TEST(IndirectProperties, MonteCarloOnAPackedBedMatchesExactVolumeWhenNothingOverlaps) {
  // Spheres on a lattice, none touching a wall or each other: the solid fraction is Vs / V.
  pb::Bed bed;
  bed.box = {0.1, 0.1, 0.2, false, false};
  pb::Random random(3);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 20; ++k) {
        bed.x.push_back(0.005 + 0.01 * i);
        bed.y.push_back(0.005 + 0.01 * j);
        bed.z.push_back(0.005 + 0.01 * k);
        bed.r.push_back(random.uniform(0.002, 0.0049));
      }
  const std::int64_t m = 2'000'000;
  const auto p = pb::indirect_properties(bed, m, 11);
  EXPECT_EQ(p.coordination, 0);
  EXPECT_EQ(p.wall_penetration_max, 0);
  expect_solid_fraction(p, p.Vs / p.V_box, m);
  EXPECT_NEAR(p.solid_fraction, 1 - p.porosity_box, 4 * p.solid_fraction_error);
}

TEST(IndirectProperties, RejectsBadInput) {
  const auto one = bed_of(kUnitBox, {{0.5, 0.5, 0.5, 0.1}});
  for (std::int64_t m : {std::int64_t{0}, std::int64_t{-5}}) {
    try {
      pb::indirect_properties(one, m);
      FAIL() << m;
    } catch (const pb::Error& e) {
      EXPECT_EQ(e.kind(), pb::ErrorKind::OutOfRange);
      EXPECT_NE(std::string(e.what()).find("monte_carlo_samples"), std::string::npos) << e.what();
    }
  }
  try {
    pb::indirect_properties(bed_of(kUnitBox, {}), 10);
    FAIL();
  } catch (const pb::Error& e) {
    EXPECT_EQ(e.kind(), pb::ErrorKind::OutOfRange);
  }
  auto nan = one;
  nan.r[0] = std::nan("");
  EXPECT_THROW(pb::indirect_properties(nan, 10), pb::Error);
  auto huge = one;
  huge.r[0] = 1e200;
  try {
    pb::indirect_properties(huge, 10);
    FAIL();
  } catch (const pb::Error& e) {
    EXPECT_EQ(e.kind(), pb::ErrorKind::NumericalFailure);
  }
}

TEST(SolidFraction, StandaloneEstimateIsTheOneInTheProperties) {
  const auto bed = bed_of({1, 1, 1, true, false}, {{0.9, 0.5, 0.1, 0.2}, {0.3, 0.2, 0.8, 0.3}});
  const auto alone = pb::estimate_solid_fraction(bed, 20000, 5);
  const auto p = pb::indirect_properties(bed, 20000, 5);
  EXPECT_EQ(alone.value, p.solid_fraction);
  EXPECT_EQ(alone.error, p.solid_fraction_error);
  const auto empty = pb::estimate_solid_fraction(bed_of(kUnitBox, {}), 100, 1);
  EXPECT_EQ(empty.value, 0);
  EXPECT_EQ(empty.error, 0);
  EXPECT_THROW(pb::estimate_solid_fraction(bed, 0, 1), pb::Error);
}

TEST(SolidFraction, SphereFarWiderThanThePeriodIsRejected) {
  auto bed = bed_of({0.01, 1, 1, true, false}, {{0.005, 0.5, 0.5, 0.4}});
  try {
    pb::indirect_properties(bed, 10);
    FAIL();
  } catch (const pb::Error& e) {
    EXPECT_EQ(e.kind(), pb::ErrorKind::OutOfRange);
    EXPECT_NE(std::string(e.what()).find("period lx = 0.01"), std::string::npos) << e.what();
  }
  bed.r[0] = 0.3;  // 30 periods: allowed
  const auto p = pb::indirect_properties(bed, 100000);
  // The images, 0.01 apart, merge into a cylinder of radius 0.3 along x, inside the walls.
  EXPECT_NEAR(p.solid_fraction, kPi * 0.09, 0.01);
}

TEST(DiameterHistogram, CountsPerBinLastBinClosed) {
  // Diameters 0.1, 0.2, 0.2, 0.3, 0.5, 0.05.
  const auto bed = bed_of(kUnitBox, {{0.5, 0.5, 0.5, 0.05},
                                     {0.5, 0.5, 0.5, 0.1},
                                     {0.5, 0.5, 0.5, 0.1},
                                     {0.5, 0.5, 0.5, 0.15},
                                     {0.5, 0.5, 0.5, 0.25},
                                     {0.5, 0.5, 0.5, 0.025}});
  EXPECT_EQ(pb::diameter_histogram(bed, {0.1, 0.2, 0.3}), (std::vector<double>{1, 3}));
  EXPECT_EQ(pb::diameter_histogram(bed, {0.0, 0.15, 1.0}), (std::vector<double>{2, 4}));
  EXPECT_EQ(pb::diameter_histogram(bed, {0.6, 0.7}), (std::vector<double>{0}));
  EXPECT_EQ(pb::diameter_histogram(bed, {0.05, 0.1, 0.2, 0.3, 0.4, 0.5}), (std::vector<double>{1, 1, 2, 1, 1}));
}

TEST(DiameterHistogram, RejectsBadEdges) {
  const auto bed = bed_of(kUnitBox, {{0.5, 0.5, 0.5, 0.1}});
  EXPECT_THROW(pb::diameter_histogram(bed, {}), pb::Error);
  EXPECT_THROW(pb::diameter_histogram(bed, {0.1}), pb::Error);
  EXPECT_THROW(pb::diameter_histogram(bed, {0.1, 0.1}), pb::Error);
  try {
    pb::diameter_histogram(bed, {0.1, std::nan(""), 0.3});
    FAIL();
  } catch (const pb::Error& e) {
    EXPECT_EQ(e.kind(), pb::ErrorKind::InvalidArgument);
    EXPECT_EQ(std::string(e.what()), "edges[1] = NaN is not a finite number");
  }
  try {
    pb::diameter_histogram(bed, {0.1, 0.3, 0.2});
    FAIL();
  } catch (const pb::Error& e) {
    EXPECT_EQ(e.kind(), pb::ErrorKind::OutOfRange);
    EXPECT_EQ(std::string(e.what()), "edges[2] = 0.2 is out of range; it must be > edges[1] = 0.3 (strictly increasing)");
  }
}

}  // namespace
