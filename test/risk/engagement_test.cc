// The contact as it develops (issue 10, item 1): impulse centre and normal from the
// engagement after first touch, so that Δv does not jump when the poses move by a
// measurement error; and friction chosen by the contact's geometry (item 7).
#include "fraccol/risk/engagement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "fraccol/risk/rollout.h"
#include "fraccol/risk/rollout_kernel.h"
#include "fraccol/risk/severity.h"

namespace fraccol::risk {
namespace {

constexpr double kPi = std::numbers::pi;

FramedBox box(double x, double y, double heading, double length, double width) {
  return framed(OrientedBox{Vec2(x, y), heading, length, width});
}

TEST(Engagement, AlignedRearEndActsOnTheCentrelineWhateverTheFirstTouch) {
  // Two 5 × 2 m boxes in one lane, the follower 1 cm into the lead. Tilting the follower by
  // 1e-3 rad makes the first touch a corner 1 m off the centreline; the engagement over
  // 0.5 m of travel moves the impulse centre by ε·W²/(12·travel)-ish, not by 1 m.
  const FramedBox lead = box(5, 0, 0, 5, 2);
  for (double tilt : {0.0, 1e-3, -1e-3}) {
    const FramedBox follower = box(0.01, 0, tilt, 5, 2);
    const auto e = engagement(lead, follower, Vec2(20, 0) - Vec2(0, 0));
    ASSERT_TRUE(e.has_value());
    // In the follower's own poses the impulse centre is on its front, on the centreline.
    EXPECT_NEAR(e->r_b.y(), 0.0, 2e-3) << tilt;
    EXPECT_NEAR(e->r_a.y(), 0.0, 2e-3) << tilt;
    EXPECT_NEAR(std::abs(e->normal.x()), 1.0, 1e-5) << tilt;
  }
}

TEST(Engagement, NormalIsTheFaceTheApproachCrossedNotTheLeastOverlap) {
  // A follower whose front overlaps the lead's rear by 5 cm laterally: after 0.5 m of crush
  // the least penetration is the 5 cm sideways, but the approach crossed the rear face.
  const FramedBox lead = box(5, 0, 0, 5, 2);
  const FramedBox follower = box(0.001, 1.95, 0, 5, 2);
  const auto e = engagement(lead, follower, Vec2(-10, 0));
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(std::abs(e->normal.x()), 1.0, 1e-12);
}

TEST(Engagement, CornerOnCornerBlendsTheTwoFacesItCrosses) {
  // b approaches a along the diagonal: both of a's faces at that corner are crossed at once.
  const FramedBox a = box(0, 0, 0, 2, 2);
  const FramedBox b = box(1.999, 1.999, 0, 2, 2);
  const auto e = engagement(a, b, Vec2(-1, -1));
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(e->normal.x(), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(e->normal.y(), std::sqrt(0.5), 1e-9);
}

TEST(Engagement, SwappingTheBodiesSwapsLeverArmsAndFlipsTheNormal) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 500; ++i) {
    const FramedBox a = box(U(rng), U(rng), kPi * U(rng), 4.5, 1.8);
    const FramedBox b = box(3 * U(rng), 3 * U(rng), kPi * U(rng), 4.0, 1.7);
    const Vec2 v(10 * U(rng), 10 * U(rng));
    const auto ab = engagement(a, b, v);
    const auto ba = engagement(b, a, -v);
    ASSERT_EQ(ab.has_value(), ba.has_value());
    if (!ab) continue;
    EXPECT_NEAR((ab->r_a - ba->r_b).norm(), 0, 1e-9);
    EXPECT_NEAR((ab->r_b - ba->r_a).norm(), 0, 1e-9);
    EXPECT_NEAR((ab->normal + ba->normal).norm(), 0, 1e-9);
  }
}

// What the contact refinement calls once it has found the boxes overlapping.
TEST(Engagement, OfBoxesKnownToOverlapIsTheEngagementBitForBit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  int overlapping = 0;
  for (int i = 0; i < 2000; ++i) {
    const FramedBox a = box(U(rng), U(rng), kPi * U(rng), 4.5, 1.8);
    const FramedBox b = box(3 * U(rng), 3 * U(rng), i % 3 == 0 ? a.box.heading : kPi * U(rng), 4.0, 1.7);
    const Vec2 v = i % 50 == 0 ? Vec2::Zero() : Vec2(10 * U(rng), 10 * U(rng));
    const std::optional<Engagement> e = engagement(a, b, v);
    ASSERT_EQ(e.has_value(), boxes_overlap(a, b)) << i;
    if (!e) continue;
    ++overlapping;
    const Engagement known = engagement_of_overlapping(a, b, v);
    EXPECT_EQ(known.r_a, e->r_a) << i;
    EXPECT_EQ(known.r_b, e->r_b) << i;
    EXPECT_EQ(known.normal, e->normal) << i;
  }
  EXPECT_GT(overlapping, 500);
}

// ---- Item 7: friction by contact geometry ---------------------------------------------------

CollidingAgent car(double x, double y, double heading, Vec2 velocity, double yaw_inertia = 0) {
  CollidingAgent c{AgentType::kPassenger, OrientedBox{Vec2(x, y), heading, 4.5, 1.8}, velocity,
                   0.0, body_properties(AgentType::kPassenger, 4.5, 1.8, 1500.0)};
  if (yaw_inertia > 0) c.body.yaw_inertia = yaw_inertia;
  return c;
}

TEST(Friction, GlancingSideswipeSlidesAndItsDeltaVFollowsFromMomentumAlone) {
  // Side by side in adjacent lanes, 1 mm into each other: a passes at 30 m/s, b at 20 m/s
  // drifts toward it at 1 m/s. Without rotation (yaw inertia → ∞) momentum alone gives the
  // answer: the normal impulse stops the 1 m/s of closing and rebounds e·1 m/s, so each
  // 1500 kg car changes its normal velocity by (1 + e)·1/2; sliding adds μ times that
  // tangentially: Δv = (1 + e)/2·√(1 + μ²) = 0.55·√1.25 = 0.6149 m/s each, L2.
  // Common tangential velocity (mu: null) would also kill the 10 m/s of relative sliding at
  // the contact: Δv = ½·√(1.1² + 10²) = 5.03 m/s each, L1 — the overstatement.
  const SeverityConfig config;  // the defaults: e = 0.1, μ = 0.5
  ASSERT_TRUE(config.mu.has_value());
  EXPECT_EQ(*config.mu, 0.5);
  const double huge = 1e15;
  const CollidingAgent a = car(0, 1.7995, 0, Vec2(30, 0), huge);
  const CollidingAgent b = car(0, 0, 0, Vec2(20, 1), huge);
  const CollisionSeverity s = assess_collision(a, b, config);
  const double expected = 0.55 * std::sqrt(1.25);
  EXPECT_NEAR(s.delta_v[0], expected, 1e-6);
  EXPECT_NEAR(s.delta_v[1], expected, 1e-6);
  EXPECT_EQ(s.level, Level::kL2);

  SeverityConfig common = config;
  common.mu.reset();
  const CollisionSeverity c = assess_collision(a, b, common);
  EXPECT_NEAR(c.delta_v[0], 0.5 * std::hypot(1.1, 10.0), 1e-6);
  EXPECT_EQ(c.level, Level::kL1);

  // With real yaw inertias the cars also spin a little; the Δv stays within 10 %
  // of the momentum figure, and L2.
  const CollisionSeverity r =
      assess_collision(car(0, 1.7995, 0, Vec2(30, 0)), car(0, 0, 0, Vec2(20, 1)), config);
  EXPECT_NEAR(r.delta_v[0], expected, 0.10 * expected);
  EXPECT_EQ(r.level, Level::kL2);
}

TEST(Friction, CentralImpactsStillReachCommonVelocity) {
  // Head-on and rear-end of identical cars: the common-velocity impulse needs no friction
  // (μ0 = 0 < μ), so D1 holds with the default μ: Δv = 5 m/s each at 10 m/s, e = 0.
  SeverityConfig config;
  config.restitution = 0;
  const CollisionSeverity s =
      assess_collision(car(0, 0, 0, Vec2(10, 0)), car(4.499, 0, 0, Vec2::Zero()), config);
  EXPECT_NEAR(s.delta_v[0], 5.0, 1e-9);
  EXPECT_NEAR(s.delta_v[1], 5.0, 1e-9);
}

// ---- Property test: Δv does not jump under measurement-sized pose errors --------------------

// Two agents at constant velocity along their headings, posed at t_c = 2 s; the boxes
// collide somewhere before or at t_c. Sampled every 0.1 s over [0, 3] s.
struct Pose {
  Vec2 p;
  double heading;
  double speed;
  double length;
  double width;
  AgentType type;
};

Trajectory trajectory(const std::string& id, const Pose& pose) {
  Trajectory t;
  t.id = id;
  t.type = pose.type;
  t.length = pose.length;
  t.width = pose.width;
  const Vec2 v = pose.speed * direction(pose.heading);
  for (int k = 0; k <= 30; ++k) {
    const double time = 0.1 * k;
    const Vec2 x = pose.p + (time - 2.0) * v;
    t.samples.push_back({time, x.x(), x.y(), pose.heading, pose.speed});
  }
  return t;
}

ConflictCase impact_case(const Pose& a, const Pose& b) {
  ConflictCase c;
  c.scene_id = "impact";
  c.type = ConflictType::kOther;
  c.initiator = trajectory("A", a);
  c.responder = trajectory("B", b);
  c.por = 0;
  return c;
}

// The logged outcome: both agents as posed, first contact refined, crash severity.
RolloutOutcome logged_outcome(const ConflictCase& c) {
  const RolloutSetup setup = make_rollout_setup(c, RolloutOptions{});
  const ResponderMotion logged = make_motion(setup.logged, Response{});
  const std::vector<int> hit = first_hits_reference(setup, std::span(&logged, 1));
  return resolve_outcome(setup, logged, hit[0], SeverityConfig{});
}

bool apart_at_start(const ConflictCase& c) {
  const AgentState& a = c.initiator.samples.front();
  const AgentState& b = c.responder.samples.front();
  return box_separation(OrientedBox{Vec2(a.x, a.y), a.heading, c.initiator.length, c.initiator.width},
                        OrientedBox{Vec2(b.x, b.y), b.heading, c.responder.length,
                                    c.responder.width}) > 0.05;
}

enum class Family { kAligned, kOblique, kCornerOn };

class ImpactGenerator {
 public:
  explicit ImpactGenerator(unsigned seed) : rng_(seed) {}

