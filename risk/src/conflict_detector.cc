#include "fraccol/risk/conflict_detector.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include "fraccol/risk/broad_phase.h"

namespace fraccol::risk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Step times are sums of floating steps: compare them with this slack. [s]
constexpr double kTimeSlack = 1e-9;
// Added to every conservative bound so that rounding cannot make it exclude a true overlap. [m]
constexpr double kBoundSlack = 1e-6;
// Time slices of the predicted interval: a pair is tested only if its swept boxes meet within
// one slice, and a turning agent's motion is bounded slice by slice (see Motion), its bound's
// drift growing with the square of the slice's duration.
constexpr std::size_t kSlices = 4;

// One agent's constants for the step: the pose now and what its prediction needs.
struct Agent {
  Vec2 p;              // box centre now
  Vec2 u;              // heading unit vector now
  double speed;        // [m/s]
  double yaw_rate;     // [rad/s]
  double half_length;  // [m]
  double half_width;   // [m]
  double radius;       // half diagonal: the circumscribed circle of the footprint [m]
};

Agent agent_of(const AgentSnapshot& s) {
  const double l = 0.5 * s.box.length;
  const double w = 0.5 * s.box.width;
  const bool given = s.u.x() != 0 || s.u.y() != 0;
  return {s.box.center, given ? s.u : direction(s.box.heading), s.speed, s.yaw_rate, l, w,
          std::sqrt(l * l + w * w)};
}

// A footprint's centre and heading unit vector at one instant.
struct Pose {
  Vec2 c;
  Vec2 u;
};

// Constant speed v and yaw rate ω move an agent along a circular arc: over τ its centre moves
// along the chord v·τ·sinc(ωτ/2) at the mid heading θ + ωτ/2, and its heading turns by ωτ.
// Turning a unit vector is multiplying it by e^{i·angle}, so one sine and cosine of ωτ/2 give
// both the mid and the end heading.
struct Advance {
  Vec2 half_turn;  // e^{iωτ/2}
  double chord;    // [m]
};

Advance advance_over(const Agent& a, double tau) {
  if (a.yaw_rate == 0) return {Vec2::UnitX(), a.speed * tau};
  const double half = 0.5 * a.yaw_rate * tau;
  const Vec2 turn = direction(half);
  const double sinc = std::abs(half) < 1e-4 ? 1 - half * half / 6 : turn.y() / half;
  return {turn, a.speed * tau * sinc};
}

Vec2 rotate(const Vec2& v, const Vec2& by) {
  return {v.x() * by.x() - v.y() * by.y(), v.x() * by.y() + v.y() * by.x()};
}

Pose advanced(const Pose& from, const Advance& by) {
  const Vec2 mid = rotate(from.u, by.half_turn);
  return {from.c + by.chord * mid, rotate(mid, by.half_turn)};
}

Pose pose_at(const Agent& a, double t) { return advanced({a.p, a.u}, advance_over(a, t)); }

// pose_at(a, k·dt) for k = 0..n−1, stepping by one advance: no trigonometry per sample.
void sample_poses(const Agent& a, double dt, Pose* out, int n) {
  const Advance step = advance_over(a, dt);
  out[0] = {a.p, a.u};
  for (int k = 1; k < n; ++k) out[k] = advanced(out[k - 1], step);
}

// Separating-axis quantities of two boxes with heading unit vectors ua, ub and half extents
// (la, wa), (lb, wb), on their four face normals u_a, v_a, u_b, v_b (v = u turned by +90°).
// reach: the sum of the two half extents projected on the normal; with c = u_a·u_b and
// s = u_a × u_b, box b spans l_b|c| + w_b|s| along u_a, and so on.
inline std::array<double, 4> face_reaches(const Vec2& ua, double la, double wa, const Vec2& ub,
                                          double lb, double wb) {
  const double c = std::abs(ua.x() * ub.x() + ua.y() * ub.y());
  const double s = std::abs(ua.x() * ub.y() - ua.y() * ub.x());
  return {la + lb * c + wb * s, wa + lb * s + wb * c, lb + la * c + wa * s,
          wb + la * s + wa * c};
}

