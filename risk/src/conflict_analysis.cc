#include "fraccol/risk/conflict_analysis.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "fraccol/risk/agent.h"
#include "fraccol/risk/geometry.h"
#include "fraccol/risk/measurement_noise.h"

namespace fraccol::risk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = std::numbers::pi / 180;

// --- Time grid and TTC -------------------------------------------------------------------
// Logs sampled finer than this are analysed at this step; it bounds the cost of long logs.
constexpr double kMinGridStep = 0.01;  // [s]
// Constant-velocity TTC is searched over this horizon; it must exceed kReactionTtc.
constexpr double kTtcHorizon = 5.0;  // [s]
constexpr double kTtcStep = 0.05;    // [s]
// Conflict onset t0: first TTC below SUMO SSM's default threshold (taxonomy.md (a) [V]).
constexpr double kOnsetTtc = 3.0;  // [s]
// "Comes into view with TTC < 4 s": PoR cue of rear-end types 1 and 3 (taxonomy.md (a)), and
// the fallback cue whenever a type's own cue is not found in the logs.
constexpr double kReactionTtc = 4.0;  // [s]
// The manoeuvre behind a conflict is looked for this long before t0: a lane change takes
// about 3–6 s, so 5 s covers its start for onsets early in the manoeuvre.
constexpr double kLookback = 5.0;  // [s]
// Braking that leads into a rear-end conflict is looked for within 3 s of t0 (the window of
// taxonomy.md #4, "a > 0 within 3 s of t0", applied to the lead's braking as well).
constexpr double kBrakeLookback = 3.0;  // [s]
// A turner is usually mid-turn at closest approach; its turn is measured this long past it.
constexpr double kTurnCompletion = 2.0;  // [s]

// --- Heading bands at t0 (taxonomy.md (a): SSAM 30° and 80° [V], 150° [P]) ------------------
// Below 30° same direction; 30–80° lane-change/angle; 80–150° crossing; above 150° opposite.
constexpr double kSameDirectionMax = 30 * kDeg;
constexpr double kCrossingMin = 80 * kDeg;
constexpr double kOppositeMin = 150 * kDeg;

// --- Lateral motion -----------------------------------------------------------------------
// Lateral speed toward the other's path that marks a lane change under way (taxonomy.md #7).
constexpr double kLateralSpeedCue = 0.3;  // [m/s]
// A lateral manoeuvre of at least half a 3–3.75 m lane is a lane change.
constexpr double kLaneChangeOffset = 1.5;  // [m]
// Once the type is known, the smallest lateral offset that identifies the agent who moved:
// the drift cue of taxonomy.md #11 (offset > 0.3 m).
constexpr double kEncroachmentOffset = 0.3;  // [m]
// Relative lateral motion alone cannot tell who moved (it is symmetric); the agent whose
// heading varied by at least this much more than the other's is the one whose path changed.
constexpr double kMinHeadingExcursion = 1 * kDeg;
// Cut-in: the changer ends ahead with a gap below max(10 m, 1 s · v_R) (taxonomy.md #8).
constexpr double kCutInMinGap = 10.0;  // [m]
constexpr double kCutInGapTime = 1.0;  // [s]

// --- Longitudinal motion --------------------------------------------------------------------
constexpr double kStoppedSpeed = 0.5;          // [m/s] lead stopped, taxonomy.md #1
constexpr double kDecelerating = -2.0;         // [m/s²] lead decelerating, taxonomy.md #2
constexpr double kUnexpectedBraking = -3.0;    // [m/s²] initiator rule 3, taxonomy.md (a)
// Braking starts where the deceleration leaves the |a| < 0.5 m/s² band that taxonomy.md #3
// counts as steady speed.
constexpr double kBrakeOnset = -0.5;  // [m/s²]

// --- Turns ----------------------------------------------------------------------------------
// Yaw rate that marks a turn under way: 0.1 rad/s is well above lane-keeping corrections.
constexpr double kTurnYawRateCue = 0.1;  // [rad/s]
// A turn across a path changes heading by more than 45°; "straight" stays within 20°.
constexpr double kTurnMin = 45 * kDeg;
constexpr double kStraightMaxTurn = 20 * kDeg;

// --- Further types (issue 18) ----------------------------------------------------------------
// A turn of more than 150° (the opposite band) is a U-turn (taxonomy #22).
constexpr double kUTurnMin = 150 * kDeg;
// Reverse motion beyond the stopped band (taxonomy #23: negative speed).
constexpr double kBackingSpeed = -kStoppedSpeed;  // [m/s]
// A lane change begun from v ≈ 0 is a pull-out (taxonomy #10: departs from v ≈ 0).
constexpr double kPullOutSpeed = 0.5;  // [m/s]
// Taxonomy #4: the lead's a > 0 within 3 s before its braking, taken as a speed gain of at
// least 2 m/s there: a car pulling away from a stop or a slower speed. SUMO's drivers vary
// their speed by ±1 m/s while holding it (Krauss's dawdling), which is not accelerating.
constexpr double kAccelerationGain = 2.0;  // [m/s]

// --- Corridors ------------------------------------------------------------------------------
// A VRU within 0.5 m of the vehicle's corridor, heading in (taxonomy.md #26).
constexpr double kVruCorridorMargin = 0.5;  // [m]
// "Heading in": closing on the vehicle's path faster than this, well below a walking pace
// (~1.2–1.5 m/s) yet above what rounding in a rotated log produces.
constexpr double kVruApproachSpeed = 0.1;  // [m/s]
// At a crossing the responder can first tell the initiator will not stop about 1 s before it
// enters the responder's path (the stop-line cue of taxonomy.md #20 without a stop line).
constexpr double kEntryWarning = 1.0;  // [s]

// ============================================================================================
// Time grid

struct Grid {
  double begin = 0;
  double step = kTtcStep;
  std::size_t size = 1;

  double t(std::size_t k) const { return begin + step * static_cast<double>(k); }
  std::size_t index_at(double time) const {
    const double k = std::round((time - begin) / step);
    return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(size - 1)));
  }
};

double finest_sample_step(const Trajectory& x) {
  double step = kInf;
  for (std::size_t i = 1; i < x.samples.size(); ++i) {
    step = std::min(step, x.samples[i].t - x.samples[i - 1].t);
  }
  return step;
}

// The union of both logged spans at the finer of the two sample steps.
Grid make_grid(const Trajectory& a, const Trajectory& b) {
  Grid grid;
  grid.begin = std::min(a.t_begin(), b.t_begin());
  const double end = std::max(a.t_end(), b.t_end());
  const double finest = std::min(finest_sample_step(a), finest_sample_step(b));
  if (std::isfinite(finest)) grid.step = std::max(kMinGridStep, finest);
  grid.size = static_cast<std::size_t>(std::floor((end - grid.begin) / grid.step + 1e-9)) + 1;
  return grid;
}

// First k in [from, to] with pred(k).
template <class Pred>
std::optional<std::size_t> first_index(std::size_t from, std::size_t to, Pred pred) {
  for (std::size_t k = from; k <= to; ++k) {
    if (pred(k)) return k;
  }
  return std::nullopt;
}

// Earliest j <= k such that pred holds on all of [j, k] (pred(k) is assumed to hold).
template <class Pred>
std::size_t run_start(std::size_t k, Pred pred) {
  while (k > 0 && pred(k - 1)) --k;
  return k;
}

// Latest j >= k, j < end, such that pred holds on all of [k, j].
template <class Pred>
std::size_t run_end(std::size_t k, std::size_t end, Pred pred) {
  while (k + 1 < end && pred(k + 1)) ++k;
  return k;
}

// k in [from, to] maximising f(k).
template <class F>
std::size_t arg_max(std::size_t from, std::size_t to, F f) {
  std::size_t best = from;
  for (std::size_t k = from + 1; k <= to; ++k) {
    if (f(k) > f(best)) best = k;
  }
  return best;
}

