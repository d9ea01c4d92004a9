#include "fraccol/risk/path.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace fraccol::risk {
namespace {

constexpr double kMergeDistance = 1e-6;  // [m]
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Consecutive steps whose directions differ by less than this continue one segment: on a
// straight road the path has one segment, which is what keeps the fast kernel's work
// proportional to the number of bends rather than of samples.
constexpr double kCollinearAngle = 1e-9;  // [rad]

bool collinear(const PathSegment& segment, const Vec2& unit) {
  return std::abs(cross(segment.direction, unit)) < kCollinearAngle &&
         segment.direction.dot(unit) > 0;
}

}  // namespace

Path::Path(const std::vector<Vec2>& points, double fallback_heading) {
  assert(!points.empty() && "a path needs at least one point");
  point_s_.reserve(points.size());
  Vec2 kept = points.front();
  double s = 0;
  for (const Vec2& p : points) {
    const double step = (p - kept).norm();
    if (step >= kMergeDistance) {
      const Vec2 unit = (p - kept) / step;
      if (!segments_.empty() && collinear(segments_.back(), unit)) {
        segments_.back().s1 = s + step;  // a straight run stays one segment
      } else {
        segments_.push_back({kept, unit, s, s + step});
      }
      s += step;
      kept = p;
    }
    point_s_.push_back(s);
  }
  if (segments_.empty()) {
    segments_.push_back({points.front(), direction(fallback_heading), 0, kInfinity});
  }
  segments_.back().s1 = kInfinity;
  frames_.assign(segments_.size(), Frame{kNaN, Vec2(kNaN, kNaN)});
}

double Path::first_heading(std::size_t j) const {
  const Vec2& d = segments_[j].direction;
  return frames_[j].heading = std::atan2(d.y(), d.x());
}

const Vec2& Path::first_axis(std::size_t j) const {
  return frames_[j].axis = direction(heading(j));
}

std::size_t Path::segment_index(double s) const {
  // First segment whose start lies beyond s, minus one; s below the first start maps to 0.
  const auto after = std::upper_bound(segments_.begin() + 1, segments_.end(), s,
                                      [](double v, const PathSegment& seg) { return v < seg.s0; });
  return static_cast<std::size_t>(after - segments_.begin()) - 1;
}

std::size_t Path::search_from(double s, std::size_t near) const {
  // The answer is the last j with j = 0 or s0_j ≤ s, i.e. one before the first j ≥ 1 that
  // starts after s (as in segment_index(s), a NaN never does). Gallop from `near` until
  // [lo, hi) brackets that, then bisect.
  const std::size_t n = segments_.size();
  if (near >= n) return segment_index(s);  // no hint: bisect the whole path
  const auto after = [&](std::size_t j) { return s < segments_[j].s0; };
  std::size_t lo = near, hi = n;
  if (lo > 0 && after(lo)) {
    hi = lo;
    for (std::size_t step = 1;; step *= 2) {
      if (hi <= step) {
        lo = 0;
        break;
      }
      lo = hi - step;
      if (!after(lo)) break;
      hi = lo;
    }
  } else {
    for (std::size_t step = 1; lo + step < n; step *= 2) {
      if (after(lo + step)) {
        hi = lo + step;
        break;
      }
      lo += step;
    }
  }
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    (after(mid) ? hi : lo) = mid;
  }
  return lo;
}

PathPose Path::pose_at(double s) const {
  const std::size_t j = segment_index(s);
  const PathSegment& seg = segments_[j];
  return PathPose{seg.start + (s - seg.s0) * seg.direction, heading(j)};
}

double Path::curvature_at(double s, std::size_t near) const {
  // Midpoint of segment j's logged part (the last segment is logged up to the last point).
  const auto mid = [&](std::size_t j) {
    const PathSegment& seg = segments_[j];
    const double end = j + 1 == segments_.size() ? std::max(seg.s0, point_s_.back()) : seg.s1;
    return 0.5 * (seg.s0 + end);
  };
  const std::size_t j = segment_index(s, near);
  std::size_t a = j;  // κ on (mid(a), mid(a + 1))
  if (s < mid(j)) {
    if (j == 0) return 0;
    a = j - 1;
  } else if (j + 1 == segments_.size()) {
    return 0;
  }
  const double ds = mid(a + 1) - mid(a);
  if (!(ds > 0)) return 0;
  return wrap_angle(heading(a + 1) - heading(a)) / ds;
}

}  // namespace fraccol::risk