// Projections of d on the same four normals (v·d = u × d).
inline std::array<double, 4> face_projections(const Vec2& ua, const Vec2& ub, const Vec2& d) {
  return {ua.x() * d.x() + ua.y() * d.y(), ua.x() * d.y() - ua.y() * d.x(),
          ub.x() * d.x() + ub.y() * d.y(), ub.x() * d.y() - ub.y() * d.x()};
}

// Same test as boxes_overlap (separating axes over the four face normals, touching within
// kTouchTolerance is apart) on poses whose axes are already known: no trigonometry.
bool poses_overlap(const Agent& a, const Pose& pa, const Agent& b, const Pose& pb) {
  const std::array<double, 4> reach =
      face_reaches(pa.u, a.half_length, a.half_width, pb.u, b.half_length, b.half_width);
  const std::array<double, 4> d = face_projections(pa.u, pb.u, pb.c - pa.c);
  return (reach[0] - std::abs(d[0]) > kTouchTolerance) &
         (reach[1] - std::abs(d[1]) > kTouchTolerance) &
         (reach[2] - std::abs(d[2]) > kTouchTolerance) &
         (reach[3] - std::abs(d[3]) > kTouchTolerance);
}

Aabb merge(const Aabb& a, const Aabb& b) {
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1),
          std::max(a.y1, b.y1)};
}

// A conservative linear bound of an agent's predicted motion over an interval [t0, t0 + T]:
// at every t in it, the predicted box lies inside the box with axes (u, perp u), centre
// origin + vel·t and half extents (half_length, half_width). One cache line.
//
// Why it holds: from its pose at t0 (centre p, heading θ) the agent turns at ω, so its heading
// stays within θ ± α, α = |ω|T. A box of half extents (l, w) turned by |β| ≤ α spans
// l|cos β| + w|sin β| ≤ min(l + w·sin α', r) along u and min(w + l·sin α', r) across, with
// α' = min(α, π/2) and r = √(l² + w²). The centre c(t0 + τ) = p + ∫₀^τ v·u(θ + ωs) ds differs
// from p + v·τ·u(θ) by at most the drift ∫₀^τ |v|·|u(θ + ωs) − u(θ)| ds ≤ ∫₀^τ |v||ω|s ds =
// |v||ω|τ²/2, and from p by at most the arc length |v|τ, which is the tighter bound once
// α > 2 (then vel = 0). Both half extents grow by the drift: a disc of that radius fits in.
struct alignas(64) Motion {
  Vec2 origin;  // centre of the bounding box extrapolated to t = 0: p − t0·vel
  Vec2 u;
  Vec2 vel;
  double half_length;
  double half_width;
};

struct Bound {
  Motion motion;
  double reach_x;  // half extents of an axis-aligned box around the bounding box at any t
  double reach_y;
};

// Inlined: its 128-byte result is otherwise returned through memory, per agent and step.
[[gnu::always_inline]] inline Bound bound_motion(const Agent& a, const Pose& start, double t0,
                                                double duration) {
  const double turn = std::abs(a.yaw_rate) * duration;
  const double s = turn == 0 ? 0 : std::sin(std::min(turn, std::numbers::pi / 2));
  const double reach = std::abs(a.speed) * duration;
  const bool straight_bound = turn <= 2;
  const Vec2 vel = straight_bound ? Vec2(a.speed * start.u) : Vec2::Zero();
  const double drift = straight_bound ? 0.5 * reach * turn : reach;
  const double l = std::min(a.half_length + a.half_width * s, a.radius);
  const double w = std::min(a.half_width + a.half_length * s, a.radius);
  // Along x and y the box reaches no farther than its circumscribed circle.
  const Vec2 u = start.u;
  return {{start.c - t0 * vel, u, vel, l + drift, w + drift},
          std::min(l * std::abs(u.x()) + w * std::abs(u.y()), a.radius) + drift + kBoundSlack,
          std::min(l * std::abs(u.y()) + w * std::abs(u.x()), a.radius) + drift + kBoundSlack};
}

