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

}  // namespace

Vec2 point_at(const RoadPath& path, double s) {
  assert(path.points.size() >= 2 && path.points.size() == path.arclength.size());
  const std::size_t i = segment_of(path, s);
  const double l = path.arclength[i + 1] - path.arclength[i];
  const double f = (s - path.arclength[i]) / l;
  return path.points[i] + f * (path.points[i + 1] - path.points[i]);
}

RoadPose pose_on_path(const RoadPath& path, double front, double length) {
  const Vec2 f = point_at(path, front);
  const Vec2 r = point_at(path, front - length);
  Vec2 axis = f - r;
  double n = axis.norm();
  if (!(n > 1e-9)) {  // a path folded back onto itself: the tangent at the front
    const std::size_t i = segment_of(path, front);
    axis = path.points[i + 1] - path.points[i];
    n = axis.norm();
  }
  const Vec2 u = axis / n;
  return {f - 0.5 * length * u, u};
}

}  // namespace fraccol::risk
