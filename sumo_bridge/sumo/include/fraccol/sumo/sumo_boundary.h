#pragma once
// The one boundary between SUMO's conventions and fraccol's (STYLE.md principle 2). SUMO
// reports an agent's position at its front bumper centre (persons: the tip of the nose) and
// its angle in degrees clockwise from north; fraccol uses the box centre and radians
// counter-clockwise from +x (east). Every conversion lives here, with round-trip tests.
#include <string_view>
#include <vector>

#include "fraccol/risk/agent.h"
#include "fraccol/risk/geometry.h"
#include "fraccol/risk/trajectory.h"

namespace fraccol::sumo_bridge {

/// An agent as SUMO reports it.
struct SumoPose {
  double x = 0, y = 0;    ///< front bumper centre, network coordinates [m]
  double angle = 0;       ///< [deg], clockwise from north
};

/// SUMO angle [deg, clockwise from north] → heading [rad, counter-clockwise from +x], (−π, π].
double heading_from_sumo_angle(double angle_deg);
/// Heading [rad] → SUMO angle [deg] in [0, 360).
double sumo_angle_from_heading(double heading);

/// An agent's state and the unit vector of its heading, u = risk::direction(state.heading),
/// which the conversion computes anyway: what reads the agent every step (the road context,
/// the detector) takes it instead of a sine and cosine of its own.
struct SumoState {
  risk::AgentState state;
  risk::Vec2 u;
};

/// SUMO's report of one agent at time t → its state (box centre, heading, speed).
risk::AgentState agent_state_from_sumo(double t, const SumoPose& pose, double speed,
                                       double length);
/// The same state, with its heading's unit vector.
SumoState sumo_state_from_pose(double t, const SumoPose& pose, double speed, double length);
/// The inverse: the pose SUMO would report for a state (e.g. to place an agent).
SumoPose sumo_pose_from_state(const risk::AgentState& state, double length);
/// Its position alone, the front bumper (what tracking along a lane needs every step).
risk::Vec2 sumo_front_from_state(const risk::AgentState& state, double length);
/// The same with the heading's unit vector given (no trigonometry), bit for bit.
risk::Vec2 sumo_front_from_state(const risk::AgentState& state, const risk::Vec2& u,
                                 double length);

/// Lane position SUMO uses for an agent (its front bumper, e.g. a vehicle's departPos) whose
/// box centre is `centre_pos` metres along a straight lane.
double sumo_lane_pos_from_centre(double centre_pos, double length);

/// Whether SUMO draws a vehicle of this shape class (libsumo VehicleType::getShapeClass:
/// "passenger", "passenger/sedan", "passenger/hatchback", "passenger/wagon",
/// "passenger/van") with its corners cut off in the footprint it tests at junctions.
bool sumo_shape_cuts_corners(std::string_view shape_class);

/// The footprint SUMO tests for collisions at junctions (MSVehicle::getBoundingPoly), in
/// network coordinates, corners counter-clockwise or clockwise in order: the box of `width`
/// along the chord from its back position `back` to its front bumper `front` (on a curved
/// lane shorter than the vehicle's length; MSVehicle::getBoundingBox), and for the passenger
/// shapes the octagon inside it whose ends are 0.6·width wide and whose sides are the full
/// width over the middle 80 % of the chord. Empty when front and back coincide.
std::vector<risk::Vec2> sumo_footprint(const risk::Vec2& front, const risk::Vec2& back,
                                       double width, bool cut_corners);

/// SUMO vehicle class → fraccol agent type ("passenger", "truck", "bus", "motorcycle",
/// "bicycle", "pedestrian" and their relatives; anything else counts as a passenger car).
risk::AgentType agent_type_from_vclass(std::string_view vclass);

}  // namespace fraccol::sumo_bridge
