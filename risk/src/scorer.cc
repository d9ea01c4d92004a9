#include "fraccol/risk/scorer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <tuple>

#include "fraccol/risk/resolution.h"
#include "fraccol/risk/thread_cpu_time.h"

namespace fraccol::risk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kLoomingThreshold = 0.2;  // [1/s], Markkula et al. 2016 (t_0.2)

Response as_logged() { return Response{}; }

// Absolute reaction time of a grid point. Fixed timing: PoR + HRT. Markkula timing:
// t_B = t_0.2 + α·(t_C − t_0.2), never before the PoR; α ≥ 1 means no response.
double reaction_time(const Reaction& r, bool kinematic, double por, double t02, double tc) {
  if (!kinematic) return por + r.timing + r.extra_delay;
  if (r.timing >= 1.0) return kInf;
  return std::max(por, t02 + r.timing * (tc - t02)) + r.extra_delay;
}

// The outcome of a rollout without contact in its window: resolved or not.
RolloutOutcome no_contact(const Resolver& resolver, const ResponderMotion& m) {
  RolloutOutcome out;
  out.resolved = resolver.resolved(m);
  return out;
}

RolloutOutcome outcome_of(const RolloutSetup& setup, const Resolver& resolver,
                          const ResponderMotion& m, int hit, const SeverityConfig& severity) {
  return hit < 0 ? no_contact(resolver, m) : resolve_outcome(setup, m, hit, severity);
}

// Outcomes of rollouts that move identically up to their contact, computed once. The first
// contact is refined inside (times[hit−1], times[hit]], so two rollouts whose arclengths
// agree over that interval have the same outcome, bit for bit:
//  - one that has not reacted by times[hit] replays the log: the logged outcome;
//  - rollouts with the same reaction time and jerk are still in the same jerk ramp while
//    times[hit] ≤ both ramps' end (the steady deceleration only matters after it).
class SharedOutcomes {
 public:
  SharedOutcomes(const RolloutSetup& setup, const Resolver& resolver,
                 const RolloutOutcome& logged, const SeverityConfig& severity)
      : setup_(setup), resolver_(resolver), logged_(logged), severity_(severity) {}

  RolloutOutcome resolve(const ResponderMotion& m, int hit) {
    if (hit < 0) return no_contact(resolver_, m);
    const double t_hit = setup_.times[static_cast<std::size_t>(hit)];
    if (t_hit <= m.t_react) return logged_;
    if (t_hit > m.t_ramp) return resolve_outcome(setup_, m, hit, severity_);
    const auto key = std::make_tuple(hit, m.t_react, m.jerk);
    if (const auto it = in_ramp_.find(key); it != in_ramp_.end()) return it->second;
    return in_ramp_[key] = resolve_outcome(setup_, m, hit, severity_);
  }

 private:
  const RolloutSetup& setup_;
  const Resolver& resolver_;
  const RolloutOutcome& logged_;
  const SeverityConfig& severity_;
  std::map<std::tuple<int, double, double>, RolloutOutcome> in_ramp_;
};

// Adds the thread CPU time since the previous lap to one stage of ScoreOptions::timings, when
// it is set (CPU time, so that figures from a loaded machine still mean something).
class StageClock {
 public:
  explicit StageClock(ScoreTimings* timings) : timings_(timings) {
    if (timings_) last_ = thread_cpu_time();
  }
  void lap(std::chrono::nanoseconds ScoreTimings::*stage) {
    if (!timings_) return;
    const std::chrono::nanoseconds t = thread_cpu_time();
    timings_->*stage += t - last_;
    last_ = t;
  }

 private:
  ScoreTimings* timings_;
  std::chrono::nanoseconds last_{0};
};

}  // namespace

Level SeverityPmf::most_probable() const {
  int best = 0;
  for (int i = 1; i < 4; ++i) {
    if (p[i] > p[best]) best = i;
  }
  return static_cast<Level>(best);
}

Level SeverityPmf::most_severe() const {
  for (int i = 0; i < 4; ++i) {
    if (p[i] > 0) return static_cast<Level>(i);
  }
  return Level::kNone;
}