// ============================================================================================
// Both agents on the grid, computed once: states, heading unit vectors, rates.

Vec2 position(const AgentState& s) { return {s.x, s.y}; }

// Equal bit for bit (−0 is not +0): what lets a value computed from them be reused exactly.
bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool same_bits(const Vec2& a, const Vec2& b) {
  return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y());
}

bool logged_at(const Trajectory& x, double t) {
  constexpr double kSlack = 1e-9;  // [s] grid times are sums of steps
  return t >= x.t_begin() - kSlack && t <= x.t_end() + kSlack;
}

// One agent sampled on the grid. Rates at grid index k are those over [t_k, t_{k+1}], like
// the lateral speed, and are read at its midpoint: a grid time that rounds just below a
// sample time would otherwise pick up the sample interval before it. 0 outside the log.
struct GridSeries {
  std::vector<AgentState> state;  // state_at(t_k)
  std::vector<Vec2> u;            // direction(state[k].heading)
  std::vector<char> logged;       // logged_at(t_k)
  std::vector<double> accel;      // [m/s²]
  std::vector<double> yaw_rate;   // [rad/s]
};

GridSeries grid_series(const Trajectory& x, const Grid& grid) {
  GridSeries g;
  g.state.resize(grid.size);
  g.u.resize(grid.size);
  g.logged.resize(grid.size);
  g.accel.resize(grid.size);
  g.yaw_rate.resize(grid.size);
  // One walk at the grid times (x.state_at), one at the midpoints (x.acceleration_at and
  // x.yaw_rate_at), without vectors of those times.
  // (Through pointers taken once: a store to `logged`, a char, may alias anything, and would
  // have every vector's data pointer loaded again after it.)
  TrajectoryWalk at_times(x), at_midpoints(x);
  AgentState* const state = g.state.data();
  Vec2* const u = g.u.data();
  char* const logged = g.logged.data();
  double* const accel = g.accel.data();
  double* const yaw_rate = g.yaw_rate.data();
  for (std::size_t k = 0; k < grid.size; ++k) {
    const double t = grid.t(k);
    state[k] = at_times.state_at(t);
    // A log that keeps its heading (a straight road) needs one sine and cosine.
    const double h = state[k].heading;
    const bool same = k > 0 && same_bits(h, state[k - 1].heading);
    u[k] = same ? u[k - 1] : direction(h);
    const bool in_log = logged_at(x, t);
    const TrajectoryWalk::Rates rates = at_midpoints.rates_at(t + grid.step / 2);
    accel[k] = in_log ? rates.acceleration : 0;
    yaw_rate[k] = in_log ? rates.yaw_rate : 0;
    logged[k] = in_log;
  }
  return g;
}

// ============================================================================================
// Constant-velocity TTC

// Box of `x` in state `s` with heading vector `u`, moved `tau` seconds ahead at constant
// speed along its heading.
FramedBox box_of(const Trajectory& x, const AgentState& s, const Vec2& u, double tau = 0) {
  return {{position(s) + s.speed * tau * u, s.heading, x.length, x.width}, u};
}

// Where the constant-velocity TTC at one instant stands against the thresholds the analysis
// uses; the TTC itself is never needed.
enum class TtcBand { kContact, kBelowOnset, kBelowReaction, kAbove };

// The summed half extents of the boxes of `a` (heading vector ua) and `b` (ub) along each of
// the face normals ua, ua⊥, ub, ub⊥, less kTouchTolerance: sizes and headings alone fix them.
using FaceReach = std::array<double, 4>;

FaceReach face_reach(const Trajectory& a, const Vec2& ua, const Trajectory& b, const Vec2& ub) {
  const std::array<Vec2, 4> axes = {ua, Vec2(-ua.y(), ua.x()), ub, Vec2(-ub.y(), ub.x())};
  FaceReach q;
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec2& ax = axes[k];
    q[k] = 0.5 * (a.length * std::abs(ua.dot(ax)) + a.width * std::abs(ua.x() * ax.y() - ua.y() * ax.x()) +
                  b.length * std::abs(ub.dot(ax)) + b.width * std::abs(ub.x() * ax.y() - ub.y() * ax.x())) -
           kTouchTolerance;
  }
  return q;
}

// The TTC of the boxes at one instant as the analysis defines it: the first overlap over
// kTtcHorizon on the kTtcStep grid (tau_i = i·kTtcStep), refined by 12 bisections so that
// thresholds on it are not biased by the sampling step. ttc < T follows from the first
// overlapping tau_i alone unless T lies in (tau_{i−1}, tau_i]; then the bisection is run.
//
// The first overlapping tau_i is found without stepping: both boxes translate, so on each of
// the four face normals the centre distance is linear in tau, d(tau) = g + r·tau, and the
// boxes overlap iff |d| < R − kTouchTolerance on all four (R: the summed half extents). That
// gives the candidate taus; a tau within `eps` of a face (eps far above the rounding of
// boxes_overlap) is decided by boxes_overlap itself, so the result is the stepping one's.
class TtcAtInstant {
 public:
  /// `q`: face_reach(a, ua, b, ub).
  TtcAtInstant(const Trajectory& a, const AgentState& sa, const Vec2& ua, const Trajectory& b,
               const AgentState& sb, const Vec2& ub, const FaceReach& q)
      : a_(a), b_(b), sa_(sa), sb_(sb), ua_(ua), ub_(ub), q_(q) {
    const Vec2 va = ua * sa.speed;
    const Vec2 vb = ub * sb.speed;
    const Vec2 d = position(sb) - position(sa);
    const Vec2 r = vb - va;
    const std::array<Vec2, 4> axes = {ua, Vec2(-ua.y(), ua.x()), ub, Vec2(-ub.y(), ub.x())};
    const double scale = std::abs(sa.x) + std::abs(sa.y) + std::abs(sb.x) + std::abs(sb.y) +
                         kTtcHorizon * (std::abs(sa.speed) + std::abs(sb.speed)) + a.length +
                         a.width + b.length + b.width;
    eps_ = 1e-12 + 1e-13 * scale;
    for (std::size_t k = 0; k < 4; ++k) {
      const Vec2& ax = axes[k];
      g_[k] = d.dot(ax);
      r_[k] = r.dot(ax);
    }
  }

  TtcBand band() const {
    if (overlaps(0)) return TtcBand::kContact;
    const int steps = static_cast<int>(std::lround(kTtcHorizon / kTtcStep));
    // Candidate taus: those that may lie inside every face band widened by eps/2.
    double lo = 0, hi = kTtcHorizon + kTtcStep;
    for (std::size_t k = 0; k < 4; ++k) {
      const double q = q_[k] + eps_ / 2;
      if (r_[k] == 0) {
        if (std::abs(g_[k]) >= q) return TtcBand::kAbove;
        continue;
      }
      double t1 = (-q - g_[k]) / r_[k];
      double t2 = (q - g_[k]) / r_[k];
      if (t1 > t2) std::swap(t1, t2);
      lo = std::max(lo, t1);
      hi = std::min(hi, t2);
      if (!(lo < hi)) return TtcBand::kAbove;
    }
    const int first = std::max(1, static_cast<int>(std::floor(lo / kTtcStep)) - 1);
    for (int i = first; i <= steps; ++i) {
      const double tau = i * kTtcStep;
      if (tau > hi + kTtcStep) break;
      if (!overlaps(tau)) continue;
      return band_of_first_overlap(tau);
    }
    return TtcBand::kAbove;
  }

  // boxes_overlap of the boxes moved by tau, decided from the face bands where it is clear
  // by eps/2 (at tau = 0: whether they overlap now).
  bool overlaps(double tau) const {
    double worst = -kInf;
    for (std::size_t k = 0; k < 4; ++k) {
      worst = std::max(worst, std::abs(g_[k] + r_[k] * tau) - q_[k]);
    }
    if (worst >= eps_ / 2) return false;
    if (worst <= -eps_ / 2) return true;
    return overlap(tau);
  }

