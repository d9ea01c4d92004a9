#pragma once
// Crash severity model (paper §3.3): maps a first-contact configuration to loss levels.
// Vehicle–vehicle: planar impact (impact.h) → the larger CG Δv → L2 < 6 mph ≤ L1 < 20 mph ≤ L0.
// Vehicle–VRU: relative contact speed → L2 < 5 mph ≤ L1 ≤ 15 mph < L0.
// Thresholds are configurable; defaults are the paper's.
#include <array>
#include <optional>
#include <string_view>

#include "fraccol/risk/agent.h"
#include "fraccol/risk/engagement.h"
#include "fraccol/risk/geometry.h"

namespace fraccol::risk {

/// Ordered from most to least severe so that `a < b` means "a is worse".
enum class Level { kL0 = 0, kL1 = 1, kL2 = 2, kNone = 3 };
inline constexpr std::array<Level, 4> kAllLevels = {Level::kL0, Level::kL1, Level::kL2,
                                                    Level::kNone};

/// "L0", "L1", "L2", "none"; nullopt otherwise.
std::optional<Level> parse_level(std::string_view name);
std::string_view to_string(Level level);

inline constexpr double kMetresPerSecondPerMph = 0.44704;
double mps_to_mph(double v);
double mph_to_mps(double v);

struct SeverityThresholds {
  double vehicle_l1_mph = 6.0;   ///< larger Δv at or above this is at least L1
  double vehicle_l0_mph = 20.0;  ///< larger Δv at or above this is L0
  double vru_l1_mph = 5.0;       ///< contact speed at or above this is at least L1
  double vru_l0_mph = 15.0;      ///< contact speed strictly above this is L0
};

/// Level of a vehicle–vehicle collision from the larger of the two CG Δv [m/s].
Level vehicle_level(double max_delta_v, const SeverityThresholds& thresholds);
/// Level of a vehicle–VRU collision from the relative contact speed [m/s].
Level vru_level(double contact_speed, const SeverityThresholds& thresholds);

/// Level of a collision: by the VRU rule from the contact speed when `vru` (a pedestrian or
/// cyclist is one of the two), else by the vehicle rule from the larger CG Δv. What
/// assess_collision gives, and what re-levels a stored outcome under other thresholds.
Level collision_level(bool vru, double contact_speed, const std::array<double, 2>& delta_v,
                      const SeverityThresholds& thresholds);

/// Optional continuous injury risk (beyond the paper's three levels), logistic curves:
/// occupant MAIS3+ from Δv (Malliaris: z = −5.450 + 0.178·Δv_mph);
/// pedestrian fatality from impact speed (Tefft 2013: z = −5.4065 + 0.13317·v_mph).
double occupant_mais3_risk(double delta_v);
double pedestrian_fatality_risk(double impact_speed);

struct BodyProperties {
  double mass;         ///< [kg]
  double yaw_inertia;  ///< [kg·m²]
};

/// Mass and yaw inertia by agent type and footprint (crash-severity.md): cars ρ = 185 kg/m²
/// of L·W; truck 12 t and bus 15 t class values [E]; motorcycle + rider 270 kg; bicycle +
/// rider 85 kg; pedestrian 75 kg; I = m·0.9·(L² + W²)/12. A given mass overrides the estimate.
BodyProperties body_properties(AgentType type, double length, double width,
                               std::optional<double> mass);

struct SeverityConfig {
  SeverityThresholds thresholds;
  double restitution = 0.1;  ///< medium/high-speed crashes (Howard et al., SAE 931842)
  /// Friction limit of the tangential impulse (Brach): the contact slides with |Pt| = μ·|Pn|
  /// where common tangential velocity would need more, else reaches it; nullopt: always
  /// common tangential velocity. [E] 0.5, dry sheet steel on steel (README "Crash severity").
  std::optional<double> mu = 0.5;
};

/// One agent at the first-contact instant.
struct CollidingAgent {
  AgentType type;
  OrientedBox box;
  Vec2 velocity;       ///< CG velocity [m/s]
  double yaw_rate;     ///< [rad/s]
  BodyProperties body;
};

struct CollisionSeverity {
  Level level = Level::kNone;
  std::array<double, 2> delta_v{0, 0};  ///< CG Δv of each agent [m/s] (impact model)
  double contact_speed = 0;  ///< |relative velocity at the contact point| [m/s]
  bool vru = false;          ///< scored by the VRU rule
  /// Continuous risk: MAIS3+ of the occupant with the larger Δv, or fatality of the VRU.
  double injury_risk = 0;
};

/// Severity of the collision of two agents whose boxes overlap (first contact), the impulse
/// acting at the contact as it develops (engagement.h). When the boxes do not overlap the
/// result is `Level::kNone`. Symmetric: swapping a and b swaps delta_v and leaves the level
/// unchanged.
CollisionSeverity assess_collision(const CollidingAgent& a, const CollidingAgent& b,
                                   const SeverityConfig& config);
/// The same for an engagement the caller already found: `contact` =
/// engagement(framed(a.box), framed(b.box), b.velocity − a.velocity).
CollisionSeverity assess_collision(const CollidingAgent& a, const CollidingAgent& b,
                                   const std::optional<Engagement>& contact,
                                   const SeverityConfig& config);

}  // namespace fraccol::risk
