#include "fraccol/sumo/sumo_boundary.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace fraccol::sumo_bridge {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(SumoBoundary, CompassAnglesMapToMathHeadings) {
  EXPECT_NEAR(heading_from_sumo_angle(0.0), kPi / 2, 1e-12);     // north
  EXPECT_NEAR(heading_from_sumo_angle(90.0), 0.0, 1e-12);        // east
  EXPECT_NEAR(heading_from_sumo_angle(180.0), -kPi / 2, 1e-12);  // south
  EXPECT_NEAR(std::abs(heading_from_sumo_angle(270.0)), kPi, 1e-12);  // west
  EXPECT_NEAR(heading_from_sumo_angle(45.0), kPi / 4, 1e-12);    // north-east
}

TEST(SumoBoundary, AngleRoundTrips) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> deg(0.0, 360.0);
  for (int i = 0; i < 1000; ++i) {
    const double a = deg(rng);
    const double back = sumo_angle_from_heading(heading_from_sumo_angle(a));
    EXPECT_NEAR(std::remainder(back - a, 360.0), 0.0, 1e-9);
    EXPECT_GE(back, 0.0);
    EXPECT_LT(back, 360.0);
  }
}

TEST(SumoBoundary, FrontBumperBecomesBoxCentre) {
  // A 5 m car heading east with its front at (100, 20): centre 2.5 m west of it.
  const risk::AgentState s = agent_state_from_sumo(3.0, SumoPose{100.0, 20.0, 90.0}, 12.0, 5.0);
  EXPECT_NEAR(s.x, 97.5, 1e-12);
  EXPECT_NEAR(s.y, 20.0, 1e-12);
  EXPECT_NEAR(s.heading, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.speed, 12.0);
  EXPECT_DOUBLE_EQ(s.t, 3.0);
  // Heading north: the centre is south of the front.
  const risk::AgentState n = agent_state_from_sumo(0.0, SumoPose{0.0, 0.0, 0.0}, 0.0, 4.0);
  EXPECT_NEAR(n.x, 0.0, 1e-12);
  EXPECT_NEAR(n.y, -2.0, 1e-12);
}

TEST(SumoBoundary, PoseRoundTrips) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1000.0, 1000.0), deg(0.0, 360.0), len(0.3, 18.0);
  for (int i = 0; i < 1000; ++i) {
    const SumoPose p{u(rng), u(rng), deg(rng)};
    const double length = len(rng);
    const SumoPose back = sumo_pose_from_state(agent_state_from_sumo(0.0, p, 1.0, length), length);
    EXPECT_NEAR(back.x, p.x, 1e-9);
    EXPECT_NEAR(back.y, p.y, 1e-9);
    EXPECT_NEAR(std::remainder(back.angle - p.angle, 360.0), 0.0, 1e-9);
  }
}

TEST(SumoBoundary, TheHeadingVectorIsTheHeadingsDirectionBitForBit) {
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> u(-1000.0, 1000.0), deg(0.0, 360.0), len(0.3, 18.0);
  for (int i = 0; i < 1000; ++i) {
    const SumoPose p{u(rng), u(rng), deg(rng)};
    const double length = len(rng);
    const SumoState s = sumo_state_from_pose(2.0, p, 3.0, length);
    const risk::AgentState plain = agent_state_from_sumo(2.0, p, 3.0, length);
    EXPECT_EQ(s.state.x, plain.x);
    EXPECT_EQ(s.state.y, plain.y);
    EXPECT_EQ(s.state.heading, plain.heading);
    EXPECT_EQ(s.u, risk::direction(plain.heading));
    EXPECT_EQ(sumo_front_from_state(s.state, s.u, length),
              sumo_front_from_state(plain, length));
  }
}

TEST(SumoBoundary, VehicleClassesMapToAgentTypes) {
  EXPECT_EQ(agent_type_from_vclass("passenger"), risk::AgentType::kPassenger);
  EXPECT_EQ(agent_type_from_vclass("truck"), risk::AgentType::kTruck);
  EXPECT_EQ(agent_type_from_vclass("bus"), risk::AgentType::kBus);
  EXPECT_EQ(agent_type_from_vclass("motorcycle"), risk::AgentType::kMotorcycle);
  EXPECT_EQ(agent_type_from_vclass("bicycle"), risk::AgentType::kBicycle);
  EXPECT_EQ(agent_type_from_vclass("pedestrian"), risk::AgentType::kPedestrian);
  EXPECT_EQ(agent_type_from_vclass("taxi"), risk::AgentType::kPassenger);
}

TEST(SumoBoundary, LanePositionOfABoxCentreIsItsFrontBumper) {
  // On a lane running east from x = 0, SUMO's lane position is the front bumper's x.
  const risk::AgentState s = agent_state_from_sumo(0.0, SumoPose{100.0, 0.0, 90.0}, 10.0, 4.5);
  EXPECT_DOUBLE_EQ(sumo_lane_pos_from_centre(s.x, 4.5), 100.0);
}

}  // namespace
}  // namespace fraccol::sumo_bridge
