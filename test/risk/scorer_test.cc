#include "fraccol/risk/scorer.h"

#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "fraccol/risk/resolution.h"
#include "scene_builders.h"

namespace fraccol::risk {
namespace {

// A model with one grid for every passenger group: the product of the given PMFs.
BehaviourModel grid_model(const Pmf& hrt, const Pmf& jerk, const Pmf& decel) {
  ResponseModel response;
  for (std::size_t i = 0; i < hrt.values.size(); ++i)
    for (std::size_t j = 0; j < jerk.values.size(); ++j)
      for (std::size_t k = 0; k < decel.values.size(); ++k)
        response.grid.push_back({hrt.values[i], 0.0, jerk.values[j], decel.values[k],
                                 hrt.probs[i] * jerk.probs[j] * decel.probs[k]});
  BehaviourModel model;
  for (ConflictGroup g : {ConflictGroup::kRearEnd, ConflictGroup::kCutIn, ConflictGroup::kCrossing,
                          ConflictGroup::kOppositeDirection, ConflictGroup::kVru}) {
    model.responders[{AgentType::kPassenger, g}] = response;
  }
  return model;
}

Pmf point(double v) { return Pmf{{v}, {1.0}}; }

// Ordinal of severity: none 0 < L2 1 < L1 2 < L0 3.
int rank(Level level) { return 3 - static_cast<int>(level); }

TEST(Scorer, ReproducesAHandWorkedRearEnd) {
  // Follower at 20 m/s, lead stopped 55 m ahead, PoR 0. HRT 0.5 s: 10 m + 20²/16 = 35 m,
  // stops short. HRT 2.0 s: 40 m, then brakes over the last 15 m: v² = 400 − 2·8·15,
  // v = 12.65 m/s; equal masses, e = 0.1 → Δv = 1.1·12.65/2 = 6.96 m/s = 15.6 mph → L1.
  // No reaction: 20 m/s at contact → Δv = 11 m/s = 24.6 mph → L0, as logged.
  test::RearEndSpec spec;
  spec.lead_speed = 0.0;
  spec.gap = 55.0;
  spec.t_brake = 0.0;
  const ConflictCase c = test::rear_end(spec);
  const BehaviourModel model = grid_model(Pmf{{0.5, 2.0}, {0.5, 0.5}}, point(1e4), point(8.0));
  for (Kernel kernel : {Kernel::kFast, Kernel::kReference}) {
    ScoreOptions options;
    options.kernel = kernel;
    const ConflictScore s = score_conflict(c, model, options, true);
    EXPECT_NEAR(s.pmf[Level::kL1], 0.5, 1e-12);
    EXPECT_NEAR(s.pmf[Level::kNone], 0.5, 1e-12);
    EXPECT_NEAR(s.pmf.fc(), 0.5, 1e-12);
    EXPECT_EQ(s.nrm.level, Level::kL0);
    EXPECT_EQ(s.logged.level, Level::kL0);
    EXPECT_NEAR(s.nrm.t_contact, 55.0 / 20.0, 1e-5);
    ASSERT_EQ(s.rollouts.size(), 2u);
    EXPECT_NEAR(s.rollouts[1].outcome.responder_speed, std::sqrt(400.0 - 240.0), 0.02);
    EXPECT_NEAR(s.rollouts[1].outcome.delta_v[1], 1.1 * std::sqrt(160.0) / 2.0, 0.02);
  }
}

TEST(Scorer, ProbabilitiesSumToOne) {
  std::mt19937_64 rng(11);
  const BehaviourModel model = grid_model(Pmf{{0.4, 0.9, 1.5, 2.5}, {0.1, 0.4, 0.3, 0.2}},
                                          Pmf{{5.0, 15.0}, {0.5, 0.5}},
                                          Pmf{{3.0, 6.0, 9.0}, {0.25, 0.5, 0.25}});
  for (int i = 0; i < 50; ++i) {
    const ConflictScore s = score_conflict(test::random_scene(rng), model, ScoreOptions{});
    double sum = 0;
    for (double p : s.pmf.p) {
      EXPECT_GE(p, 0.0);
      sum += p;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

TEST(Scorer, InvariantUnderTranslatingAndRotatingTheScene) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const BehaviourModel model = grid_model(Pmf{{0.3, 0.8, 1.4, 2.2}, {0.25, 0.25, 0.25, 0.25}},
                                          Pmf{{6.0, 20.0}, {0.5, 0.5}},
                                          Pmf{{4.0, 8.0}, {0.5, 0.5}});
  int colliding = 0;
  for (int i = 0; i < 40; ++i) {
    const ConflictCase c = test::random_scene(rng);
    const ConflictCase moved = test::transformed(c, 3.0 * U(rng), Vec2(500.0 * U(rng), 500.0 * U(rng)));
    const ConflictScore a = score_conflict(c, model, ScoreOptions{});
    const ConflictScore b = score_conflict(moved, model, ScoreOptions{});
    for (Level level : kAllLevels) EXPECT_NEAR(a.pmf[level], b.pmf[level], 1e-9) << "scene " << i;
    EXPECT_EQ(a.nrm.level, b.nrm.level);
    EXPECT_EQ(a.logged.level, b.logged.level);
    EXPECT_NEAR(a.nrm.t_contact, b.nrm.t_contact, 1e-6);
    colliding += a.pmf.fc() > 0;
  }
  EXPECT_GT(colliding, 8);  // the property is exercised on colliding scenes too
}

TEST(Scorer, ALaterReactionNeverLowersTheSeverity) {
  // Lead braking hard in front of a close follower: sweep a single-point HRT.
  test::RearEndSpec spec;
  spec.gap = 12.0;
  spec.lead_decel = 7.0;
  int previous_rank = -1;
  double previous_dv = 0;
  std::set<int> ranks;
  for (int i = 0; i <= 30; ++i) {
    const double hrt = 0.1 * i;
    const ConflictScore s =
        score_conflict(test::rear_end(spec), grid_model(point(hrt), point(12.0), point(7.0)),
                       ScoreOptions{}, true);
    const int r = rank(s.pmf.most_probable());
    EXPECT_GE(r, previous_rank) << "hrt " << hrt;
    const double dv = s.rollouts[0].outcome.delta_v[1];
    EXPECT_GE(dv, previous_dv - 1e-9) << "hrt " << hrt;
    previous_rank = r;
    previous_dv = dv;
    ranks.insert(r);
  }
  EXPECT_GE(ranks.size(), 3u);  // the sweep spans no collision up to L0
}

TEST(Scorer, ExpectedCollisionGrowsWhenTheHrtDistributionShiftsLater) {
  test::RearEndSpec spec;
  spec.gap = 15.0;
  spec.lead_decel = 6.0;
  double previous = -1;
  for (double shift : {0.0, 0.3, 0.6, 0.9, 1.2}) {
    const BehaviourModel model =
        grid_model(Pmf{{0.4 + shift, 0.9 + shift, 1.6 + shift}, {0.3, 0.5, 0.2}},
                   Pmf{{8.0, 20.0}, {0.5, 0.5}}, Pmf{{4.0, 7.0}, {0.5, 0.5}});
    const double fc = score_conflict(test::rear_end(spec), model, ScoreOptions{}).pmf.fc();
    EXPECT_GE(fc, previous);
    previous = fc;
  }
  EXPECT_GT(previous, 0.5);
}

TEST(Scorer, MarkkulaTimingFollowsTheLooming) {
  // Lead stopped 150 m ahead of a 20 m/s follower: τ⁻¹ = 20/gap reaches 0.2 s⁻¹ at gap
  // 100 m (t = 2.5 s); no-reaction collision at t = 7.5 s. α = 0.5 → t_B = 5.0 s.
  test::RearEndSpec spec;
  spec.lead_speed = 0.0;
  spec.gap = 150.0;
  spec.t_brake = 0.0;
  BehaviourModel model = grid_model(point(1.0), point(12.0), point(6.0));
  ResponseModel& rear = model.responders[{AgentType::kPassenger, ConflictGroup::kRearEnd}];
  rear.kinematic_grid = std::vector<Reaction>{{0.5, 0.0, 12.0, 6.0, 0.5}, {1.2, 0.0, 12.0, 6.0, 0.5}};
  const ConflictScore s = score_conflict(test::rear_end(spec), model, ScoreOptions{}, true);
  ASSERT_TRUE(s.kinematic_timing);
  ASSERT_EQ(s.rollouts.size(), 2u);
  EXPECT_NEAR(s.rollouts[0].hrt, 5.0, 0.02);
  EXPECT_FALSE(s.rollouts[0].outcome.collision);  // 5 s: 100 m + stop in 36 m < 150 m
  EXPECT_FALSE(std::isfinite(s.rollouts[1].hrt));  // α ≥ 1: no response
  EXPECT_EQ(s.rollouts[1].outcome.level, Level::kL0);
  EXPECT_NEAR(s.pmf[Level::kL0], 0.5, 1e-12);
}

TEST(Scorer, MarkkulaTimingFallsBackWithoutANoReactionCollision) {
  test::RearEndSpec spec;
  spec.lead_speed = 25.0;  // pulling away: no collision without reaction
  spec.lead_decel = 0.5;
  BehaviourModel model = grid_model(point(1.0), point(12.0), point(6.0));
  model.responders[{AgentType::kPassenger, ConflictGroup::kRearEnd}].kinematic_grid =
      std::vector<Reaction>{{0.5, 0.0, 12.0, 6.0, 1.0}};
  const ConflictScore s = score_conflict(test::rear_end(spec), model, ScoreOptions{}, true);
  EXPECT_FALSE(s.kinematic_timing);
  EXPECT_NEAR(s.rollouts[0].hrt, 1.0, 1e-12);
}

// Two cars heading +x, both 4.5 × 1.8 m, logged at constant speed from 0 to 10 s: the lead
// (initiator) at `lead_speed` with its rear `gap` m ahead of the follower's front.
ConflictCase cruise_pair(double follower_speed, double lead_speed, double gap, double duration) {
  ConflictCase c;
  c.scene_id = "cruise";
  c.type = ConflictType::kRearEndLeadSlower;
  c.por = 0;
  c.initiator = {"L", AgentType::kPassenger, 4.5, 1.8, std::nullopt, {}};
  c.responder = {"F", AgentType::kPassenger, 4.5, 1.8, std::nullopt, {}};
  for (int k = 0; k <= static_cast<int>(std::lround(duration / 0.1)); ++k) {
    const double t = 0.1 * k;
    c.initiator.samples.push_back({t, gap + 4.5 + lead_speed * t, 0, 0, lead_speed});
    c.responder.samples.push_back({t, follower_speed * t, 0, 0, follower_speed});
  }
  return c;
}

// Issue 10 item 3: at 20 m/s, 100 m behind a lead at 10 m/s, reacting after 1 s. Braking at
// 0.2 m/s² it closes 10 m in the first second and ∫(10 − 0.2τ)dτ = 81.9 m in the next 9: no
// contact by the 10 s horizon, still closing at 8.2 m/s — unresolved. Braking at 8 m/s² it
// falls behind and stops: resolved. p_unresolved = 0.5, and it is part of P(none).
TEST(Scorer, ReportsTheRolloutsStillClosingAtTheHorizonAsUnresolved) {
  const ConflictCase c = cruise_pair(20.0, 10.0, 100.0, 10.0);
  ScoreOptions options;
  const BehaviourModel model = grid_model(point(1.0), point(1e4), Pmf{{0.2, 8.0}, {0.5, 0.5}});
  for (Kernel kernel : {Kernel::kFast, Kernel::kReference}) {
    options.kernel = kernel;
    const ConflictScore s = score_conflict(c, model, options, true);
    EXPECT_EQ(s.pmf.fc(), 0.0);
    EXPECT_DOUBLE_EQ(s.p_unresolved, 0.5);
    EXPECT_DOUBLE_EQ(s.pmf[Level::kNone], 1.0);
    ASSERT_EQ(s.rollouts.size(), 2u);
    EXPECT_FALSE(s.rollouts[0].outcome.resolved);
    EXPECT_TRUE(s.rollouts[1].outcome.resolved);
    EXPECT_FALSE(s.nrm.resolved);  // keeps 20 m/s: still closing, 10 m short at 10 s
    EXPECT_FALSE(s.nrm.collision);
  }
  // Given a longer horizon, the slow braker hits: closing 10 − 0.2τ m/s, the 90 m gap is
  // gone at τ = 10 s after the reaction (90 = 10τ − 0.1τ²), t = 11 s.
  options.rollout.horizon = 15.0;
  const ConflictScore longer = score_conflict(c, model, options, true);
  EXPECT_DOUBLE_EQ(longer.p_unresolved, 0.0);
  ASSERT_TRUE(longer.rollouts[0].outcome.collision);
  EXPECT_NEAR(longer.rollouts[0].outcome.t_contact, 1.0 + (50.0 - std::sqrt(2500.0 - 900.0)), 1e-4);
}

// A follower that has stopped behind a stopped lead, and one that is slower than its lead,
// are resolved: no contact is possible after the horizon.
TEST(Scorer, StoppedAndOpeningRolloutsAreResolved) {
  const BehaviourModel model = grid_model(point(0.5), point(10.0), Pmf{{3.0, 6.0}, {0.5, 0.5}});
  const ConflictScore stopped = score_conflict(cruise_pair(15.0, 0.0, 60.0, 10.0), model, {});
  EXPECT_EQ(stopped.pmf.fc(), 0.0);
  EXPECT_EQ(stopped.p_unresolved, 0.0);
  const ConflictScore opening = score_conflict(cruise_pair(10.0, 12.0, 5.0, 10.0), model, {});
  EXPECT_EQ(opening.p_unresolved, 0.0);
  EXPECT_TRUE(opening.nrm.resolved);  // 10 m/s behind 12 m/s: the gap only grows
}

// Issue 10 item 3: the rollouts run to PoR + horizon even when the logs end earlier; the
// lead logged for 2 s only moves on at its last velocity, as if logged. A follower at
// 20 m/s 30 m behind a lead at 10 m/s collides without reaction at t = 3 s whether the lead
// is logged to 10 s or to 2 s (before, the 2 s log ended the rollouts: no collision).
TEST(Scorer, TheInitiatorMovesOnPastItsLogsEnd) {
  const BehaviourModel model = grid_model(point(5.0), point(10.0), point(1.0));
  const ConflictCase full = cruise_pair(20.0, 10.0, 30.0, 10.0);
  ConflictCase short_lead = full;
  short_lead.initiator.samples.resize(21);  // 0 to 2 s
  for (Kernel kernel : {Kernel::kFast, Kernel::kReference}) {
    ScoreOptions options;
    options.kernel = kernel;
    const ConflictScore a = score_conflict(full, model, options);
    const ConflictScore b = score_conflict(short_lead, model, options);
    ASSERT_TRUE(b.nrm.collision);
    EXPECT_NEAR(b.nrm.t_contact, 3.0, 1e-6);
    EXPECT_NEAR(a.nrm.t_contact, b.nrm.t_contact, 1e-9);
    EXPECT_NEAR(a.nrm.delta_v[1], b.nrm.delta_v[1], 1e-6);
    EXPECT_EQ(a.pmf.p, b.pmf.p);
    EXPECT_EQ(a.p_unresolved, 0.0);
  }
}

// A contact that only the extension past a log's end makes is no logged collision: the same
// lead logged for 2 s, the follower closing at 10 m/s and logged only to 2.5 s, meets it at
// 3 s — the NRM (a counterfactual) still collides there, the logged outcome is none.
TEST(Scorer, AContactPastTheEndOfALogIsNoLoggedCollision) {
  const BehaviourModel model = grid_model(point(5.0), point(10.0), point(1.0));
  const ConflictCase full = cruise_pair(20.0, 10.0, 30.0, 10.0);
  ConflictCase cut = full;
  cut.initiator.samples.resize(21);  // 0 to 2 s
  cut.responder.samples.resize(26);  // 0 to 2.5 s
  const ConflictScore a = score_conflict(full, model, {});
  const ConflictScore b = score_conflict(cut, model, {});
  ASSERT_TRUE(a.logged.collision);
  EXPECT_NEAR(a.logged.t_contact, 3.0, 1e-6);
  EXPECT_FALSE(b.logged.collision);
  EXPECT_EQ(b.logged.level, Level::kNone);
  ASSERT_TRUE(b.nrm.collision);
  EXPECT_NEAR(b.nrm.t_contact, 3.0, 1e-6);
  EXPECT_EQ(a.pmf.p, b.pmf.p);  // the rollouts are those of the whole logs
}

// Issue 10 item 2 through the scorer: a follower whose log already brakes at 9 m/s² from
// the PoR on and stops 1 m short of a stopped lead; every drawn deceleration is softer. The
// modelled humans hold the logged 9 m/s² and stop short as the logged one did — fc 0 (when
// they dropped to the drawn value, every rollout collided).
TEST(Scorer, AModelledHumanNeverBrakesLessThanTheLoggedOne) {
  ConflictCase c;
  c.scene_id = "hard_brake";
  c.type = ConflictType::kRearEndLeadStopped;
  c.por = 0;
  c.initiator = {"L", AgentType::kPassenger, 4.5, 1.8, std::nullopt, {}};
  c.responder = {"F", AgentType::kPassenger, 4.5, 1.8, std::nullopt, {}};
  // From 18 m/s at 9 m/s²: stops after 2 s and 18 m; the lead's rear is 19 m ahead.
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.02 * k * 5;
    const double tb = std::min(t, 2.0);
    c.responder.samples.push_back({t, 18.0 * tb - 4.5 * tb * tb, 0, 0, 18.0 - 9.0 * tb});
    c.initiator.samples.push_back({t, 19.0 + 4.5, 0, 0, 0});
  }
  const BehaviourModel model =
      grid_model(Pmf{{0.5, 1.0, 1.5}, {0.3, 0.4, 0.3}}, point(20.0), Pmf{{4.0, 6.0, 8.0}, {0.3, 0.4, 0.3}});
  const ConflictScore s = score_conflict(c, model, {});
  EXPECT_FALSE(s.logged.collision);
  EXPECT_EQ(s.pmf.fc(), 0.0);
  EXPECT_EQ(s.p_unresolved, 0.0);
}

// score_conflict runs rollouts to the initiator's log's end first and only the unresolved
// ones on to PoR + horizon; the result must be the whole window's, rollout by rollout, on
// random scenes whose logs end before the horizon.
TEST(Scorer, RunningOnOnlyTheUnresolvedRolloutsChangesNoOutcome) {
  std::mt19937_64 rng(77);
  const BehaviourModel model =
      grid_model(Pmf{{0.3, 1.0, 2.0}, {0.3, 0.4, 0.3}}, Pmf{{5.0, 30.0}, {0.5, 0.5}},
                 Pmf{{0.5, 3.0, 7.0}, {0.2, 0.5, 0.3}});
  int staged = 0;
  for (int scene = 0; scene < 150; ++scene) {
    ConflictCase c = test::random_scene(rng);
    c.type = ConflictType::kStraightCrossingPath;
    const ConflictScore score = score_conflict(c, model, ScoreOptions{}, true);
    const RolloutSetup whole = make_rollout_setup(c, RolloutOptions{});
    staged += whole.times.back() > c.initiator.t_end() + 1e-9;
    const Resolver resolver(whole);
    const ResponseModel& response = model.response(c.responder.type, group_of(c.type));
    ASSERT_EQ(score.rollouts.size(), response.grid.size());
    double unresolved = 0;
    for (std::size_t i = 0; i < response.grid.size(); ++i) {
      const Reaction& r = response.grid[i];
      const ResponderMotion m = make_motion(whole.logged, Response{c.por + r.timing, r.jerk, r.decel});
      const int hit = first_hits_reference(whole, std::span(&m, 1))[0];
      const RolloutOutcome& got = score.rollouts[i].outcome;
      ASSERT_EQ(got.collision, hit >= 0) << "scene " << scene << " rollout " << i;
      if (hit >= 0) {
        const RolloutOutcome want = resolve_outcome(whole, m, hit, model.severity);
        EXPECT_EQ(got.level, want.level);
        EXPECT_EQ(got.t_contact, want.t_contact);
      } else {
        EXPECT_EQ(got.resolved, resolver.resolved(m)) << "scene " << scene << " rollout " << i;
        unresolved += got.resolved ? 0 : r.weight;
      }
    }
    EXPECT_DOUBLE_EQ(score.p_unresolved, unresolved);
  }
  EXPECT_GT(staged, 100);  // the random logs end before PoR + 10 s
}

}  // namespace
}  // namespace fraccol::risk
