#include "fraccol/risk/conflict_analysis.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace fraccol::risk {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 0.05;  // log sample step [s]; the analysis grid uses the same step
// Cue times below are worked out in continuous time; the analysis sees them on the 0.05 s
// grid, one step late at most, so 0.1 s is two grid steps of slack.
constexpr double kCueTolerance = 0.1;  // [s]

// ---------------------------------------------------------------------------------------
// Scene builders: an agent is a footprint plus a closed-form motion profile, sampled at kDt.

struct Motion {
  double x = 0;
  double y = 0;
  double heading = 0;
  double speed = 0;
};
using MotionProfile = std::function<Motion(double t)>;

struct Footprint {
  AgentType type;
  double length;
  double width;
};
constexpr Footprint kCar{AgentType::kPassenger, 4.5, 1.8};
constexpr Footprint kPedestrian{AgentType::kPedestrian, 0.5, 0.5};
constexpr Footprint kBicycle{AgentType::kBicycle, 1.8, 0.6};

Trajectory track(const std::string& id, Footprint footprint, const MotionProfile& motion,
                 double t_end, double t_begin = 0) {
  Trajectory x;
  x.id = id;
  x.type = footprint.type;
  x.length = footprint.length;
  x.width = footprint.width;
  const long n = std::lround((t_end - t_begin) / kDt);
  for (long i = 0; i <= n; ++i) {
    const double t = t_begin + static_cast<double>(i) * kDt;
    const Motion m = motion(t);
    x.samples.push_back({t, m.x, m.y, m.heading, m.speed});
  }
  return x;
}

// Constant velocity from (x0, y0) at t = 0.
MotionProfile cruise(double x0, double y0, double heading, double v) {
  return [=](double t) {
    return Motion{x0 + v * t * std::cos(heading), y0 + v * t * std::sin(heading), heading, v};
  };
}

// Eastward at v0, braking at `decel` from t_brake until it stops.
MotionProfile brake_at(double x0, double y0, double v0, double t_brake, double decel) {
  return [=](double t) {
    if (t <= t_brake) return Motion{x0 + v0 * t, y0, 0, v0};
    const double tau = std::min(t - t_brake, v0 / decel);
    return Motion{x0 + v0 * t_brake + v0 * tau - decel * tau * tau / 2, y0, 0,
                  v0 - decel * tau};
  };
}

// Along `heading` at v_long, with a lateral speed v_lat (positive = to its left) from
// t_start until it has moved `distance` sideways; heading follows the velocity.
MotionProfile lateral_move(double x0, double y0, double heading, double v_long, double t_start,
                           double v_lat, double distance) {
  const double duration = distance / std::abs(v_lat);
  return [=](double t) {
    const bool moving = t >= t_start && t < t_start + duration;
    const double lateral = v_lat * std::clamp(t - t_start, 0.0, duration);
    const double v_side = moving ? v_lat : 0;
    const double c = std::cos(heading);
    const double s = std::sin(heading);
    const double along = v_long * t;
    return Motion{x0 + c * along - s * lateral, y0 + s * along + c * lateral,
                  heading + std::atan2(v_side, v_long), std::hypot(v_long, v_side)};
  };
}

// Eastward at v, then from t_turn a left turn of radius r through `angle`, then straight on.
MotionProfile arc_turn(double x0, double y0, double v, double t_turn, double r, double angle) {
  const double cx = x0 + v * t_turn;
  const double cy = y0 + r;
  const double turn_duration = angle * r / v;
  return [=](double t) {
    if (t <= t_turn) return Motion{x0 + v * t, y0, 0, v};
    const double theta = v * (std::min(t, t_turn + turn_duration) - t_turn) / r;
    const double after = std::max(0.0, t - t_turn - turn_duration) * v;
    return Motion{cx + r * std::sin(theta) + after * std::cos(theta),
                  cy - r * std::cos(theta) + after * std::sin(theta), theta, v};
  };
}

// Eastward at v, then from t_turn a 90° left turn of radius r, then northward.
MotionProfile left_turn(double x0, double y0, double v, double t_turn, double r) {
  return arc_turn(x0, y0, v, t_turn, r, kPi / 2);
}

// Eastward: from v0 accelerating at `accel` until t_accel, then steady, then from t_brake
// braking at `decel` to a stop.
MotionProfile accelerate_then_brake(double x0, double y0, double v0, double accel, double t_accel,
                                    double t_brake, double decel) {
  return [=](double t) {
    const double ta = std::min(t, t_accel);
    double x = x0 + v0 * ta + accel * ta * ta / 2;
    const double v1 = v0 + accel * t_accel;
    if (t <= t_accel) return Motion{x, y0, 0, v0 + accel * t};
    x += v1 * (std::min(t, t_brake) - t_accel);
    if (t <= t_brake) return Motion{x, y0, 0, v1};
    const double tau = std::min(t - t_brake, v1 / decel);
    return Motion{x + v1 * tau - decel * tau * tau / 2, y0, 0, v1 - decel * tau};
  };
}

