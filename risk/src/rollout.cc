#include "fraccol/risk/rollout.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace fraccol::risk {
namespace {

Path make_path(const Trajectory& responder) {
  std::vector<Vec2> points;
  points.reserve(responder.samples.size());
  for (const AgentState& s : responder.samples) points.emplace_back(s.x, s.y);
  return Path(points, responder.samples.front().heading);
}

LoggedProgress make_progress(const Trajectory& responder, const Path& path) {
  std::vector<double> t, v;
  t.reserve(responder.samples.size());
  v.reserve(responder.samples.size());
  for (const AgentState& s : responder.samples) {
    t.push_back(s.t);
    v.push_back(s.speed);
  }
  return LoggedProgress(std::move(t), path.point_arclengths(), std::move(v));
}

OrientedBox box_of(const Trajectory& agent, const AgentState& state) {
  return OrientedBox{Vec2(state.x, state.y), state.heading, agent.length, agent.width};
}

std::vector<double> sample_times(const ConflictCase& c, const RolloutOptions& options) {
  // Not cut at either log's end: both are extended past it (rollout.h).
  const double end = c.por + options.horizon;
  std::vector<double> times{c.por};
  // Multiply rather than accumulate so that sample times carry no drift.
  for (int k = 1;; ++k) {
    const double t = c.por + k * options.step;
    if (t > end + 1e-9) break;
    times.push_back(t);
  }
  return times;
}

// The initiator at each of `times` (from its first sample on): its log, and past the log's
// end its last state moving on at constant velocity along its heading.
std::vector<AgentState> initiator_states(const Trajectory& initiator,
                                         const std::vector<double>& times) {
  std::vector<AgentState> out = initiator.states_at(times);
  const AgentState& last = initiator.samples.back();
  const Vec2 velocity = last.speed * direction(last.heading);
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (times[k] <= last.t) continue;
    const double dt = times[k] - last.t;
    out[k].t = times[k];
    out[k].x = last.x + dt * velocity.x();
    out[k].y = last.y + dt * velocity.y();
  }
  return out;
}

// Within one sample interval [times[k−1], times[k]]: the initiator's box and the logged
// arclength interpolated linearly between the two samples (the log is piecewise linear, and
// the samples are far denser than its bends), so refining a contact costs no searches.
class SampleInterval {
 public:
  SampleInterval(const RolloutSetup& setup, std::size_t k)
      : a_(setup.initiator_boxes[k - 1]),
        b_(setup.initiator_boxes[k]),
        ua_(setup.initiator_axes[k - 1]),
        turn_(wrap_angle(b_.heading - a_.heading)),
        t0_(setup.times[k - 1]),
        dt_(setup.times[k] - t0_),
        s0_(setup.s_logged[k - 1]),
        ds_(setup.s_logged[k] - s0_),
        v0_(setup.initiator_speeds[k - 1]),
        dv_(setup.initiator_speeds[k] - v0_) {}

  double t0() const { return t0_; }
  double t1() const { return t0_ + dt_; }
  // The initiator's centre and heading at t; `same`: the heading is the first sample's, bit
  // for bit (an initiator that does not turn over the interval), whose heading vector it keeps.
  struct Pose {
    Vec2 center;
    double heading;
    bool same;
  };
  Pose pose(double t) const {
    const double u = (t - t0_) / dt_;
    const double heading = a_.heading + u * turn_;
    return {a_.center + u * (b_.center - a_.center), heading,
            std::bit_cast<std::uint64_t>(heading) == std::bit_cast<std::uint64_t>(a_.heading)};
  }
  FramedBox initiator(const Pose& p) const {
    return {{p.center, p.heading, a_.length, a_.width}, p.same ? ua_ : direction(p.heading)};
  }
  FramedBox initiator(double t) const { return initiator(pose(t)); }
  const Vec2& initiator_axis() const { return ua_; }  ///< at the first sample
  double s_logged(double t) const { return s0_ + (t - t0_) / dt_ * ds_; }
  double initiator_speed(double t) const { return v0_ + (t - t0_) / dt_ * dv_; }
  double initiator_yaw_rate() const { return turn_ / dt_; }

 private:
  const OrientedBox& a_;
  const OrientedBox& b_;
  const Vec2& ua_;
  double turn_, t0_, dt_, s0_, ds_, v0_, dv_;
};

bool same_bits(const Vec2& a, const Vec2& b) {
  return std::bit_cast<std::uint64_t>(a.x()) == std::bit_cast<std::uint64_t>(b.x()) &&
         std::bit_cast<std::uint64_t>(a.y()) == std::bit_cast<std::uint64_t>(b.y());
}

// The responder's centre at arclength s on segment j (the one that contains s).
Vec2 center_on(const PathSegment& seg, double s) { return seg.start + (s - seg.s0) * seg.direction; }

// The responder's box on segment j (the one that contains s).
FramedBox frame_on(const RolloutSetup& setup, double s, std::size_t j) {
  const Trajectory& r = setup.conflict->responder;
  return {{center_on(setup.path.segments()[j], s), setup.path.heading(j), r.length, r.width},
          setup.path.axis(j)};
}

