// Fast kernel: blocked arclength intervals per sample, then one comparison per rollout.
//
// On path segment j the responder's centre is c(s) = start_j + (s − s0_j)·e_j with a fixed
// heading, so on each separating axis a the centre distance projects linearly in s and the
// separating-axis condition |(c(s) − c_I)·a| < R_a − kTouchTolerance (boxes_overlap's
// definition) is an open interval of s. The four axes'
// intervals intersect to the exact set of s at which boxes_overlap() is true on segment j.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "fraccol/risk/rollout_kernel.h"

namespace fraccol::risk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMargin = 1e-6;  // [m] slack on pruning bounds only, never on intervals

Vec2 normal_of(const Vec2& d) { return Vec2(-d.y(), d.x()); }

// Arclength range reachable by any of the motions at each sample: motions are monotone in
// s, so a lower bound is the logged s at the earliest reaction; an upper bound is each
// reacted motion's no-braking continuation s0 + v0·(t − t_react), maximised in closed form.
struct ReachBounds {
  double t_first_react = kInf;
  double s_first_react = 0;
  double offset = -kInf;  // max over motions of s0 − v0·(t_react − t0)
  double speed = 0;       // max over motions of v0
  double t0 = 0;

  double lo(const RolloutSetup& setup, std::size_t k) const {
    return setup.times[k] < t_first_react ? setup.s_logged[k] : s_first_react;
  }
  double hi(const RolloutSetup& setup, std::size_t k) const {
    return std::max(setup.s_logged[k], offset + speed * (setup.times[k] - t0));
  }
};

ReachBounds reach_bounds(const RolloutSetup& setup, std::span<const ResponderMotion> motions) {
  ReachBounds b;
  b.t0 = setup.times.front();
  for (const ResponderMotion& m : motions) {
    if (!std::isfinite(m.t_react)) continue;
    if (m.t_react < b.t_first_react) {
      b.t_first_react = m.t_react;
      b.s_first_react = m.s0;
    }
    b.offset = std::max(b.offset, m.s0 - m.v0 * (m.t_react - b.t0));
    b.speed = std::max(b.speed, m.v0);
  }
  return b;
}

double distance_to_segment(const Vec2& p, const PathSegment& seg, double s_a, double s_b) {
  const double along = std::clamp((p - seg.start).dot(seg.direction), s_a - seg.s0, s_b - seg.s0);
  return (seg.start + along * seg.direction - p).norm();
}

double half_diagonal(double length, double width) { return 0.5 * std::hypot(length, width); }