// Standing at (x0, y0) facing east until t_start, then pulling out to the left at `angle`,
// accelerating at `accel` until it has moved `lateral` sideways, then east at that speed.
MotionProfile pull_out(double x0, double y0, double t_start, double angle, double accel,
                       double lateral) {
  const double path = lateral / std::sin(angle);       // along the slanted part [m]
  const double t_slant = std::sqrt(2 * path / accel);  // its duration [s]
  const double v_end = accel * t_slant;
  return [=](double t) {
    if (t <= t_start) return Motion{x0, y0, 0, 0};
    const double tau = t - t_start;
    if (tau <= t_slant) {
      const double d = accel * tau * tau / 2;
      return Motion{x0 + d * std::cos(angle), y0 + d * std::sin(angle), angle, accel * tau};
    }
    return Motion{x0 + path * std::cos(angle) + v_end * (tau - t_slant), y0 + lateral, 0, v_end};
  };
}

// Standing at (x0, y0) facing `heading` until t_start, then reversing at `speed` (> 0).
MotionProfile reverse_from(double x0, double y0, double heading, double speed, double t_start) {
  return [=](double t) {
    const double d = -speed * std::max(0.0, t - t_start);
    return Motion{x0 + d * std::cos(heading), y0 + d * std::sin(heading), heading,
                  t >= t_start ? -speed : 0};
  };
}

// Standing at (x0, y0) facing `heading` until t_start, then walking at v.
MotionProfile walk_from(double x0, double y0, double heading, double v, double t_start) {
  return [=](double t) {
    const double d = v * std::max(0.0, t - t_start);
    return Motion{x0 + d * std::cos(heading), y0 + d * std::sin(heading), heading,
                  t >= t_start ? v : 0};
  };
}

// The scene's mirror image in the x axis (left and right swapped).
Trajectory mirrored(Trajectory x) {
  for (AgentState& p : x.samples) {
    p.y = -p.y;
    p.heading = std::remainder(-p.heading, 2 * kPi);
  }
  return x;
}

// The scene rotated by `angle` about the origin, then shifted by (dx, dy).
Trajectory transformed(Trajectory x, double angle, double dx, double dy) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  for (AgentState& p : x.samples) {
    const double px = p.x;
    p.x = c * px - s * p.y + dx;
    p.y = s * px + c * p.y + dy;
    p.heading = std::remainder(p.heading + angle, 2 * kPi);
  }
  return x;
}

// ---------------------------------------------------------------------------------------
// One scene per recognised type, with the expected initiator and the hand-computed PoR cue.

struct Case {
  std::string name;
  Trajectory a;
  Trajectory b;
  ConflictType type;
  std::string initiator;
  std::optional<double> por;  // nullopt: the PoR is the onset t0
  SceneContext context = {};  // the agents' road context, where the type needs it
};

constexpr Footprint kMotorcycle{AgentType::kMotorcycle, 2.2, 0.8};

RoadContext dir(const std::string& link_dir) { return RoadContext{link_dir, "", false}; }