double markkula_t02(const RolloutSetup& setup, const ResponderMotion& nrm, double t_collision) {
  // The no-reaction responder keeps its PoR speed nrm.v0 throughout.
  const double half_lengths =
      0.5 * (setup.conflict->initiator.length + setup.conflict->responder.length);
  for (std::size_t k = 0; k < setup.times.size() && setup.times[k] < t_collision; ++k) {
    const double t = setup.times[k];
    const PathPose pose = setup.path.pose_at(motion_s(nrm, t, setup.s_logged[k]));
    const Vec2 heading = direction(pose.heading);
    const OrientedBox& l = setup.initiator_boxes[k];
    const double gap = (l.center - pose.position).dot(heading) - half_lengths;
    const double closing =
        nrm.v0 - setup.initiator_speeds[k] * direction(l.heading).dot(heading);
    if (gap <= 0 || closing >= kLoomingThreshold * gap) return t;
  }
  return -1;
}

namespace {

// The grid's motions, appended to `motions`: each reaction time resolved, the logged state
// looked up once per time.
void append_grid_motions(const RolloutSetup& setup, const ConflictCase& conflict,
                         const std::vector<Reaction>& grid, bool kinematic, double t02, double tc,
                         std::vector<ResponderMotion>& motions) {
  std::map<double, LoggedProgress::Point> logged_at;
  // Grids run hrt-major, so consecutive points mostly share their reaction time.
  const std::pair<const double, LoggedProgress::Point>* last = nullptr;
  for (const Reaction& r : grid) {
    const double t_react = reaction_time(r, kinematic, conflict.por, t02, tc);
    const Response response{t_react, r.jerk, r.decel};
    if (!std::isfinite(t_react)) {
      motions.push_back(make_motion(setup.logged, response));
      continue;
    }
    if (!last || last->first != t_react) {
      auto it = logged_at.find(t_react);
      if (it == logged_at.end()) it = logged_at.emplace(t_react, setup.logged.at(t_react)).first;
      last = &*it;
    }
    motions.push_back(make_motion(last->second, response));
  }
}


// The rollouts' window with what is built on it: the setup, the fast kernel (for the reach of
// the motions it is made for), the resolution test and the outcomes shared by rollouts.
class Window {
 public:
  Window(RolloutSetup setup, Kernel kernel, const SeverityConfig& severity)
      : setup_(std::move(setup)), kernel_(kernel), resolver_(setup_), severity_(severity) {}
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  const RolloutSetup& setup() const { return setup_; }
  /// The fast kernel, built for the reach of these motions (later calls reaching farther
  /// rebuild it, rollout_kernel.h).
  void build_kernel(std::span<const ResponderMotion> reach) {
    if (kernel_ == Kernel::kFast) fast_.emplace(setup_, reach);
  }
  std::vector<int> hits(std::span<const ResponderMotion> m) const {
    return fast_ ? fast_->first_hits(m) : first_hits(kernel_, setup_, m);
  }
  RolloutOutcome outcome(const ResponderMotion& m, int hit) const {
    return outcome_of(setup_, resolver_, m, hit, severity_);
  }
  const Resolver& resolver() const { return resolver_; }
  /// The grid's outcomes share the logged one (set once the baselines are scored).
  void share_logged(const RolloutOutcome& logged) {
    shared_.emplace(setup_, resolver_, logged, severity_);
  }
  RolloutOutcome grid_outcome(const ResponderMotion& m, int hit) {
    return shared_->resolve(m, hit);
  }

 private:
  RolloutSetup setup_;
  Kernel kernel_;
  Resolver resolver_;
  const SeverityConfig& severity_;
  std::optional<FastKernel> fast_;
  std::optional<SharedOutcomes> shared_;
};

// Rollouts first run to the initiator's log's end (the window the kernels had before issue
// 10 when both logs end together); only those that end it neither in contact nor resolved
// run on to PoR + horizon. The outcome is the same as the whole window's: past that end the
// initiator moves at its last velocity, which is what the resolution test assumes, so a
// rollout resolved there makes no contact later. Most conflicts cost the first window only.
class Windows {
 public:
  Windows(const ConflictCase& conflict, const ScoreOptions& options,
          const SeverityConfig& severity)
      : options_(options), severity_(severity) {
    RolloutOptions first = options.rollout;
    // The first sample at or after the log's end, so that the initiator is extrapolated after it.
    const double step = options.rollout.step;
    const double samples = std::ceil((conflict.initiator.t_end() - conflict.por) / step - 1e-9);
    first.horizon = std::clamp(samples * step, 0.0, options.rollout.horizon);
    whole_ = first.horizon >= options.rollout.horizon;
    first_ = std::make_unique<Window>(make_rollout_setup(conflict, first), options.kernel, severity);
  }

