#include "ptm/path_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pb::ptm {

PathTracker::PathTracker(const PtmBed& bed, const PtmOptions& options) : bed_(bed), options_(options) {}

Score PathTracker::score() const {
  return options_.particle_choice == ParticleChoice::SurfaceDistance ? Score::SurfaceDistance
                                                                      : Score::CentreDistance;
}

bool PathTracker::start_triangle(double x, double y, Triangle& out) const {
  const SphereKdTree& tree = bed_.tree;
  const Point isp{x, y, bed_.z_bottom};
  const auto any = [](std::uint32_t) { return true; };
  std::uint32_t nearest[SphereKdTree::kMaxResults];
  int found = tree.best(isp, score(), 3, any, nearest);
  if (found < 3) return false;
  const auto quality = [&](std::uint32_t third) {
    return triangle_frame(tree.centre(nearest[0]), tree.centre(nearest[1]), tree.centre(third)).quality;
  };
  std::uint32_t third = nearest[2];
  if (degenerate(quality(third))) {
    found = tree.best(isp, score(), std::min(options_.start_candidates, SphereKdTree::kMaxResults), any, nearest);
    int k = 3;
    while (k < found && degenerate(quality(nearest[k]))) ++k;
    if (k >= found) return false;
    third = nearest[k];
  }
  out = {nearest[0], nearest[1], third};
  std::sort(out.begin(), out.end());
  return true;
}

Point PathTracker::ideal_location(const Triangle& t, const TriangleFrame& frame) const {
  if (options_.ideal_location == IdealLocation::TetrahedronApex) return tetrahedron_apex(frame);
  const SphereKdTree& tree = bed_.tree;
  return touching_sphere_centre(tree.centre(t[0]), tree.radius(t[0]), tree.centre(t[1]), tree.radius(t[1]),
                                tree.centre(t[2]), tree.radius(t[2]), bed_.r_mean, frame);
}

