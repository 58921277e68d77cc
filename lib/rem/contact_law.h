// The contact laws of the REM engine (docs/rem.md#the-simulation): what a contact between two
// spheres does to the first of them, and the non-viscous damping of a force component.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>


// The step's inner loop calls the contact law once per listed partner; at -O2 GCC keeps a body this
// size out of line, and the call (with its results through memory) then costs more than the law.
#if defined(__GNUC__)
#define PB_REM_INLINE inline __attribute__((always_inline))
#else
#define PB_REM_INLINE inline
#endif

namespace pb::rem {

// One sphere's state in a single cache-aligned record: the pair loop reads two spheres at a time
// from scattered indices, and one 128-byte record is two cache lines instead of a dozen arrays.
// The radius is not stored: it is scale x base always (growth changes one number per step, not
// every record), and the mass follows from it.
struct alignas(64) Sphere {
  double x, y, z, base;  // centre [m]; requested radius [m]
  double vx, vy, vz, pad0;
  double wx, wy, wz, pad1;
  double bx, by, bz;     // position at the last neighbour build
  double pad2;
};

// Radius and mass of a sphere at the current scale: the same expressions everywhere, so every
// loop sees the same values bit for bit.
struct SphereScale {
  double scale;          // radius / requested radius
  double volume_factor;  // 4/3 pi density
  double radius(const Sphere& s) const { return scale * s.base; }
  double mass(double r) const { return volume_factor * r * r * r; }
};

// Tangential spring displacement [m] of a contact, as one of its spheres sees it.
struct Spring {
  double x = 0, y = 0, z = 0;
};

struct ContactLaw {
  double omega2;          // k_n / m_eff = (pi^2 + ln^2 e) / t_c^2
  double damping_factor;  // c_n / m_eff = -2 ln(e) / t_c
  double dt;              // time step [s]
  double mu;              // Coulomb friction coefficient
  double kt_ratio;        // k_t / k_n
};

// What a contact does to sphere A: force, n x F_t (the torque on A is -r_A times it) and overlap.
struct ContactForce {
  double fx, fy, fz;
  double mx, my, mz;
  double overlap;
};

// Linear spring-dashpot normal force without tension, tangential spring capped by Coulomb
// friction. `spring` is the contact's spring as A sees it; it is updated, or released (zeroed)
// when the spheres are apart, in which case the function returns false and `out` is untouched.
PB_REM_INLINE bool contact_force(const Sphere& A, const Sphere& B, Spring& spring, const ContactLaw& law,
                                 const SphereScale& size, ContactForce& out) {
  const double dx = A.x - B.x, dy = A.y - B.y, dz = A.z - B.z;
  const double dist2 = dx * dx + dy * dy + dz * dz;
  const double ra = size.radius(A), rb = size.radius(B);
  const double reach = ra + rb;
  if (dist2 >= reach * reach || dist2 == 0) {
    spring = Spring{};
    return false;
  }
  const double dist = std::sqrt(dist2);
  const double inv = 1.0 / dist;
  const double nx = dx * inv, ny = dy * inv, nz = dz * inv;  // from B to A
  const double delta = reach - dist;
  const double ma = size.mass(ra), mb = size.mass(rb);
  const double m_eff = ma * mb / (ma + mb);
  const double kn = m_eff * law.omega2, cn = m_eff * law.damping_factor;
  // Relative velocity of A's contact point against B's: v_A - v_B - r_A w_A x n - r_B w_B x n.
  const double cxw = -(ra * (A.wy * nz - A.wz * ny) + rb * (B.wy * nz - B.wz * ny));
  const double cyw = -(ra * (A.wz * nx - A.wx * nz) + rb * (B.wz * nx - B.wx * nz));
  const double czw = -(ra * (A.wx * ny - A.wy * nx) + rb * (B.wx * ny - B.wy * nx));
  const double vrx = A.vx - B.vx + cxw, vry = A.vy - B.vy + cyw, vrz = A.vz - B.vz + czw;
  const double vn = vrx * nx + vry * ny + vrz * nz;
  const double fn = std::max(0.0, kn * delta - cn * vn);  // no tension
  // Tangential spring: keep it in the tangent plane, add this step's slip, cap by Coulomb.
  double sx = spring.x, sy = spring.y, sz = spring.z;
  const double sn = sx * nx + sy * ny + sz * nz;
  sx += (vrx - vn * nx) * law.dt - sn * nx;
  sy += (vry - vn * ny) * law.dt - sn * ny;
  sz += (vrz - vn * nz) * law.dt - sn * nz;
  const double kt = law.kt_ratio * kn;
  double ftx = -kt * sx, fty = -kt * sy, ftz = -kt * sz;
  const double ft2 = ftx * ftx + fty * fty + ftz * ftz;
  const double limit = law.mu * fn;
  if (ft2 > limit * limit) {
    const double f = limit / std::sqrt(ft2);
    ftx *= f; fty *= f; ftz *= f;
    if (kt > 0) { sx = -ftx / kt; sy = -fty / kt; sz = -ftz / kt; }
  }
  spring.x = sx; spring.y = sy; spring.z = sz;
  out.fx = fn * nx + ftx; out.fy = fn * ny + fty; out.fz = fn * nz + ftz;
  out.mx = ny * ftz - nz * fty; out.my = nz * ftx - nx * ftz; out.mz = nx * fty - ny * ftx;
  out.overlap = delta;
  return true;
}

// Zeroes the spring of a pair that does not touch, without a branch (bit masks keep +0, never -0).
PB_REM_INLINE void release_unless(bool touch, Spring& spring) {
  const std::uint64_t keep = ~static_cast<std::uint64_t>(0) * static_cast<std::uint64_t>(touch);
  double* v[3] = {&spring.x, &spring.y, &spring.z};
  for (double* x : v) {
    std::uint64_t bits;
    std::memcpy(&bits, x, sizeof bits);
    bits &= keep;
    std::memcpy(x, &bits, sizeof bits);
  }
}

// Non-viscous (Cundall) damping: the component loses lambda |f| against the motion.
// Written without branches: the sign of f v is a coin toss in a packing, and six mispredicted
// branches per sphere and step cost more than the arithmetic.
PB_REM_INLINE double damped(double f, double v, double lambda) {
  const double fv = f * v;
  const double sign = static_cast<double>(fv > 0) - static_cast<double>(fv < 0);
  return f * (1.0 - lambda * sign);
}

}  // namespace pb::rem