// Axis-aligned box around everything `b` covers while its centre is on the segment p0–p1.
Aabb box_between(const Bound& b, const Vec2& p0, const Vec2& p1) {
  return {std::min(p0.x(), p1.x()) - b.reach_x, std::min(p0.y(), p1.y()) - b.reach_y,
          std::max(p0.x(), p1.x()) + b.reach_x, std::max(p0.y(), p1.y()) + b.reach_y};
}

// Axis-aligned box around everything `b` covers over [t_begin, t_end]: the segment swept by
// the centre, widened.
Aabb box_over(const Bound& b, double t_begin, double t_end) {
  return box_between(b, b.motion.origin + t_begin * b.motion.vel,
                     b.motion.origin + t_end * b.motion.vel);
}

// box_over(b, t[p], t[p + 1]) for every time slice p, each end point computed once.
void boxes_over_slices(const Bound& b, const std::array<double, kSlices + 1>& t,
                       std::array<Aabb, kSlices>& out) {
  Vec2 p0 = b.motion.origin + t[0] * b.motion.vel;
  for (std::size_t p = 0; p < kSlices; ++p) {
    const Vec2 p1 = b.motion.origin + t[p + 1] * b.motion.vel;
    out[p] = box_between(b, p0, p1);
    p0 = p1;
  }
}

// Times within [t_begin, t_end] at which the bounding boxes of `a` and `b`, grown by
// `margin`, overlap: the separating-axis test over the four face normals, each axis giving the
// open time interval in which the projections of the two translating boxes overlap. Empty
// (lo ≥ hi) when they do not. Most pairs are apart along some axis at both ends of the
// interval, which settles it without a division.
struct TimeInterval {
  double lo;
  double hi;
};

TimeInterval overlap_times(const Motion& a, const Motion& b, double margin, double t_begin,
                           double t_end) {
  std::array<double, 4> reach =
      face_reaches(a.u, a.half_length, a.half_width, b.u, b.half_length, b.half_width);
  const std::array<double, 4> gap = face_projections(a.u, b.u, b.origin - a.origin);
  const std::array<double, 4> rate = face_projections(a.u, b.u, b.vel - a.vel);
  bool apart = false;  // along some axis, on one side at both ends (no branch per axis)
  for (std::size_t k = 0; k < 4; ++k) {
    reach[k] += margin;
    const double first = gap[k] + rate[k] * t_begin;
    const double last = gap[k] + rate[k] * t_end;
    apart |= (std::min(first, last) >= reach[k]) | (std::max(first, last) <= -reach[k]);
  }
  if (apart) return {kInf, -kInf};
  TimeInterval out{t_begin, t_end};
  for (std::size_t k = 0; k < 4; ++k) {
    if (rate[k] == 0) continue;  // apart along it would have returned above
    const double inv = 1 / rate[k];
    const double t1 = (-reach[k] - gap[k]) * inv;
    const double t2 = (reach[k] - gap[k]) * inv;
    out.lo = std::max(out.lo, std::min(t1, t2));
    out.hi = std::min(out.hi, std::max(t1, t2));
  }
  return out;
}

struct OpenEpisode {
  Episode episode;
  std::uint64_t hot_step;  // the last step at which the pair was hot
};

