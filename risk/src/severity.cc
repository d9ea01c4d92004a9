#include "fraccol/risk/severity.h"

#include <algorithm>
#include <cmath>

#include "fraccol/risk/impact.h"

namespace fraccol::risk {
namespace {

constexpr std::array<std::pair<Level, std::string_view>, 4> kLevelNames = {{
    {Level::kL0, "L0"},
    {Level::kL1, "L1"},
    {Level::kL2, "L2"},
    {Level::kNone, "none"},
}};

double logistic(double z) { return 1 / (1 + std::exp(-z)); }

// Class masses where the footprint says little (crash-severity.md): [kg].
constexpr double kCarDensity = 185;  // kg per m² of L·W, from measured test vehicles
constexpr double kTruckMass = 12000;
constexpr double kBusMass = 15000;
constexpr double kMotorcycleMass = 270;  // with rider
constexpr double kBicycleMass = 85;      // with rider
constexpr double kPedestrianMass = 75;

double estimated_mass(AgentType type, double length, double width) {
  switch (type) {
    case AgentType::kPassenger:
      return kCarDensity * length * width;
    case AgentType::kTruck:
      return kTruckMass;
    case AgentType::kBus:
      return kBusMass;
    case AgentType::kMotorcycle:
      return kMotorcycleMass;
    case AgentType::kBicycle:
      return kBicycleMass;
    case AgentType::kPedestrian:
      return kPedestrianMass;
  }
  return kCarDensity * length * width;
}

ImpactBody impact_body(const CollidingAgent& agent, const Vec2& r) {
  return ImpactBody{agent.body.mass, agent.body.yaw_inertia, agent.velocity, agent.yaw_rate, r};
}

}  // namespace

std::optional<Level> parse_level(std::string_view name) {
  for (const auto& [level, level_name] : kLevelNames) {
    if (level_name == name) return level;
  }
  return std::nullopt;
}

std::string_view to_string(Level level) {
  for (const auto& [l, name] : kLevelNames) {
    if (l == level) return name;
  }
  return "?";
}

double mps_to_mph(double v) { return v / kMetresPerSecondPerMph; }
double mph_to_mps(double v) { return v * kMetresPerSecondPerMph; }

// Comparisons are made in m/s against the converted thresholds, so that a speed given as
// mph_to_mps(threshold) lands exactly on the boundary.
Level vehicle_level(double max_delta_v, const SeverityThresholds& th) {
  if (max_delta_v >= mph_to_mps(th.vehicle_l0_mph)) return Level::kL0;
  if (max_delta_v >= mph_to_mps(th.vehicle_l1_mph)) return Level::kL1;
  return Level::kL2;
}

Level vru_level(double contact_speed, const SeverityThresholds& th) {
  if (contact_speed > mph_to_mps(th.vru_l0_mph)) return Level::kL0;
  if (contact_speed >= mph_to_mps(th.vru_l1_mph)) return Level::kL1;
  return Level::kL2;
}

// Malliaris et al. MAIS3+ curve, as tabulated in crash-severity.md.
double occupant_mais3_risk(double delta_v) {
  return logistic(-5.450 + 0.178 * mps_to_mph(delta_v));
}

// Tefft 2013 (AAA Foundation), pedestrian death vs impact speed.
double pedestrian_fatality_risk(double impact_speed) {
  return logistic(-5.4065 + 0.13317 * mps_to_mph(impact_speed));
}

BodyProperties body_properties(AgentType type, double length, double width,
                               std::optional<double> mass) {
  const double m = mass.value_or(estimated_mass(type, length, width));
  // Radius of gyration k² ≈ 0.9·(L² + W²)/12: a uniform plate over-estimates by ≈ 10 %.
  return BodyProperties{m, m * 0.9 * (length * length + width * width) / 12};
}

CollisionSeverity assess_collision(const CollidingAgent& a, const CollidingAgent& b,
                                   const SeverityConfig& config) {
  return assess_collision(a, b, engagement(framed(a.box), framed(b.box), b.velocity - a.velocity),
                          config);
}

CollisionSeverity assess_collision(const CollidingAgent& a, const CollidingAgent& b,
                                   const std::optional<Engagement>& contact,
                                   const SeverityConfig& config) {
  CollisionSeverity out;
  if (!contact) return out;

  const ImpactDeltaV impact = impact_delta_v(ImpactInput{
      {impact_body(a, contact->r_a), impact_body(b, contact->r_b)}, contact->normal,
      config.restitution, config.mu});
  // The relative velocity of the two contact points, v + ω ẑ × r of each.
  out.contact_speed = impact.contact_velocity.norm();
  // Contact points that already separate along the a→b normal exchange no impulse; the
  // equations would otherwise pull the bodies together.
  if (impact.normal_velocity > 0) out.delta_v = impact.delta_v;

  out.vru = is_vulnerable(a.type) || is_vulnerable(b.type);
  out.level = collision_level(out.vru, out.contact_speed, out.delta_v, config.thresholds);
  out.injury_risk = out.vru ? pedestrian_fatality_risk(out.contact_speed)
                            : occupant_mais3_risk(std::max(out.delta_v[0], out.delta_v[1]));
  return out;
}

Level collision_level(bool vru, double contact_speed, const std::array<double, 2>& delta_v,
                      const SeverityThresholds& thresholds) {
  return vru ? vru_level(contact_speed, thresholds)
             : vehicle_level(std::max(delta_v[0], delta_v[1]), thresholds);
}

}  // namespace fraccol::risk