// Open interval of σ = s − s0 on which |d0·a + σ·(e·a)| < r.
bool axis_interval(double d0a, double ea, double r, double& lo, double& hi) {
  if (std::abs(ea) < 1e-14) return std::abs(d0a) < r;
  double a = (-r - d0a) / ea;
  double b = (r - d0a) / ea;
  if (a > b) std::swap(a, b);
  lo = std::max(lo, a);
  hi = std::min(hi, b);
  return lo < hi;
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// One segment's overlap interval for the last initiator box it was computed for: a stopped or
// repeating initiator gives the same box at many samples, and the interval depends on nothing
// else (the reach bounds only decide which segments are looked at).
struct SegmentMemo {
  Vec2 center = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  double heading = 0;
  double lo = 0, hi = 0;  // of σ = s − s0
  bool ok = false;
};

// Open interval of σ on segment `seg` at which the responder overlaps initiator box `ib`
// (heading vector u); false when empty. On axis a ∈ {u, w, e, n} (w, n the normals of u, e)
// the radius is ½(L_I·|u·a| + W_I·|w·a| + L_R·|e·a| + W_R·|n·a|) − kTouchTolerance. Of the
// sixteen dot products four differ, each computed once, bit for bit as the plain one: a
// vector's dot with its own normal is exactly 0 (so is e·n), its normal's with itself is its
// own (the same two products summed), and between the boxes |e·u| = |n·w| = |u·e| and
// |e·w| = |n·u| = |w·e| (IEEE products commute, and a difference rounds to the negation of
// the reversed difference); a zero term leaves a sum of non-negative terms as it was.
bool segment_interval(const RolloutSetup& setup, const OrientedBox& ib, const Vec2& u,
                      const PathSegment& seg, double& lo, double& hi) {
  const Trajectory& r = setup.conflict->responder;
  const Vec2 w = normal_of(u);
  const Vec2& e = seg.direction;
  const Vec2 n = normal_of(e);
  const Vec2 d0 = seg.start - ib.center;
  const double uu = std::abs(u.dot(u)), ee = std::abs(e.dot(e));
  const double c = u.dot(e), s = w.dot(e);
  const double ac = std::abs(c), as = std::abs(s);
  const double along_e = ib.length * ac + ib.width * as;  // the initiator's extent on e
  const double along_n = ib.length * as + ib.width * ac;  // on n
  lo = -kInf;
  hi = kInf;
  // The axes in the order u, w, e, n, each sum in the plain formula's order.
  return axis_interval(d0.dot(u), c,
                       0.5 * (ib.length * uu + r.length * ac + r.width * as) - kTouchTolerance,
                       lo, hi) &&
         axis_interval(d0.dot(w), s,
                       0.5 * (ib.width * uu + r.length * as + r.width * ac) - kTouchTolerance,
                       lo, hi) &&
         axis_interval(d0.dot(e), ee, 0.5 * (along_e + r.length * ee) - kTouchTolerance, lo,
                       hi) &&
         axis_interval(d0.dot(n), 0.0, 0.5 * (along_n + r.width * ee) - kTouchTolerance, lo, hi);
}

// Broad phase of BlockedScan::append: given segment j out of `reach` of `p`, the last
// segment up to j_end that is surely out of reach too. The path is no longer than its
// arclength, so from the start q of segment j + 1 every point within arclength σ of it lies
// at least |p − q| − σ from p: the segments that end within σ = |p − q| − reach of q are
// skipped. The margins cover rounding and the gaps of at most 1e-9 rad × length that merging
// nearly collinear steps leaves between segments (path.h); a skipped segment would have been
// skipped by the exact test, so the intervals are the same.
std::size_t last_out_of_reach(const Path& path, std::size_t j, const Vec2& p, double reach,
                              std::size_t j_end) {
  if (j + 1 >= j_end) return j;
  const PathSegment& next = path.segments()[j + 1];
  const double slack = (next.start - p).norm() - reach;
  if (!(slack > 1e-3)) return j;
  const double s_far = next.s0 + slack * (1 - 1e-6) - 1e-3;
  if (j_end + 1 < path.segments().size() && s_far >= path.segments()[j_end + 1].s0) return j_end;
  const std::size_t last = path.segment_index(s_far, j + 1);
  if (last <= j + 1) return j;
  return last > j_end ? j_end : last - 1;  // `last` itself may reach
}

// The arclength span [a, b] of the segments within reach of a box (those the exact distance
// test keeps); empty while a > b.
struct Span {
  double a = kInf, b = -kInf;
};

// Just below the lowest arclength x of a segment past the first (x > 0): the open bound
// std::nextafter(x, −∞), without the call.
double just_below(double x) {
  return x > 0 && std::isfinite(x) ? std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) - 1)
                                   : std::nextafter(x, -kInf);
}

// Blocked intervals sample by sample, carrying from one sample to the next what does not
// change much: the boxes' reach, the segments where the last sample's range began and ended
// (searches start there), and each segment's interval for the last box it was computed for.
class BlockedScan {
 public:
  explicit BlockedScan(const RolloutSetup& setup)
      : setup_(setup),
        reach_(half_diagonal(setup.conflict->initiator.length, setup.conflict->initiator.width) +
               half_diagonal(setup.conflict->responder.length, setup.conflict->responder.width)),
        memo_(setup.path.segments().size()) {}

  /// Appends sample k's merged intervals within arclengths [s_lo, s_hi] to `out` (which may
  /// hold earlier samples' intervals); `core`, when given, receives the span of the segments
  /// that passed the distance test.
  void append(std::size_t k, double s_lo, double s_hi, std::vector<Interval>& out,
              Span* core = nullptr);

 private:
  const RolloutSetup& setup_;
  double reach_;
  std::size_t j_lo_ = 0, j_hi_ = 0;
  std::vector<SegmentMemo> memo_;  // one per path segment
};

