#pragma once
// The responder's logged path as a polyline parameterised by arclength. Counterfactual
// responders slide along it (paper §3.2: reactions are longitudinal); past its last point it
// is extended straight. The pose heading on a segment is the segment's direction, which
// makes the responder's box a rigid translation per segment — what lets the fast kernel
// compute blocked arclength intervals exactly.
#include <cmath>
#include <cstddef>
#include <vector>

#include "fraccol/risk/geometry.h"

namespace fraccol::risk {

struct PathPose {
  Vec2 position;   ///< box centre [m]
  double heading;  ///< [rad]
};

struct PathSegment {
  Vec2 start;       ///< world position at arclength s0
  Vec2 direction;   ///< unit
  double s0;        ///< arclength at start [m]
  double s1;        ///< arclength at end [m]; +infinity for the last (extended) segment
};

class Path {
 public:
  /// `points` are consecutive centre positions; points closer than 1e-6 m to the previous
  /// kept point are merged, and consecutive steps in the same direction (within 1e-9 rad)
  /// form one segment. With fewer than two distinct points the path is a straight
  /// line from the first point along `fallback_heading`.
  Path(const std::vector<Vec2>& points, double fallback_heading);

  /// Arclength at each input point (same indexing as the constructor's `points`).
  const std::vector<double>& point_arclengths() const { return point_s_; }
  /// Segments in order; the last one extends to infinity. Never empty.
  const std::vector<PathSegment>& segments() const { return segments_; }
  /// Heading of segment j [rad], atan2 of its direction. Computed on first use, as is
  /// axis(j): a logged path has a segment per sample step, and the fast kernel reads only
  /// directions, so most segments' headings are never needed. (The caches make a Path, like
  /// the rollout setup holding it, a one-thread object.)
  double heading(std::size_t j) const {
    const double h = frames_[j].heading;
    return std::isnan(h) ? first_heading(j) : h;
  }
  /// direction(heading(j)): the heading vector of a box posed with that heading, which is
  /// not bit for bit the segment's direction.
  const Vec2& axis(std::size_t j) const {
    const Vec2& a = frames_[j].axis;
    return std::isnan(a.x()) ? first_axis(j) : a;
  }
  /// Index of the segment that contains arclength `s` (s < 0 maps to the first).
  std::size_t segment_index(double s) const;
  /// The same, searched outward from segment `near` (any index; one past the end is fine):
  /// O(1) when s lies on it, O(log d) for an answer d segments away; for callers whose
  /// arclengths move little.
  std::size_t segment_index(double s, std::size_t near) const {
    const std::size_t n = segments_.size();
    // s on segment `near` or one of its neighbours: a step, inline.
    if (near < n && (near == 0 || segments_[near].s0 <= s)) {
      if (near + 1 == n || s < segments_[near + 1].s0) return near;
      if (near + 2 == n || s < segments_[near + 2].s0) {
        if (segments_[near + 1].s0 <= s) return near + 1;
      }
    }
    return search_from(s, near);
  }
  /// Pose at arclength `s`; s < 0 extrapolates backwards along the first segment.
  PathPose pose_at(double s) const;
  /// Curvature dθ/ds [1/m] at arclength `s` of the path the polyline samples: the heading
  /// taken as linear in s between consecutive segments' midpoints (a segment's heading is
  /// the path's at its midpoint); 0 before the first midpoint, after the last one and on the
  /// straight extension. A vehicle sliding along the path at speed v yaws at v·κ.
  double curvature_at(double s) const { return curvature_at(s, segments_.size()); }
  /// The same, its segment searched from `near` as segment_index(s, near) does.
  double curvature_at(double s, std::size_t near) const;

 private:
  std::size_t search_from(double s, std::size_t near) const;  ///< segment_index(s, near)
  double first_heading(std::size_t j) const;  ///< heading(j) computed and kept
  const Vec2& first_axis(std::size_t j) const;  ///< axis(j) computed and kept

  std::vector<double> point_s_;
  std::vector<PathSegment> segments_;
  struct Frame {  // NaN until computed
    double heading;
    Vec2 axis;
  };
  mutable std::vector<Frame> frames_;  // one per segment
};

}  // namespace fraccol::risk
