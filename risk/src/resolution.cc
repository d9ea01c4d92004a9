#include "fraccol/risk/resolution.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fraccol::risk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A remaining path whose heading spreads by more than this is a curve, not a straight road
// with rounding in its samples [rad].
constexpr double kStraightSpread = 1e-4;

Vec2 normal_of(const Vec2& d) { return Vec2(-d.y(), d.x()); }

// On one side of one axis (resolution.h): p = d·a ≥ r now, and it stays there (r is R_a
// less the touch tolerance: boxes_overlap's, so "open" is exactly "no overlap on a").
bool stays_open(double p, double ea, double wa, double v, double delta, double r) {
  if (!(p >= r) || wa > 0) return false;
  if (ea >= 0 || delta <= 0) return true;  // the responder adds nothing toward the initiator
  if (v * ea - wa >= 0) return true;        // the gap opens from the start
  if (!std::isfinite(delta)) return false;  // closing for ever
  return p + delta * ea - (delta / v) * wa >= r;
}

}  // namespace

Resolver::Resolver(const RolloutSetup& setup) : setup_(&setup), axes_(setup.path.segments().size()) {}

// Range of the path's (unwrapped) heading over segments [j, J], from sparse min/max tables
// built on first use: a logged straight road is many segments whose headings differ by
// rounding only, and the test treats them as one straight line with a margin.
double Resolver::heading_spread(std::size_t j, std::size_t last) const {
  if (j == last) return 0;
  const auto& segments = setup_->path.segments();
  if (lo_.empty()) {
    std::vector<double> h(segments.size());
    const Path& path = setup_->path;
    h[0] = path.heading(0);
    for (std::size_t i = 1; i < h.size(); ++i) {
      h[i] = h[i - 1] + wrap_angle(path.heading(i) - path.heading(i - 1));
    }
    lo_.push_back(h);
    hi_.push_back(h);
    for (std::size_t w = 1; 2 * w <= h.size(); w *= 2) {
      const std::vector<double>& pl = lo_.back();
      const std::vector<double>& ph = hi_.back();
      std::vector<double> nl(pl.size() - w), nh(ph.size() - w);
      for (std::size_t i = 0; i < nl.size(); ++i) {
        nl[i] = std::min(pl[i], pl[i + w]);
        nh[i] = std::max(ph[i], ph[i + w]);
      }
      lo_.push_back(std::move(nl));
      hi_.push_back(std::move(nh));
    }
  }
  const std::size_t n = last - j + 1;
  std::size_t p = 0;
  while ((std::size_t{2} << p) <= n) ++p;
  const std::size_t b = last + 1 - (std::size_t{1} << p);
  return std::max(hi_[p][j], hi_[p][b]) - std::min(lo_[p][j], lo_[p][b]);
}

// The four axes against the initiator's last box, for the responder on segment j: the
// responder's centre projects as p0 + (s − s0)·(e·a) on each.
const Resolver::SegmentAxes& Resolver::axes(std::size_t j) const {
  std::optional<SegmentAxes>& cached = axes_[j];
  if (cached) return *cached;
  const RolloutSetup& setup = *setup_;
  const std::size_t k = setup.times.size() - 1;
  const OrientedBox& ib = setup.initiator_boxes[k];
  const Vec2& ui = setup.initiator_axes[k];
  const Vec2 ni = normal_of(ui);
  const PathSegment& seg = setup.path.segments()[j];
  const Vec2& e = setup.path.axis(j);
  const Vec2 nr = normal_of(e);
  const Vec2 w = setup.initiator_speeds[k] * ui;
  const Trajectory& resp = setup.conflict->responder;
  SegmentAxes out;
  out.s0 = seg.s0;
  const std::array<Vec2, 4> all = {ui, ni, e, nr};
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec2& a = all[i];
    out.axis[i] = {(seg.start - ib.center).dot(a), e.dot(a), w.dot(a),
                   0.5 * (ib.length * std::abs(ui.dot(a)) + ib.width * std::abs(ni.dot(a)) +
                          resp.length * std::abs(e.dot(a)) + resp.width * std::abs(nr.dot(a))) -
                       kTouchTolerance};
  }
  cached = out;
  return *cached;
}

bool Resolver::resolved(const ResponderMotion& motion) const {
  const RolloutSetup& setup = *setup_;
  const std::size_t k = setup.times.size() - 1;
  const double t = setup.times[k];
  const bool reacted = motion.t_react <= t;
  // Both standing: the boxes, apart at the last sample (no contact), stay apart.
  if (reacted && t >= motion.t_stop && setup.initiator_speeds[k] == 0) return true;
  const double s = motion_s(motion, t, setup.s_logged[k]);
  // Speed bound and remaining travel from t on. After the reaction speed never grows and
  // the motion stops at s_stop; before it, the logged speed is bounded by its maximum ahead.
  const double v = reacted ? motion_v(motion, t, setup.logged) : setup.logged.max_speed_from(t);
  double delta = reacted ? motion.s_stop - s : kInf;
  if (v <= 0) delta = 0;
  // The responder's future must be (nearly) straight along the segment it is on, or it must
  // be standing. Over a remaining path whose heading spreads by δθ the box strays from the
  // straight line by at most Δ·δθ and turns by δθ: the gap must clear that margin too.
  const std::size_t j = setup.path.segment_index(s);
  double margin = 0;
  if (delta > 0) {
    const std::size_t last = setup.path.segment_index(s + delta);
    if (!std::isfinite(delta) && last != j) return false;
    const double spread = heading_spread(j, last);
    if (spread > kStraightSpread) return false;
    const Trajectory& r = setup.conflict->responder;
    if (spread > 0) margin = spread * (delta + 0.5 * (r.length + r.width));
  }
  const SegmentAxes& ax = axes(j);
  for (const Axis& a : ax.axis) {
    const double p = a.p0 + (s - ax.s0) * a.ea;
    const double r = a.r + margin;
    if (stays_open(p, a.ea, a.wa, v, delta, r) || stays_open(-p, -a.ea, -a.wa, v, delta, r)) {
      return true;
    }
  }
  return false;
}

}  // namespace fraccol::risk