// The scenes of the types that issue 18 added, each with its hand-worked cue.
void add_issue18_cases(std::vector<Case>& cases) {
  // Lead 30 m ahead at 10 m/s speeds up at 1.5 m/s² for 2 s (by 3 m/s), then brakes at
  // 6 m/s² from 2.5 s: brake onset 2.5 s.
  cases.push_back({"rear_end_lead_accelerating_then_braking", track("f", kCar, cruise(0, 0, 0, 15), 7),
                   track("l", kCar, accelerate_then_brake(30, 0, 10, 1.5, 2.0, 2.5, 6), 7),
                   ConflictType::kRearEndLeadAcceleratingThenBraking, "l", 2.5});
  // The follower at 20 m/s changes from the left lane into the lane of a 10 m/s car 45 m
  // ahead (moving right at 1 m/s from 1 s) and runs into its back at 4.05 s: lateral onset 1.0 s.
  cases.push_back({"rear_end_follower_manoeuvre",
                   track("c", kCar, lateral_move(0, 3.5, 0, 20, 1.0, -1.0, 3.5), 7),
                   track("l", kCar, cruise(45, 0, 0, 10), 7), ConflictType::kRearEndFollowerManoeuvre,
                   "c", 1.0});
  // A car standing at the kerb 3.2 m right of a 12 m/s car's lane pulls out at 30° from 1 s
  // (2 m/s²) into it, 40 m ahead: its lateral speed 2τ · sin 30° passes 0.3 m/s at τ = 0.3 s.
  cases.push_back({"pull_out", track("r", kCar, cruise(0, 0, 0, 12), 7),
                   track("p", kCar, pull_out(40, -3.2, 1.0, kPi / 6, 2.0, 3.2), 7),
                   ConflictType::kPullOut, "p", 1.3});
  // A car 2.6 m left of another, both at 15 m/s, drifts right at 0.5 m/s from 1 s by 1 m
  // (no lane change) until they touch: lateral onset 1.0 s.
  cases.push_back({"drift", track("d", kCar, lateral_move(0, 2.6, 0, 15, 1.0, -0.5, 1.0), 6),
                   track("r", kCar, cruise(0, 0, 0, 15), 6), ConflictType::kDrift, "d", 1.0});
  // The cut-in of ClassifiesEachRecognisedScene by a motorcycle: lateral onset 1.0 s.
  cases.push_back({"motorcycle_filtering",
                   track("m", kMotorcycle, lateral_move(30, 3.5, 0, 15, 1.0, -1.0, 3.5), 7),
                   track("r", kCar, cruise(0, 0, 0, 20), 7), ConflictType::kMotorcycleFiltering,
                   "m", 1.0});
  // A car facing north 6 m north of a 10 m/s eastbound car's lane reverses south at 1.5 m/s
  // from 1 s across it: reverse-motion onset 1.0 s.
  cases.push_back({"backing", track("r", kCar, cruise(-40, 0, 0, 10), 7),
                   track("b", kCar, reverse_from(0, 6, kPi / 2, 1.5, 1.0), 7),
                   ConflictType::kBacking, "b", 1.0});
  // Eastbound at 5 m/s, a U-turn of radius 1.75 m from 2 s into the westbound lane ahead of
  // a 12 m/s westbound car: turn onset 2.0 s.
  cases.push_back({"u_turn", track("u", kCar, arc_turn(0, -1.75, 5, 2.0, 1.75, kPi), 6),
                   track("o", kCar, cruise(60, 1.75, kPi, 12), 6), ConflictType::kUTurn, "u", 2.0});
  // Eastbound at 10 m/s, a left turn (r = 10 m) from 2 s into the northbound lane x = 0, just
  // ahead of a 14 m/s northbound car coming from its right: turn onset 2.0 s.
  cases.push_back({"left_turn_into_path", track("t", kCar, left_turn(-30, -1.75, 10, 2.0, 10), 7),
                   track("r", kCar, cruise(0, -50, kPi / 2, 14), 7),
                   ConflictType::kLeftTurnIntoPath, "t", 2.0});
  // Its mirror image: a right turn into the path of a car coming from the left.
  cases.push_back({"right_turn_into_path",
                   mirrored(track("t", kCar, left_turn(-30, -1.75, 10, 2.0, 10), 7)),
                   mirrored(track("r", kCar, cruise(0, -50, kPi / 2, 14), 7)),
                   ConflictType::kRightTurnIntoPath, "t", 2.0});
  // The same left turn across a 12 m/s southbound car from its left (x = −3.5 m), whose path
  // it crosses at t ≈ 2.7 s: turn onset 2.0 s.
  cases.push_back({"left_turn_across_path_lateral",
                   track("t", kCar, left_turn(-30, -1.75, 10, 2.0, 10), 7),
                   track("r", kCar, cruise(-3.5, 33, -kPi / 2, 12), 7),
                   ConflictType::kLeftTurnAcrossPathLateral, "t", 2.0});
  // From the left lane a right turn (r = 8 m, 8 m/s) from 2 s across a 10 m/s car alongside
  // in the right lane: turn onset 2.0 s.
  cases.push_back({"same_direction_turn",
                   mirrored(track("t", kCar, left_turn(-20, 0, 8, 2.0, 8), 6)),
                   track("r", kCar, cruise(-26, -3.5, 0, 10), 6), ConflictType::kSameDirectionTurn,
                   "t", 2.0});
  // The same right turn across a 5 m/s cyclist riding straight on alongside, 2 m to its
  // right: turn onset 2.0 s.
  cases.push_back({"cyclist_turn_hook", mirrored(track("t", kCar, left_turn(-20, 0, 8, 2.0, 8), 6)),
                   track("bike", kBicycle, cruise(1.29 - 13.6, -2, 0, 5), 6),
                   ConflictType::kCyclistTurnHook, "t", 2.0});
  // A left-turner waiting in the junction (standing, not yet yawing) for an oncoming car: only
  // its link's direction tells the turn; the right of way is the oncoming car's.
  cases.push_back({"left_turn_across_path_opposite_by_link", track("t", kCar, cruise(0, 0, 0, 0), 6),
                   track("o", kCar, cruise(40, 0.5, kPi, 12), 6),
                   ConflictType::kLeftTurnAcrossPathOpposite, "t", std::nullopt,
                   {dir("l"), dir("s")}});
}

// Follower at 15 m/s behind a lead 25 m ahead (20.5 m bumper gap) that brakes at 4 m/s² from
// t = 2 s: the lead's brake onset, 2.0 s, is the cue.
Case lead_decelerating_case() {
  return {"rear_end_lead_decelerating", track("f", kCar, cruise(0, 0, 0, 15), 8),
          track("l", kCar, brake_at(25, 0, 15, 2.0, 4.0), 8),
          ConflictType::kRearEndLeadDecelerating, "l", 2.0};
}