std::uint64_t pair_key(int a, int b) {
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

void sort_episodes(std::vector<Episode>& episodes) {
  std::sort(episodes.begin(), episodes.end(), [](const Episode& x, const Episode& y) {
    if (x.t_first != y.t_first) return x.t_first < y.t_first;
    return std::pair(x.a, x.b) < std::pair(y.a, y.b);
  });
}

void require(bool ok, const std::string& field, const std::string& message, double value) {
  if (ok) return;
  std::ostringstream text;
  text << "DetectorConfig." << field << " " << message << ", got " << value;
  throw std::invalid_argument(text.str());
}

DetectorConfig checked(DetectorConfig c) {
  require(std::isfinite(c.horizon) && c.horizon > 0, "horizon", "must be > 0", c.horizon);
  require(std::isfinite(c.sample) && c.sample > 0 && c.sample <= c.horizon, "sample",
          "must be in (0, horizon]", c.sample);
  require(c.ttc_threshold >= 0 && c.ttc_threshold <= c.horizon, "ttc_threshold",
          "must be in [0, horizon]", c.ttc_threshold);
  require(std::isfinite(c.grace) && c.grace >= 0, "grace", "must be >= 0", c.grace);
  require(std::isfinite(c.cell) && c.cell >= 0, "cell", "must be >= 0 (0 = automatic)", c.cell);
  return c;
}

}  // namespace

OrientedBox predicted_box(const AgentSnapshot& agent, double t) {
  const Pose pose = pose_at(agent_of(agent), t);
  return {pose.c, agent.box.heading + agent.yaw_rate * t, agent.box.length, agent.box.width};
}

struct ConflictDetector::Impl {
  explicit Impl(DetectorConfig c) : config(checked(c)), broad(config.cell) {
    // A TTC in (t_{k−1}, t_k] is below the threshold only if t_{k−1} is: later samples can
    // never make a step hot, so prediction stops at k = ⌈threshold/sample⌉.
    const double dt = config.sample;
    const int in_horizon = static_cast<int>(std::floor(config.horizon / dt + kTimeSlack));
    last_sample = std::min(in_horizon,
                           static_cast<int>(std::ceil(config.ttc_threshold / dt + kTimeSlack)));
    span = last_sample * dt;
    for (std::size_t p = 0; p <= kSlices; ++p) {
      slice_end.push_back(static_cast<int>(p) * last_sample / static_cast<int>(kSlices));
      slice_t[p] = slice_end[p] * dt;
    }
  }

  DetectorConfig config;
  int last_sample;  // predictions at k·sample, k = 0..last_sample
  double span;      // last_sample·sample: the predicted interval [s]
  // Time slice p spans samples slice_end[p]..slice_end[p + 1] (some empty on short spans).
  std::vector<int> slice_end;
  std::array<double, kSlices + 1> slice_t;  // slice_end[p]·sample [s]

  std::uint64_t step_count = 0;
  double last_t = -kInf;
  std::size_t narrow_pairs = 0;
  std::size_t filtered_pairs = 0;

  // Per step, per agent (index into the snapshot).
  std::vector<Agent> agents;
  std::vector<int> handles;
  std::vector<Motion> motions;  // one per straight agent, one per slice of a turning one
  std::vector<std::uint32_t> first_motion;             // per agent, into `motions`
  std::vector<char> turning;                           // per agent: yaw rate ≠ 0, or along a path
  std::vector<RoadPath> roads;  // per agent: its path when predicted along one, else empty
  std::vector<std::array<Aabb, kSlices>> slice_boxes;  // per agent and time slice
  std::vector<Aabb> aabbs;                             // per agent, over the whole span
  std::vector<int> pose_row;  // per agent: its row of `poses`, −1 until first needed
  std::vector<Pose> poses;    // rows of last_sample + 1 predicted poses of turning agents
  int pose_rows = 0;

  BroadPhase broad;  // kept across steps
  std::vector<std::pair<std::uint32_t, std::uint32_t>> candidates;  // agents, any order

  std::vector<std::uint64_t> seen;  // per handle: last step at which it was present
  std::vector<OpenEpisode> open;
  std::unordered_map<std::uint64_t, std::size_t> open_index;

  std::vector<Episode> step(double t, std::span<const AgentSnapshot> snapshot,
                            const PairFilter* filter, const PathSource* paths);
  std::vector<Episode> flush();

