// Direct properties from a distribution (docs/method.md#direct-properties; paper Table 1, Eqs. 7-10).
#include <gtest/gtest.h>

#include <cmath>

#include "props/direct_properties.h"
#include "psd/user_distribution.h"
#include "util/error.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(DirectProperties, SingleBinByHand) {
  // 1000 spheres of 2 mm at porosity 0.4, worked by hand from Table 1 and Eqs. 7-10.
  const auto psd = pb::make_user_bins({2e-3}, {1000});
  const auto p = pb::direct_properties(psd, 0.4);
  const double vs = 1000 * kPi * 8e-9 / 6;  // Eq. 9
  EXPECT_DOUBLE_EQ(p.Vs, vs);
  EXPECT_DOUBLE_EQ(p.Vp, vs * 0.4 / 0.6);  // Eq. 10
  EXPECT_DOUBLE_EQ(p.V, vs / 0.6);         // Eq. 7
  EXPECT_DOUBLE_EQ(p.lc, std::cbrt(vs / 0.6 / 2));  // Eq. 8
  EXPECT_DOUBLE_EQ(p.porosity, 0.4);
  EXPECT_DOUBLE_EQ(p.packing, 0.6);
  EXPECT_DOUBLE_EQ(p.void_ratio, 0.4 / 0.6);
  EXPECT_DOUBLE_EQ(p.Sp, 1000 * kPi * 4e-6);
  EXPECT_DOUBLE_EQ(p.S0_carman, 6 / 2e-3);  // 6/d for monodisperse spheres
  EXPECT_DOUBLE_EQ(p.S0_kozeny, 0.6 * 6 / 2e-3);
  EXPECT_DOUBLE_EQ(p.d32, 2e-3);
  EXPECT_DOUBLE_EQ(p.n_particles, 1000);
}

TEST(DirectProperties, SauterDiameterOfTwoSizes) {
  const auto psd = pb::make_user_bins({1e-3, 2e-3}, {8, 1});
  const auto p = pb::direct_properties(psd, 0.413);
  // d32 = sum n d^3 / sum n d^2 = (8 + 8)/(8 + 4) mm
  EXPECT_NEAR(p.d32, 16.0 / 12.0 * 1e-3, 1e-18);
  EXPECT_NEAR(p.d_mean, 10.0 / 9.0 * 1e-3, 1e-18);
}

TEST(DirectProperties, RejectsPorosityOutsideOpenUnitInterval) {
  const auto psd = pb::make_user_bins({1e-3}, {1});
  for (double phi : {0.0, 1.0, -0.1, 1.5, double(NAN), double(INFINITY)})
    EXPECT_THROW(pb::direct_properties(psd, phi), pb::Error) << phi;
}

TEST(DirectProperties, OverflowIsReportedNotReturned) {
  const auto psd = pb::make_user_bins({1e200}, {1});
  EXPECT_THROW(pb::direct_properties(psd, 0.4), pb::Error);
}

}  // namespace