std::vector<Case> recognised_cases() {
  std::vector<Case> cases;
  // Lead standing 100 m ahead (95.5 m centre distance to contact) for the whole log: the
  // follower sees TTC < 4 s once (95.5 − 15 t) / 15 < 4, at t = 35.5 / 15 = 2.367 s.
  cases.push_back({"rear_end_lead_stopped", track("f", kCar, cruise(0, 0, 0, 15), 8),
                   track("l", kCar, cruise(100, 0, 0, 0), 8), ConflictType::kRearEndLeadStopped,
                   "l", 35.5 / 15});
  // Lead at 10 m/s brakes at 5 m/s² from t = 1 s, 73 m ahead: it is below 0.5 m/s from
  // t = 2.9 s, where the bumper gap is 73 + 19.975 − 43.5 − 4.5 = 45 m (TTC 3.1 s); TTC < 4 s
  // came earlier (≈ 2.5 s), so the later stop time is the cue.
  cases.push_back({"rear_end_lead_stops_late", track("f", kCar, cruise(0, 0, 0, 15), 6),
                   track("l", kCar, brake_at(73, 0, 10, 1.0, 5.0), 6),
                   ConflictType::kRearEndLeadStopped, "l", 2.9});
  cases.push_back(lead_decelerating_case());
  // Lead at 10 m/s, 35.5 m bumper gap, follower at 15 m/s: TTC = (35.5 − 5 t) / 5 < 4 at 3.1 s.
  cases.push_back({"rear_end_lead_slower", track("f", kCar, cruise(0, 0, 0, 15), 10),
                   track("l", kCar, cruise(40, 0, 0, 10), 10), ConflictType::kRearEndLeadSlower,
                   "l", 3.1});
  // Changer 30 m ahead in the left lane at 15 m/s moves right at 1 m/s from t = 1 s into the
  // lane of a 20 m/s follower and ends ahead of it: lateral onset 1.0 s.
  cases.push_back({"cut_in", track("c", kCar, lateral_move(30, 3.5, 0, 15, 1.0, -1.0, 3.5), 7),
                   track("r", kCar, cruise(0, 0, 0, 20), 7), ConflictType::kCutIn, "c", 1.0});
  // The same lane change alongside the other car: sideswipe, lateral onset 1.0 s.
  cases.push_back({"lane_change_sideswipe",
                   track("c", kCar, lateral_move(0, 3.5, 0, 15, 1.0, -1.0, 3.5), 7),
                   track("r", kCar, cruise(0, 0, 0, 15), 7), ConflictType::kLaneChangeSideswipe,
                   "c", 1.0});
  // Oncoming car drifts across the centre line toward the other's lane from t = 1 s.
  cases.push_back({"head_on", track("r", kCar, cruise(0, 0, 0, 15), 6),
                   track("e", kCar, lateral_move(120, 3.5, kPi, 15, 1.0, 1.0, 3.5), 6),
                   ConflictType::kHeadOn, "e", 1.0});
  // Eastbound car turns left (r = 10 m, 1 rad/s) from t = 3.5 s across an oncoming 15 m/s car
  // that reaches the conflict point (2.6, 1.75) at t ≈ 4.4 s: turn onset 3.5 s.
  cases.push_back({"left_turn_across_path_opposite",
                   track("t", kCar, left_turn(-40, -1.75, 10, 3.5, 10), 8),
                   track("s", kCar, cruise(68, 1.75, kPi, 15), 8),
                   ConflictType::kLeftTurnAcrossPathOpposite, "t", 3.5});
  // Northbound car's front reaches the eastbound car's corridor (|y| <= 0.9 m) at
  // (40 − 2.25 − 0.9) / 10 = 3.685 s, before the eastbound one reaches the northbound
  // corridor at (50 − 2.25 − 0.9) / 12 = 3.904 s: PoR one second before, 2.685 s.
  cases.push_back({"straight_crossing_path", track("e", kCar, cruise(-50, 0, 0, 12), 8),
                   track("n", kCar, cruise(0, -40, kPi / 2, 10), 8),
                   ConflictType::kStraightCrossingPath, "n", 3.685 - 1.0});
  // Pedestrian 5 m south of the car's path walks north at 1.5 m/s from t = 1 s; its front edge
  // comes within 0.5 m of the car's corridor (y = −0.9 m) at y_centre = −1.65 m:
  // t = 1 + 3.35 / 1.5 = 3.233 s.
  cases.push_back({"pedestrian_midblock", track("car", kCar, cruise(-45, 0, 0, 12), 8),
                   track("ped", kPedestrian, walk_from(0, -5, kPi / 2, 1.5, 1.0), 8),
                   ConflictType::kPedestrianMidblock, "ped", 1.0 + 3.35 / 1.5});
  // Cyclist 12 m south rides north at 5 m/s from t = 1 s; within 0.5 m of the corridor at
  // y_centre = −0.9 − 0.5 − 0.9 = −2.3 m: t = 1 + 9.7 / 5 = 2.94 s.
  cases.push_back({"cyclist_crossing",
                   track("bike", kBicycle, walk_from(0, -12, kPi / 2, 5, 1.0), 8),
                   track("car", kCar, cruise(-40, 0, 0, 12), 8), ConflictType::kCyclistCrossing,
                   "bike", 1.0 + 9.7 / 5});
  // Pedestrian walking in the lane ahead (47.5 m gap, closing 10.6 m/s): no approach cue, so
  // TTC < 4 s at (47.5 − 42.4) / 10.6 = 0.481 s.
  cases.push_back({"pedestrian_along_road", track("car", kCar, cruise(0, 0, 0, 12), 6),
                   track("ped", kPedestrian, cruise(50, 0.5, 0, 1.4), 6),
                   ConflictType::kPedestrianAlongRoad, "car", 5.1 / 10.6});
  // Cyclist riding ahead in the lane (36.85 m gap, closing 7 m/s): TTC < 4 s at 8.85 / 7 s.
  cases.push_back({"cyclist_same_direction", track("car", kCar, cruise(0, 0, 0, 12), 6),
                   track("bike", kBicycle, cruise(40, 0.8, 0, 5), 6),
                   ConflictType::kCyclistSameDirection, "car", 8.85 / 7});
  add_issue18_cases(cases);
  // Two straight paths converging at 50° on the origin at t = 6 s: no rule of a named type
  // matches; the 12 m/s car closes far faster than the 4 m/s one (rule 4), PoR = t0.
  const double h = 50 * kPi / 180;
  cases.push_back({"other", track("a", kCar, cruise(-72, 0, 0, 12), 8),
                   track("b", kCar, cruise(-24 * std::cos(h), -24 * std::sin(h), h, 4), 8),
                   ConflictType::kOther, "a", std::nullopt});
  return cases;
}