  const RolloutSetup& first_setup() const { return first_->setup(); }
  void build_kernel(std::span<const ResponderMotion> reach) { first_->build_kernel(reach); }

  /// Each motion's window (0 first, 1 whole) and first hit in it; `resolved` when the
  /// resolution test already found the motion resolved without contact in the first window.
  struct Hit {
    int window, index;
    bool resolved = false;
  };
  std::vector<Hit> hits(std::span<const ResponderMotion> motions) {
    const std::vector<int> first = first_->hits(motions);
    std::vector<Hit> out(motions.size());
    std::vector<ResponderMotion> on;
    std::vector<std::size_t> which;
    for (std::size_t i = 0; i < motions.size(); ++i) {
      out[i] = {0, first[i]};
      if (first[i] >= 0 || whole_) continue;
      if (first_->outcome(motions[i], -1).resolved) {
        out[i].resolved = true;  // no_contact() of it, without running the test again
      } else {
        on.push_back(motions[i]);
        which.push_back(i);
      }
    }
    if (on.empty()) return out;
    if (!rest_) {
      // The first window's samples begin this one's: only the rest are computed.
      rest_ = std::make_unique<Window>(extend_rollout_setup(first_->setup(), options_.rollout),
                                       options_.kernel, severity_);
      rest_->build_kernel(on);
      if (logged_) rest_->share_logged(*logged_);
    }
    const std::vector<int> more = rest_->hits(on);
    for (std::size_t j = 0; j < on.size(); ++j) out[which[j]] = {1, more[j]};
    return out;
  }
  Window& window(int w) { return w == 0 ? *first_ : *rest_; }
  RolloutOutcome outcome(const ResponderMotion& m, const Hit& h) {
    return h.resolved ? RolloutOutcome{} : window(h.window).outcome(m, h.index);
  }
  RolloutOutcome grid_outcome(const ResponderMotion& m, const Hit& h) {
    return h.resolved ? RolloutOutcome{} : window(h.window).grid_outcome(m, h.index);
  }
  void share_logged(const RolloutOutcome& logged) {
    logged_ = logged;
    first_->share_logged(*logged_);
    if (rest_) rest_->share_logged(*logged_);
  }

 private:
  const ScoreOptions& options_;
  const SeverityConfig& severity_;
  bool whole_ = true;
  std::unique_ptr<Window> first_, rest_;
  std::optional<RolloutOutcome> logged_;
};

// The grid's sums under another severity setting, from the same motions and hits: the
// severity stage of score_conflict again (the logged outcome first, shared as there).
SeverityVariantScore under_severity(Windows& windows, const ResponderMotion& logged_motion,
                                    const Windows::Hit& logged_hit, const std::vector<Reaction>& grid,
                                    std::span<const ResponderMotion> motions,
                                    const std::vector<Windows::Hit>& hits,
                                    const SeverityConfig& severity) {
  const Window& logged_window = windows.window(logged_hit.window);
  const RolloutOutcome logged = outcome_of(logged_window.setup(), logged_window.resolver(),
                                           logged_motion, logged_hit.index, severity);
  std::array<std::optional<SharedOutcomes>, 2> shared;
  SeverityVariantScore v;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const int w = hits[i].window;
    if (!shared[w]) {
      const Window& window = windows.window(w);
      shared[w].emplace(window.setup(), window.resolver(), logged, severity);
    }
    const RolloutOutcome outcome =
        hits[i].resolved ? RolloutOutcome{} : shared[w]->resolve(motions[i], hits[i].index);
    add_outcome(v, grid[i].weight, outcome);
  }
  return v;
}

}  // namespace