void BlockedScan::append(std::size_t k, double s_lo, double s_hi, std::vector<Interval>& out,
                         Span* core) {
  const std::size_t first = out.size();
  const RolloutSetup& setup = setup_;
  const OrientedBox& ib = setup.initiator_boxes[k];
  const Vec2& u = setup.initiator_axes[k];
  const auto& segments = setup.path.segments();
  const std::size_t j_end = j_hi_ = setup.path.segment_index(s_hi + kMargin, j_hi_);
  j_lo_ = setup.path.segment_index(s_lo - kMargin, j_lo_);
  for (std::size_t j = j_lo_; j <= j_end; ++j) {
    const PathSegment& seg = segments[j];
    if (distance_to_segment(ib.center, seg, std::max(seg.s0, s_lo - kMargin),
                            std::min(seg.s1, s_hi + kMargin)) >= reach_) {
      j = last_out_of_reach(setup.path, j, ib.center, reach_, j_end);
      continue;
    }
    if (core) {
      core->a = std::min(core->a, seg.s0);
      core->b = std::max(core->b, seg.s1);
    }
    SegmentMemo& m = memo_[j];
    if (!same_bits(m.center.x(), ib.center.x()) || !same_bits(m.center.y(), ib.center.y()) ||
        !same_bits(m.heading, ib.heading)) {
      m.center = ib.center;
      m.heading = ib.heading;
      m.ok = segment_interval(setup, ib, u, seg, m.lo, m.hi);
    }
    if (!m.ok) continue;
    double lo = m.lo + seg.s0;
    double hi = m.hi + seg.s0;
    // A segment owns [s0, s1): the first extends backwards, the last forwards, and a
    // closed lower end becomes the open bound just below it.
    if (j > 0 && lo < seg.s0) lo = just_below(seg.s0);
    hi = std::min(hi, seg.s1);
    if (lo >= hi) continue;
    if (out.size() > first && lo < out.back().hi) {
      out.back().hi = std::max(out.back().hi, hi);
    } else {
      out.push_back({lo, hi});
    }
  }
}

// Where a motion's arclength can be blocked, per sample: the lowest blocked arclength of
// every sample range [k, k + 2^p), so that one comparison rules out a whole range, and of
// every suffix [k, n).
class LowestBlocked {
 public:
  explicit LowestBlocked(std::vector<double> low) : floor_(low.size() + 1, kInf) {
    for (std::size_t k = low.size(); k-- > 0;) floor_[k] = std::min(floor_[k + 1], low[k]);
    levels_.push_back(std::move(low));
    for (std::size_t w = 1; 2 * w <= levels_[0].size(); w *= 2) {
      const std::vector<double>& prev = levels_.back();
      std::vector<double> next(prev.size() - w);
      for (std::size_t k = 0; k < next.size(); ++k) next[k] = std::min(prev[k], prev[k + w]);
      levels_.push_back(std::move(next));
    }
  }

  /// First sample j in [k, n] from which no interval starts below s: arclength never
  /// decreases, so a motion whose final arclength is s cannot hit from j on.
  std::size_t none_below(std::size_t k, double s) const {
    return static_cast<std::size_t>(
        std::lower_bound(floor_.begin() + static_cast<std::ptrdiff_t>(k), floor_.end() - 1, s,
                         [](double f, double x) { return f < x; }) -
        floor_.begin());
  }

  /// First sample j in [k, end) at which the arclength bound s_ref + v·(t_j − t_ref) (which
  /// grows with j) may exceed the lowest blocked arclength; `end` when there is none.
  std::size_t next_candidate(const std::vector<double>& times, std::size_t k, std::size_t end,
                             double s_ref, double t_ref, double v) const {
    const auto bound = [&](std::size_t j) { return s_ref + v * (times[j] - t_ref) + kMargin; };
    // Range [k, k + 2^p) is free when the bound at its end cannot reach its lowest blocked
    // arclength. The range size is kept from one skip to the next and grown or shrunk by
    // one level at a time (a gallop), so a long free stretch costs O(log n) tests in all.
    const auto free = [&](std::size_t p) {
      return k + (std::size_t{1} << p) <= end &&
             levels_[p][k] >= bound(k + (std::size_t{1} << p) - 1);
    };
    std::size_t p = 0;
    while (k < end) {
      const double b = bound(k);
      if (levels_[0][k] < b) return k;
      if (b <= floor_[k]) {
        // Nothing from k on starts below floor_[k]: every sample whose bound stays at or
        // below it is free. The bound grows by v·Δt a sample, so the first that exceeds it
        // is where that says, give or take the rounding that the comparisons below correct
        // (for a standing initiator this is the only step).
        const double f = floor_[k];
        std::size_t j = end;
        if (k + 1 < end) {
          const double samples = std::ceil((f - b) / (v * (times[k + 1] - times[k])));
          if (samples < static_cast<double>(end - k)) {
            j = k + std::max<std::size_t>(1, static_cast<std::size_t>(samples));
          }
        }
        while (j > k + 1 && bound(j - 1) > f) --j;
        while (j < end && bound(j) <= f) ++j;
        k = j;
        continue;
      }
      while (p + 1 < levels_.size() && free(p + 1)) ++p;
      while (p > 0 && !free(p)) --p;
      k += std::size_t{1} << p;
    }
    return end;
  }