const Trajectory& by_id(const ConflictAnalysis& result, const Trajectory& a,
                        const Trajectory& b) {
  return result.initiator == 0 ? a : b;
}

void expect_matches(const Case& c, const ConflictAnalysis& result, const Trajectory& first,
                    const Trajectory& second) {
  EXPECT_EQ(to_string(result.type), to_string(c.type));
  EXPECT_EQ(by_id(result, first, second).id, c.initiator);
  EXPECT_NEAR(result.por, c.por.value_or(result.onset), kCueTolerance);
}

TEST(ConflictAnalysis, ClassifiesEachRecognisedScene) {
  for (const Case& c : recognised_cases()) {
    SCOPED_TRACE(c.name);
    expect_matches(c, analyse_conflict(c.a, c.b, {}, c.context), c.a, c.b);
  }
}

TEST(ConflictAnalysis, OtherTypePorIsTheOnset) {
  const Case c = recognised_cases().back();
  ASSERT_EQ(c.type, ConflictType::kOther);
  const ConflictAnalysis result = analyse_conflict(c.a, c.b);
  // Contact is due near t = 6 s, so t0 (TTC < 3 s) lies well inside both logs and the clamp
  // to the responder's span cannot be what makes PoR and t0 agree.
  EXPECT_GT(result.onset, 2.0);
  EXPECT_DOUBLE_EQ(result.por, result.onset);
}

TEST(ConflictAnalysis, SwappedOrderGivesSameTypeInitiatorAndPor) {
  for (const Case& c : recognised_cases()) {
    SCOPED_TRACE(c.name);
    const ConflictAnalysis forward = analyse_conflict(c.a, c.b, {}, c.context);
    const ConflictAnalysis swapped = analyse_conflict(c.b, c.a, {}, {c.context[1], c.context[0]});
    EXPECT_EQ(to_string(swapped.type), to_string(forward.type));
    EXPECT_EQ(by_id(swapped, c.b, c.a).id, by_id(forward, c.a, c.b).id);
    EXPECT_NEAR(swapped.por, forward.por, 1e-9);
    EXPECT_NEAR(swapped.onset, forward.onset, 1e-9);
  }
}

TEST(ConflictAnalysis, RigidTransformLeavesTypeRolesAndPorUnchanged) {
  std::mt19937 rng(20250607);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> shift(-1000, 1000);
  for (const Case& c : recognised_cases()) {
    const ConflictAnalysis original = analyse_conflict(c.a, c.b, {}, c.context);
    for (int i = 0; i < 4; ++i) {
      const double rotation = angle(rng);
      const double dx = shift(rng);
      const double dy = shift(rng);
      SCOPED_TRACE(c.name + " rotated " + std::to_string(rotation));
      const ConflictAnalysis moved = analyse_conflict(transformed(c.a, rotation, dx, dy),
                                                      transformed(c.b, rotation, dx, dy), {},
                                                      c.context);
      EXPECT_EQ(to_string(moved.type), to_string(original.type));
      EXPECT_EQ(moved.initiator, original.initiator);
      // Rounding in the rotated boxes may move a threshold crossing by one grid step.
      EXPECT_NEAR(moved.por, original.por, kDt + 1e-9);
    }
  }
}

// A left turn's mirror image is a right turn and the other way round; the across-path left
// turns have no mirror type (a right turn across the path of traffic is a left-hand-traffic
// manoeuvre the right-hand-traffic taxonomy does not name), so they are left out.
std::optional<ConflictType> mirror_type(ConflictType type) {
  switch (type) {
    case ConflictType::kLeftTurnIntoPath: return ConflictType::kRightTurnIntoPath;
    case ConflictType::kRightTurnIntoPath: return ConflictType::kLeftTurnIntoPath;
    case ConflictType::kLeftTurnAcrossPathOpposite:
    case ConflictType::kLeftTurnAcrossPathLateral: return std::nullopt;
    default: return type;
  }
}

std::optional<RoadContext> mirrored(std::optional<RoadContext> c) {
  if (c && (c->link_dir == "l" || c->link_dir == "r")) c->link_dir = c->link_dir == "l" ? "r" : "l";
  return c;
}

TEST(ConflictAnalysis, MirrorImageGivesTheMirroredTypeSameInitiatorAndPor) {
  for (const Case& c : recognised_cases()) {
    const auto expected = mirror_type(c.type);
    if (!expected) continue;
    SCOPED_TRACE(c.name + " mirrored");
    const Trajectory a = mirrored(c.a), b = mirrored(c.b);
    const ConflictAnalysis result =
        analyse_conflict(a, b, {}, {mirrored(c.context[0]), mirrored(c.context[1])});
    EXPECT_EQ(to_string(result.type), to_string(*expected));
    EXPECT_EQ(by_id(result, a, b).id, c.initiator);
    EXPECT_NEAR(result.por, c.por.value_or(result.onset), kCueTolerance);
  }
}