  void prepare(std::span<const AgentSnapshot> snapshot, const PathSource* paths);
  void predict_along(std::uint32_t i, std::array<Aabb, kSlices>& slices);
  Pose pose_along(std::uint32_t i, double t) const;
  const Pose* sample_row(std::uint32_t i);
  int first_overlap(std::uint32_t i, std::uint32_t j, const TimeInterval& window, int k_begin,
                    int k_end);
  // Halves the bracket [t_{k−1}, t_k] around the first time at which `overlaps` holds.
  template <typename Overlaps>
  double bisect(int k, Overlaps overlaps) const {
    double lo = (k - 1) * config.sample;
    double hi = k * config.sample;
    while (hi - lo > kTtcResolution) {
      const double mid = 0.5 * (lo + hi);
      const bool overlap = overlaps(mid);
      hi = overlap ? mid : hi;
      lo = overlap ? lo : mid;
    }
    return hi;
  }
  double time_to_collision(std::uint32_t i, std::uint32_t j);
  void record_hot(double t, int a, int b, double ttc);
  std::vector<Episode> close_cleared(double t);
};

void ConflictDetector::Impl::prepare(std::span<const AgentSnapshot> snapshot,
                                     const PathSource* paths) {
  // Every per-agent table gets its row written below: sized once, not grown agent by agent.
  const std::size_t n = snapshot.size();
  agents.resize(n);
  handles.resize(n);
  first_motion.resize(n);
  turning.resize(n);
  roads.resize(n);
  slice_boxes.resize(n);
  aabbs.resize(n);
  motions.clear();
  pose_row.assign(n, -1);
  pose_rows = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const AgentSnapshot& s = snapshot[i];
    assert(s.handle >= 0 && "handles are non-negative");
    const auto h = static_cast<std::size_t>(s.handle);
    if (h >= seen.size()) seen.resize(h + 1, 0);
    assert(seen[h] != step_count && "a handle appears twice in one snapshot");
    seen[h] = step_count;
    const PathPrediction prediction = paths != nullptr ? paths->prediction(s.handle)
                                                       : PathPrediction{};
    Agent& a = agents[i] = agent_of(s);
    if (prediction.kind == PathKind::kStraight) a.yaw_rate = 0;
    const bool along = prediction.kind == PathKind::kAlong && a.speed >= 0;
    handles[i] = s.handle;
    first_motion[i] = static_cast<std::uint32_t>(motions.size());
    turning[i] = a.yaw_rate != 0 || along;
    roads[i] = along ? prediction.path : RoadPath{};
    std::array<Aabb, kSlices>& slices = slice_boxes[i];
    if (along) {
      predict_along(i, slices);
    } else if (turning[i]) {
      for (std::size_t p = 0; p < kSlices; ++p) {
        const double t0 = slice_t[p];
        const double t1 = slice_t[p + 1];
        const Bound slice = bound_motion(a, pose_at(a, t0), t0, t1 - t0);
        motions.push_back(slice.motion);
        slices[p] = box_over(slice, t0, t1);
      }
    } else {
      const Bound whole = bound_motion(a, {a.p, a.u}, 0, span);
      motions.push_back(whole.motion);
      boxes_over_slices(whole, slice_t, slices);
    }
    Aabb all = slices[0];  // in registers: the tables could alias for all the compiler knows
    for (const Aabb& box : slices) all = merge(all, box);
    aabbs[i] = all;
  }
}

// Pose of agent i, predicted along its road, t seconds ahead.
Pose ConflictDetector::Impl::pose_along(std::uint32_t i, double t) const {
  const Agent& a = agents[i];
  const RoadPose p = pose_on_path(roads[i], roads[i].front + a.speed * t, 2 * a.half_length);
  return {p.center, p.u};
}