 private:
  // boxes_overlap of the moved boxes, exactly as the stepping search tests it.
  bool overlap(double tau) const {
    return boxes_overlap(box_of(a_, sa_, ua_, tau), box_of(b_, sb_, ub_, tau));
  }

  TtcBand band_of_first_overlap(double tau) const {
    const auto below = [&](double threshold) {
      if (tau < threshold) return true;
      double lo = tau - kTtcStep;
      if (lo >= threshold) return false;
      constexpr int kBisections = 12;  // refines kTtcStep to about 1e-5 s
      double hi = tau;
      for (int j = 0; j < kBisections; ++j) {
        const double mid = (lo + hi) / 2;
        (overlaps(mid) ? hi : lo) = mid;
      }
      return hi < threshold;
    };
    if (below(kOnsetTtc)) return TtcBand::kBelowOnset;
    return below(kReactionTtc) ? TtcBand::kBelowReaction : TtcBand::kAbove;
  }

  const Trajectory& a_;
  const Trajectory& b_;
  const AgentState& sa_;
  const AgentState& sb_;
  const Vec2& ua_;
  const Vec2& ub_;
  std::array<double, 4> g_{}, r_{};
  FaceReach q_;
  double eps_ = 0;
};

// ============================================================================================
// Paths

// A logged path as a polyline, extended straight past both ends along the first and last
// headings so that points beside it before it starts or after it ends still get an offset.
class PathLine {
 public:
  explicit PathLine(const Trajectory& x)
      : first_dir_(direction(x.samples.front().heading)),
        last_dir_(direction(x.samples.back().heading)) {
    // Points closer than this add no direction information and make segments degenerate.
    constexpr double kMinSpacing = 1e-3;  // [m]
    points_.reserve(x.samples.size());
    pieces_.reserve(x.samples.size());
    points_.push_back(position(x.samples.front()));
    for (std::size_t i = 1; i < x.samples.size(); ++i) {
      const Vec2 p = position(x.samples[i]);
      // The gap to the last point kept is the piece it ends, if it is kept. Eigen's
      // normalized() is seg / norm() where the norm is not 0, as here (> kMinSpacing).
      const Vec2 seg = p - points_.back();
      const double length = seg.norm();
      if (length > kMinSpacing) {
        pieces_.push_back({points_.back(), seg / length, length});
        points_.push_back(p);
      }
    }
    measure_straightness();
    for (std::size_t b = 0; b < pieces_.size(); b += kBlock) {
      const std::size_t e = std::min(pieces_.size(), b + kBlock);
      Block block{kInf, kInf, -kInf, -kInf, b, e};
      for (std::size_t i = b; i <= e; ++i) {
        block.x0 = std::min(block.x0, points_[i].x());
        block.y0 = std::min(block.y0, points_[i].y());
        block.x1 = std::max(block.x1, points_[i].x());
        block.y1 = std::max(block.y1, points_[i].y());
      }
      blocks_.push_back(block);
    }
  }

  /// Bounds [lo, hi] on offset(p) without computing it; infinite unless the path is straight.
  //
  // A straight path (every point within line_error_ of the line L from its first to its last
  // point, every piece and both extensions heading along L within axis_error_) has, near p,
  // every piece's line within tau(p) = line_error_ + 2·axis_error_·(|p − o_L|₁ + span_) of L,
  // and the extended path covers all of L. So the nearest piece lies at |perp_L(p)| ± tau(p),
  // and once |perp_L(p)| > tau(p) every piece puts p on the side of L that perp_L(p) gives.
  std::array<double, 2> offset_bounds(const Vec2& p) const {
    if (!straight_) return {-kInf, kInf};
    const Vec2 d = p - points_.front();
    const double perp = cross(line_dir_, d);
    const double tau = line_error_ + 2 * axis_error_ * (std::abs(d.x()) + std::abs(d.y()) + span_) +
                       1e-9 * (1 + std::abs(p.x()) + std::abs(p.y()));
    if (std::abs(perp) > tau) return {perp - tau, perp + tau};
    return {-std::abs(perp) - tau, std::abs(perp) + tau};
  }

  /// Signed lateral offset of `p` from the path [m], positive to the left of travel: that of
  /// the first piece (front extension, segments in order, back extension) nearest to `p`.
  double offset(const Vec2& p) const {
    double best = kInf;
    double signed_offset = 0;
    // Distance to origin + u·dir for u in [u_min, u_max]; left is taken relative to `dir`.
    auto consider = [&](const Vec2& origin, const Vec2& dir, double u_min, double u_max) {
      const double u = std::clamp((p - origin).dot(dir), u_min, u_max);
      const double d = (p - origin - u * dir).norm();
      if (d < best) {
        best = d;
        signed_offset = cross(dir, p - origin) < 0 ? -d : d;
      }
    };
    // A block's pieces lie in its box, so none is nearer than the box; the farthest corner of
    // any box bounds the nearest distance from above. Blocks that cannot hold the nearest
    // piece are skipped; the rest are visited in order, so the first nearest piece wins as
    // in a scan of every piece.
    double bound2 = kInf;
    for (const Block& b : blocks_) bound2 = std::min(bound2, farthest2(b, p));
    consider(points_.front(), first_dir_, -kInf, 0);
    const double slack = 1e-9 * (1 + std::abs(p.x()) + std::abs(p.y()));
    const double reach = std::min(std::sqrt(bound2), best) + slack;
    for (const Block& b : blocks_) {
      if (nearest2(b, p) > reach * reach) continue;
      for (std::size_t i = b.begin; i < b.end; ++i) {
        consider(pieces_[i].origin, pieces_[i].dir, 0, pieces_[i].length);
      }
    }
    consider(points_.back(), last_dir_, 0, kInf);
    return signed_offset;
  }

 private:
  void measure_straightness() {
    if (points_.size() < 2) return;
    const Vec2 chord = points_.back() - points_.front();
    if (chord.norm() < 1.0) return;  // [m] too short to have a direction worth testing
    line_dir_ = chord.normalized();
    for (const Vec2& p : points_) {
      const Vec2 d = p - points_.front();
      line_error_ = std::max(line_error_, std::abs(cross(line_dir_, d)));
      span_ = std::max(span_, std::abs(d.x()) + std::abs(d.y()));
    }
    // The largest squared error, rooted once: the square root is monotone.
    double axis_error2 = 0;
    const auto along = [&](const Vec2& dir) {
      axis_error2 = std::max(axis_error2, (dir - line_dir_).squaredNorm());
      return dir.dot(line_dir_) > 0.5;
    };
    bool forward = along(first_dir_) && along(last_dir_);
    for (const Piece& piece : pieces_) forward = forward && along(piece.dir);
    axis_error_ = std::sqrt(axis_error2);
    // A bent path gives bounds too wide to decide anything.
    constexpr double kMaxAxisError = 0.01;
    straight_ = forward && axis_error_ < kMaxAxisError;
  }

  static constexpr std::size_t kBlock = 8;
  struct Piece {
    Vec2 origin;
    Vec2 dir;  // unit
    double length;
  };
  struct Block {
    double x0, y0, x1, y1;  // bounding box of its points
    std::size_t begin, end;  // pieces [begin, end)
  };
  // Squared distances from p to the nearest and the farthest point of a block's box.
  static double nearest2(const Block& b, const Vec2& p) {
    const double dx = std::max({b.x0 - p.x(), 0.0, p.x() - b.x1});
    const double dy = std::max({b.y0 - p.y(), 0.0, p.y() - b.y1});
    return dx * dx + dy * dy;
  }
  static double farthest2(const Block& b, const Vec2& p) {
    const double dx = std::max(std::abs(p.x() - b.x0), std::abs(p.x() - b.x1));
    const double dy = std::max(std::abs(p.y() - b.y0), std::abs(p.y() - b.y1));
    return dx * dx + dy * dy;
  }