PathResult PathTracker::trace(const Triangle& start, bool keep_polyline) const {
  const SphereKdTree& tree = bed_.tree;
  const double z_top = bed_.z_top;
  const double close_below = options_.close_distance * bed_.d_max;
  const double longest_step = options_.step_guard * bed_.d_max;
  const double end_reach = options_.end_reach * bed_.r_mean;

  PathResult path;
  Triangle t = start;
  TriangleFrame frame = triangle_frame(tree.centre(t[0]), tree.centre(t[1]), tree.centre(t[2]));
  const Point first_gc = frame.gc;
  double length = 0, core_length = 0;
  // Length of a straight piece rising from z0 to z1 that lies in the core of the bed.
  const double core_low = bed_.z_bottom + options_.core_fraction * bed_.depth();
  const double core_high = z_top - options_.core_fraction * bed_.depth();
  const auto add = [&](double piece, double z0, double z1) {
    length += piece;
    const double inside = std::min(z1, core_high) - std::max(z0, core_low);
    if (inside > 0 && z1 > z0) core_length += piece * (inside / (z1 - z0));
  };
  if (options_.vertical_start) {
    path.start = {first_gc[0], first_gc[1], bed_.z_bottom};
    path.depth = bed_.depth();
    add(first_gc[2] - bed_.z_bottom, bed_.z_bottom, first_gc[2]);
  } else {
    path.start = first_gc;
    path.depth = z_top - first_gc[2];
  }
  if (keep_polyline) {
    path.polyline.push_back(path.start);
    if (options_.vertical_start) path.polyline.push_back(first_gc);
  }

  const auto finish = [&](PathStatus status, const Point& end) {
    path.status = status;
    path.end = end;
    path.length = length;
    path.tau = status == PathStatus::Ok ? length / path.depth : std::numeric_limits<double>::quiet_NaN();
    path.tau_core = status == PathStatus::Ok && core_high > core_low ? core_length / (core_high - core_low)
                                                                      : std::numeric_limits<double>::quiet_NaN();
    if (keep_polyline && status == PathStatus::Ok) path.polyline.push_back(end);
    return path;
  };
  const auto close_vertically = [&]() {
    add(z_top - frame.gc[2], frame.gc[2], z_top);
    return finish(PathStatus::Ok, Point{frame.gc[0], frame.gc[1], z_top});
  };

  if (degenerate(frame.quality)) return finish(PathStatus::Degenerate, frame.gc);
  // z(GC) rises strictly with every step (the new particle is above all three vertices and the
  // lowest is dropped), so a path visits each particle at most once: n steps bound the loop.
  for (std::size_t guard = 0; guard <= tree.size(); ++guard) {
    const Point il = ideal_location(t, frame);
    const Point gc = frame.gc;
    if (options_.end_rule == EndRule::IdealAboveTop && il[2] + end_reach >= z_top) return close_vertically();
    const Point normal = frame.normal;
    const double top = frame.top;
    const auto candidate = [&](std::uint32_t i) {
      if (i == t[0] || i == t[1] || i == t[2]) return false;
      const Point& c = tree.centre(i);
      return c[2] > top && dot(c - gc, normal) > 0;
    };
    // Any candidate farther than `reach` from IL would give a step longer than the guard: with
    // c the new and v the dropped centre, 3 |step| = |c - v| >= |c - IL| - |IL - GC| - |v - GC|.
    // Searching within it is exact and spares the many fruitless searches of the top layer.
    double spread = 0;
    for (std::uint32_t v : t) spread = std::max(spread, norm(tree.centre(v) - gc));
    const double reach = 3 * longest_step + spread + norm(il - gc);
    const bool near_top = z_top - gc[2] <= close_below;
    std::uint32_t next = 0;
    bool found = tree.best(il, score(), 1, candidate, &next, reach) == 1;
    // By surface distance a centre beyond reach scores >= reach - r_max, so a closer find is the
    // best overall only below that; otherwise (rare) search the whole tree.
    const bool certain = found && (score() == Score::CentreDistance ||
                                   norm(tree.centre(next) - il) - tree.radius(next) < reach - tree.max_radius());
    if (!found && near_top) return close_vertically();  // none, or only overlong steps: close
    if (!certain) found = tree.best(il, score(), 1, candidate, &next) == 1;
    if (!found) {
      if (near_top) return close_vertically();
      return finish(PathStatus::NoCandidate, gc);
    }
    // Drop the lowest vertex (the new face's centroid is then highest); on equal heights the one
    // farthest from the new particle (the more compact new triangle), then the lower index.
    const Point& added = tree.centre(next);
    int drop = 0;
    for (int k = 1; k < 3; ++k) {
      const Point& ck = tree.centre(t[static_cast<std::size_t>(k)]);
      const Point& cd = tree.centre(t[static_cast<std::size_t>(drop)]);
      if (ck[2] < cd[2]) {
        drop = k;
      } else if (ck[2] == cd[2]) {
        const double dk = dot(ck - added, ck - added), dd = dot(cd - added, cd - added);
        if (dk > dd) drop = k;  // index order already favours the lower index on a full tie
      }
    }
    Triangle moved = t;
    moved[static_cast<std::size_t>(drop)] = next;
    std::sort(moved.begin(), moved.end());
    const TriangleFrame moved_frame =
        triangle_frame(tree.centre(moved[0]), tree.centre(moved[1]), tree.centre(moved[2]));
    const Point step = moved_frame.gc - gc;
    const double step_length = norm(step);
    if (step_length > longest_step) {
      if (near_top) return close_vertically();
      return finish(PathStatus::StepGuard, gc);
    }
    ++path.steps;
    if (moved_frame.gc[2] >= z_top) {  // only the part below the top plane counts
      const double part = (z_top - gc[2]) / (moved_frame.gc[2] - gc[2]);
      add(part * step_length, gc[2], z_top);
      return finish(PathStatus::Ok, gc + part * step);
    }
    add(step_length, gc[2], moved_frame.gc[2]);
    t = moved;
    frame = moved_frame;
    if (keep_polyline) path.polyline.push_back(frame.gc);
    if (degenerate(frame.quality)) return finish(PathStatus::Degenerate, frame.gc);
  }
  return finish(PathStatus::StepGuard, frame.gc);  // unreachable: see the loop bound
}

}  // namespace pb::ptm