std::vector<ConflictScore> score_responses(const ConflictCase& conflict,
                                           const SeverityConfig& severity,
                                           std::span<const ResponseModel* const> responses,
                                           const ScoreOptions& options, bool keep_rollouts) {
  StageClock clock(options.timings);
  Windows windows(conflict, options, severity);
  // The motions need only the responder's logged progress, the same in every window.
  const RolloutSetup& progress = windows.first_setup();
  const std::vector<ResponderMotion> baselines = {
      make_motion(progress.logged, no_reaction(conflict.por)),
      make_motion(progress.logged, as_logged())};
  // With fixed timing the grid's motions are known before the baselines are scored, and one
  // fast kernel serves both (and every response's); Markkula timing needs the no-reaction
  // collision first.
  // Those grids' motions are written where the kernel reads its reach from, not copied there.
  std::vector<ResponderMotion> reach = baselines;
  std::size_t fixed = 0;
  for (const ResponseModel* response : responses) {
    if (!response->kinematic_grid) fixed += response->grid.size();
  }
  reach.reserve(reach.size() + fixed);  // no reallocation below: the spans stay valid
  std::vector<std::span<const ResponderMotion>> motions(responses.size());
  for (std::size_t r = 0; r < responses.size(); ++r) {
    if (responses[r]->kinematic_grid) continue;
    const std::size_t begin = reach.size();
    append_grid_motions(progress, conflict, responses[r]->grid, false, -1, kInf, reach);
    motions[r] = std::span<const ResponderMotion>(reach).subspan(begin);
  }
  windows.build_kernel(reach);
  clock.lap(&ScoreTimings::setup);
  const std::vector<Windows::Hit> baseline_hits = windows.hits(baselines);
  clock.lap(&ScoreTimings::kernel);
  ConflictScore common;
  common.nrm = windows.outcome(baselines[0], baseline_hits[0]);
  common.logged = windows.outcome(baselines[1], baseline_hits[1]);
  windows.share_logged(common.logged);
  // The rollouts that have not reacted share that outcome, extended logs and all; but a
  // contact past the end of either log is not one the logs show, so it is no logged
  // collision (a SUMO run that ends as a conflict begins would otherwise log a crash that
  // only the extension made).
  if (common.logged.collision &&
      common.logged.t_contact > std::min(conflict.initiator.t_end(), conflict.responder.t_end())) {
    common.logged = RolloutOutcome{};
  }
  double t02 = -1;
  const bool any_kinematic = std::any_of(responses.begin(), responses.end(),
                                         [](const ResponseModel* r) { return r->kinematic_grid; });
  if (any_kinematic && common.nrm.collision) {
    t02 = markkula_t02(windows.window(baseline_hits[0].window).setup(), baselines[0],
                       common.nrm.t_contact);
  }
  clock.lap(&ScoreTimings::severity);

  std::vector<ConflictScore> scores;
  for (std::size_t r = 0; r < responses.size(); ++r) {
    const ResponseModel& response = *responses[r];
    ConflictScore score = common;
    score.kinematic_timing = response.kinematic_grid && t02 >= 0;
    const std::vector<Reaction>& grid =
        score.kinematic_timing ? *response.kinematic_grid : response.grid;
    std::vector<ResponderMotion> timed;  // a kinematic grid's motions, known only now
    if (response.kinematic_grid) {
      timed.reserve(grid.size());
      append_grid_motions(progress, conflict, grid, score.kinematic_timing, t02,
                          common.nrm.t_contact, timed);
      motions[r] = timed;
    }
    clock.lap(&ScoreTimings::setup);
    const std::vector<Windows::Hit> hits = windows.hits(motions[r]);
    clock.lap(&ScoreTimings::kernel);
    // Reduce in grid order: the result never depends on how the hits were computed.
    for (std::size_t i = 0; i < grid.size(); ++i) {
      const RolloutOutcome outcome = windows.grid_outcome(motions[r][i], hits[i]);
      add_outcome(score, grid[i].weight, outcome);
      if (keep_rollouts) {
        score.rollouts.push_back({grid[i], motions[r][i].t_react - conflict.por, outcome});
      }
    }
    for (const SeverityConfig& other : options.also_severities) {
      score.under_severities.push_back(
          under_severity(windows, baselines[1], baseline_hits[1], grid, motions[r], hits, other));
    }
    clock.lap(&ScoreTimings::severity);
    scores.push_back(std::move(score));
  }
  return scores;
}

ConflictScore score_conflict(const ConflictCase& conflict, const BehaviourModel& model,
                             const ScoreOptions& options, bool keep_rollouts) {
  const ResponseModel* response = &model.response(conflict.responder.type, group_of(conflict.type));
  return std::move(
      score_responses(conflict, model.severity, {&response, 1}, options, keep_rollouts).front());
}

}  // namespace fraccol::risk
