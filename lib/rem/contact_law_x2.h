// The contact law of contact_law.h for two contacts at once, in the two lanes of an SSE2 register
// (every x86-64 processor has them). A contact is a long chain of dependent operations (sqrt,
// divisions, ...); two chains side by side in one register halve the instructions per contact.
// Every operation is the scalar law's own, in the same order, on IEEE doubles (no fused
// multiply-add), so each lane's result is the scalar law's bit for bit - tested against it
// (tests/unit/test_rem_contact_law.cpp). Elsewhere, contact_pair() falls back to the scalar law.
#pragma once

#include "rem/contact_law.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pb::rem {

#if defined(__SSE2__)
namespace lanes {

struct D2 {
  __m128d v;
};
PB_REM_INLINE D2 pack(double lane0, double lane1) { return {_mm_set_pd(lane1, lane0)}; }
PB_REM_INLINE D2 splat(double x) { return {_mm_set1_pd(x)}; }
PB_REM_INLINE D2 operator+(D2 a, D2 b) { return {_mm_add_pd(a.v, b.v)}; }
PB_REM_INLINE D2 operator-(D2 a, D2 b) { return {_mm_sub_pd(a.v, b.v)}; }
PB_REM_INLINE D2 operator*(D2 a, D2 b) { return {_mm_mul_pd(a.v, b.v)}; }
PB_REM_INLINE D2 operator/(D2 a, D2 b) { return {_mm_div_pd(a.v, b.v)}; }
PB_REM_INLINE D2 operator-(D2 a) { return {_mm_xor_pd(a.v, _mm_set1_pd(-0.0))}; }  // exact, as -x
PB_REM_INLINE D2 sqrt(D2 a) { return {_mm_sqrt_pd(a.v)}; }
// std::max(0.0, x): x where 0 < x, else 0 (also for NaN and -0), as maxpd(x, 0) gives.
PB_REM_INLINE D2 max_zero(D2 x) { return {_mm_max_pd(x.v, _mm_setzero_pd())}; }
PB_REM_INLINE D2 greater(D2 a, D2 b) { return {_mm_cmpgt_pd(a.v, b.v)}; }  // all-ones where a > b
PB_REM_INLINE D2 both(D2 m, D2 n) { return {_mm_and_pd(m.v, n.v)}; }
PB_REM_INLINE D2 select(D2 mask, D2 a, D2 b) {
  return {_mm_or_pd(_mm_and_pd(mask.v, a.v), _mm_andnot_pd(mask.v, b.v))};
}
PB_REM_INLINE double lane0(D2 a) { return _mm_cvtsd_f64(a.v); }
PB_REM_INLINE double lane1(D2 a) { return _mm_cvtsd_f64(_mm_unpackhi_pd(a.v, a.v)); }

}  // namespace lanes
#endif

