#include "ptm/ptm_bed.h"

#include <algorithm>
#include <limits>
#include <string>

#include "util/check.h"
#include "util/error.h"

namespace pb::ptm {
namespace {

// Bed axis that becomes PTM x, y, z; a cyclic permutation, so the frame stays right-handed.
constexpr int kFrame[3][3] = {{1, 2, 0}, {2, 0, 1}, {0, 1, 2}};

std::vector<Point> permuted_centres(const Bed& bed, int axis) {
  const std::vector<double>* coordinate[3] = {&bed.x, &bed.y, &bed.z};
  std::vector<Point> points(bed.size());
  for (std::size_t i = 0; i < bed.size(); ++i)
    for (int k = 0; k < 3; ++k) points[i][static_cast<std::size_t>(k)] = (*coordinate[kFrame[axis][k]])[i];
  return points;
}

const Bed& checked(const Bed& bed) {
  validate_bed(bed, false);
  if (bed.size() < 4)
    throw Error(ErrorKind::InvalidArgument,
                "bed has " + std::to_string(bed.size()) +
                    " spheres; the Path Tracking Method needs at least 4 (one tetrahedral structure)");
  if (bed.size() > std::numeric_limits<std::uint32_t>::max() / 2)
    throw Error(ErrorKind::ResourceLimit, "bed has " + std::to_string(bed.size()) +
                                              " spheres; the Path Tracking Method handles at most 2^31");
  return bed;
}

}  // namespace

PtmBed::PtmBed(const Bed& bed, int axis_) : axis(axis_), tree(permuted_centres(checked(bed), axis_), bed.r) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  z_bottom = x_min = y_min = inf;
  z_top = x_max = y_max = -inf;
  d_max = 0;
  double r_sum = 0;
  for (std::uint32_t i = 0; i < tree.size(); ++i) {
    const Point& c = tree.centre(i);
    const double r = tree.radius(i);
    x_min = std::min(x_min, c[0] - r), x_max = std::max(x_max, c[0] + r);
    y_min = std::min(y_min, c[1] - r), y_max = std::max(y_max, c[1] + r);
    z_bottom = std::min(z_bottom, c[2] - r), z_top = std::max(z_top, c[2] + r);
    d_max = std::max(d_max, 2 * r);
    r_sum += r;
  }
  r_mean = r_sum / static_cast<double>(tree.size());
  reject_duplicates(bed);
}

Point bed_frame_point(const Point& p, int axis) {
  Point out{};
  for (int k = 0; k < 3; ++k) out[static_cast<std::size_t>(kFrame[axis][k])] = p[static_cast<std::size_t>(k)];
  return out;
}

void PtmBed::reject_duplicates(const Bed& bed) const {
  // Each sphere's nearest other centre; closer than 1e-9 of the smaller radius counts as the same.
  for (std::uint32_t i = 0; i < tree.size(); ++i) {
    std::uint32_t j = 0;
    const auto other = [i](std::uint32_t k) { return k != i; };
    if (tree.best(tree.centre(i), Score::CentreDistance, 1, other, &j) == 0) continue;
    const Point& a = tree.centre(i);
    const Point& b = tree.centre(j);
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    const double distance = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (distance <= 1e-9 * std::min(bed.r[i], bed.r[j]))
      throw Error(ErrorKind::InvalidArgument,
                  "bed: spheres " + std::to_string(std::min(i, j)) + " and " + std::to_string(std::max(i, j)) +
                      " have the same centre (" + format_number(distance) +
                      " m apart); remove the duplicate - the Path Tracking Method needs distinct centres");
  }
}

}  // namespace pb::ptm