 private:
  std::vector<std::vector<double>> levels_;  // levels_[p][k] = min of low over [k, k + 2^p)
  std::vector<double> floor_;                // floor_[k] = min of low over [k, n)
};

}  // namespace

std::optional<Interval> segment_blocked(const RolloutSetup& setup, std::size_t k,
                                        std::size_t j) {
  Interval iv{};
  if (!segment_interval(setup, setup.initiator_boxes[k], setup.initiator_axes[k],
                        setup.path.segments()[j], iv.lo, iv.hi)) {
    return std::nullopt;
  }
  return iv;
}

std::vector<Interval> blocked_intervals(const RolloutSetup& setup, std::size_t k, double s_lo,
                                        double s_hi) {
  std::vector<Interval> out;
  BlockedScan(setup).append(k, s_lo, s_hi, out);
  return out;
}

// Every sample's blocked intervals for motions within one reach, with what the search needs.
struct FastKernel::Table {
  ReachBounds bounds;
  std::vector<Interval> intervals;  // those of sample k are [begin[k], begin[k+1])
  std::vector<std::size_t> begin;
  std::optional<LowestBlocked> lowest;
  std::size_t logged_hit = 0;  // first sample at which the logged arclength is blocked

  std::span<const Interval> blocked(std::size_t k) const {
    return std::span<const Interval>(intervals.data() + begin[k], begin[k + 1] - begin[k]);
  }
};

namespace {

bool inside(std::span<const Interval> ivs, double s) {
  bool in = false;
  for (const Interval& iv : ivs) in |= (s > iv.lo) & (s < iv.hi);
  return in;
}

// True when every motion of `b` reaches no farther than those of `a` allow, up to the slack
// that the interval search adds to its range anyway.
bool covers(const ReachBounds& a, const ReachBounds& b, double t_last) {
  const bool lo = b.t_first_react >= a.t_first_react && b.s_first_react >= a.s_first_react;
  const double hi_gap =
      (b.offset - a.offset) + std::max(0.0, b.speed - a.speed) * (t_last - a.t0);
  return lo && (b.offset == -kInf || hi_gap <= kMargin / 2);
}

}  // namespace