// An agent predicted along its road gets its row of poses now (sample 0 is its pose now, the
// others on the path), and per slice a stationary bound: the axis-aligned box around its
// boxes at the slice's samples. Only sampled poses are ever tested (a TTC is bracketed
// between a clear sample and an overlapping one), so the bound need hold at those alone.
void ConflictDetector::Impl::predict_along(std::uint32_t i, std::array<Aabb, kSlices>& slices) {
  const std::size_t row_size = static_cast<std::size_t>(last_sample) + 1;
  pose_row[i] = pose_rows++;
  poses.resize(static_cast<std::size_t>(pose_rows) * row_size);
  Pose* row = &poses[static_cast<std::size_t>(pose_row[i]) * row_size];
  const Agent& a = agents[i];
  row[0] = {a.p, a.u};
  // pose_along at every sample, the segment searches walking ahead with the front.
  PathWalker walk(roads[i], 2 * a.half_length);
  for (int k = 1; k <= last_sample; ++k) {
    const RoadPose p = walk.pose(roads[i].front + a.speed * (k * config.sample));
    row[k] = {p.center, p.u};
  }
  auto box_of = [&a](const Pose& p) {
    const double rx = std::min(a.half_length * std::abs(p.u.x()) + a.half_width * std::abs(p.u.y()),
                               a.radius) + kBoundSlack;
    const double ry = std::min(a.half_length * std::abs(p.u.y()) + a.half_width * std::abs(p.u.x()),
                               a.radius) + kBoundSlack;
    return Aabb{p.c.x() - rx, p.c.y() - ry, p.c.x() + rx, p.c.y() + ry};
  };
  for (std::size_t p = 0; p < kSlices; ++p) {
    Aabb box = box_of(row[slice_end[p]]);
    for (int k = slice_end[p] + 1; k <= slice_end[p + 1]; ++k) box = merge(box, box_of(row[k]));
    slices[p] = box;
    const Vec2 centre(0.5 * (box.x0 + box.x1), 0.5 * (box.y0 + box.y1));
    motions.push_back({centre, Vec2::UnitX(), Vec2::Zero(), 0.5 * (box.x1 - box.x0),
                       0.5 * (box.y1 - box.y0)});
  }
}

// The predicted poses of a turning agent i at all sample times, computed on first use in a
// step (straight agents need no trigonometry: pose_at serves them directly). The pointer is
// valid until the next call (a new row may move the table).
const Pose* ConflictDetector::Impl::sample_row(std::uint32_t i) {
  const std::size_t row_size = static_cast<std::size_t>(last_sample) + 1;
  if (pose_row[i] < 0) {
    pose_row[i] = pose_rows++;
    poses.resize(static_cast<std::size_t>(pose_rows) * row_size);
    Pose* row = &poses[static_cast<std::size_t>(pose_row[i]) * row_size];
    sample_poses(agents[i], config.sample, row, static_cast<int>(row_size));
  }
  return &poses[static_cast<std::size_t>(pose_row[i]) * row_size];
}

// First sample in k_begin..k_end, and within `window`, at which the predicted boxes overlap;
// −1 when none does.
int ConflictDetector::Impl::first_overlap(std::uint32_t i, std::uint32_t j,
                                          const TimeInterval& window, int k_begin, int k_end) {
  const double dt = config.sample;
  const int k_lo = std::max(k_begin, -floor_to_int(kTimeSlack - window.lo / dt));  // ceil
  const int k_hi = std::min(k_end, floor_to_int(window.hi / dt + kTimeSlack));
  if (k_lo > k_hi) return -1;
  const Agent& a = agents[i];
  const Agent& b = agents[j];
  const Pose* row_a = turning[i] ? sample_row(i) : nullptr;
  const Pose* row_b = turning[j] ? sample_row(j) : nullptr;
  if (row_a != nullptr) row_a = sample_row(i);  // the second row may have moved the first
  auto sample = [dt](const Agent& x, const Pose* row, int k) {
    return row != nullptr ? row[k] : pose_at(x, k * dt);
  };
  const double reach = a.radius + b.radius;
  for (int k = k_lo; k <= k_hi; ++k) {
    const Pose pa = sample(a, row_a, k);
    const Pose pb = sample(b, row_b, k);
    // Boxes lie inside their circumscribed circles: circles apart, boxes apart.
    if ((pa.c - pb.c).squaredNorm() < reach * reach && poses_overlap(a, pa, b, pb)) return k;
  }
  return -1;
}