TEST(ConflictAnalysis, ALeadGainingLessThanTwoMetresPerSecondBeforeBrakingIsDecelerating) {
  // As the accelerating-then-braking scene, but 0.5 m/s² for 2 s: a gain of 1 m/s.
  const ConflictAnalysis r = analyse_conflict(
      track("f", kCar, cruise(0, 0, 0, 15), 7),
      track("l", kCar, accelerate_then_brake(30, 0, 10, 0.5, 2.0, 2.5, 6), 7));
  EXPECT_EQ(to_string(r.type), to_string(ConflictType::kRearEndLeadDecelerating));
  EXPECT_NEAR(r.por, 2.5, kCueTolerance);
}

// A lead standing at the stop line at the origin until 3 s, then turning right (r = 8 m) at
// 8 m/s.
Trajectory waiting_right_turner() {
  return mirrored(track("l", kCar, [](double t) {
    if (t < 3.0) return Motion{0, 0, 0, 0};
    return arc_turn(-24, 0, 8, 3.0, 8, kPi / 2)(t);
  }, 6));
}

// A turner and a vehicle behind it in its lane when the conflict begins are a rear end, even
// if the follower has moved beside it by the time the turn begins: here the follower at
// 12 m/s closes on it (TTC < 3 s at once) and changes to the lane on the right from 1.5 s.
// With the lane change a jump of one sample (as SUMO changes lanes without
// --lanechange.duration: 3.5 m at 70 m/s at 1.0 s, from 60 m back), it is beside the waiting
// turner before the conflict begins, but its lane change brought them together.
TEST(ConflictAnalysis, AFollowerBehindOrBesideAWaitingTurnerByItsLaneChangeMakesNoSameDirectionTurn) {
  for (const Trajectory& follower :
       {track("f", kCar, lateral_move(-30, 0, 0, 12, 1.5, -2.0, 3.5), 6),
        track("f", kCar, lateral_move(-60, 0, 0, 12, 1.0, -70.0, 3.5), 6)}) {
    const ConflictAnalysis r = analyse_conflict(follower, waiting_right_turner());
    EXPECT_NE(to_string(r.type), to_string(ConflictType::kSameDirectionTurn));
  }
}

// A left-turner standing in the junction, yawed 8° into its turn, and a car coming up behind
// it in its lane from 100 m back (0.4 m off its centre line) are a rear end: far behind, the
// 8° put the follower 14 m "beside" the turner in the turner's own frame (seen in dense.yaml).
TEST(ConflictAnalysis, AWaitingTurnersFollowerFarBehindInItsLaneIsARearEnd) {
  const double yaw = -8 * kPi / 180;
  const ConflictAnalysis r =
      analyse_conflict(track("f", kCar, cruise(-100, 0.4, 0, 12.9), 8),
                       track("t", kCar, cruise(0, 0, yaw, 0), 8), {}, {dir("s"), dir("l")});
  EXPECT_EQ(to_string(r.type), to_string(ConflictType::kRearEndLeadStopped));
  EXPECT_EQ(r.initiator, 1);  // the turner, the stopped lead
}

// A follower weaving 0.6 m within the lane of a lead standing 60 m ahead is in a rear end,
// not a drift: it did not start beside the lead's path.
TEST(ConflictAnalysis, WeavingInTheLeadsLaneIsNoDrift) {
  const ConflictAnalysis r =
      analyse_conflict(track("f", kCar, lateral_move(0, 0, 0, 15, 1.0, -0.5, 0.6), 6),
                       track("l", kCar, cruise(60, 0, 0, 0), 6));
  EXPECT_EQ(to_string(r.type), to_string(ConflictType::kRearEndLeadStopped));
}

TEST(ConflictAnalysis, OnsetIsFirstTtcBelowThreeSeconds) {
  // Lead slower scene: TTC = (35.5 − 5 t) / 5 < 3 from t = 4.1 s.
  const ConflictAnalysis result =
      analyse_conflict(track("f", kCar, cruise(0, 0, 0, 15), 10),
                       track("l", kCar, cruise(40, 0, 0, 10), 10));
  EXPECT_NEAR(result.onset, 4.1, kCueTolerance);
}

TEST(ConflictAnalysis, OnsetFallsBackToClosestApproach) {
  // Opposite lanes 3.5 m apart, never on a collision course; centres pass at t = 5 s.
  const ConflictAnalysis result =
      analyse_conflict(track("a", kCar, cruise(0, 0, 0, 10), 10),
                       track("b", kCar, cruise(100, 3.5, kPi, 10), 10));
  EXPECT_NEAR(result.onset, 5.0, kDt / 2);
}

