#include "fraccol/sumo/sumo_boundary.h"

#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include "fraccol/risk/geometry.h"

namespace fraccol::sumo_bridge {

double heading_from_sumo_angle(double angle_deg) {
  return risk::wrap_angle((90.0 - angle_deg) * std::numbers::pi / 180.0);
}

double sumo_angle_from_heading(double heading) {
  const double deg = std::fmod(90.0 - heading * 180.0 / std::numbers::pi, 360.0);
  return deg < 0 ? deg + 360.0 : deg;
}

SumoState sumo_state_from_pose(double t, const SumoPose& pose, double speed, double length) {
  const double heading = heading_from_sumo_angle(pose.angle);
  const risk::Vec2 u = risk::direction(heading);
  const risk::Vec2 centre = risk::Vec2(pose.x, pose.y) - 0.5 * length * u;
  return {risk::AgentState{t, centre.x(), centre.y(), heading, speed}, u};
}

risk::AgentState agent_state_from_sumo(double t, const SumoPose& pose, double speed,
                                       double length) {
  return sumo_state_from_pose(t, pose, speed, length).state;
}

risk::Vec2 sumo_front_from_state(const risk::AgentState& state, const risk::Vec2& u,
                                 double length) {
  return risk::Vec2(state.x, state.y) + 0.5 * length * u;
}

risk::Vec2 sumo_front_from_state(const risk::AgentState& state, double length) {
  return sumo_front_from_state(state, risk::direction(state.heading), length);
}

SumoPose sumo_pose_from_state(const risk::AgentState& state, double length) {
  const risk::Vec2 front = sumo_front_from_state(state, length);
  return SumoPose{front.x(), front.y(), sumo_angle_from_heading(state.heading)};
}

double sumo_lane_pos_from_centre(double centre_pos, double length) {
  return centre_pos + 0.5 * length;
}

bool sumo_shape_cuts_corners(std::string_view shape_class) {
  return shape_class == "passenger" || shape_class == "passenger/sedan" ||
         shape_class == "passenger/hatchback" || shape_class == "passenger/wagon" ||
         shape_class == "passenger/van";
}

std::vector<risk::Vec2> sumo_footprint(const risk::Vec2& front, const risk::Vec2& back,
                                       double width, bool cut_corners) {
  const risk::Vec2 axis = back - front;
  const double chord = axis.norm();
  if (chord <= 0) return {};
  const risk::Vec2 side = risk::Vec2(-axis.y(), axis.x()) / chord;  // one side, unit
  const double half = 0.5 * width;
  if (!cut_corners) {
    return {front + half * side, back + half * side, back - half * side, front - half * side};
  }
  // The ends 0.3·width to each side of the axis, the sides 0.5·width out from 10 % to 90 %
  // of the chord (SUMO: the side line scaled by 0.8 about its middle).
  const double end = 0.3 * width;
  const risk::Vec2 near = front + 0.1 * axis;
  const risk::Vec2 far = front + 0.9 * axis;
  return {front + end * side, near + half * side, far + half * side, back + end * side,
          back - end * side,  far - half * side,  near - half * side, front - end * side};
}

risk::AgentType agent_type_from_vclass(std::string_view vclass) {
  using risk::AgentType;
  static constexpr std::array<std::pair<std::string_view, AgentType>, 9> kClasses = {{
      {"truck", AgentType::kTruck},
      {"trailer", AgentType::kTruck},
      {"bus", AgentType::kBus},
      {"coach", AgentType::kBus},
      {"motorcycle", AgentType::kMotorcycle},
      {"moped", AgentType::kMotorcycle},
      {"bicycle", AgentType::kBicycle},
      {"pedestrian", AgentType::kPedestrian},
      {"tram", AgentType::kBus},
  }};
  for (const auto& [name, type] : kClasses) {
    if (name == vclass) return type;
  }
  return AgentType::kPassenger;
}

}  // namespace fraccol::sumo_bridge
