// The contact law of contact_law.h on PB_LANES_WIDTH contacts at once (see contact_law_lanes.h,
// which includes this once per lane type). Keep it operation for operation the scalar law.
PB_LANES_ATTRIBUTES void PB_LANES_FUNCTION(const Sphere* const* A, const Sphere* const* B, Spring* const* spring,
                                           const ContactLaw& law, const SphereScale& size, ContactForce* out) {
  using namespace lanes;
  using V = PB_LANES_TYPE;
  const V k{};  // names the lane type for splat and gather
  const V dx = gather(k, A, &Sphere::x) - gather(k, B, &Sphere::x);
  const V dy = gather(k, A, &Sphere::y) - gather(k, B, &Sphere::y);
  const V dz = gather(k, A, &Sphere::z) - gather(k, B, &Sphere::z);
  const V dist2 = dx * dx + dy * dy + dz * dz;
  const V scale = splat(k, size.scale), volume_factor = splat(k, size.volume_factor);
  const V ra = scale * gather(k, A, &Sphere::base), rb = scale * gather(k, B, &Sphere::base);
  const V reach = ra + rb;
  const V dist = sqrt(dist2);
  const V inv = splat(k, 1.0) / dist;
  const V nx = dx * inv, ny = dy * inv, nz = dz * inv;
  const V delta = reach - dist;
  const V ma = volume_factor * ra * ra * ra, mb = volume_factor * rb * rb * rb;
  const V m_eff = ma * mb / (ma + mb);
  const V kn = m_eff * splat(k, law.omega2), cn = m_eff * splat(k, law.damping_factor);
  const V awx = gather(k, A, &Sphere::wx), awy = gather(k, A, &Sphere::wy), awz = gather(k, A, &Sphere::wz);
  const V bwx = gather(k, B, &Sphere::wx), bwy = gather(k, B, &Sphere::wy), bwz = gather(k, B, &Sphere::wz);
  const V cxw = -(ra * (awy * nz - awz * ny) + rb * (bwy * nz - bwz * ny));
  const V cyw = -(ra * (awz * nx - awx * nz) + rb * (bwz * nx - bwx * nz));
  const V czw = -(ra * (awx * ny - awy * nx) + rb * (bwx * ny - bwy * nx));
  const V vrx = gather(k, A, &Sphere::vx) - gather(k, B, &Sphere::vx) + cxw;
  const V vry = gather(k, A, &Sphere::vy) - gather(k, B, &Sphere::vy) + cyw;
  const V vrz = gather(k, A, &Sphere::vz) - gather(k, B, &Sphere::vz) + czw;
  const V vn = vrx * nx + vry * ny + vrz * nz;
  const V fn = max_zero(kn * delta - cn * vn);
  V sx = gather(k, spring, &Spring::x), sy = gather(k, spring, &Spring::y), sz = gather(k, spring, &Spring::z);
  const V sn = sx * nx + sy * ny + sz * nz;
  const V dt = splat(k, law.dt);
  sx = sx + ((vrx - vn * nx) * dt - sn * nx);
  sy = sy + ((vry - vn * ny) * dt - sn * ny);
  sz = sz + ((vrz - vn * nz) * dt - sn * nz);
  const V kt = splat(k, law.kt_ratio) * kn;
  V ftx = -kt * sx, fty = -kt * sy, ftz = -kt * sz;
  const V ft2 = ftx * ftx + fty * fty + ftz * ftz;
  const V limit = splat(k, law.mu) * fn;
  // Sliding lanes are capped; the other lanes' quotient (perhaps 0/0) is computed and discarded.
  const V sliding = greater(ft2, limit * limit);
  const V f = limit / sqrt(ft2);
  ftx = select(sliding, ftx * f, ftx);
  fty = select(sliding, fty * f, fty);
  ftz = select(sliding, ftz * f, ftz);
  const V reset = both(sliding, greater(kt, splat(k, 0.0)));
  sx = select(reset, -ftx / kt, sx);
  sy = select(reset, -fty / kt, sy);
  sz = select(reset, -ftz / kt, sz);
  double r[10][PB_LANES_WIDTH];
  scatter(fn * nx + ftx, r[0]);
  scatter(fn * ny + fty, r[1]);
  scatter(fn * nz + ftz, r[2]);
  scatter(ny * ftz - nz * fty, r[3]);
  scatter(nz * ftx - nx * ftz, r[4]);
  scatter(nx * fty - ny * ftx, r[5]);
  scatter(delta, r[6]);
  scatter(sx, r[7]);
  scatter(sy, r[8]);
  scatter(sz, r[9]);
  for (int l = 0; l < PB_LANES_WIDTH; ++l) {
    out[l] = ContactForce{r[0][l], r[1][l], r[2][l], r[3][l], r[4][l], r[5][l], r[6][l]};
    *spring[l] = Spring{r[7][l], r[8][l], r[9][l]};
  }
}

#undef PB_LANES_TYPE
#undef PB_LANES_WIDTH
#undef PB_LANES_FUNCTION
#undef PB_LANES_ATTRIBUTES