  std::vector<Vec2> points_;
  std::vector<Piece> pieces_;
  std::vector<Block> blocks_;
  Vec2 first_dir_;
  Vec2 last_dir_;
  bool straight_ = false;  // see offset_bounds
  Vec2 line_dir_ = Vec2::UnitX();
  double line_error_ = 0, axis_error_ = 0, span_ = 0;
};

// Distance from a box to the corridor of half-width `width`/2 around `path` (0 inside).
double corridor_distance(const FramedBox& box, const PathLine& path, double width) {
  double lo = kInf;
  double hi = -kInf;
  for (const Vec2& corner : corners(box)) {
    const double o = path.offset(corner);
    lo = std::min(lo, o);
    hi = std::max(hi, o);
  }
  const double half = width / 2;
  if (lo > half) return lo - half;
  if (hi < -half) return -half - hi;
  return 0;
}

// corridor_distance(box, path, width) <= margin, decided from offset bounds where they tell.
bool corridor_within(const FramedBox& box, const PathLine& path, double width, double margin) {
  // lo and hi of corridor_distance lie in [lo_lower, lo_upper] and [hi_lower, hi_upper].
  double lo_lower = kInf, lo_upper = kInf, hi_lower = -kInf, hi_upper = -kInf;
  const std::array<Vec2, 4> cs = corners(box);
  for (const Vec2& corner : cs) {
    const auto [l, u] = path.offset_bounds(corner);
    lo_lower = std::min(lo_lower, l);
    lo_upper = std::min(lo_upper, u);
    hi_lower = std::max(hi_lower, l);
    hi_upper = std::max(hi_upper, u);
  }
  // Within the margin ⇔ lo ≤ half + margin and hi ≥ −half − margin, up to rounding.
  const double reach = width / 2 + margin;
  const double slack = 1e-9 * (1 + reach);
  if (lo_upper < reach - slack && hi_lower > -reach + slack) return true;
  if (lo_lower > reach + slack || hi_upper < -reach - slack) return false;
  return corridor_distance(box, path, width) <= margin;
}

// ============================================================================================
// The scene: both agents on one grid, with the TTC bands and the conflict window.

// The turn of an agent around the conflict: the run of yaw rate above kTurnYawRateCue that holds
// its fastest turning, and the heading change from its onset to kTurnCompletion after closest
// approach (positive = left).
struct Turn {
  std::optional<std::size_t> onset;
  double angle = 0;  // [rad]
};

struct Scene {
  std::array<const Trajectory*, 2> agent;
  std::array<PathLine, 2> path;
  Grid grid;
  std::array<GridSeries, 2> series;
  std::size_t onset = 0;           // t0
  std::size_t close = 0;           // first overlap at or after t0, else closest approach
  std::size_t window_begin = 0;    // t0 − kLookback
  std::optional<std::size_t> reaction_ttc;  // first TTC < kReactionTtc
  mutable std::array<std::vector<double>, 2> lateral_offset;  // see offsets_from_other_path
  // Per agent, computed on first use: the rules ask for them several times.
  mutable std::array<std::optional<Turn>, 2> turn;                            // turn_of
  mutable std::array<std::optional<std::optional<std::size_t>>, 2> entry;  // corridor_entry
  // The face reach of the last instant ttc_at was asked for, and its heading vectors.
  struct Reach {
    Vec2 ua, ub;
    FaceReach q;
    bool valid = false;
  };
  mutable Reach reach;

  const Trajectory& at(int i) const { return *agent[static_cast<std::size_t>(i)]; }
  const GridSeries& on_grid(int i) const { return series[static_cast<std::size_t>(i)]; }
  double t(std::size_t k) const { return grid.t(k); }
  const AgentState& state(int i, std::size_t k) const { return on_grid(i).state[k]; }
  bool logged(int i, std::size_t k) const { return on_grid(i).logged[k] != 0; }
  bool both_logged(std::size_t k) const { return logged(0, k) && logged(1, k); }
  std::size_t last() const { return grid.size - 1; }
  FramedBox box(int i, std::size_t k) const { return box_of(at(i), state(i, k), on_grid(i).u[k]); }
  // Signed offset of the centre of `who` from the other's path at every grid index, computed
  // on first use (the lateral rules ask for it several times).
  const std::vector<double>& offsets_from_other_path(int who) const {
    std::vector<double>& offset = lateral_offset[static_cast<std::size_t>(who)];
    if (offset.empty()) {
      const PathLine& other_path = path[static_cast<std::size_t>(1 - who)];
      offset.resize(grid.size);
      for (std::size_t k = 0; k < grid.size; ++k) offset[k] = other_path.offset(position(state(who, k)));
    }
    return offset;
  }
  TtcAtInstant ttc_at(std::size_t k) const {
    const Vec2& ua = on_grid(0).u[k];
    const Vec2& ub = on_grid(1).u[k];
    // Logs that keep their headings (straight roads) keep their face reach: computed again
    // only when a heading vector changes (bit for bit).
    if (!reach.valid || !same_bits(ua, reach.ua) || !same_bits(ub, reach.ub)) {
      reach = {ua, ub, face_reach(at(0), ua, at(1), ub), true};
    }
    return TtcAtInstant(at(0), state(0, k), ua, at(1), state(1, k), ub, reach.q);
  }
  TtcBand ttc_band(std::size_t k) const {
    if (!both_logged(k)) return TtcBand::kAbove;  // the TTC is infinite outside a log
    return ttc_at(k).band();
  }
  // boxes_overlap(box(0, k), box(1, k)) where both are logged.
  bool overlapping(std::size_t k) const { return both_logged(k) && ttc_at(k).overlaps(0); }
};

double centre_distance(const Scene& s, std::size_t k) {
  return (position(s.state(0, k)) - position(s.state(1, k))).norm();
}