  std::pair<Pose, Pose> next(Family family) {
    const double scene = uniform(-kPi, kPi);  // the whole scene's orientation
    Pose a = vehicle(scene);
    Pose b = vehicle(scene);
    a.p = Vec2(uniform(-50, 50), uniform(-50, 50));
    const Vec2 ua = direction(a.heading), na(-ua.y(), ua.x());
    switch (family) {
      case Family::kAligned: {
        // Rear-end or head-on along a's axis, lateral offset from none to a sliver.
        const bool head_on = uniform(0, 1) < 0.3;
        b.heading = head_on ? a.heading + kPi : a.heading;
        const double offset = pick_offset(0.5 * (a.width + b.width));
        const double side = head_on ? 1 : -1;  // b behind a (rear-end) or ahead (head-on)
        b.p = a.p + side * (0.5 * (a.length + b.length) - 0.3) * ua + offset * na;
        a.speed = head_on ? uniform(3, 20) : uniform(0, 15);
        b.speed = head_on ? uniform(3, 20) : a.speed + uniform(3, 20);
        break;
      }
      case Family::kOblique: {
        // b's front centre 0.3 m into a's side (or front or rear) at 20°–160°.
        const double angle = uniform(20, 160) * kPi / 180 * (uniform(0, 1) < 0.5 ? 1 : -1);
        b.heading = a.heading + angle;
        const Vec2 ub = direction(b.heading);
        const double along = uniform(-0.45, 0.45) * a.length;
        const double side = angle > 0 ? -1 : 1;  // b comes from the side it points away from
        const Vec2 target = a.p + along * ua + side * (0.5 * a.width - 0.3) * na;
        b.p = target - 0.5 * b.length * ub;
        a.speed = uniform(0, 20);
        b.speed = uniform(3, 20);
        break;
      }
      case Family::kCornerOn: {
        // b's front corner into a corner of a, at 20°–160°, offsets of ±0.4 m around it.
        const double angle = uniform(20, 160) * kPi / 180 * (uniform(0, 1) < 0.5 ? 1 : -1);
        b.heading = a.heading + angle;
        const Vec2 ub = direction(b.heading), nb(-ub.y(), ub.x());
        const double side = angle > 0 ? -1 : 1;
        const double end = uniform(0, 1) < 0.5 ? 1 : -1;
        const Vec2 corner = a.p + end * 0.5 * a.length * ua + side * 0.5 * a.width * na;
        const Vec2 target = corner + uniform(-0.4, 0.4) * ua + uniform(-0.4, 0.4) * na;
        const double corner_side = uniform(0, 1) < 0.5 ? 1 : -1;
        b.p = target - 0.5 * b.length * ub - corner_side * 0.5 * b.width * nb;
        a.speed = uniform(0, 20);
        b.speed = uniform(3, 20);
        break;
      }
    }
    return {a, b};
  }