// Two different contacts (A0, B0) and (A1, B1), both touching (the caller has checked that the
// centres are closer than the sum of the radii, and not equal); as contact_force() for each.
PB_REM_INLINE void contact_pair(const Sphere& A0, const Sphere& B0, Spring& spring0, const Sphere& A1,
                                const Sphere& B1, Spring& spring1, const ContactLaw& law,
                                const SphereScale& size, ContactForce& out0, ContactForce& out1) {
#if defined(__SSE2__)
  using namespace lanes;
  const D2 dx = pack(A0.x, A1.x) - pack(B0.x, B1.x);
  const D2 dy = pack(A0.y, A1.y) - pack(B0.y, B1.y);
  const D2 dz = pack(A0.z, A1.z) - pack(B0.z, B1.z);
  const D2 dist2 = dx * dx + dy * dy + dz * dz;
  const D2 scale = splat(size.scale), volume_factor = splat(size.volume_factor);
  const D2 ra = scale * pack(A0.base, A1.base), rb = scale * pack(B0.base, B1.base);
  const D2 reach = ra + rb;
  const D2 dist = sqrt(dist2);
  const D2 inv = splat(1.0) / dist;
  const D2 nx = dx * inv, ny = dy * inv, nz = dz * inv;
  const D2 delta = reach - dist;
  const D2 ma = volume_factor * ra * ra * ra, mb = volume_factor * rb * rb * rb;
  const D2 m_eff = ma * mb / (ma + mb);
  const D2 kn = m_eff * splat(law.omega2), cn = m_eff * splat(law.damping_factor);
  const D2 awx = pack(A0.wx, A1.wx), awy = pack(A0.wy, A1.wy), awz = pack(A0.wz, A1.wz);
  const D2 bwx = pack(B0.wx, B1.wx), bwy = pack(B0.wy, B1.wy), bwz = pack(B0.wz, B1.wz);
  const D2 cxw = -(ra * (awy * nz - awz * ny) + rb * (bwy * nz - bwz * ny));
  const D2 cyw = -(ra * (awz * nx - awx * nz) + rb * (bwz * nx - bwx * nz));
  const D2 czw = -(ra * (awx * ny - awy * nx) + rb * (bwx * ny - bwy * nx));
  const D2 vrx = pack(A0.vx, A1.vx) - pack(B0.vx, B1.vx) + cxw;
  const D2 vry = pack(A0.vy, A1.vy) - pack(B0.vy, B1.vy) + cyw;
  const D2 vrz = pack(A0.vz, A1.vz) - pack(B0.vz, B1.vz) + czw;
  const D2 vn = vrx * nx + vry * ny + vrz * nz;
  const D2 fn = max_zero(kn * delta - cn * vn);
  D2 sx = pack(spring0.x, spring1.x), sy = pack(spring0.y, spring1.y), sz = pack(spring0.z, spring1.z);
  const D2 sn = sx * nx + sy * ny + sz * nz;
  const D2 dt = splat(law.dt);
  sx = sx + ((vrx - vn * nx) * dt - sn * nx);
  sy = sy + ((vry - vn * ny) * dt - sn * ny);
  sz = sz + ((vrz - vn * nz) * dt - sn * nz);
  const D2 kt = splat(law.kt_ratio) * kn;
  D2 ftx = -kt * sx, fty = -kt * sy, ftz = -kt * sz;
  const D2 ft2 = ftx * ftx + fty * fty + ftz * ftz;
  const D2 limit = splat(law.mu) * fn;
  // Sliding lanes are capped; the other lanes' quotient (perhaps 0/0) is computed and discarded.
  const D2 sliding = greater(ft2, limit * limit);
  const D2 f = limit / sqrt(ft2);
  ftx = select(sliding, ftx * f, ftx);
  fty = select(sliding, fty * f, fty);
  ftz = select(sliding, ftz * f, ftz);
  const D2 reset = both(sliding, greater(kt, splat(0.0)));
  sx = select(reset, -ftx / kt, sx);
  sy = select(reset, -fty / kt, sy);
  sz = select(reset, -ftz / kt, sz);
  const D2 fx = fn * nx + ftx, fy = fn * ny + fty, fz = fn * nz + ftz;
  const D2 mx = ny * ftz - nz * fty, my = nz * ftx - nx * ftz, mz = nx * fty - ny * ftx;
  spring0 = Spring{lane0(sx), lane0(sy), lane0(sz)};
  out0 = ContactForce{lane0(fx), lane0(fy), lane0(fz), lane0(mx), lane0(my), lane0(mz), lane0(delta)};
  spring1 = Spring{lane1(sx), lane1(sy), lane1(sz)};
  out1 = ContactForce{lane1(fx), lane1(fy), lane1(fz), lane1(mx), lane1(my), lane1(mz), lane1(delta)};
#else
  contact_force(A0, B0, spring0, law, size, out0);
  contact_force(A1, B1, spring1, law, size, out1);
#endif
}

}  // namespace pb::rem