// The first sample at which the boxes overlap, then bisection of the bracket between the
// previous sample (clear) and it, down to kTtcResolution.
//
// Two straight agents keep their headings, so the times at which their boxes overlap are
// exactly the open interval the separating-axis test gives for boxes that must penetrate by
// more than kTouchTolerance: the first sample and every bisection step follow from it.
// Otherwise the linear bounds, slice by slice, leave some samples possible; those are tested
// on the predicted boxes.
double ConflictDetector::Impl::time_to_collision(std::uint32_t i, std::uint32_t j) {
  const double dt = config.sample;
  if (!turning[i] && !turning[j]) {
    // The open interval of overlap, clipped to [−1, span]: a start below 0 is contact now.
    const TimeInterval in = overlap_times(motions[first_motion[i]], motions[first_motion[j]],
                                          -kTouchTolerance, -1, span);
    if (in.lo >= in.hi || in.hi <= 0) return kInf;
    if (in.lo < 0) return 0;
    int k = floor_to_int(in.lo / dt) + 1;
    if (k * dt <= in.lo) ++k;  // the quotient rounded up to an integer
    if (k > last_sample || k * dt >= in.hi) return kInf;
    return bisect(k, [&in](double t) { return t > in.lo; });
  }
  int k = -1;
  for (std::size_t p = 0; p < kSlices && k < 0; ++p) {
    // A straight agent's single bound holds on every slice.
    const Motion& ma = motions[first_motion[i] + (turning[i] ? p : 0)];
    const Motion& mb = motions[first_motion[j] + (turning[j] ? p : 0)];
    const TimeInterval window =
        overlap_times(ma, mb, kBoundSlack, slice_t[p], slice_t[p + 1]);
    k = first_overlap(i, j, window, slice_end[p], slice_end[p + 1]);
  }
  if (k <= 0) return k == 0 ? 0 : kInf;
  // A turning agent advances from its sample before the bracket: one sine and cosine.
  const double t_before = (k - 1) * dt;
  auto pose = [&](std::uint32_t x, double t) {
    if (!roads[x].points.empty()) return pose_along(x, t);
    return turning[x] ? advanced(sample_row(x)[k - 1], advance_over(agents[x], t - t_before))
                      : pose_at(agents[x], t);
  };
  return bisect(k, [&](double t) {
    return poses_overlap(agents[i], pose(i, t), agents[j], pose(j, t));
  });
}

void ConflictDetector::Impl::record_hot(double t, int a, int b, double ttc) {
  const auto [it, inserted] = open_index.try_emplace(pair_key(a, b), open.size());
  if (inserted) {
    Episode e;
    e.a = a;
    e.b = b;
    e.t_first = t;
    e.min_ttc = kInf;
    open.push_back({e, step_count});
  }
  OpenEpisode& o = open[it->second];
  o.hot_step = step_count;
  o.episode.t_last = t;
  if (ttc < o.episode.min_ttc) {
    o.episode.min_ttc = ttc;
    o.episode.t_min_ttc = t;
  }
  if (ttc == 0 && !o.episode.contact) {
    o.episode.contact = true;
    o.episode.t_contact = t;
  }
}

