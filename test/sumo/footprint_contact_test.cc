// Logged contact as SUMO's geometry shows it (issue 11, footprint_contact): SUMO's junction
// footprint worked by hand, the polygon overlap test, and on a hand-made junction with a tight
// right turn (netconvert, 7.6 m radius) two cars placed at a grid of positions on the turn and
// on the straight lane it merges with: wherever SUMO's own collision check reports a
// collision our SUMO footprints overlap and nowhere else, while the logged boxes also
// overlap where SUMO sees none.
#include "fraccol/sumo/footprint_contact.h"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fraccol/risk/trajectory_store.h"
#include "fraccol/sumo/lane_topology.h"
#include "fraccol/sumo/road_context.h"
#include "fraccol/sumo/sumo_agents.h"
#include "fraccol/sumo/sumo_boundary.h"
#include "fraccol/sumo/sumo_session.h"

#include "test_dir.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;
using risk::Vec2;

TEST(SumoFootprint, PassengerShapesHaveTheirCornersCut) {
  // Front (0, 0), back (−5, 0), 2 m wide: ends ±0.6 m (0.3·width), sides ±1 m from
  // x = −0.5 to −4.5 (10 % and 90 % of the chord).
  const std::vector<Vec2> f = sumo_footprint({0, 0}, {-5, 0}, 2.0, true);
  const std::vector<Vec2> expected{{0, -0.6}, {-0.5, -1}, {-4.5, -1}, {-5, -0.6},
                                   {-5, 0.6}, {-4.5, 1},  {-0.5, 1},  {0, 0.6}};
  ASSERT_EQ(f.size(), expected.size());
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_NEAR((f[i] - expected[i]).norm(), 0, 1e-12) << i;
  // Other shapes: the box along the chord, here 3 m long at 45°.
  const std::vector<Vec2> box = sumo_footprint({3, 3}, {3 - 3 / std::sqrt(2.0), 3 - 3 / std::sqrt(2.0)}, 2.0, false);
  ASSERT_EQ(box.size(), 4u);
  EXPECT_NEAR((box[0] - box[1]).norm(), 3.0, 1e-12);
  EXPECT_NEAR((box[1] - box[2]).norm(), 2.0, 1e-12);
  EXPECT_TRUE(sumo_footprint({1, 1}, {1, 1}, 2.0, true).empty());
  EXPECT_TRUE(sumo_shape_cuts_corners("passenger/van"));
  EXPECT_FALSE(sumo_shape_cuts_corners("truck"));
}

TEST(ConvexPolygons, OverlapOnlyWithInteriorsIntersecting) {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  auto moved = [&](double dx, double dy) {
    std::vector<Vec2> s = square;
    for (Vec2& p : s) p += Vec2(dx, dy);
    return s;
  };
  EXPECT_TRUE(convex_polygons_overlap(square, moved(0.5, 0.5)));
  EXPECT_FALSE(convex_polygons_overlap(square, moved(1.0, 0.0)));  // edge to edge
  EXPECT_FALSE(convex_polygons_overlap(square, moved(1.2, 0.3)));
  // A diamond whose tip reaches 0.1 m into the square's corner region but not the square:
  // apart only along the diamond's own edge normal.
  const std::vector<Vec2> diamond{{1.6, 1.0}, {2.6, 2.0}, {1.6, 3.0}, {0.6, 2.0}};
  EXPECT_FALSE(convex_polygons_overlap(square, diamond));
  EXPECT_TRUE(convex_polygons_overlap(square, moved(-0.9, -0.9)));
}

TEST(EpisodeFootprints, AJunctionContactStandsOnlyWhereAStepShowsIt) {
  EpisodeFootprints off_junction;
  off_junction.note(false, false);
  EXPECT_TRUE(off_junction.logged_contact_stands());
  EpisodeFootprints unseen;
  unseen.note(false, false);
  unseen.note(true, false);
  EXPECT_FALSE(unseen.logged_contact_stands());
  EpisodeFootprints seen = unseen;
  seen.note(false, true);
  EXPECT_TRUE(seen.logged_contact_stands());
}

fs::path scratch() {
  const fs::path dir =
      fs::temp_directory_path() / ("fraccol_footprint_test_" + std::to_string(::getpid()));
  if (fs::create_directories(dir)) fraccol::test::remove_when_passed(dir);
  return dir;
}

// A priority junction: the main road west → east, a minor road from the south whose right
// turn onto the main road (:C_0_0) merges with the main road's straight lane (:C_2_0).
fs::path tight_turn_net() {
  const fs::path dir = scratch();
  std::ofstream(dir / "n.nod.xml") << R"(<nodes>
  <node id="C" x="0" y="0" type="priority"/>
  <node id="W" x="-60" y="0"/><node id="E" x="60" y="0"/>
  <node id="S" x="0" y="-60"/><node id="N" x="0" y="60"/>
</nodes>
)";
  std::ofstream(dir / "n.edg.xml") << R"(<edges>
  <edge id="wc" from="W" to="C" numLanes="1" speed="13.9" priority="2"/>
  <edge id="ce" from="C" to="E" numLanes="1" speed="13.9" priority="2"/>
  <edge id="sc" from="S" to="C" numLanes="1" speed="13.9" priority="1"/>
  <edge id="cn" from="C" to="N" numLanes="1" speed="13.9" priority="1"/>