// Closest approach at or after `from`, over the times both agents are logged.
std::size_t closest_approach(const Scene& s, std::size_t from) {
  std::size_t best = from;
  double best_distance = kInf;
  for (std::size_t k = from; k < s.grid.size; ++k) {
    if (!s.both_logged(k)) continue;
    const double d = centre_distance(s, k);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  return best;
}

Scene make_scene(const Trajectory& a, const Trajectory& b) {
  const Grid grid = make_grid(a, b);
  Scene s{{&a, &b}, {PathLine(a), PathLine(b)}, grid,
          {grid_series(a, grid), grid_series(b, grid)}, 0, 0, 0, std::nullopt, {}, {}, {}, {}};
  // Onset: the first TTC below kOnsetTtc; the first below kReactionTtc comes no later.
  std::optional<std::size_t> onset;
  for (std::size_t k = 0; k < s.grid.size && !onset; ++k) {
    const TtcBand band = s.ttc_band(k);
    if (band == TtcBand::kAbove) continue;
    if (!s.reaction_ttc) s.reaction_ttc = k;
    if (band != TtcBand::kBelowReaction) onset = k;
  }
  s.onset = onset ? *onset : closest_approach(s, 0);
  // Contact: the TTC is 0 exactly when the boxes overlap now.
  const auto contact =
      first_index(s.onset, s.last(), [&](std::size_t k) { return s.overlapping(k); });
  s.close = contact ? *contact : closest_approach(s, s.onset);
  s.window_begin = s.grid.index_at(s.t(s.onset) - kLookback);
  return s;
}

// First time the constant-velocity TTC drops below kReactionTtc; t0 if it never does.
double reaction_ttc_time(const Scene& s) { return s.t(s.reaction_ttc.value_or(s.onset)); }

double cue_time_or_reaction_ttc(const Scene& s, std::optional<std::size_t> cue) {
  return cue ? s.t(*cue) : reaction_ttc_time(s);
}

double heading_gap(const Scene& s, std::size_t k) {
  return std::abs(wrap_angle(s.state(0, k).heading - s.state(1, k).heading));
}

// ============================================================================================
// Features, one per cue

// Heading of `who` at each grid index of [k0, k1] to `visit`, unwrapped along the grid and
// relative to its heading at k0 [rad]; returns the last.
template <class Visit>
double unwrapped_heading(const Scene& s, int who, std::size_t k0, std::size_t k1, Visit visit) {
  double heading = 0;
  visit(heading);
  for (std::size_t k = k0; k < k1; ++k) {
    heading += wrap_angle(s.state(who, k + 1).heading - s.state(who, k).heading);
    visit(heading);
  }
  return heading;
}

// Heading change from k0 to k1, positive to the left [rad].
double heading_change(const Scene& s, int who, std::size_t k0, std::size_t k1) {
  return unwrapped_heading(s, who, k0, k1, [](double) {});
}

// Range of the heading of `who` over the conflict window [rad].
double heading_excursion(const Scene& s, int who) {
  double lo = kInf, hi = -kInf;
  unwrapped_heading(s, who, s.window_begin, s.close, [&](double h) {
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  });
  return hi - lo;
}

// One lateral manoeuvre of `who` toward the other agent's path: the run of lateral speed
// above kLateralSpeedCue that contains its fastest lateral motion in the conflict window.
struct LateralManoeuvre {
  std::size_t onset = 0;    // first grid index of the run
  double displacement = 0;  // lateral motion toward the other's path over the run [m]
};

std::optional<LateralManoeuvre> lateral_manoeuvre(const Scene& s, int who) {
  if (s.grid.size < 2) return std::nullopt;
  const std::vector<double>& offset = s.offsets_from_other_path(who);
  // "Toward" keeps the side the agent started the window on, also once it has crossed over.
  const double side = offset[s.window_begin] < 0 ? -1 : 1;
  const auto toward_speed = [&](std::size_t k) {
    return -side * (offset[k + 1] - offset[k]) / s.grid.step;
  };
  const auto moving = [&](std::size_t k) { return toward_speed(k) > kLateralSpeedCue; };
  const std::size_t last_speed = s.grid.size - 2;
  const std::size_t peak = arg_max(std::min(s.window_begin, last_speed),
                                   std::min(s.close, last_speed), toward_speed);
  if (!moving(peak)) return std::nullopt;
  const std::size_t onset = run_start(peak, moving);
  const std::size_t end = run_end(peak, last_speed + 1, moving) + 1;
  return LateralManoeuvre{onset, -side * (offset[end] - offset[onset])};
}

std::optional<std::size_t> lateral_onset(const Scene& s, int who) {
  const auto manoeuvre = lateral_manoeuvre(s, who);
  if (!manoeuvre) return std::nullopt;
  return manoeuvre->onset;
}

// The agent whose path changed laterally toward the other by at least `min_displacement`:
// the one whose heading varied more (by kMinHeadingExcursion), if its manoeuvre is that large.
std::optional<int> lateral_changer(const Scene& s, double min_displacement) {
  const double e0 = heading_excursion(s, 0);
  const double e1 = heading_excursion(s, 1);
  if (std::abs(e0 - e1) < kMinHeadingExcursion) return std::nullopt;
  const int changer = e0 > e1 ? 0 : 1;
  const auto manoeuvre = lateral_manoeuvre(s, changer);
  if (!manoeuvre || manoeuvre->displacement < min_displacement) return std::nullopt;
  return changer;
}

double acceleration(const Scene& s, int who, std::size_t k) { return s.on_grid(who).accel[k]; }

double yaw_rate(const Scene& s, int who, std::size_t k) { return s.on_grid(who).yaw_rate[k]; }

// Grid index of the strongest deceleration of `who` within kBrakeLookback before t0.
std::size_t strongest_braking(const Scene& s, int who) {
  const std::size_t from = s.grid.index_at(s.t(s.onset) - kBrakeLookback);
  return arg_max(from, s.onset, [&](std::size_t k) { return -acceleration(s, who, k); });
}

// Brake onset: walking back from the strongest braking to where a < kBrakeOnset begins.
std::optional<std::size_t> brake_onset(const Scene& s, int who) {
  const auto braking = [&](std::size_t k) { return acceleration(s, who, k) < kBrakeOnset; };
  const std::size_t hardest = strongest_braking(s, who);
  if (!braking(hardest)) return std::nullopt;
  return run_start(hardest, braking);
}

bool stopped_at(const Scene& s, int who, std::size_t k) {
  return std::abs(s.state(who, k).speed) < kStoppedSpeed;
}

// `who` stands at every logged instant from t0 to the closest approach (or first overlap).
bool stands_throughout(const Scene& s, int who) {
  for (std::size_t k = s.onset; k <= s.close; ++k) {
    if (s.logged(who, k) && !stopped_at(s, who, k)) return false;
  }
  return true;
}

// When `who`, stopped at t0, came to a stop; nullopt if it is moving at t0.
std::optional<std::size_t> stop_index(const Scene& s, int who) {
  const auto stopped = [&](std::size_t k) { return stopped_at(s, who, k); };
  if (!stopped(s.onset)) return std::nullopt;
  return run_start(s.onset, stopped);
}

// Lead: the agent ahead of the other along their mean heading at t0.
int lead_index(const Scene& s) {
  const AgentState sa = s.state(0, s.onset);
  const AgentState sb = s.state(1, s.onset);
  const double mean = sa.heading + wrap_angle(sb.heading - sa.heading) / 2;
  return direction(mean).dot(position(sb) - position(sa)) > 0 ? 1 : 0;
}

// The agent contributing more to the closing speed at t0 (initiator rule 4, "the follower,
// it was closing", generalised to any geometry).
int closer_index(const Scene& s) {
  const AgentState sa = s.state(0, s.onset);
  const AgentState sb = s.state(1, s.onset);
  const Vec2 ab = position(sb) - position(sa);
  if (ab.norm() == 0) return 0;
  const Vec2 u = ab.normalized();
  const double closing_a = sa.speed * direction(sa.heading).dot(u);
  const double closing_b = -sb.speed * direction(sb.heading).dot(u);
  return closing_a >= closing_b ? 0 : 1;
}

Turn compute_turn(const Scene& s, int who) {
  const std::size_t end = s.grid.index_at(s.t(s.close) + kTurnCompletion);
  const auto magnitude = [&](std::size_t k) { return std::abs(yaw_rate(s, who, k)); };
  const std::size_t peak = arg_max(s.window_begin, end, magnitude);
  if (magnitude(peak) <= kTurnYawRateCue) {
    return {std::nullopt, heading_change(s, who, s.window_begin, end)};
  }
  const double sense = yaw_rate(s, who, peak) > 0 ? 1 : -1;
  const std::size_t onset =
      run_start(peak, [&](std::size_t k) { return sense * yaw_rate(s, who, k) > kTurnYawRateCue; });
  return {onset, heading_change(s, who, onset, end)};
}

Turn turn_of(const Scene& s, int who) {
  std::optional<Turn>& turn = s.turn[static_cast<std::size_t>(who)];
  if (!turn) turn = compute_turn(s, who);
  return *turn;
}

// The agent that turned more.
int turner_index(const Scene& s) {
  return std::abs(turn_of(s, 0).angle) >= std::abs(turn_of(s, 1).angle) ? 0 : 1;
}

// The turner, if it clearly turned (> kTurnMin) while the other went roughly straight.
std::optional<int> clear_turner(const Scene& s) {
  const int turner = turner_index(s);
  const Turn turn = turn_of(s, turner);
  const Turn other = turn_of(s, 1 - turner);
  if (!turn.onset || std::abs(turn.angle) <= kTurnMin) return std::nullopt;
  if (std::abs(other.angle) >= kStraightMaxTurn) return std::nullopt;
  return turner;
}

// LTAP/OD: a clear left turn by an agent that started it roughly opposite to the other.
bool left_turn_across_opposite(const Scene& s) {
  const auto turner = clear_turner(s);
  if (!turner) return false;
  const Turn turn = turn_of(s, *turner);
  return turn.angle > 0 && heading_gap(s, *turn.onset) > kOppositeMin;
}

// First grid index at or after the window start where `pred` holds, walked back to the start
// of that run.
template <class Pred>
std::optional<std::size_t> first_run(const Scene& s, Pred pred) {
  const auto first = first_index(s.window_begin, s.last(), pred);
  if (!first) return std::nullopt;
  return run_start(*first, pred);
}

// corridor_distance of the box of `who` from the other's path corridor <= margin.
bool corridor_within_at(const Scene& s, int who, std::size_t k, double margin) {
  const Trajectory& other = s.at(1 - who);
  return corridor_within(s.box(who, k), s.path[static_cast<std::size_t>(1 - who)], other.width,
                         margin);
}

// When the box of `who` enters the other's path corridor (the other's width along its path).
std::optional<std::size_t> corridor_entry(const Scene& s, int who) {
  std::optional<std::optional<std::size_t>>& entry = s.entry[static_cast<std::size_t>(who)];
  if (!entry) {
    entry = first_run(s, [&](std::size_t k) {
      return s.logged(who, k) && corridor_within_at(s, who, k, 0);
    });
  }
  return *entry;
}

// Initiator at a straight crossing: the agent that entered the other's path first (it cut
// across; the other, still approaching, has to answer). Ties give nullopt.
std::optional<int> first_entrant(const Scene& s) {
  const auto e0 = corridor_entry(s, 0);
  const auto e1 = corridor_entry(s, 1);
  if (e0 && (!e1 || *e0 < *e1)) return 0;
  if (e1 && (!e0 || *e1 < *e0)) return 1;
  return std::nullopt;
}

// When the VRU `vru` comes within kVruCorridorMargin of the vehicle's corridor, heading in.
std::optional<std::size_t> vru_approach(const Scene& s, int vru) {
  const PathLine& vehicle_path = s.path[static_cast<std::size_t>(1 - vru)];
  const auto centre_offset = [&](std::size_t k) {
    return std::abs(vehicle_path.offset(position(s.state(vru, k))));
  };
  return first_run(s, [&](std::size_t k) {
    return k < s.last() && s.logged(vru, k) &&
           corridor_within_at(s, vru, k, kVruCorridorMargin) &&
           (centre_offset(k) - centre_offset(k + 1)) / s.grid.step > kVruApproachSpeed;
  });
}

int vru_rank(AgentType type) {
  if (type == AgentType::kPedestrian) return 2;
  return type == AgentType::kBicycle ? 1 : 0;
}

// The VRU of the pair: a pedestrian before a cyclist before a vehicle; among equals, the
// slower at t0.
int vru_index(const Scene& s) {
  const int r0 = vru_rank(s.at(0).type);
  const int r1 = vru_rank(s.at(1).type);
  if (r0 != r1) return r0 > r1 ? 0 : 1;
  return std::abs(s.state(0, s.onset).speed) <= std::abs(s.state(1, s.onset).speed) ? 0 : 1;
}

// ============================================================================================
// Initiator rules in the order of taxonomy.md (a). Rule 1 (right-of-way violation) needs
// link and signal states, which logged trajectories do not carry, so it is skipped here.

int ordered_initiator(const Scene& s) {
  if (const auto changer = lateral_changer(s, kLaneChangeOffset)) return *changer;
  if (const auto turner = clear_turner(s)) return *turner;
  if (heading_gap(s, s.onset) < kCrossingMin) {
    const int lead = lead_index(s);
    const double hardest = acceleration(s, lead, strongest_braking(s, lead));
    const bool hard_braking = hardest < kUnexpectedBraking;
    if (stopped_at(s, lead, s.onset) || hard_braking) return lead;
  }
  return closer_index(s);
}

// ============================================================================================
// Classification

ConflictType vru_type(const Scene& s, double gap) {
  const bool crossing = gap >= kSameDirectionMax && gap <= kOppositeMin;
  if (s.at(vru_index(s)).type == AgentType::kBicycle) {
    return crossing ? ConflictType::kCyclistCrossing : ConflictType::kCyclistSameDirection;
  }
  return crossing ? ConflictType::kPedestrianMidblock : ConflictType::kPedestrianAlongRoad;
}

// Cut-in when the changer ends (at closest approach or contact) with its centre ahead of the
// other's front bumper and a gap below max(10 m, 1 s · v_other); otherwise a sideswipe.
ConflictType lane_change_type(const Scene& s, int changer) {
  const int other = 1 - changer;
  const AgentState sc = s.state(changer, s.close);
  const AgentState so = s.state(other, s.close);
  const double ahead = direction(so.heading).dot(position(sc) - position(so));
  const double gap = ahead - (s.at(changer).length + s.at(other).length) / 2;
  const double max_gap =
      std::max(kCutInMinGap, kCutInGapTime * std::abs(s.state(other, s.onset).speed));
  const bool cut_in = ahead > s.at(other).length / 2 && gap < max_gap;
  return cut_in ? ConflictType::kCutIn : ConflictType::kLaneChangeSideswipe;
}

// Taxonomy #4: a lead that sped up within kBrakeLookback before the braking that leads into
// the conflict — by at least kAccelerationGain from its slowest there (a car pulling away,
// not the jitter of a driver holding its speed).
bool accelerated_before_braking(const Scene& s, int lead) {
  const auto onset = brake_onset(s, lead);
  if (!onset) return false;
  const std::size_t from = s.grid.index_at(s.t(*onset) - kBrakeLookback);
  double slowest = kInf;
  for (std::size_t k = from; k <= *onset; ++k) {
    if (!s.logged(lead, k)) continue;
    slowest = std::min(slowest, s.state(lead, k).speed);
    if (s.state(lead, k).speed - slowest >= kAccelerationGain) return true;
  }
  return false;
}

ConflictType rear_end_type(const Scene& s) {
  const int lead = lead_index(s);
  if (stopped_at(s, lead, s.onset)) return ConflictType::kRearEndLeadStopped;
  if (acceleration(s, lead, strongest_braking(s, lead)) < kDecelerating) {
    return accelerated_before_braking(s, lead) ? ConflictType::kRearEndLeadAcceleratingThenBraking
                                                : ConflictType::kRearEndLeadDecelerating;
  }
  return ConflictType::kRearEndLeadSlower;
}

bool has_vru(const Scene& s) {
  return is_vulnerable(s.at(0).type) || is_vulnerable(s.at(1).type);
}

// --- Turns from heading change and link direction (taxonomy #12, #16–#19, #22, #29) --------

// A link direction's turn: +1 left (l, L), −1 right (r, R), 2 U-turn (t), 0 straight (s);
// nullopt when unknown.
std::optional<int> link_turn(const SceneContext& context, int who) {
  const auto& c = context[static_cast<std::size_t>(who)];
  if (!c || c->link_dir.empty()) return std::nullopt;
  const char d = c->link_dir[0];
  if (d == 'l' || d == 'L') return 1;
  if (d == 'r' || d == 'R') return -1;
  if (d == 't') return 2;
  return 0;
}

bool turns_by_link(const SceneContext& context, int who) {
  const auto turn = link_turn(context, who);
  return turn && *turn != 0;
}

// The turner: the one agent whose link turns while the other's does not (the road says so
// before the heading does: a turner waiting for a gap has not yawed yet), else the clear
// turner by heading.
std::optional<int> context_turner(const Scene& s, const SceneContext& context) {
  const bool t0 = turns_by_link(context, 0);
  const bool t1 = turns_by_link(context, 1);
  if (t0 != t1) {
    const int turner = t0 ? 0 : 1;
    // The other agent goes straight by its link or by its heading.
    const auto other = link_turn(context, 1 - turner);
    if (other ? *other == 0 : std::abs(turn_of(s, 1 - turner).angle) < kStraightMaxTurn) {
      return turner;
    }
    return std::nullopt;
  }
  return clear_turner(s);
}

// Heading gap between `who` at grid index k and the other agent at index j.
double heading_gap_between(const Scene& s, int who, std::size_t k, std::size_t j) {
  return std::abs(wrap_angle(s.state(who, k).heading - s.state(1 - who, j).heading));
}

// The centre of `who` at grid index k off the other's path by more than half their summed
// widths: beside it, not in its lane.
bool beside_path(const Scene& s, int who, std::size_t k) {
  return std::abs(s.offsets_from_other_path(who)[k]) > (s.at(0).width + s.at(1).width) / 2;
}

// `who` beside the other at grid index k: its centre off the other's heading line by more than
// half their summed widths (not in the other's lane, ahead of or behind it).
bool alongside(const Scene& s, int who, std::size_t k) {
  const AgentState other = s.state(1 - who, k);
  const double across = cross(direction(other.heading), position(s.state(who, k)) - position(other));
  return std::abs(across) > (s.at(0).width + s.at(1).width) / 2;
}

// How far `who` moved across its own initial heading from the window's start to the onset [m]
// (a lane change moves it a lane width; driving on straight, nothing).
double sideways_before_onset(const Scene& s, int who) {
  const AgentState start = s.state(who, s.window_begin);
  const Vec2 u = direction(start.heading);
  double most = 0;
  for (std::size_t k = s.window_begin; k <= s.onset; ++k) {
    if (!s.logged(who, k)) continue;
    most = std::max(most, std::abs(cross(u, position(s.state(who, k)) - position(start))));
  }
  return most;
}

// Types of a vehicle-vehicle conflict with a turner, or nullopt to classify by geometry.
std::optional<ConflictType> turn_type(const Scene& s, const SceneContext& context) {
  const auto turner = context_turner(s, context);
  if (!turner) return std::nullopt;
  const Turn turn = turn_of(s, *turner);
  const auto by_link = link_turn(context, *turner);
  if ((by_link && *by_link == 2) || std::abs(turn.angle) > kUTurnMin) return ConflictType::kUTurn;
  const bool left = by_link ? *by_link == 1 : turn.angle > 0;
  // The two directions before the turn, and the turner's after it against the other's.
  const std::size_t before = turn.onset.value_or(s.window_begin);
  const std::size_t after = s.grid.index_at(s.t(s.close) + kTurnCompletion);
  const double initial = heading_gap_between(s, *turner, before, before);
  const double final = heading_gap_between(s, *turner, after, s.close);
  if (initial < kSameDirectionMax) {
    // Across a vehicle alongside (taxonomy #12); one behind the other when the conflict
    // begins is a rear end, whichever of them turns (CRSS 21–31: "stopped, turning", …).
    if (!alongside(s, *turner, before) || !alongside(s, *turner, s.onset)) return std::nullopt;
    // Beside it because it changed lanes (in SUMO a lane change may be a jump): its lane
    // change, not the turn, brought them together.
    if (sideways_before_onset(s, 1 - *turner) >= kLaneChangeOffset) return std::nullopt;
    return ConflictType::kSameDirectionTurn;
  }
  if (left && initial > kOppositeMin) return ConflictType::kLeftTurnAcrossPathOpposite;
  // Into the other's path: the turner ends up going its way.
  if (final < kSameDirectionMax && std::abs(turn.angle) > kTurnMin) {
    return left ? ConflictType::kLeftTurnIntoPath : ConflictType::kRightTurnIntoPath;
  }
  if (left && initial >= kCrossingMin) return ConflictType::kLeftTurnAcrossPathLateral;
  return std::nullopt;
}

// Taxonomy #29: a vehicle turning across a cyclist riding alongside it in its direction.
bool cyclist_hook(const Scene& s, const SceneContext& context) {
  const int bike = vru_index(s);
  if (s.at(bike).type != AgentType::kBicycle) return false;
  const int vehicle = 1 - bike;
  const Turn turn = turn_of(s, vehicle);
  const bool turning = turns_by_link(context, vehicle) ||
                       (turn.onset && std::abs(turn.angle) > kTurnMin);
  if (!turning) return false;
  const std::size_t before = turn.onset.value_or(s.window_begin);
  return heading_gap(s, before) < kSameDirectionMax &&
         std::abs(turn_of(s, bike).angle) < kStraightMaxTurn;
}

// --- Backing (taxonomy #23): negative speed along the heading --------------------------------

bool backing_at(const Scene& s, int who, std::size_t k) {
  return s.logged(who, k) && s.state(who, k).speed < kBackingSpeed;
}

// The agent that reverses in the conflict window (the faster reverser if both do).
std::optional<int> backer(const Scene& s) {
  std::array<double, 2> slowest{0, 0};
  for (int who = 0; who < 2; ++who) {
    for (std::size_t k = s.window_begin; k <= s.close; ++k) {
      if (backing_at(s, who, k)) slowest[static_cast<std::size_t>(who)] =
                                     std::min(slowest[static_cast<std::size_t>(who)], s.state(who, k).speed);
    }
  }
  if (slowest[0] == 0 && slowest[1] == 0) return std::nullopt;
  return slowest[0] <= slowest[1] ? 0 : 1;
}

// Reverse-motion onset: the start of the run of negative speed holding the first backing.
std::optional<std::size_t> reverse_onset(const Scene& s, int who) {
  const auto first = first_index(s.window_begin, s.close, [&](std::size_t k) { return backing_at(s, who, k); });
  if (!first) return std::nullopt;
  return run_start(*first, [&](std::size_t k) { return s.logged(who, k) && s.state(who, k).speed < 0; });
}

// --- Lateral manoeuvres (taxonomy #5, #7, #8, #10, #11, #13) ---------------------------------

// The changer ends behind the other (its front short of the other's rear): its own lane
// change made it the follower (taxonomy #5).
bool ends_behind(const Scene& s, int changer) {
  const int other = 1 - changer;
  const AgentState sc = s.state(changer, s.close);
  const AgentState so = s.state(other, s.close);
  const double ahead = direction(so.heading).dot(position(sc) - position(so));
  return ahead < -(s.at(changer).length + s.at(other).length) / 2;
}

// Taxonomy #10: the changer was standing (|v| < kPullOutSpeed) within kBrakeLookback before
// its lateral motion began: it departed from v ≈ 0 into the other's lane.
bool pulled_out(const Scene& s, int changer) {
  const auto onset = lateral_onset(s, changer);
  if (!onset) return false;
  const std::size_t from = s.grid.index_at(s.t(*onset) - kBrakeLookback);
  for (std::size_t k = from; k <= *onset; ++k) {
    if (s.logged(changer, k) && std::abs(s.state(changer, k).speed) < kPullOutSpeed) return true;
  }
  return false;
}

ConflictType lateral_type(const Scene& s, int changer, double gap) {
  if (pulled_out(s, changer)) return ConflictType::kPullOut;
  if (s.at(changer).type == AgentType::kMotorcycle) return ConflictType::kMotorcycleFiltering;
  if (gap < kSameDirectionMax && ends_behind(s, changer)) {
    return ConflictType::kRearEndFollowerManoeuvre;
  }
  return lane_change_type(s, changer);
}

ConflictType classify(const Scene& s, const SceneContext& context) {
  const double gap = heading_gap(s, s.onset);
  if (has_vru(s)) {
    if (cyclist_hook(s, context)) return ConflictType::kCyclistTurnHook;
    return vru_type(s, gap);
  }
  if (backer(s)) return ConflictType::kBacking;
  if (const auto turned = turn_type(s, context)) return *turned;
  if (gap >= kCrossingMin) {
    if (left_turn_across_opposite(s)) return ConflictType::kLeftTurnAcrossPathOpposite;
    return gap > kOppositeMin ? ConflictType::kHeadOn : ConflictType::kStraightCrossingPath;
  }
  if (const auto changer = lateral_changer(s, kLaneChangeOffset)) {
    return lateral_type(s, *changer, gap);
  }
  if (gap < kSameDirectionMax) {
    // Taxonomy #11: a lateral offset toward the other without a lane change, by an agent
    // that started beside the other's path (in its lane it is a rear end, however it weaves).
    if (const auto drifter = lateral_changer(s, kEncroachmentOffset);
        drifter && beside_path(s, *drifter, s.window_begin)) {
      return ConflictType::kDrift;
    }
    return rear_end_type(s);
  }
  return ConflictType::kOther;
}

// ============================================================================================
// Roles and PoR per type

enum class InitiatorRule { kLead, kFollower, kLateralChanger, kTurner, kFirstEntrant, kVru,
                           kVehicle, kBacker, kOrdered };
enum class PorRule { kLeadStop, kBrakeOnset, kReactionTtc, kLateralOnset, kTurnOnset,
                     kCorridorEntry, kVruCorridor, kReverseOnset, kOnset };

struct TypeRules {
  InitiatorRule initiator;
  PorRule por;
};

// Initiator and PoR cue of each type, from the columns of taxonomy.md (a).
TypeRules rules_for(ConflictType type) {
  using T = ConflictType;
  using I = InitiatorRule;
  using P = PorRule;
  switch (type) {
    case T::kRearEndLeadStopped: return {I::kLead, P::kLeadStop};
    case T::kRearEndLeadDecelerating:
    case T::kRearEndLeadAcceleratingThenBraking: return {I::kLead, P::kBrakeOnset};
    case T::kRearEndLeadSlower:
    case T::kParkedObstacle: return {I::kLead, P::kReactionTtc};
    case T::kRearEndFollowerManoeuvre: return {I::kFollower, P::kLateralOnset};
    case T::kRearEndFollowerClosing: return {I::kFollower, P::kOnset};
    case T::kLaneChangeSideswipe:
    case T::kCutIn:
    case T::kMerge:
    case T::kPullOut:
    case T::kDrift:
    case T::kMotorcycleFiltering:
    case T::kHeadOn:
    case T::kOppositeOvertaking: return {I::kLateralChanger, P::kLateralOnset};
    case T::kSameDirectionTurn:
    case T::kLeftTurnAcrossPathOpposite:
    case T::kLeftTurnAcrossPathLateral:
    case T::kLeftTurnIntoPath:
    case T::kRightTurnIntoPath:
    case T::kUTurn:
    case T::kCyclistTurnHook: return {I::kTurner, P::kTurnOnset};
    case T::kPedestrianCrosswalkTurning: return {I::kVehicle, P::kTurnOnset};
    case T::kStraightCrossingPath:
    case T::kSignalViolation: return {I::kFirstEntrant, P::kCorridorEntry};
    case T::kPedestrianMidblock:
    case T::kCyclistCrossing: return {I::kVru, P::kVruCorridor};
    case T::kPedestrianCrosswalkStraight:
    case T::kPedestrianAlongRoad:
    case T::kCyclistSameDirection: return {I::kVehicle, P::kVruCorridor};
    case T::kBacking: return {I::kBacker, P::kReverseOnset};
    case T::kOther: return {I::kOrdered, P::kOnset};
  }
  return {I::kOrdered, P::kOnset};
}

int or_ordered_initiator(const Scene& s, std::optional<int> found) {
  return found ? *found : ordered_initiator(s);
}

int infer_initiator(InitiatorRule rule, const Scene& s, const SceneContext& context) {
  switch (rule) {
    case InitiatorRule::kLead: return lead_index(s);
    case InitiatorRule::kFollower: return 1 - lead_index(s);
    case InitiatorRule::kLateralChanger:
      return or_ordered_initiator(s, lateral_changer(s, kEncroachmentOffset));
    case InitiatorRule::kTurner: {
      const auto turner = context_turner(s, context);
      return turner ? *turner : turner_index(s);
    }
    case InitiatorRule::kBacker: return or_ordered_initiator(s, backer(s));
    case InitiatorRule::kFirstEntrant: return or_ordered_initiator(s, first_entrant(s));
    case InitiatorRule::kVru: return vru_index(s);
    case InitiatorRule::kVehicle: return 1 - vru_index(s);
    case InitiatorRule::kOrdered: return ordered_initiator(s);
  }
  return ordered_initiator(s);
}

double infer_por(PorRule rule, int initiator, const Scene& s) {
  switch (rule) {
    case PorRule::kLeadStop: {
      // The later of the lead stopping and the follower seeing it (TTC < 4 s).
      const auto stop = stop_index(s, initiator);
      const double seen = reaction_ttc_time(s);
      return stop ? std::max(s.t(*stop), seen) : seen;
    }
    case PorRule::kBrakeOnset: return cue_time_or_reaction_ttc(s, brake_onset(s, initiator));
    case PorRule::kReactionTtc: return reaction_ttc_time(s);
    case PorRule::kLateralOnset: return cue_time_or_reaction_ttc(s, lateral_onset(s, initiator));
    case PorRule::kTurnOnset: return cue_time_or_reaction_ttc(s, turn_of(s, initiator).onset);
    case PorRule::kCorridorEntry: {
      const auto entry = corridor_entry(s, initiator);
      return entry ? s.t(*entry) - kEntryWarning : reaction_ttc_time(s);
    }
    case PorRule::kVruCorridor: return cue_time_or_reaction_ttc(s, vru_approach(s, vru_index(s)));
    case PorRule::kReverseOnset: return cue_time_or_reaction_ttc(s, reverse_onset(s, initiator));
    case PorRule::kOnset: return s.t(s.onset);
  }
  return s.t(s.onset);
}

std::optional<int> index_of(const Trajectory& a, const Trajectory& b,
                            const std::optional<std::string>& id) {
  if (!id) return std::nullopt;
  if (*id == a.id) return 0;
  if (*id == b.id) return 1;
  return std::nullopt;
}

// A given initiator, or the other of a given responder.
std::optional<int> initiator_override(const Trajectory& a, const Trajectory& b,
                                      const AnalysisOverrides& overrides) {
  if (const auto initiator = index_of(a, b, overrides.initiator)) return initiator;
  if (const auto responder = index_of(a, b, overrides.responder)) return 1 - *responder;
  return std::nullopt;
}

}  // namespace