std::vector<Episode> ConflictDetector::Impl::close_cleared(double t) {
  std::vector<Episode> closed;
  for (std::size_t k = 0; k < open.size();) {
    const OpenEpisode& o = open[k];
    const bool present = seen[static_cast<std::size_t>(o.episode.a)] == step_count &&
                         seen[static_cast<std::size_t>(o.episode.b)] == step_count;
    const bool cleared =
        o.hot_step != step_count && t - o.episode.t_last >= config.grace - kTimeSlack;
    if (present && !cleared) {
      ++k;
      continue;
    }
    closed.push_back(o.episode);
    open_index.erase(pair_key(o.episode.a, o.episode.b));
    if (k + 1 != open.size()) {
      open[k] = open.back();
      open_index[pair_key(open[k].episode.a, open[k].episode.b)] = k;
    }
    open.pop_back();
  }
  sort_episodes(closed);
  return closed;
}

std::vector<Episode> ConflictDetector::Impl::step(double t,
                                                  std::span<const AgentSnapshot> snapshot,
                                                  const PairFilter* filter,
                                                  const PathSource* paths) {
  assert(t > last_t && "step times increase");
  last_t = t;
  ++step_count;
  prepare(snapshot, paths);
  broad.find(handles, aabbs, candidates);
  narrow_pairs = 0;
  filtered_pairs = 0;
  for (const auto& [x, y] : candidates) {
    bool meet = false;  // within one time slice
    for (std::size_t p = 0; p < kSlices; ++p) {
      meet |= overlap(slice_boxes[x][p], slice_boxes[y][p]);
    }
    if (!meet) continue;
    if (filter != nullptr && !filter->may_meet(handles[x], handles[y])) {
      ++filtered_pairs;
      continue;
    }
    ++narrow_pairs;
    // The lower handle first: the arithmetic, and so the result, does not depend on the
    // order of the snapshot.
    const bool swap = handles[x] > handles[y];
    const std::uint32_t i = swap ? y : x;
    const std::uint32_t j = swap ? x : y;
    const double ttc = time_to_collision(i, j);  // 0 exactly when the boxes overlap now
    if (ttc < config.ttc_threshold || ttc == 0) {
      record_hot(t, handles[i], handles[j], ttc);
    }
  }
  return close_cleared(t);
}

std::vector<Episode> ConflictDetector::Impl::flush() {
  std::vector<Episode> closed;
  closed.reserve(open.size());
  for (const OpenEpisode& o : open) closed.push_back(o.episode);
  open.clear();
  open_index.clear();
  sort_episodes(closed);
  return closed;
}

ConflictDetector::ConflictDetector(DetectorConfig config)
    : impl_(std::make_unique<Impl>(config)) {}
ConflictDetector::~ConflictDetector() = default;
ConflictDetector::ConflictDetector(ConflictDetector&&) noexcept = default;
ConflictDetector& ConflictDetector::operator=(ConflictDetector&&) noexcept = default;

std::vector<Episode> ConflictDetector::step(double t, std::span<const AgentSnapshot> agents,
                                            const PairFilter* filter, const PathSource* paths) {
  return impl_->step(t, agents, filter, paths);
}
std::vector<Episode> ConflictDetector::flush() { return impl_->flush(); }
std::size_t ConflictDetector::open_episodes() const { return impl_->open.size(); }

std::vector<std::pair<int, int>> ConflictDetector::open_pairs() const {
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(impl_->open.size());
  for (const OpenEpisode& o : impl_->open) pairs.emplace_back(o.episode.a, o.episode.b);
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}
std::vector<Episode> ConflictDetector::open_episode_list() const {
  std::vector<Episode> episodes;
  episodes.reserve(impl_->open.size());
  for (const OpenEpisode& o : impl_->open) episodes.push_back(o.episode);
  sort_episodes(episodes);
  return episodes;
}
std::size_t ConflictDetector::last_narrow_pairs() const { return impl_->narrow_pairs; }
std::size_t ConflictDetector::last_filtered_pairs() const { return impl_->filtered_pairs; }
const DetectorConfig& ConflictDetector::config() const { return impl_->config; }
double ConflictDetector::prediction_span() const { return impl_->span; }

}  // namespace fraccol::risk