TEST(ConflictAnalysis, TypeOverrideIsKeptAndItsPorInferred) {
  const Case c = lead_decelerating_case();
  AnalysisOverrides overrides;
  overrides.type = ConflictType::kRearEndLeadSlower;
  const ConflictAnalysis result = analyse_conflict(c.a, c.b, overrides);
  EXPECT_EQ(result.type, ConflictType::kRearEndLeadSlower);
  EXPECT_EQ(by_id(result, c.a, c.b).id, "l");
  // Lead-slower PoR is TTC < 4 s: with τ = t − 2, (20.5 − 2τ²) / (4τ) < 4 from
  // τ = −4 + √26.25 = 1.1235, i.e. t = 3.12 s, not the brake onset at 2.0 s.
  EXPECT_NEAR(result.por, 2.0 - 4 + std::sqrt(26.25), kCueTolerance);
}

TEST(ConflictAnalysis, InitiatorOverrideFixesBothRoles) {
  const Case c = lead_decelerating_case();
  AnalysisOverrides as_initiator;
  as_initiator.initiator = "f";
  AnalysisOverrides as_responder;
  as_responder.responder = "l";
  for (const AnalysisOverrides& overrides : {as_initiator, as_responder}) {
    const ConflictAnalysis result = analyse_conflict(c.a, c.b, overrides);
    EXPECT_EQ(result.type, ConflictType::kRearEndLeadDecelerating);
    EXPECT_EQ(by_id(result, c.a, c.b).id, "f");
    // The PoR follows the given initiator: the follower never brakes, so the cue falls back
    // to TTC < 4 s (3.12 s, as in the type-override test).
    EXPECT_NEAR(result.por, 2.0 - 4 + std::sqrt(26.25), kCueTolerance);
  }
}

TEST(ConflictAnalysis, PorOverrideIsKept) {
  const Case c = lead_decelerating_case();
  AnalysisOverrides overrides;
  overrides.por = 2.5;
  const ConflictAnalysis result = analyse_conflict(c.a, c.b, overrides);
  EXPECT_DOUBLE_EQ(result.por, 2.5);
  EXPECT_EQ(result.type, ConflictType::kRearEndLeadDecelerating);
}

// Issue 10: a given PoR is kept as given — clamping it would invent the states a rollout
// starts from; por_outside_logs() names the problem and `fraccol score` refuses it.
TEST(ConflictAnalysis, PorOverrideOutsideResponderSpanIsKeptAndReported) {
  const Case c = lead_decelerating_case();
  for (double por : {20.0, -3.0}) {
    AnalysisOverrides given;
    given.por = por;
    const ConflictAnalysis a = analyse_conflict(c.a, c.b, given);
    EXPECT_DOUBLE_EQ(a.por, por);
    ConflictCase cc;
    cc.initiator = a.initiator == 0 ? c.a : c.b;
    cc.responder = a.initiator == 0 ? c.b : c.a;
    cc.por = a.por;
    EXPECT_NE(por_outside_logs(cc).find("outside the responder"), std::string::npos);
  }
}

TEST(ConflictAnalysis, InferredPorBeforeResponderLogIsClamped) {
  // The follower's log starts at 2.5 s, after the lead's brake onset at 2.0 s.
  const Trajectory follower = track("f", kCar, cruise(0, 0, 0, 15), 8, 2.5);
  const Trajectory lead = track("l", kCar, brake_at(25, 0, 15, 2.0, 4.0), 8);
  const ConflictAnalysis result = analyse_conflict(follower, lead);
  EXPECT_EQ(result.type, ConflictType::kRearEndLeadDecelerating);
  EXPECT_DOUBLE_EQ(result.por, 2.5);
}

// ---------------------------------------------------------------------------------------
// Right of way (right_of_way.h): the road context decides who initiates.

RoadContext link(const std::string& dir, const std::string& state, bool at_crossing = false) {
  return RoadContext{dir, state, at_crossing};
}

TEST(RightOfWay, RanksSumosLinkStates) {
  for (const char* s : {"G", "M", "O"}) EXPECT_EQ(priority_rank(s), 2) << s;
  for (const char* s : {"g", "m", "y", "o", "="}) EXPECT_EQ(priority_rank(s), 1) << s;
  for (const char* s : {"r", "s", "u", "w"}) EXPECT_EQ(priority_rank(s), 0) << s;
  for (const char* s : {"", "Gg", "Z", "-"}) EXPECT_FALSE(priority_rank(s)) << s;
  EXPECT_EQ(right_of_way_violator({link("s", "G"), link("s", "r")}), 1);
  EXPECT_EQ(right_of_way_violator({link("l", "g"), link("s", "G")}), 0);
  EXPECT_FALSE(right_of_way_violator({link("s", "G"), link("s", "G")}));
  EXPECT_FALSE(right_of_way_violator({link("s", "G"), std::nullopt}));
}

// The straight crossing of ClassifiesEachRecognisedScene: geometry alone makes the northbound
// car, first into the other's path, the initiator (PoR 2.685 s).
Case case_named(const std::string& name) {
  for (const Case& c : recognised_cases()) {
    if (c.name == name) return c;
  }
  ADD_FAILURE() << "no scene " << name;
  return {};
}

Case crossing_case() { return case_named("straight_crossing_path"); }