  Pose perturbed(Pose p) {
    p.p += Vec2(sign() * 0.01, sign() * 0.01);
    p.heading += sign() * 1e-3;
    return p;
  }

 private:
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  double sign() { return uniform(0, 1) < 0.5 ? -1.0 : 1.0; }

  Pose vehicle(double heading) {
    const double u = uniform(0, 1);
    if (u < 0.1) return {Vec2::Zero(), heading, 0, uniform(8, 12), 2.5, AgentType::kTruck};
    // A third of the cars are exactly 4.5 × 1.8 m, so aligned pairs share their edges.
    if (u < 0.4) return {Vec2::Zero(), heading, 0, 4.5, 1.8, AgentType::kPassenger};
    return {Vec2::Zero(), heading, 0, uniform(3.5, 5.5), uniform(1.6, 2.0), AgentType::kPassenger};
  }

  // Lateral offset of an aligned pair: exactly in line, a random offset, or a sliver.
  double pick_offset(double half_widths) {
    const double u = uniform(0, 1);
    if (u < 0.4) return 0;
    const double s = sign();
    if (u < 0.7) return s * uniform(0, half_widths - 0.1);
    return s * (half_widths - uniform(0.1, 0.3));
  }

  std::mt19937 rng_;
};

bool near_threshold(double max_dv, double band) {
  const SeverityThresholds t;
  for (double mph : {t.vehicle_l1_mph, t.vehicle_l0_mph}) {
    if (std::abs(max_dv - mph_to_mps(mph)) <= band) return true;
  }
  return false;
}

// Over 1,200 random two-box impacts (400 each: aligned — exactly in line, offset, a sliver —
// oblique, corner-on), each pose moved ±1 cm and turned ±1e-3 rad four times. Aligned
// impacts must move each body's Δv by at most 2 % of the larger Δv, and change the level
// only within that band of a threshold. Oblique and corner-on impacts do not all meet it
// yet (README "Crash severity"): where the relative motion nearly slides along a face, a
// centimetre moves the first touch along that face several times as far, and corner-on
// contacts that the 0.02 s samples catch one step apart jump; the test holds them to the
// share measured when the engagement rule was introduced, so that a regression shows.
TEST(EngagementProperty, PoseErrorsOfACentimetreMoveDeltaVByAtMostTwoPercent) {
  ImpactGenerator gen(2026);
  constexpr int kPerFamily = 400;
  const struct {
    Family family;
    const char* name;
    int allowed_over_band;  // impacts with a perturbation beyond the 2 % band
  } families[] = {{Family::kAligned, "aligned", 0},
                  {Family::kOblique, "oblique", 25},
                  {Family::kCornerOn, "corner-on", 55}};
  int impacts = 0;
  for (const auto& f : families) {
    int family_impacts = 0, over_band = 0, level_changes = 0;
    double worst = 0;
    for (int attempt = 0; family_impacts < kPerFamily && attempt < 4000; ++attempt) {
      const auto [a, b] = gen.next(f.family);
      const ConflictCase base = impact_case(a, b);
      if (!apart_at_start(base)) continue;
      const RolloutOutcome o = logged_outcome(base);
      if (!o.collision) continue;
      const double larger = std::max(o.delta_v[0], o.delta_v[1]);
      if (larger < 0.5) continue;  // a touch with no closing speed to speak of
      ++family_impacts;
      const double band = 0.02 * larger;
      bool over = false;
      for (int k = 0; k < 4; ++k) {
        const RolloutOutcome p = logged_outcome(impact_case(gen.perturbed(a), gen.perturbed(b)));
        if (!p.collision) {  // a graze that a centimetre decides
          over = true;
          continue;
        }
        for (int i = 0; i < 2; ++i) {
          const double change = std::abs(p.delta_v[i] - o.delta_v[i]);
          worst = std::max(worst, change / larger);
          if (change > band) {
            over = true;
            if (f.allowed_over_band == 0) {
              ADD_FAILURE() << f.name << " attempt " << attempt << " body " << i << ": Δv "
                            << o.delta_v[i] << " → " << p.delta_v[i];
            }
          }
        }
        if (p.level != o.level) {
          ++level_changes;
          if (f.allowed_over_band == 0) {
            EXPECT_TRUE(near_threshold(larger, band))
                << f.name << " attempt " << attempt << ": level changed, larger Δv " << larger;
          }
        }
      }
      over_band += over;
    }
    EXPECT_EQ(family_impacts, kPerFamily) << f.name;
    EXPECT_LE(over_band, f.allowed_over_band) << f.name;
    std::cout << f.name << ": " << family_impacts << " impacts, " << over_band
              << " beyond the 2 % band, worst change " << worst
              << " of the larger Δv, level changes " << level_changes << "\n";
    impacts += family_impacts;
  }
  EXPECT_GE(impacts, 1000);
}

}  // namespace
}  // namespace fraccol::risk
