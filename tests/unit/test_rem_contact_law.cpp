// The REM engine evaluates touching pairs four or two at a time (lib/rem/contact_law_lanes.h); each
// lane must give what the one-pair contact law gives, bit for bit, or beds would depend on how
// pairs fall into lanes and on the processor. Random touching pairs, sticking and sliding, with
// spinning spheres.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "rem/contact_law.h"
#include "rem/contact_law_lanes.h"

namespace {

using namespace pb::rem;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same(const ContactForce& a, const ContactForce& b, const Spring& sa, const Spring& sb) {
  const double va[] = {a.fx, a.fy, a.fz, a.mx, a.my, a.mz, a.overlap, sa.x, sa.y, sa.z};
  const double vb[] = {b.fx, b.fy, b.fz, b.mx, b.my, b.mz, b.overlap, sb.x, sb.y, sb.z};
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(same_bits(va[k], vb[k])) << "component " << k << ": " << va[k] << " vs " << vb[k];
}

Sphere random_sphere(std::mt19937_64& rng, double base) {
  std::uniform_real_distribution<double> u(-1, 1);
  Sphere s{};
  s.base = base;
  s.vx = 0.01 * u(rng); s.vy = 0.01 * u(rng); s.vz = 0.01 * u(rng);
  s.wx = 5 * u(rng); s.wy = 5 * u(rng); s.wz = 5 * u(rng);
  return s;
}

#if PB_REM_HAVE_LANES
__attribute__((target("avx"))) void lanes4(const Sphere* const* a, const Sphere* const* b, Spring* const* s,
                                            const ContactLaw& law, const SphereScale& size, ContactForce* out) {
  contact_lanes4(a, b, s, law, size, out);
}

// W random touching contacts per trial, through `lanes` and through the scalar law.
template <int W, class Lanes>
void check_lanes(Lanes&& lanes) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1), unit(0, 1);
  const SphereScale size{1.3, 4.0 / 3.0 * 3.14159265358979323846 * 2500};
  int sliding = 0, sticking = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const ContactLaw law{1e7 * (1 + unit(rng)), 1e3 * unit(rng), 8e-5, trial % 3 == 0 ? 0.0 : 0.5 * unit(rng),
                         trial % 7 == 0 ? 0.0 : 2.0 / 7.0};
    Sphere a[W], b[W];
    Spring spring[W], one[W], many[W];
    for (int l = 0; l < W; ++l) {
      a[l] = random_sphere(rng, 1e-3 * (1 + unit(rng)));
      b[l] = random_sphere(rng, 1e-3 * (1 + unit(rng)));
      // b touches a: centre distance below the radius sum, in a random direction.
      double nx = u(rng), ny = u(rng), nz = u(rng);
      const double norm = std::sqrt(nx * nx + ny * ny + nz * nz);
      const double d = (size.radius(a[l]) + size.radius(b[l])) * (1 - 0.01 * unit(rng));
      b[l].x = a[l].x + d * nx / norm; b[l].y = a[l].y + d * ny / norm; b[l].z = a[l].z + d * nz / norm;
      const double s = ((trial + l) % 2 ? 1e-4 : 1e-7) * unit(rng);  // large springs slide
      spring[l] = one[l] = many[l] = Spring{s * u(rng), s * u(rng), s * u(rng)};
    }
    ContactForce f_one[W]{}, f_many[W]{};
    const Sphere *pa[W], *pb[W];
    Spring* ps[W];
    for (int l = 0; l < W; ++l) {
      contact_force(a[l], b[l], one[l], law, size, f_one[l]);
      pa[l] = &a[l];
      pb[l] = &b[l];
      ps[l] = &many[l];
    }
    lanes(pa, pb, ps, law, size, f_many);
    for (int l = 0; l < W; ++l) {
      expect_same(f_one[l], f_many[l], one[l], many[l]);
      // A capped (sliding) contact comes back with a shorter spring than it went in with.
      const bool capped = law.mu > 0 && law.kt_ratio > 0 && std::abs(one[l].x) < std::abs(spring[l].x);
      (capped ? sliding : sticking)++;
    }
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(sliding, 100);  // both branches of the Coulomb cap were exercised
  EXPECT_GT(sticking, 100);
}

TEST(RemContactLaw, TwoLanesGiveTheOnePairLawBitForBit) {
  check_lanes<2>([](auto... args) { contact_lanes2(args...); });
}

TEST(RemContactLaw, FourLanesGiveTheOnePairLawBitForBit) {
  if (!__builtin_cpu_supports("avx")) GTEST_SKIP() << "the processor has no AVX";
  check_lanes<4>(lanes4);
}
#endif

TEST(RemContactLaw, ApartPairsReleaseTheirSpringToPositiveZero) {
  Spring s{-1e-5, 2e-5, -0.0};
  release_unless(true, s);
  EXPECT_EQ(s.x, -1e-5);
  release_unless(false, s);
  EXPECT_TRUE(same_bits(s.x, 0.0) && same_bits(s.y, 0.0) && same_bits(s.z, 0.0));
}

}  // namespace