// Path::segment_index(s) searched from the segment `j` of a nearby arclength (the
// refinement's arclengths lie within one sample step); `j` becomes the result.
std::size_t segment_near(const Path& path, double s, std::size_t& j) {
  return j = path.segment_index(s, j);
}

// The signed box separation within one sample interval, shifted so that overlap
// (boxes_overlap) is exactly g < 0. The face axes depend only on the two heading vectors, so
// while the initiator keeps its sample's, they are computed once per responder segment and
// initiator heading vector and kept in the setup (RolloutSetup::segment_axes) for the
// refinements of the conflict's other rollouts.
class OverlapMargin {
 public:
  OverlapMargin(const RolloutSetup& setup, const SampleInterval& interval,
                const ResponderMotion& motion)
      : setup_(setup), interval_(interval), motion_(motion) {}

  double operator()(double t) {
    const double s = motion_s(motion_, t, interval_.s_logged(t));
    const std::size_t j = segment_near(setup_.path, s, segment_);
    const SampleInterval::Pose p = interval_.pose(t);
    const Vec2 center = center_on(setup_.path.segments()[j], s);
    if (!p.same) {
      const FaceAxes turned = face_axes(interval_.initiator(p), frame_on(setup_, s, j));
      return box_separation(turned, p.center, center) + kTouchTolerance;
    }
    // An initiator that keeps its heading over the interval keeps its sample's heading vector.
    if (setup_.segment_axes.empty()) setup_.segment_axes.resize(setup_.path.segments().size());
    RolloutSetup::SegmentAxes& kept = setup_.segment_axes[j];
    const Vec2& ua = interval_.initiator_axis();
    if (!kept.known || !same_bits(kept.initiator_axis, ua)) {
      kept = {true, ua, face_axes(interval_.initiator(p), frame_on(setup_, s, j))};
    }
    return box_separation(kept.axes, p.center, center) + kTouchTolerance;
  }
  /// The responder segment of the last evaluation, for segment_near.
  std::size_t segment() const { return segment_; }

 private:
  const RolloutSetup& setup_;
  const SampleInterval& interval_;
  const ResponderMotion& motion_;
  std::size_t segment_ = setup_.contact_segment;  // a hint for the first search
};

// The instant of first contact and the initiator's box and logged arclength there, as the
// refinement saw them (so that the contact configuration is the overlapping one).
struct ContactInstant {
  double t;
  FramedBox initiator;
  double initiator_speed;
  double initiator_yaw_rate;
  double s_logged;
  std::size_t segment;  ///< a responder segment near the contact, for segment_near
  bool overlapping;     ///< the refinement found the boxes there to overlap (boxes_overlap)
};

// First contact in (times[k−1], times[k]], given g(times[k−1]) ≥ 0 > g(times[k]): regula
// falsi with the Illinois modification (superlinear on the nearly linear approach, never
// slower than bisection by more than a constant), stopping once the contact is located to
// `tolerance` in time or the penetration at `hi` is below 0.1 mm. Keeps `hi` overlapping.
ContactInstant first_contact(const RolloutSetup& setup, const ResponderMotion& motion,
                             std::size_t k) {
  if (k == 0) {
    const double t = setup.times[0];
    return {t,
            {setup.initiator_boxes[0], setup.initiator_axes[0]},
            setup.initiator_speeds[0],
            setup.conflict->initiator.yaw_rate_at(t),
            setup.s_logged[0],
            setup.path.segments().size(),  // none
            false};                         // not tested
  }
  constexpr double kPenetrationTolerance = 1e-4;  // [m]
  const SampleInterval interval(setup, k);
  OverlapMargin margin(setup, interval, motion);
  double lo = interval.t0(), hi = interval.t1();
  double g_lo = margin(lo);
  double g_hi = margin(hi);
  // g_hi's sign as evaluated (the Illinois halving could round a tiny one to zero).
  bool overlapping = g_hi < 0;
  int side = 0;
  while (hi - lo > setup.tolerance && g_hi < -kPenetrationTolerance) {
    double t = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
    if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
    const double g = margin(t);
    if (g < 0) {
      hi = t;
      g_hi = g;
      overlapping = true;
      if (side == -1) g_lo *= 0.5;
      side = -1;
    } else {
      lo = t;
      g_lo = g;
      if (side == 1) g_hi *= 0.5;
      side = 1;
    }
  }
  setup.contact_segment = margin.segment();
  return {hi,
          interval.initiator(hi),
          interval.initiator_speed(hi),
          interval.initiator_yaw_rate(),
          interval.s_logged(hi),
          margin.segment(),
          overlapping};
}

