#pragma once
// Planar impulse–momentum impact of two rigid bodies (Brach 1983; Brach & Brach, "Vehicle
// Accident Analysis and Reconstruction Methods", SAE). Equations as in
// shared/reference/crash-severity.md. SI units, world frame, yaw rates CCW positive.
#include <array>
#include <optional>

#include "fraccol/risk/geometry.h"

namespace fraccol::risk {

struct ImpactBody {
  double mass = 0;          ///< [kg], > 0
  double yaw_inertia = 0;   ///< about the CG [kg·m²], > 0
  Vec2 velocity = Vec2::Zero();  ///< CG velocity [m/s]
  double yaw_rate = 0;      ///< [rad/s]
  Vec2 r = Vec2::Zero();    ///< CG → contact point [m]
};

struct ImpactInput {
  std::array<ImpactBody, 2> bodies;
  Vec2 normal = Vec2::UnitX();  ///< unit contact normal n; either orientation gives the same Δv
  double restitution = 0.1;     ///< e: normal rebound un' = −e·un
  /// nullopt: common tangential velocity at the contact (ut' = 0). A value μ: sliding with
  /// |Pt| = |μ|·|Pn| (sign opposing the slip) when |μ| < |μ0|, else common velocity.
  std::optional<double> mu;
};

struct ImpactBodyResult {
  Vec2 delta_velocity = Vec2::Zero();  ///< Δv of the CG [m/s]
  double delta_v = 0;                  ///< |Δv| [m/s]
  double delta_yaw_rate = 0;           ///< Δω [rad/s]
};

struct ImpactResult {
  std::array<ImpactBodyResult, 2> bodies;
  Vec2 impulse = Vec2::Zero();  ///< P acting on body 1 (−P on body 2) [N·s]
  double pn = 0;                ///< P·n
  double pt = 0;                ///< P·t, t = ẑ × n
  double mu = 0;                ///< impulse ratio used, Pt/Pn
  double mu0 = 0;               ///< impulse ratio of the common-velocity solution
  bool sliding = false;         ///< true when regime (a) was used
  double normal_velocity = 0;   ///< un = (v_C1 − v_C2)·n before impact [m/s]
  double energy_loss = 0;       ///< −½ P·(u + u') [J]
};

/// Solves the impact. Preconditions (checked by the callers that parse input): masses and
/// inertias positive and finite, |normal| = 1, 0 ≤ e ≤ 1.
ImpactResult planar_impact(const ImpactInput& input);

/// What a crash severity needs of the impact, bit for bit what planar_impact gives, without
/// the yaw-rate changes and the energy (once per colliding rollout).
struct ImpactDeltaV {
  std::array<double, 2> delta_v{0, 0};  ///< planar_impact's bodies[i].delta_v [m/s]
  double normal_velocity = 0;           ///< planar_impact's normal_velocity [m/s]
  Vec2 contact_velocity = Vec2::Zero();  ///< u = v_C1 − v_C2 before impact [m/s]
};
ImpactDeltaV impact_delta_v(const ImpactInput& input);

}  // namespace fraccol::risk
