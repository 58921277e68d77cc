// Closure laws of the form of Eq. 1 (docs/method.md#closures): Kozeny-Carman, Ergun, Macdonald,
// the derived K/d/f and the pressure gradient.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "closure/closure_laws.h"
#include "util/error.h"

namespace {

// The paper's bed: d_e = 6.072 mm, phi_e = 0.413 (docs/method.md#study).
constexpr double kPhi = 0.413;
constexpr double kD = 6.072e-3;

void expect_rel(double actual, double expected, double tolerance) {
  EXPECT_NEAR(actual, expected, tolerance * std::fabs(expected)) << "expected " << expected;
}

template <class F>
pb::Error error_of(F f) {
  try {
    f();
  } catch (const pb::Error& e) {
    return e;
  }
  ADD_FAILURE() << "no pb::Error thrown";
  return pb::Error(pb::ErrorKind::InvalidArgument, "");
}

// Fails unless f throws pb::Error of `kind` whose text contains every piece of `parts`.
template <class F>
void expect_error(F f, pb::ErrorKind kind, std::initializer_list<const char*> parts) {
  const pb::Error e = error_of(f);
  EXPECT_EQ(e.kind(), kind) << e.what();
  for (const char* part : parts)
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
        << "'" << part << "' missing from: " << e.what();
}

TEST(Ergun, PaperBedByHand) {
  // By hand: 1 - phi = 0.587, (1 - phi)^2 = 0.344569, phi^3 = 0.413^3 = 0.070444997,
  // d^2 = (6.072e-3)^2 = 3.6869184e-5 m^2.
  // A = 150 * 0.344569 / (0.070444997 * 3.6869184e-5) = 150 * 4.8913196774 / 3.6869184e-5
  //   = 1.99000323e7 1/m^2
  // B = 1.75 * 0.587 / (0.070444997 * 6.072e-3) = 1.75 * 8.3327422102 / 6.072e-3
  //   = 2.40156437e3 1/m,  f = 2B = 4.80312874e3 1/m.
  const auto c = pb::ergun(kPhi, kD);
  const double A_formula = 150.0 * (1 - kPhi) * (1 - kPhi) / (kPhi * kPhi * kPhi * kD * kD);
  const double B_formula = 1.75 * (1 - kPhi) / (kPhi * kPhi * kPhi * kD);
  expect_rel(c.A, A_formula, 1e-12);
  expect_rel(c.B, B_formula, 1e-12);
  expect_rel(c.A, 19900032.276520398, 1e-12);
  expect_rel(c.B, 2401.5643721783736, 1e-12);
  expect_rel(c.d, 19900032.276520398, 1e-12);
  expect_rel(c.f, 4803.1287443567472, 1e-12);
  // The rounded published check (the CFD use case: Ergun at the paper's d_e and phi_e): d ~ 1.99e7, f ~ 4.80e3.
  expect_rel(c.d, 1.99e7, 5e-3);
  expect_rel(c.f, 4.80e3, 5e-3);
}

TEST(Closure, DerivedFieldsFollowFromAandB) {
  const auto c = pb::ergun(kPhi, kD);
  EXPECT_DOUBLE_EQ(c.K, 1.0 / c.A);  // permeability [m^2]
  EXPECT_EQ(c.d, c.A);               // OpenFOAM d = A
  EXPECT_EQ(c.f, 2.0 * c.B);         // OpenFOAM f = 2B (its source carries rho|U| f/2)
  expect_rel(c.K, 5.025117477723278e-08, 1e-12);

  const auto m = pb::closure_from_coefficients(4.0, 3.0);
  EXPECT_EQ(m.A, 4.0);
  EXPECT_EQ(m.B, 3.0);
  EXPECT_EQ(m.K, 0.25);
  EXPECT_EQ(m.d, 4.0);
  EXPECT_EQ(m.f, 6.0);
}

TEST(KozenyCarman, ClassicPresetIsMacdonaldsViscousTermForSpheres) {
  // k0 tau_f = 2.5 * 2 = 5 and S0 = 6/d give 5 * 36 = 180 (1 - phi)^2/(phi^3 d^2).
  const auto kc = pb::kozeny_carman_classic(kPhi, 6.0 / kD);
  const auto mac = pb::macdonald(kPhi, kD, pb::kMacdonaldSmooth);
  expect_rel(kc.A, mac.A, 1e-14);
  expect_rel(kc.A, 180.0 * (1 - kPhi) * (1 - kPhi) / (kPhi * kPhi * kPhi * kD * kD), 1e-12);
  EXPECT_EQ(kc.B, 0.0);
  EXPECT_EQ(kc.f, 0.0);
  EXPECT_DOUBLE_EQ(kc.K, 1.0 / kc.A);
  // The preset is the general law with its constants.
  const auto general = pb::kozeny_carman(kPhi, 6.0 / kD, 2.5, 2.0);
  EXPECT_EQ(general.A, kc.A);
  EXPECT_EQ(pb::kKozenyCarmanK0 * pb::kKozenyCarmanTauFactor, 5.0);
}

TEST(KozenyCarman, GeneralLawByHand) {
  // phi = 0.4, S0 = 1000 1/m, k0 = 3, tau_f = 1.5:
  // A = 3 * 1.5 * 1e6 * 0.36 / 0.064 = 4.5e6 * 5.625 = 2.53125e7 1/m^2.
  const auto c = pb::kozeny_carman(0.4, 1000.0, 3.0, 1.5);
  expect_rel(c.A, 2.53125e7, 1e-12);
  EXPECT_EQ(c.B, 0.0);
}

TEST(KozenyCarman, PaperPresetCountsTortuosityTwice) {
  // C_KC = 5 with tau_f = tau^2: for tau = 1.208 the ratio to the classic A is
  // (5 tau^2)/(2.5 * 2) = tau^2 = 1.459264 -- the measured tau^2 on top of the tau_f ~ 2
  // already inside the 5.
  const double s0 = 1001.0;  // the paper's Eq. 19 at sigma -> 0, 1/m
  const auto paper = pb::kozeny_carman_paper(kPhi, s0, 1.208);
  const auto classic = pb::kozeny_carman_classic(kPhi, s0);
  expect_rel(paper.A / classic.A, 1.208 * 1.208, 1e-14);
  expect_rel(paper.A,
             5.0 * 1.208 * 1.208 * s0 * s0 * (1 - kPhi) * (1 - kPhi) / (kPhi * kPhi * kPhi), 1e-12);
  EXPECT_EQ(paper.B, 0.0);
  // tau = 1 leaves only the constant 5.
  expect_rel(pb::kozeny_carman_paper(kPhi, s0, 1.0).A, classic.A, 1e-14);
}

TEST(Macdonald, RoughnessScalesOnlyTheInertialTerm) {
  const auto smooth = pb::macdonald(kPhi, kD, pb::kMacdonaldSmooth);
  const auto rough = pb::macdonald(kPhi, kD, pb::kMacdonaldRough);
  EXPECT_EQ(smooth.A, rough.A);
  expect_rel(rough.B / smooth.B, 4.0 / 1.8, 1e-14);
  expect_rel(smooth.B, 1.8 * (1 - kPhi) / (kPhi * kPhi * kPhi * kD), 1e-12);
  // Macdonald's smooth B is 1.8/1.75 of Ergun's; its A is 180/150 of Ergun's.
  const auto e = pb::ergun(kPhi, kD);
  expect_rel(smooth.B / e.B, 1.8 / 1.75, 1e-14);
  expect_rel(smooth.A / e.A, 180.0 / 150.0, 1e-14);
}

TEST(PressureGradient, WaterThroughThePaperBedByHand) {
  // Ergun coefficients of the paper bed, water at 20 C: mu = 1e-3 Pa s, rho = 998 kg/m^3,
  // v = 0.01 m/s.
  //   A mu v     = 1.99000323e7 * 1e-3 * 0.01      = 199.000323 Pa/m
  //   B rho v^2  = 2.40156437e3 * 998 * 1e-4       = 239.676124 Pa/m
  //   -dp/dx     = 438.676447 Pa/m
  const auto c = pb::ergun(kPhi, kD);
  const double g = pb::pressure_gradient(c, 1e-3, 998.0, 0.01);
  expect_rel(g, c.A * 1e-3 * 0.01 + c.B * 998.0 * 0.01 * 0.01, 1e-12);
  expect_rel(g, 438.67644710860566, 1e-12);
  expect_rel(g, 438.676, 1e-5);
  // Odd in v: reversing the flow reverses the gradient; no flow, no gradient.
  EXPECT_DOUBLE_EQ(pb::pressure_gradient(c, 1e-3, 998.0, -0.01), -g);
  EXPECT_EQ(pb::pressure_gradient(c, 1e-3, 998.0, 0.0), 0.0);
  // A Darcy law (B = 0) is linear in v.
  const auto kc = pb::kozeny_carman_classic(kPhi, 6.0 / kD);
  expect_rel(pb::pressure_gradient(kc, 1e-3, 998.0, 0.02),
             2.0 * pb::pressure_gradient(kc, 1e-3, 998.0, 0.01), 1e-14);
}

TEST(ClosureErrors, PorosityMustLieInOpenUnitInterval) {
  for (double phi : {0.0, 1.0, -0.1, 1.5}) {
    expect_error([&] { pb::ergun(phi, kD); }, pb::ErrorKind::OutOfRange,
                 {"porosity = ", "it must lie in (0, 1)"});
    expect_error([&] { pb::macdonald(phi, kD, 1.8); }, pb::ErrorKind::OutOfRange, {"porosity"});
    expect_error([&] { pb::kozeny_carman_classic(phi, 1000.0); }, pb::ErrorKind::OutOfRange,
                 {"porosity"});
  }
  expect_error([] { pb::ergun(NAN, kD); }, pb::ErrorKind::InvalidArgument,
               {"porosity = NaN is not a finite number"});
}

TEST(ClosureErrors, EveryBadArgumentIsNamedWithItsRange) {
  using K = pb::ErrorKind;
  expect_error([] { pb::ergun(kPhi, 0.0); }, K::OutOfRange, {"d = 0", "> 0 (m)"});
  expect_error([] { pb::ergun(kPhi, -1e-3); }, K::OutOfRange, {"d = -0.001", "> 0"});
  expect_error([] { pb::ergun(kPhi, INFINITY); }, K::InvalidArgument, {"d = Inf"});
  expect_error([] { pb::macdonald(kPhi, 0.0, 1.8); }, K::OutOfRange, {"d = 0"});
  expect_error([] { pb::macdonald(kPhi, kD, 1.7); }, K::OutOfRange,
               {"roughness_b = 1.7", "it must lie in [1.8, 4]"});
  expect_error([] { pb::macdonald(kPhi, kD, 4.1); }, K::OutOfRange, {"roughness_b = 4.1"});
  expect_error([] { pb::macdonald(kPhi, kD, NAN); }, K::InvalidArgument, {"roughness_b = NaN"});
  expect_error([] { pb::kozeny_carman(kPhi, 0.0, 2.5, 2.0); }, K::OutOfRange,
               {"s0_carman = 0", "> 0 (1/m)"});
  expect_error([] { pb::kozeny_carman(kPhi, 1000.0, 0.0, 2.0); }, K::OutOfRange, {"k0 = 0"});
  expect_error([] { pb::kozeny_carman(kPhi, 1000.0, 2.5, 0.99); }, K::OutOfRange,
               {"tau_factor = 0.99", "it must be >= 1"});
  expect_error([] { pb::kozeny_carman(kPhi, 1000.0, 2.5, NAN); }, K::InvalidArgument,
               {"tau_factor = NaN"});
  expect_error([] { pb::kozeny_carman_paper(kPhi, 1000.0, 0.9); }, K::OutOfRange,
               {"tortuosity = 0.9", "it must be >= 1"});
  const auto c = pb::ergun(kPhi, kD);
  expect_error([&] { pb::pressure_gradient(c, 0.0, 998.0, 0.01); }, K::OutOfRange,
               {"mu = 0", "> 0 (Pa s)"});
  expect_error([&] { pb::pressure_gradient(c, 1e-3, -1.0, 0.01); }, K::OutOfRange,
               {"rho = -1", "> 0 (kg/m^3)"});
  expect_error([&] { pb::pressure_gradient(c, 1e-3, 998.0, NAN); }, K::InvalidArgument,
               {"v = NaN is not a finite number"});
  expect_error([&] { pb::pressure_gradient(c, 1e-3, 998.0, INFINITY); }, K::InvalidArgument,
               {"v = Inf"});
  pb::ClosureCoefficients bad = c;
  bad.A = -1.0;
  expect_error([&] { pb::pressure_gradient(bad, 1e-3, 998.0, 0.01); }, K::OutOfRange, {"A = -1"});
  expect_error([] { pb::closure_from_coefficients(0.0, 1.0); }, K::OutOfRange, {"A = 0"});
  expect_error([] { pb::closure_from_coefficients(1.0, -1.0); }, K::OutOfRange,
               {"B = -1", ">= 0 (1/m)"});
}

TEST(ClosureErrors, OverflowIsReportedNotReturned) {
  expect_error([] { pb::ergun(0.4, 1e-200); }, pb::ErrorKind::NumericalFailure, {"ergun"});
  expect_error([] { pb::closure_from_coefficients(1e-310, 0.0); },
               pb::ErrorKind::NumericalFailure, {"overflows"});
  const auto c = pb::closure_from_coefficients(1e300, 1e300);
  expect_error([&] { pb::pressure_gradient(c, 1e10, 1e10, 1e10); },
               pb::ErrorKind::NumericalFailure, {"overflows"});
}

}  // namespace