// Fills the per-sample vectors for setup.times[first, n) (those before `first` are there).
void append_samples(RolloutSetup& setup, std::size_t first) {
  const Trajectory& initiator = setup.conflict->initiator;
  const std::vector<double> times(setup.times.begin() + static_cast<std::ptrdiff_t>(first),
                                  setup.times.end());
  const std::vector<double> s = setup.logged.s_at(times);
  setup.s_logged.insert(setup.s_logged.end(), s.begin(), s.end());
  setup.initiator_boxes.reserve(setup.times.size());
  setup.initiator_speeds.reserve(setup.times.size());
  for (const AgentState& state : initiator_states(initiator, times)) {
    setup.initiator_boxes.push_back(box_of(initiator, state));
    setup.initiator_speeds.push_back(state.speed);
  }
  // Heading vectors once per sample; a log that keeps its heading needs one sine and cosine.
  setup.initiator_axes.reserve(setup.times.size());
  for (std::size_t k = first; k < setup.initiator_boxes.size(); ++k) {
    const double h = setup.initiator_boxes[k].heading;
    const bool same = k > 0 && std::bit_cast<std::uint64_t>(h) ==
                                   std::bit_cast<std::uint64_t>(setup.initiator_boxes[k - 1].heading);
    setup.initiator_axes.push_back(same ? setup.initiator_axes.back() : direction(h));
  }
}

}  // namespace

RolloutSetup make_rollout_setup(const ConflictCase& conflict, const RolloutOptions& options) {
  if (const std::string why = por_outside_logs(conflict); !why.empty()) {
    throw std::invalid_argument("conflict '" + conflict.scene_id + "': " + why);
  }
  Path path = make_path(conflict.responder);
  LoggedProgress logged = make_progress(conflict.responder, path);
  RolloutSetup setup{&conflict,
                     std::move(path),
                     std::move(logged),
                     sample_times(conflict, options),
                     {},
                     {},
                     {},
                     body_properties(conflict.initiator.type, conflict.initiator.length,
                                     conflict.initiator.width, conflict.initiator.mass),
                     body_properties(conflict.responder.type, conflict.responder.length,
                                     conflict.responder.width, conflict.responder.mass),
                     options.contact_time_tolerance,
                     {}};
  append_samples(setup, 0);
  return setup;
}

RolloutSetup extend_rollout_setup(const RolloutSetup& prefix, const RolloutOptions& options) {
  RolloutSetup setup = prefix;
  setup.times = sample_times(*prefix.conflict, options);
  setup.tolerance = options.contact_time_tolerance;
  const std::size_t n = prefix.times.size();
  assert(n <= setup.times.size() &&
         std::bit_cast<std::uint64_t>(setup.times[n - 1]) ==
             std::bit_cast<std::uint64_t>(prefix.times[n - 1]) &&
         "the prefix's samples must begin the window's");
  append_samples(setup, n);
  return setup;
}

OrientedBox responder_box(const RolloutSetup& setup, double s) {
  const PathPose pose = setup.path.pose_at(s);
  const Trajectory& r = setup.conflict->responder;
  return OrientedBox{pose.position, pose.heading, r.length, r.width};
}

FramedBox responder_frame(const RolloutSetup& setup, double s) {
  // Path::pose_at, keeping the segment's index for its heading vector.
  return frame_on(setup, s, setup.path.segment_index(s));
}

RolloutOutcome resolve_outcome(const RolloutSetup& setup, const ResponderMotion& motion, int hit,
                               const SeverityConfig& severity) {
  RolloutOutcome out;
  if (hit < 0) return out;
  // Sample 0 (the PoR) has no earlier clear instant to refine against.
  const ContactInstant c = first_contact(setup, motion, static_cast<std::size_t>(hit));
  const double s = motion_s(motion, c.t, c.s_logged);
  std::size_t segment = c.segment;
  const FramedBox responder = frame_on(setup, s, segment_near(setup.path, s, segment));
  const double v = motion_v(motion, c.t, setup.logged);

  const CollidingAgent a{setup.conflict->initiator.type, c.initiator.box,
                         c.initiator_speed * c.initiator.u, c.initiator_yaw_rate,
                         setup.initiator_body};
  // Sliding along its path, the responder turns at the path's curvature times its speed.
  const double yaw_rate = v * setup.path.curvature_at(s, segment);
  const CollidingAgent b{setup.conflict->responder.type, responder.box, v * responder.u, yaw_rate,
                         setup.responder_body};
  // The boxes are the ones the refinement's last overlapping evaluation tested.
  const Vec2 relative_velocity = b.velocity - a.velocity;
  const CollisionSeverity cs = assess_collision(
      a, b,
      c.overlapping ? engagement_of_overlapping(c.initiator, responder, relative_velocity)
                    : engagement(c.initiator, responder, relative_velocity),
      severity);
  assert(cs.level != Level::kNone && "refined contact must overlap");
  out.collision = true;
  out.t_contact = c.t;
  out.level = cs.level;
  out.delta_v = cs.delta_v;
  out.contact_speed = cs.contact_speed;
  out.responder_speed = v;
  out.responder_yaw_rate = yaw_rate;
  out.injury_risk = cs.injury_risk;
  return out;
}

}  // namespace fraccol::risk