</edges>
)";
  const fs::path net = dir / "n.net.xml";
  const std::string cmd = "netconvert --no-turnarounds true --default.junctions.radius 6 -n " +
                          (dir / "n.nod.xml").string() + " -e " + (dir / "n.edg.xml").string() +
                          " -o " + net.string() + " >/dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return net;
}

TEST(FootprintContactSumo, OnATightTurnOurFootprintsTouchExactlyWhereSumosCheckDoes) {
  const fs::path net = tight_turn_net();
  ASSERT_TRUE(fs::exists(net));
  SumoSession session({"sumo", "-n", net.string(), "--no-step-log", "true", "--no-warnings",
                       "true", "--collision.check-junctions", "true", "--collision.action",
                       "warn", "--step-length", "0.1", "--time-to-teleport", "-1"},
                      scratch() / "err.log");
  const LaneTopology topology = LaneTopology::from_simulation();
  const std::string turn = ":C_0_0", straight = ":C_2_0";
  ASSERT_GE(topology.lane_index(turn), 0);
  ASSERT_EQ(libsumo::Lane::getLinks("sc_0").front().approachedInternal, turn);
  libsumo::Route::add("turn", {"sc", "ce"});
  libsumo::Route::add("straight", {"wc", "ce"});
  libsumo::Vehicle::add("a", "turn", "DEFAULT_VEHTYPE", "now", "first", "50");
  libsumo::Vehicle::add("b", "straight", "DEFAULT_VEHTYPE", "now", "first", "50");
  session.step();
  for (const char* v : {"a", "b"}) {
    libsumo::Vehicle::setSpeedMode(v, 0);
    libsumo::Vehicle::setSpeed(v, 0);
  }
  const double length = libsumo::Vehicle::getLength("a");
  const bool cut = sumo_shape_cuts_corners(libsumo::Vehicle::getShapeClass("a"));
  EXPECT_TRUE(cut);
  const double turn_length = libsumo::Lane::getLength(turn);
  int placements = 0, sumo_collisions = 0, rigid_only = 0, disagreements = 0;
  // The turner's rear on its turn (front ≥ one length in), the other anywhere on its lane.
  for (double p = length + 0.05; p <= turn_length - 0.05; p += 0.1) {
    for (double q = length; q <= libsumo::Lane::getLength(straight) - 0.05; q += 0.5) {
      // Placed twice: SUMO's first step after a jump back still knows the old placement.
      for (int twice = 0; twice < 2; ++twice) {
        libsumo::Vehicle::moveTo("a", turn, p);
        libsumo::Vehicle::moveTo("b", straight, q);
        session.step();
      }
      const bool sumo = !libsumo::Simulation::getCollisions().empty();
      // A fresh reader and road context: the cars jump from one placement to the next.
      AgentReader reader;
      risk::TrajectoryStore store(30.0);
      RoadContext road(topology, 1.5);
      const double t = session.time();
      const std::vector<SumoAgent>& agents = reader.read(t);
      ASSERT_EQ(agents.size(), 2u);
      std::vector<risk::AgentObservation> observations;
      for (const SumoAgent& a : agents) {
        observations.push_back({a.id, a.type, a.length, a.width, a.state.x, a.state.y,
                                a.state.heading, a.state.speed});
      }
      const auto snapshots = store.record(t, observations);
      road.update(t, agents, snapshots);
      std::vector<std::vector<Vec2>> ours, logged;
      for (std::size_t i = 0; i < 2; ++i) {
        const int h = snapshots[i].handle;
        ASSERT_TRUE(road.on_junction_lane(h, agents[i].length));
        const std::optional<Vec2> back = road.back_position(h, agents[i].length);
        ASSERT_TRUE(back.has_value()) << agents[i].id << " at " << p << ", " << q;
        ours.push_back(agent_footprint(agents[i], back, cut));
        logged.push_back(agent_footprint(agents[i], std::nullopt, cut));
      }
      const bool overlap = convex_polygons_overlap(ours[0], ours[1]);
      ++placements;
      sumo_collisions += sumo;
      rigid_only += !sumo && convex_polygons_overlap(logged[0], logged[1]);
      disagreements += overlap != sumo;
      EXPECT_EQ(overlap, sumo) << "turner at " << p << " m, other at " << q << " m";
    }
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(sumo_collisions, 10);
  // Placements where the logged boxes touch and SUMO sees no collision: what this rule removes.
  EXPECT_GT(rigid_only, 3);
  std::printf("%d placements: SUMO collisions %d, logged boxes only %d\n", placements,
              sumo_collisions, rigid_only);
}

}  // namespace
}  // namespace fraccol::sumo_bridge