namespace {

std::shared_ptr<const FastKernel::Table> build_table(const RolloutSetup& setup,
                                                     const ReachBounds& bounds) {
  auto table = std::make_shared<FastKernel::Table>();
  FastKernel::Table& t = *table;
  const std::size_t samples = setup.times.size();
  t.bounds = bounds;
  t.begin.assign(samples + 1, 0);
  BlockedScan scan(setup);
  // A box that repeats (a stopped initiator) has the same segments within reach at every
  // sample: once their whole span lies inside a sample's arclength range, the clamping to
  // that range changes none of their distances, and no other segment can pass, so the
  // sample's intervals are those of the whole path, computed once per repeated box.
  std::optional<std::size_t> repeated;  // sample whose box `whole` was computed for
  std::vector<Interval> whole;
  Span span;
  const auto same_box = [&](std::size_t a, std::size_t b) {
    const OrientedBox& x = setup.initiator_boxes[a];
    const OrientedBox& y = setup.initiator_boxes[b];
    return same_bits(x.center.x(), y.center.x()) && same_bits(x.center.y(), y.center.y()) &&
           same_bits(x.heading, y.heading);
  };
  for (std::size_t k = 0; k < samples; ++k) {
    t.begin[k] = t.intervals.size();
    const double lo = bounds.lo(setup, k), hi = bounds.hi(setup, k);
    if (k > 0 && same_box(k, k - 1)) {
      if (!repeated || !same_box(*repeated, k)) {
        whole.clear();
        span = Span{};
        scan.append(k, -kInf, kInf, whole, &span);
        repeated = k;
      }
      if (lo - kMargin <= span.a && span.b <= hi + kMargin) {
        t.intervals.insert(t.intervals.end(), whole.begin(), whole.end());
        continue;
      }
    }
    scan.append(k, lo, hi, t.intervals);
  }
  t.begin[samples] = t.intervals.size();
  // low[k]: no interval of sample k starts below it (+∞: none).
  std::vector<double> low(samples, kInf);
  for (std::size_t k = 0; k < samples; ++k) {
    for (const Interval& iv : t.blocked(k)) low[k] = std::min(low[k], iv.lo);
  }
  t.lowest.emplace(std::move(low));
  t.logged_hit = samples;
  for (std::size_t k = 0; k < samples && t.logged_hit == samples; ++k) {
    if (!t.blocked(k).empty() && inside(t.blocked(k), setup.s_logged[k])) t.logged_hit = k;
  }
  return table;
}

}  // namespace

FastKernel::FastKernel(const RolloutSetup& setup, std::span<const ResponderMotion> reach_of)
    : setup_(&setup), table_(build_table(setup, reach_bounds(setup, reach_of))) {}

FastKernel::~FastKernel() = default;

std::vector<int> first_hits_fast(const RolloutSetup& setup,
                                 std::span<const ResponderMotion> motions) {
  return FastKernel(setup, motions).first_hits(motions);
}

std::vector<int> FastKernel::first_hits(std::span<const ResponderMotion> motions) const {
  const RolloutSetup& setup = *setup_;
  const std::size_t n = motions.size();
  std::vector<int> hits(n, -1);
  if (n == 0) return hits;
  const ReachBounds bounds = reach_bounds(setup, motions);
  const std::shared_ptr<const Table> own =
      covers(table_->bounds, bounds, setup.times.back()) ? table_ : build_table(setup, bounds);
  const Table& table = *own;
  const LowestBlocked& lowest = *table.lowest;
  const auto blocked = [&](std::size_t k) { return table.blocked(k); };
  const std::size_t logged_hit = table.logged_hit;
  const double t_last = setup.times.back();
  // Samples up to the reaction (t_k ≤ t_react) replay the log; grids run hrt-major, so
  // consecutive motions mostly share their reaction time and its first reacted sample.
  double last_react = std::numeric_limits<double>::quiet_NaN();
  std::size_t reacted = 0;
  for (std::size_t m = 0; m < n; ++m) {
    const ResponderMotion& motion = motions[m];
    if (!same_bits(motion.t_react, last_react)) {
      last_react = motion.t_react;
      reacted = static_cast<std::size_t>(
          std::upper_bound(setup.times.begin(), setup.times.end(), motion.t_react) -
          setup.times.begin());
    }
    if (logged_hit < reacted) {
      hits[m] = static_cast<int>(logged_hit);
      continue;
    }
    // From the first sample at which floor ≥ the final arclength on, it cannot hit.
    const double s_final = motion_s(motion, t_last, setup.s_logged.back());
    const std::size_t end = lowest.none_below(reacted, s_final);
    // After the reaction speed never grows, so s(t) ≤ s_ref + v_ref·(t − t_ref) from any
    // point (t_ref, s_ref, v_ref) of the motion: samples the line cannot reach are skipped.
    double t_ref = motion.t_react, s_ref = motion.s0, v_ref = motion.v0;
    for (std::size_t k = reacted; k < end; ++k) {
      k = lowest.next_candidate(setup.times, k, end, s_ref, t_ref, v_ref);
      if (k >= end) break;
      const double t = setup.times[k];
      const double s = motion_s(motion, t, setup.s_logged[k]);
      if (inside(blocked(k), s)) {
        hits[m] = static_cast<int>(k);
        break;
      }
      t_ref = t;
      s_ref = s;
      v_ref = motion_v(motion, t, setup.logged);
    }
  }
  return hits;
}

}  // namespace fraccol::risk
