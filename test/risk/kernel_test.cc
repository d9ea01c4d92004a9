#include "fraccol/risk/rollout_kernel.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "scene_builders.h"

namespace fraccol::risk {
namespace {

// A small behaviour grid around the PoR plus the two baselines.
std::vector<ResponderMotion> motion_grid(const RolloutSetup& setup, double por) {
  std::vector<ResponderMotion> motions;
  for (double hrt : {0.0, 0.3, 0.7, 1.1, 1.6, 2.4, 3.5}) {
    for (double jerk : {4.0, 12.0, 40.0}) {
      for (double decel : {2.0, 5.5, 9.0}) {
        motions.push_back(make_motion(setup.logged, Response{por + hrt, jerk, decel}));
      }
    }
  }
  motions.push_back(make_motion(setup.logged, no_reaction(por)));
  motions.push_back(make_motion(setup.logged, Response{}));
  return motions;
}

TEST(RolloutKernel, FastAndReferenceAgreeOnEveryRollout) {
  std::mt19937_64 rng(20250611);
  const SeverityConfig severity;
  int scenes_with_collisions = 0, collisions = 0, total = 0;
  for (int scene = 0; scene < 300; ++scene) {
    const ConflictCase c = test::random_scene(rng);
    const RolloutSetup setup = make_rollout_setup(c, RolloutOptions{});
    const std::vector<ResponderMotion> motions = motion_grid(setup, c.por);
    const std::vector<int> fast = first_hits_fast(setup, motions);
    const std::vector<int> reference = first_hits_reference(setup, motions);
    bool any = false;
    for (std::size_t m = 0; m < motions.size(); ++m) {
      ASSERT_EQ(fast[m], reference[m]) << "scene " << scene << " motion " << m;
      const RolloutOutcome a = resolve_outcome(setup, motions[m], fast[m], severity);
      const RolloutOutcome b = resolve_outcome(setup, motions[m], reference[m], severity);
      EXPECT_EQ(a.level, b.level);
      EXPECT_NEAR(a.t_contact, b.t_contact, 1e-3);
      collisions += a.collision;
      any |= a.collision;
      ++total;
    }
    scenes_with_collisions += any;
  }
  // The generator must exercise both outcomes, or agreement would prove little.
  EXPECT_GT(scenes_with_collisions, 60);
  EXPECT_GT(collisions, total / 10);
  EXPECT_LT(collisions, total * 9 / 10);
}

// A stopped initiator repeats its box, which the fast kernel's table computes once; the
// responder's log rounded to 1e-9 m (as a CSV export writes it) breaks a straight path into
// hundreds of segments, which the table's broad phase skips. Half the initiators stand for
// their whole log, half stop halfway.
TEST(RolloutKernel, FastAndReferenceAgreeBesideAStoppedInitiator) {
  std::mt19937_64 rng(14);
  int collisions = 0, total = 0;
  for (int scene = 0; scene < 200; ++scene) {
    ConflictCase c = test::random_scene(rng);
    std::vector<AgentState>& initiator = c.initiator.samples;
    const std::size_t from = scene % 2 ? 0 : initiator.size() / 2;
    const AgentState stop = initiator[initiator.size() / 2];
    for (std::size_t k = from; k < initiator.size(); ++k) {
      initiator[k] = {initiator[k].t, stop.x, stop.y, stop.heading, 0.0};
    }
    for (AgentState& r : c.responder.samples) {
      r.x = std::round(r.x * 1e9) / 1e9;
      r.y = std::round(r.y * 1e9) / 1e9;
    }
    const RolloutSetup setup = make_rollout_setup(c, RolloutOptions{});
    const std::vector<ResponderMotion> motions = motion_grid(setup, c.por);
    const std::vector<int> fast = first_hits_fast(setup, motions);
    ASSERT_EQ(fast, first_hits_reference(setup, motions)) << "scene " << scene;
    for (int hit : fast) collisions += hit >= 0;
    total += static_cast<int>(motions.size());
  }
  EXPECT_GT(collisions, total / 10);
  EXPECT_LT(collisions, total * 9 / 10);
}

TEST(RolloutKernel, OneFastKernelServesEveryCallOfAConflict) {
  // Built for the reach of all motions, then asked for subsets (as score_conflict asks for
  // the baselines, then the grid), and for motions reaching farther (it rebuilds).
  std::mt19937_64 rng(1414);
  for (int scene = 0; scene < 100; ++scene) {
    const ConflictCase c = test::random_scene(rng);
    const RolloutSetup setup = make_rollout_setup(c, RolloutOptions{});
    const std::vector<ResponderMotion> all = motion_grid(setup, c.por);
    const std::span<const ResponderMotion> everything(all);
    const FastKernel shared(setup, everything);
    const FastKernel narrow(setup, everything.last(2));
    for (const auto part : {everything.first(all.size() - 2), everything.last(2), everything}) {
      const std::vector<int> reference = first_hits_reference(setup, part);
      ASSERT_EQ(shared.first_hits(part), reference) << "scene " << scene;
      ASSERT_EQ(narrow.first_hits(part), reference) << "scene " << scene;
    }
  }
}

TEST(RolloutKernel, BlockedIntervalsMatchABruteForceScan) {
  std::mt19937_64 rng(7);
  for (int scene = 0; scene < 40; ++scene) {
    const ConflictCase c = test::random_scene(rng);
    const RolloutSetup setup = make_rollout_setup(c, RolloutOptions{});
    for (std::size_t k = 0; k < setup.times.size(); k += 7) {
      const std::vector<Interval> blocked = blocked_intervals(setup, k, 0.0, 400.0);
      for (double s = 0.0; s < 400.0; s += 0.05) {
        bool in = false;
        for (const Interval& iv : blocked) in |= s > iv.lo && s < iv.hi;
        ASSERT_EQ(in, boxes_overlap(setup.initiator_boxes[k], responder_box(setup, s)))
            << "scene " << scene << " sample " << k << " s " << s;
      }
    }
  }
}

// The blocked interval of one segment as the plain separating-axis formula gives it: on each
// of the four axes the radius from all sixteen dot products, then the open σ-interval.
std::optional<Interval> plain_segment_interval(const RolloutSetup& setup, std::size_t k,
                                               std::size_t j) {
  const OrientedBox& ib = setup.initiator_boxes[k];
  const Trajectory& r = setup.conflict->responder;
  const PathSegment& seg = setup.path.segments()[j];
  const Vec2 u = setup.initiator_axes[k], w(-u.y(), u.x());
  const Vec2 e = seg.direction, n(-e.y(), e.x());
  const Vec2 d0 = seg.start - ib.center;
  Interval iv{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (const Vec2& a : {u, w, e, n}) {
    const double radius = 0.5 * (ib.length * std::abs(u.dot(a)) + ib.width * std::abs(w.dot(a)) +
                                 r.length * std::abs(e.dot(a)) + r.width * std::abs(n.dot(a))) -
                          kTouchTolerance;
    const double d0a = d0.dot(a), ea = e.dot(a);
    if (std::abs(ea) < 1e-14) {
      if (std::abs(d0a) < radius) continue;
      return std::nullopt;
    }
    double lo = (-radius - d0a) / ea, hi = (radius - d0a) / ea;
    if (lo > hi) std::swap(lo, hi);
    iv.lo = std::max(iv.lo, lo);
    iv.hi = std::min(iv.hi, hi);
    if (!(iv.lo < iv.hi)) return std::nullopt;
  }
  return iv;
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

TEST(RolloutKernel, SegmentIntervalsEqualThePlainFormulaBitForBit) {
  std::mt19937_64 rng(1402);
  int blocked = 0, total = 0;
  for (int scene = 0; scene < 60; ++scene) {
    ConflictCase c = test::random_scene(rng);
    for (AgentState& r : c.responder.samples) {  // many segments, each nearly collinear
      r.x = std::round(r.x * 1e9) / 1e9;
      r.y = std::round(r.y * 1e9) / 1e9;
    }
    const RolloutSetup setup = make_rollout_setup(c, RolloutOptions{});
    for (std::size_t k = 0; k < setup.times.size(); k += 5) {
      for (std::size_t j = 0; j < setup.path.segments().size(); ++j) {
        const std::optional<Interval> fast = segment_blocked(setup, k, j);
        const std::optional<Interval> plain = plain_segment_interval(setup, k, j);
        ASSERT_EQ(fast.has_value(), plain.has_value()) << "scene " << scene << " k " << k;
        ++total;
        if (!fast) continue;
        ++blocked;
        ASSERT_TRUE(same_bits(fast->lo, plain->lo) && same_bits(fast->hi, plain->hi))
            << "scene " << scene << " k " << k << " segment " << j;
      }
    }
  }
  EXPECT_GT(blocked, total / 100);  // the overlapping case is exercised, not only the empty one
}

TEST(RolloutSetup, AnExtendedWindowEqualsOneBuiltWholeBitForBit) {
  std::mt19937_64 rng(1403);
  std::uniform_real_distribution<double> share(0.0, 1.0);
  const auto same_vec = [](const Vec2& a, const Vec2& b) {
    return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y());
  };
  for (int scene = 0; scene < 100; ++scene) {
    const ConflictCase c = test::random_scene(rng);
    RolloutOptions first;
    first.horizon = std::round(share(rng) * 500) * first.step;  // 0 to the whole 10 s
    const RolloutSetup prefix = make_rollout_setup(c, first);
    prefix.path.heading(0);  // a cache filled before the copy is taken over as it is
    const RolloutSetup extended = extend_rollout_setup(prefix, RolloutOptions{});
    const RolloutSetup whole = make_rollout_setup(c, RolloutOptions{});
    ASSERT_EQ(extended.times.size(), whole.times.size()) << "scene " << scene;
    for (std::size_t k = 0; k < whole.times.size(); ++k) {
      ASSERT_TRUE(same_bits(extended.times[k], whole.times[k]) &&
                  same_bits(extended.s_logged[k], whole.s_logged[k]) &&
                  same_vec(extended.initiator_boxes[k].center, whole.initiator_boxes[k].center) &&
                  same_bits(extended.initiator_boxes[k].heading, whole.initiator_boxes[k].heading) &&
                  same_bits(extended.initiator_speeds[k], whole.initiator_speeds[k]) &&
                  same_vec(extended.initiator_axes[k], whole.initiator_axes[k]))
          << "scene " << scene << " sample " << k;
    }
    ASSERT_EQ(extended.path.segments().size(), whole.path.segments().size());
    for (std::size_t j = 0; j < whole.path.segments().size(); ++j) {
      ASSERT_TRUE(same_bits(extended.path.heading(j), whole.path.heading(j)) &&
                  same_vec(extended.path.axis(j), whole.path.axis(j)));
    }
    EXPECT_EQ(extended.path.point_arclengths(), whole.path.point_arclengths());
    EXPECT_EQ(extended.tolerance, whole.tolerance);
    const std::vector<ResponderMotion> motions = motion_grid(whole, c.por);
    EXPECT_EQ(first_hits_fast(extended, motions), first_hits_fast(whole, motions));
  }
}

TEST(RolloutKernel, ContactIsRefinedBelowTheSampleStep) {
  // Lead stopped 20 m ahead of a 10 m/s follower that never brakes: the follower's front
  // touches the lead's rear at t = 2.0 s exactly; samples every 0.3 s straddle it.
  test::RearEndSpec spec;
  spec.speed = 10.0;
  spec.lead_speed = 0.0;
  spec.gap = 20.0;
  spec.t_brake = 0.0;
  const ConflictCase c = test::rear_end(spec);
  RolloutOptions options;
  options.step = 0.3;
  const RolloutSetup setup = make_rollout_setup(c, options);
  const ResponderMotion never = make_motion(setup.logged, Response{});
  const std::vector<int> hit = first_hits_fast(setup, std::span(&never, 1));
  ASSERT_EQ(hit[0], 7);  // 2.1 s is the first overlapping sample
  const RolloutOutcome out = resolve_outcome(setup, never, hit[0], SeverityConfig{});
  EXPECT_NEAR(out.t_contact, 2.0, 1e-5);
}

TEST(RolloutKernel, AStoppedResponderCanStillBeHit) {
  // Responder at 15 m/s, front at x = -42.75 m at the PoR (t = 1 s), brakes at D so that
  // its front stops 0.5 m into the crossing lane (x = 0.5 > -0.9): D = 112.5 / 43.25.
  // The crossing initiator (12 m/s along +y) arrives later: its centre passes the origin
  // at t = 3.85 + 4 s, so its front reaches the responder's side (y = -0.9) at
  // t = 7.85 - 3.15 / 12 = 7.5875 s, long after the responder stopped (t = 6.77 s).
  test::CrossingSpec spec;
  spec.offset = 4.0;
  const ConflictCase c = test::crossing(spec);
  const RolloutSetup setup = make_rollout_setup(c, RolloutOptions{});
  const ResponderMotion m = make_motion(setup.logged, Response{c.por, 1e4, 112.5 / 43.25});
  const std::vector<int> fast = first_hits_fast(setup, std::span(&m, 1));
  EXPECT_EQ(fast, first_hits_reference(setup, std::span(&m, 1)));
  ASSERT_GE(fast[0], 0);
  const RolloutOutcome out = resolve_outcome(setup, m, fast[0], SeverityConfig{});
  EXPECT_NEAR(out.t_contact, 7.5875, 2e-3);
  EXPECT_DOUBLE_EQ(out.responder_speed, 0.0);
}

// Issue 10 item 6: a responder on a circle of radius 20 m at 10 m/s yaws at 0.5 rad/s; so
// does its counterfactual box at contact (the path's curvature × its speed), here running
// into a car standing on that circle 2 rad ahead.
TEST(RolloutKernel, AResponderOnACurveYawsAtContact) {
  ConflictCase c;
  c.scene_id = "curve";
  c.type = ConflictType::kRearEndLeadStopped;
  c.responder = {"R", AgentType::kPassenger, 4.5, 1.8, std::nullopt, {}};
  c.initiator = {"I", AgentType::kPassenger, 4.5, 1.8, std::nullopt, {}};
  for (int k = 0; k <= 60; ++k) {
    const double t = 0.1 * k, a = 0.5 * t;
    c.responder.samples.push_back({t, 20.0 * std::sin(a), 20.0 * (1.0 - std::cos(a)), a, 10.0});
    c.initiator.samples.push_back({t, 20.0 * std::sin(2.0), 20.0 * (1.0 - std::cos(2.0)), 2.0, 0.0});
  }
  const RolloutSetup setup = make_rollout_setup(c, RolloutOptions{});
  const ResponderMotion logged = make_motion(setup.logged, Response{});
  const std::vector<int> hit = first_hits_fast(setup, std::span(&logged, 1));
  ASSERT_EQ(hit, first_hits_reference(setup, std::span(&logged, 1)));
  ASSERT_GE(hit[0], 0);
  const RolloutOutcome out = resolve_outcome(setup, logged, hit[0], SeverityConfig{});
  // Path steps are 1 m chords turning by 0.05 rad: κ = 0.05 / (40·sin 0.025) m⁻¹.
  EXPECT_NEAR(out.responder_yaw_rate, 10.0 * 0.05 / (40.0 * std::sin(0.025)), 1e-9);
  EXPECT_NEAR(out.responder_yaw_rate, 0.5, 1e-3);
}

// resolve_outcome keeps in the setup the segment of its last contact, as a hint for the next
// refinement's search, and the face axes per responder segment and initiator heading vector:
// the outcomes must not depend on them. Every rollout resolved in a shared setup, forwards
// and then backwards, or in a fresh one with its hint at the path's end, equals the same
// rollout in a fresh setup, bit for bit. Random scenes with the responder's log rounded as
// above (paths of many segments), and crossings of a straight responder (one segment) by a
// slow initiator whose heading steps every few samples, so that rollouts touch the one
// segment under different initiator heading vectors.
int expect_outcomes_independent_of_history(const ConflictCase& c, const std::string& name) {
  const SeverityConfig severity;
  int collisions = 0;
  const RolloutSetup shared = make_rollout_setup(c, RolloutOptions{});
  const std::vector<ResponderMotion> motions = motion_grid(shared, c.por);
  const std::vector<int> hits = first_hits_fast(shared, motions);
  std::vector<RolloutOutcome> forwards(motions.size());
  for (std::size_t m = 0; m < motions.size(); ++m) {
    forwards[m] = resolve_outcome(shared, motions[m], hits[m], severity);
  }
  for (std::size_t m = motions.size(); m-- > 0;) {
    const RolloutOutcome backwards = resolve_outcome(shared, motions[m], hits[m], severity);
    const RolloutSetup fresh = make_rollout_setup(c, RolloutOptions{});
    const RolloutOutcome alone = resolve_outcome(fresh, motions[m], hits[m], severity);
    fresh.contact_segment = fresh.path.segments().size() - 1;  // as far as a hint can be
    const RolloutOutcome far = resolve_outcome(fresh, motions[m], hits[m], severity);
    for (const RolloutOutcome* o : {&std::as_const(forwards[m]), &backwards, &far}) {
      EXPECT_EQ(o->collision, alone.collision) << name << ' ' << m;
      EXPECT_EQ(o->level, alone.level) << name << ' ' << m;
      EXPECT_TRUE(same_bits(o->t_contact, alone.t_contact)) << name << ' ' << m;
      EXPECT_TRUE(same_bits(o->delta_v[0], alone.delta_v[0])) << name << ' ' << m;
      EXPECT_TRUE(same_bits(o->delta_v[1], alone.delta_v[1])) << name << ' ' << m;
      EXPECT_TRUE(same_bits(o->contact_speed, alone.contact_speed)) << name << ' ' << m;
      EXPECT_TRUE(same_bits(o->responder_yaw_rate, alone.responder_yaw_rate)) << name << ' ' << m;
      EXPECT_TRUE(same_bits(o->injury_risk, alone.injury_risk)) << name << ' ' << m;
    }
    collisions += alone.collision;
  }
  return collisions;
}

TEST(RolloutKernel, AnOutcomeDoesNotDependOnTheRolloutsResolvedBefore) {
  std::mt19937_64 rng(1414);
  int collisions = 0;
  std::size_t segments = 0;
  for (int scene = 0; scene < 60; ++scene) {
    ConflictCase c = test::random_scene(rng);
    for (AgentState& r : c.responder.samples) {
      r.x = std::round(r.x * 1e9) / 1e9;
      r.y = std::round(r.y * 1e9) / 1e9;
    }
    segments += make_rollout_setup(c, RolloutOptions{}).path.segments().size();
    collisions += expect_outcomes_independent_of_history(c, "random " + std::to_string(scene));
  }
  EXPECT_GT(collisions, 200);
  EXPECT_GT(segments, 60 * 20);
  int weaving = 0;
  for (double offset : {0.2, 0.6, 1.0, 1.4}) {
    ConflictCase c = test::crossing({.initiator_speed = 2.0, .offset = offset, .dt = 0.02});
    ASSERT_EQ(make_rollout_setup(c, RolloutOptions{}).path.segments().size(), 1u);
    for (std::size_t k = 0; k < c.initiator.samples.size(); ++k) {
      c.initiator.samples[k].heading += 0.01 * static_cast<double>(k / 5 % 4);
    }
    weaving += expect_outcomes_independent_of_history(c, "weaving " + std::to_string(offset));
  }
  EXPECT_GT(weaving, 40);
}

}  // namespace
}  // namespace fraccol::risk
