#include "fraccol/risk/road_path.h"

#include <cassert>
#include <cstddef>

#include "fraccol/risk/interval_search.h"

namespace fraccol::risk {
namespace {

// Index i of the segment [i, i + 1] that holds arclength s (the first or last one outside).
std::size_t segment_of(const RoadPath& path, double s) {
  return interval_index(path.arclength, s, [](double a) { return a; });
}

// segment_of(path, s) for an s at or beyond the arclength at which `from` was found: the
// first segment from there whose end lies beyond s, or the last one (interval_index's value:
// the last point at or before s, clamped to the segments).
std::size_t segment_from(const RoadPath& path, double s, std::size_t from) {
  return interval_index_from(path.arclength, s, from, [](double a) { return a; });
}

// The point at arclength s on segment i (or on its extension).
Vec2 point_on(const RoadPath& path, std::size_t i, double s) {
  const double l = path.arclength[i + 1] - path.arclength[i];
  const double f = (s - path.arclength[i]) / l;
  return path.points[i] + f * (path.points[i + 1] - path.points[i]);
}

// The footprint from its front point f (on segment `front_segment`) and its rear point r.
RoadPose pose_between(const RoadPath& path, const Vec2& f, const Vec2& r,
                      std::size_t front_segment, double length) {
  Vec2 axis = f - r;
  double n = axis.norm();
  if (!(n > 1e-9)) {  // a path folded back onto itself: the tangent at the front
    axis = path.points[front_segment + 1] - path.points[front_segment];
    n = axis.norm();
  }
  const Vec2 u = axis / n;
  return {f - 0.5 * length * u, u};
}

}  // namespace

Vec2 point_at(const RoadPath& path, double s) {
  assert(path.points.size() >= 2 && path.points.size() == path.arclength.size());
  return point_on(path, segment_of(path, s), s);
}

RoadPose pose_on_path(const RoadPath& path, double front, double length) {
  const std::size_t i = segment_of(path, front);
  const double rear = front - length;
  return pose_between(path, point_on(path, i, front),
                      point_on(path, segment_of(path, rear), rear), i, length);
}

RoadPose PathWalker::pose(double front) {
  assert(path_.points.size() >= 2 && path_.points.size() == path_.arclength.size());
  const double rear = front - length_;
  front_segment_ = segment_from(path_, front, front_segment_);
  rear_segment_ = segment_from(path_, rear, rear_segment_);
  return pose_between(path_, point_on(path_, front_segment_, front),
                      point_on(path_, rear_segment_, rear), front_segment_, length_);
}

}  // namespace fraccol::risk
