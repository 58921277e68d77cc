// A bed: spheres (centre, radius) in a container (docs/method.md#containers). The container is an
// axis-aligned box [0, lx] x [0, ly] x [0, lz] with rigid walls, or periodic in x and/or y.
// Coordinates are stored as separate arrays (structure of arrays) because the DEM force loop
// streams through them.
#pragma once

#include <cstdint>
#include <vector>

namespace pb {

struct Container {
  double lx = 0, ly = 0, lz = 0;  // box size [m]
  bool periodic_x = false, periodic_y = false;
  double volume() const { return lx * ly * lz; }
};

struct Bed {
  Container box;
  std::vector<double> x, y, z, r;  // centres and radii [m]
  std::size_t size() const { return r.size(); }
};

// Throws pb::Error unless the box is finite and positive and every sphere is finite with r > 0.
// `require_inside` also demands every centre inside the box.
void validate_bed(const Bed& bed, bool require_inside);

}  // namespace pb