std::optional<Trajectory> denoised_for_analysis(const Trajectory& x) {
  // The cues are rates over one sample interval; what noise they may keep: a sixth of each.
  constexpr RateNoise kRateNoise{kLateralSpeedCue / 6, kTurnYawRateCue / 6, -kBrakeOnset / 6};
  return denoised(x, kRateNoise);
}

ConflictAnalysis analyse_conflict(const Trajectory& a, const Trajectory& b,
                                  const AnalysisOverrides& overrides, const SceneContext& context) {
  const Scene s = make_scene(a, b);
  ConflictAnalysis out;
  out.onset = s.t(s.onset);
  out.type = overrides.type ? *overrides.type : classify(s, context);
  RightOfWay row = right_of_way(out.type, context);
  // A vehicle standing from the onset to the closest approach yields, whatever its signal
  // says: waiting at its red while a walker crosses in front, it enters no crossing.
  if (row.type && stands_throughout(s, *row.initiator)) row = {};
  if (!overrides.type && row.type) out.type = *row.type;
  const TypeRules rules = rules_for(out.type);
  const auto given = initiator_override(a, b, overrides);
  out.initiator = given            ? *given
                  : row.initiator ? *row.initiator
                                  : infer_initiator(rules.initiator, s, context);
  const Trajectory& initiator = out.initiator == 0 ? a : b;
  const Trajectory& responder = out.initiator == 0 ? b : a;
  if (overrides.por) {
    out.por = *overrides.por;  // as given: a PoR outside the logs is the caller's bad input
  } else {
    // Inferred: never before both agents are logged, nor after the responder's log.
    const double first = std::max(responder.t_begin(), initiator.t_begin());
    out.por = std::clamp(infer_por(rules.por, out.initiator, s), std::min(first, responder.t_end()),
                         responder.t_end());
  }
  // The PoR cue is that of the conflict's geometry; running the red makes it a violation.
  if (!overrides.type) out.type = with_signal_violation(out.type, out.initiator, context);
  return out;
}

}  // namespace fraccol::risk
