#include "ptm/triangle_geometry.h"

#include <algorithm>

namespace pb::ptm {

TriangleFrame triangle_frame(const Point& a, const Point& b, const Point& c) {
  TriangleFrame t;
  t.gc = (1.0 / 3.0) * (a + b + c);
  const Point ab = b - a, ac = c - a, bc = c - b;
  const Point n = cross(ab, ac);
  const double twice_area = norm(n);
  const double squares = dot(ab, ab) + dot(ac, ac) + dot(bc, bc);
  t.mean_edge = (norm(ab) + norm(ac) + norm(bc)) / 3.0;
  t.quality = squares > 0 ? 2.0 * std::sqrt(3.0) * twice_area / squares : 0.0;
  t.normal = twice_area > 0 ? (1.0 / twice_area) * n : Point{0, 0, 1};
  if (t.normal[2] < 0) t.normal = -1.0 * t.normal;
  t.top = std::max({a[2], b[2], c[2]});
  return t;
}

Point tetrahedron_apex(const TriangleFrame& t) {
  return t.gc + (std::sqrt(2.0 / 3.0) * t.mean_edge) * t.normal;
}

Point touching_sphere_centre(const Point& a, double ra, const Point& b, double rb, const Point& c, double rc,
                             double radius, const TriangleFrame& t) {
  // Trilateration in the triangle's own frame: a at the origin, e_x towards b, e_y in-plane.
  const Point ab = b - a, ac = c - a;
  const double d = norm(ab);
  const Point ex = (1.0 / d) * ab;
  const double i = dot(ex, ac);
  Point ey = ac - i * ex;
  const double j = norm(ey);
  ey = (1.0 / j) * ey;
  const double s1 = (ra + radius) * (ra + radius), s2 = (rb + radius) * (rb + radius),
               s3 = (rc + radius) * (rc + radius);
  const double x = (s1 - s2 + d * d) / (2 * d);
  const double y = (s1 - s3 + i * i + j * j) / (2 * j) - (i / j) * x;
  const double h2 = s1 - x * x - y * y;
  const double h = h2 > 0 ? std::sqrt(h2) : 0.0;
  return a + x * ex + y * ey + h * t.normal;
}

}  // namespace pb::ptm