TEST(RightOfWay, TheAgentWithoutRightOfWayInitiatesACrossingAndOnRedItIsASignalViolation) {
  const Case c = crossing_case();
  ASSERT_EQ(c.type, ConflictType::kStraightCrossingPath);
  // a = eastbound "e", b = northbound "n". The eastbound car must yield: it initiates, and
  // the PoR is its own entry into the other's corridor less 1 s, (50 − 2.25 − 0.9) / 12 − 1.
  const ConflictAnalysis yield = analyse_conflict(c.a, c.b, {}, {link("s", "g"), link("s", "G")});
  EXPECT_EQ(yield.type, ConflictType::kStraightCrossingPath);
  EXPECT_EQ(by_id(yield, c.a, c.b).id, "e");
  EXPECT_NEAR(yield.por, (50 - 2.25 - 0.9) / 12 - 1.0, kCueTolerance);
  const ConflictAnalysis red = analyse_conflict(c.a, c.b, {}, {link("s", "r"), link("s", "G")});
  EXPECT_EQ(red.type, ConflictType::kSignalViolation);
  EXPECT_EQ(by_id(red, c.a, c.b).id, "e");
  EXPECT_NEAR(red.por, yield.por, 1e-12);
  // The same ranks, or one context unknown: geometry decides as without context.
  for (const SceneContext& none : {SceneContext{link("s", "G"), link("s", "G")},
                                   SceneContext{link("s", "r"), std::nullopt}}) {
    const ConflictAnalysis plain = analyse_conflict(c.a, c.b, {}, none);
    EXPECT_EQ(plain.type, ConflictType::kStraightCrossingPath);
    EXPECT_EQ(by_id(plain, c.a, c.b).id, "n");
  }
  // What the caller gives wins over the right of way.
  AnalysisOverrides given;
  given.initiator = "n";
  given.type = ConflictType::kStraightCrossingPath;
  const ConflictAnalysis kept = analyse_conflict(c.a, c.b, given, {link("s", "r"), link("s", "G")});
  EXPECT_EQ(kept.type, ConflictType::kStraightCrossingPath);
  EXPECT_EQ(by_id(kept, c.a, c.b).id, "n");
}

TEST(RightOfWay, ARearEndAtARedLightKeepsTheLeadAsInitiator) {
  const Case c = lead_decelerating_case();  // a = follower "f", b = lead "l"
  const ConflictAnalysis r = analyse_conflict(c.a, c.b, {}, {link("s", "G"), link("s", "r")});
  EXPECT_EQ(r.type, ConflictType::kRearEndLeadDecelerating);
  EXPECT_EQ(by_id(r, c.a, c.b).id, "l");
}

TEST(RightOfWay, AVehicleNotYieldingToAPersonOnACrossingInitiatesACrosswalkConflict) {
  const Case c = case_named("pedestrian_midblock");  // a = "car", b = "ped"
  ASSERT_EQ(c.type, ConflictType::kPedestrianMidblock);
  // The person on the crossing with its walk signal, the car turning right on 'g'.
  const ConflictAnalysis turning =
      analyse_conflict(c.a, c.b, {}, {link("r", "g"), link("", "G", true)});
  EXPECT_EQ(turning.type, ConflictType::kPedestrianCrosswalkTurning);
  EXPECT_EQ(by_id(turning, c.a, c.b).id, "car");
  const ConflictAnalysis straight =
      analyse_conflict(c.a, c.b, {}, {link("s", "r"), link("", "G", true)});
  EXPECT_EQ(straight.type, ConflictType::kPedestrianCrosswalkStraight);
  EXPECT_EQ(by_id(straight, c.a, c.b).id, "car");
  // A person stepping out against the red keeps the dart-out type and the initiator's role.
  const ConflictAnalysis dart =
      analyse_conflict(c.a, c.b, {}, {link("s", "G"), link("", "r", true)});
  EXPECT_EQ(dart.type, ConflictType::kPedestrianMidblock);
  EXPECT_EQ(by_id(dart, c.a, c.b).id, "ped");
  // Away from a crossing the right of way does not decide a VRU conflict.
  const ConflictAnalysis away = analyse_conflict(c.a, c.b, {}, {link("s", "r"), link("", "G")});
  EXPECT_EQ(away.type, ConflictType::kPedestrianMidblock);
  EXPECT_EQ(by_id(away, c.a, c.b).id, "ped");
}

TEST(RightOfWay, AVehicleStandingAtItsRedYieldsToThePersonCrossingInFront) {
  // The car waits at its red, its front 0.75 m short of the walk the person crosses on its
  // green: the car enters no crossing, so it is no crosswalk conflict's initiator.
  const Case c = case_named("pedestrian_midblock");
  const Trajectory standing = track("car", kCar, cruise(-3, 0, 0, 0), 8);
  const ConflictAnalysis waiting =
      analyse_conflict(standing, c.b, {}, {link("s", "r"), link("", "G", true)});
  EXPECT_NE(waiting.type, ConflictType::kPedestrianCrosswalkStraight);
  EXPECT_EQ(by_id(waiting, standing, c.b).id, "ped");
  // The same car rolling on at 3 m/s does enter it: a crosswalk conflict it initiates.
  const Trajectory rolling = track("car", kCar, cruise(-8, 0, 0, 3), 8);
  const ConflictAnalysis entering =
      analyse_conflict(rolling, c.b, {}, {link("s", "r"), link("", "G", true)});
  EXPECT_EQ(entering.type, ConflictType::kPedestrianCrosswalkStraight);
  EXPECT_EQ(by_id(entering, rolling, c.b).id, "car");
}

}  // namespace
}  // namespace fraccol::risk
