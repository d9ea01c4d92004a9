#pragma once
// Synthetic conflict scenes with known kinematics, shared by the kernel and scorer tests
// and the benchmarks. All in SI units, box centres, headings CCW from +x.
#include <cstdint>
#include <random>

#include "fraccol/risk/conflict.h"
#include "fraccol/risk/geometry.h"

namespace fraccol::test {

/// The responder's speed under the scorer's closed-form brake profile, written here from its
/// formula (not from risk/responder_motion): v0 held to t_r, then jerk j up to the steady
/// deceleration d, held until the stop.
double profile_speed(double t, double v0, double t_r, double j, double d);

/// Follower (responder, id "F") at `speed` behind a lead (initiator, id "L") whose rear
/// bumper is `gap` metres ahead of the follower's front bumper. The lead drives at
/// `lead_speed` and from `t_brake` brakes at `lead_decel` to a stop. Both 4.5 × 1.8 m cars
/// heading +x. Sampled every `dt` over [0, duration]; PoR = t_brake.
struct RearEndSpec {
  double speed = 20.0;
  double lead_speed = 20.0;
  double gap = 30.0;
  double t_brake = 1.0;
  double lead_decel = 8.0;
  double dt = 0.1;
  double duration = 10.0;
};
risk::ConflictCase rear_end(const RearEndSpec& spec);

/// Responder (id "R") heading +x at `speed` from x = −`distance`; initiator (id "I") on a
/// path crossing the responder's at the origin at `angle` [rad] from +x, at
/// `initiator_speed`, timed to reach the crossing `offset` seconds after the responder's
/// front would. PoR = `por`.
struct CrossingSpec {
  double speed = 15.0;
  double distance = 60.0;
  double angle = 1.5707963267948966;
  double initiator_speed = 12.0;
  double offset = 0.0;
  double por = 1.0;
  double dt = 0.1;
  double duration = 10.0;
};
risk::ConflictCase crossing(const CrossingSpec& spec);

/// A random scene: random sizes, speeds, crossing geometry and a responder that may curve
/// (constant yaw rate) and change speed; for property and agreement tests.
risk::ConflictCase random_scene(std::mt19937_64& rng);

/// The same scene with every position and heading moved by a rigid transform.
risk::ConflictCase transformed(const risk::ConflictCase& c, double rotation, const risk::Vec2& shift);

}  // namespace fraccol::test
