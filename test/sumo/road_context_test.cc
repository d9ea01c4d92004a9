// The road topology (lane_topology) and the per-step road context (road_context): which lanes
// are related, from hand-made lane records and from SUMO networks — a flyover whose roads
// cross without a junction, SUMO's `cross` game network — and the detector consulting them.
#include "fraccol/sumo/lane_topology.h"
#include "fraccol/sumo/road_context.h"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "fraccol/risk/conflict_detector.h"
#include "fraccol/risk/trajectory_store.h"
#include "fraccol/sumo/sumo_agents.h"
#include "fraccol/sumo/sumo_session.h"

#include "test_dir.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;

LaneRecord lane(const std::string& id, const std::string& edge, std::vector<risk::Vec2> shape,
                std::vector<LaneRecord::Link> links = {}, std::vector<std::string> foes = {}) {
  return {id, edge, 3.2, std::move(shape), std::move(links), std::move(foes)};
}

// A junction J: west arm w_in → east arm e_out straight through :J_0, north arm n_in → south
// arm s_out straight through :J_1 (foes of each other), and w_in → s_out right turn :J_2
// (no foe of :J_1: SUMO would list it if it were).
LaneTopology junction() {
  return LaneTopology({
      lane("w_in_0", "w_in", {{-100, -1.6}, {-10, -1.6}}, {{"e_out_0", ":J_0_0"}, {"s_out_0", ":J_2_0"}}),
      lane("w_in_1", "w_in", {{-100, 1.6}, {-10, 1.6}}),
      lane(":J_0_0", ":J_0", {{-10, -1.6}, {10, -1.6}}, {{"e_out_0", ""}}, {":J_1_0"}),
      lane(":J_2_0", ":J_2", {{-10, -1.6}, {-1.6, -10}}, {{"s_out_0", ""}}),
      lane("e_out_0", "e_out", {{10, -1.6}, {100, -1.6}}),
      lane("n_in_0", "n_in", {{1.6, 100}, {1.6, 10}}, {{"s_out_0", ":J_1_0"}}),
      lane(":J_1_0", ":J_1", {{1.6, 10}, {1.6, -10}}, {{"s_out_0", ""}}),
      lane("s_out_0", "s_out", {{1.6, -10}, {1.6, -100}}),
      lane(":J_c0_0", ":J_c0", {{-10, 12}, {10, 12}}, {{":J_w0_0", ""}}),
      lane(":J_w0_0", ":J_w0", {{10, 12}, {12, 12}}),
  });
}

TEST(LaneKind, FollowsNetconvertsNames) {
  EXPECT_EQ(lane_kind_of_edge("w_in"), LaneKind::kNormal);
  EXPECT_EQ(lane_kind_of_edge(":J_0"), LaneKind::kInternal);
  EXPECT_EQ(lane_kind_of_edge(":J_c0"), LaneKind::kCrossing);
  EXPECT_EQ(lane_kind_of_edge(":J_w12"), LaneKind::kWalkingArea);
  EXPECT_EQ(lane_kind_of_edge(":cluster_c_12"), LaneKind::kInternal);
  EXPECT_EQ(lane_kind_of_edge(":J_c"), LaneKind::kInternal);
}

TEST(LaneTopology, RelatesSameEdgeConsecutiveAndFoeLanesOnly) {
  const LaneTopology t = junction();
  auto rel = [&t](const char* a, const char* b) {
    const int x = t.lane_index(a), y = t.lane_index(b);
    EXPECT_GE(x, 0) << a;
    EXPECT_GE(y, 0) << b;
    EXPECT_EQ(t.related(x, y), t.related(y, x)) << a << " " << b;  // symmetric
    return t.related(x, y);
  };
  EXPECT_TRUE(rel("w_in_0", "w_in_0"));
  EXPECT_TRUE(rel("w_in_0", "w_in_1"));    // side by side on one edge
  EXPECT_TRUE(rel("w_in_0", ":J_0_0"));    // consecutive
  EXPECT_TRUE(rel("w_in_0", "e_out_0"));   // through the junction
  EXPECT_TRUE(rel(":J_0_0", "e_out_0"));
  EXPECT_TRUE(rel(":J_0_0", ":J_1_0"));    // foes (listed one way only)
  EXPECT_TRUE(rel(":J_2_0", "s_out_0"));   // both lead onto s_out: a merge
  EXPECT_TRUE(rel(":J_1_0", "s_out_0"));
  EXPECT_TRUE(rel(":J_c0_0", ":J_w0_0"));  // a crossing and the walking area it leads to
  EXPECT_FALSE(rel(":J_2_0", ":J_1_0"));   // not foes
  EXPECT_FALSE(rel("w_in_1", "n_in_0"));   // two approaches
  EXPECT_FALSE(rel("e_out_0", "s_out_0"));
  EXPECT_FALSE(rel("n_in_0", ":J_0_0"));   // the foe of the lane after it, not of it
  EXPECT_EQ(t.lane_index("nowhere"), -1);
  EXPECT_EQ(t.lane_index(""), -1);
}

TEST(LaneTopology, PackedTablesHoldEachLanesLengthKindAndLinks) {
  const LaneTopology t = junction();
  for (int i = 0; i < static_cast<int>(t.lane_count()); ++i) {
    const TopologyLane& l = t.lane(i);
    EXPECT_EQ(t.length(i), l.length()) << l.id;
    EXPECT_EQ(t.kind(i), l.kind) << l.id;
  }
  // Each link in SUMO's order: the lane entered (the internal lane, if any), the lane it ends
  // on and that lane's edge; none out of lanes that lead nowhere.
  auto links_of = [&t](const char* lane) {
    std::vector<std::array<int, 3>> out;
    for (const LaneLink& l : t.links(t.lane_index(lane))) {
      out.push_back({l.first, l.target, l.target_edge});
    }
    return out;
  };
  auto link = [&t](const char* first, const char* target) {
    const int target_lane = t.lane_index(target);
    return std::array<int, 3>{t.lane_index(first), target_lane, t.lane(target_lane).edge};
  };
  using Links = std::vector<std::array<int, 3>>;
  EXPECT_EQ(links_of("w_in_0"), (Links{link(":J_0_0", "e_out_0"), link(":J_2_0", "s_out_0")}));
  EXPECT_EQ(links_of(":J_0_0"), (Links{link("e_out_0", "e_out_0")}));
  EXPECT_EQ(links_of("n_in_0"), (Links{link(":J_1_0", "s_out_0")}));
  EXPECT_EQ(links_of(":J_c0_0"), (Links{link(":J_w0_0", ":J_w0_0")}));
  EXPECT_TRUE(links_of("w_in_1").empty());
  EXPECT_TRUE(links_of("e_out_0").empty());
}

TEST(LaneTopology, ArclengthsFollowTheShapeAndDropRepeatedPoints) {
  const LaneTopology t({lane("a_0", "a", {{0, 0}, {3, 4}, {3, 4}, {3, 10}})});
  const TopologyLane& l = t.lane(0);
  ASSERT_EQ(l.shape.size(), 3u);
  EXPECT_DOUBLE_EQ(l.length(), 11.0);
  EXPECT_DOUBLE_EQ(l.arclength[1], 5.0);
}

// ---- with SUMO ----------------------------------------------------------------------------

const fs::path kNetworks = fs::path(FRACCOL_SOURCE_DIR) / "networks";

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("fraccol_road_test_" + std::to_string(::getpid()));
  if (fs::create_directories(dir)) fraccol::test::remove_when_passed(dir);
  return dir;
}

std::vector<std::string> sumo_on(const fs::path& net, const std::vector<std::string>& more = {}) {
  std::vector<std::string> cmd{"sumo", "-n", net.string(), "--no-step-log", "true",
                               "--no-warnings", "true", "--collision.check-junctions", "true",
                               "--collision.action", "warn", "--step-length", "0.1"};
  cmd.insert(cmd.end(), more.begin(), more.end());
  return cmd;
}

TEST(LaneTopologySumo, FlyoverRoadsShareNoRelation) {
  SumoSession session(sumo_on(kNetworks / "flyover" / "flyover.net.xml"), scratch() / "err.log");
  const LaneTopology t = LaneTopology::from_simulation();
  const int motorway = t.lane_index("mw_e_0"), bridge = t.lane_index("br_n_0");
  ASSERT_GE(motorway, 0);
  ASSERT_GE(bridge, 0);
  EXPECT_TRUE(t.related(motorway, t.lane_index("mw_e_1")));
  EXPECT_FALSE(t.related(motorway, bridge));
  EXPECT_FALSE(t.related(t.lane_index("mw_w_0"), t.lane_index("br_s_0")));
}

// One step of the bridge's pieces as the runner chains them.
struct Pipeline {
  explicit Pipeline(const LaneTopology& t) : road(t, detector.prediction_span()) {}
  AgentReader reader;
  risk::TrajectoryStore store{30.0};
  risk::ConflictDetector detector{risk::DetectorConfig{}};
  risk::ConflictDetector unfiltered{risk::DetectorConfig{}};
  RoadContext road;
  std::vector<risk::AgentObservation> observations;

  void step(double t) {
    const std::vector<SumoAgent>& agents = reader.read(t);
    observations.clear();
    for (const SumoAgent& a : agents) {
      observations.push_back({a.id, a.type, a.length, a.width, a.state.x, a.state.y,
                              a.state.heading, a.state.speed});
    }
    const auto snapshots = store.record(t, observations);
    road.update(t, agents, snapshots);
    detector.step(t, snapshots, &road, &road);
    unfiltered.step(t, snapshots);
  }
};

TEST(RoadContextSumo, CarsOnTheBridgeAndTheMotorwayBeneathNeverConflict) {
  SumoSession session(sumo_on(kNetworks / "flyover" / "flyover.net.xml"), scratch() / "err.log");
  const LaneTopology t = LaneTopology::from_simulation();
  libsumo::Route::add("east", {"mw_e"});
  libsumo::Route::add("north", {"br_n"});
  libsumo::Vehicle::add("below", "east", "DEFAULT_VEHTYPE", "0", "0", "0", "10");
  libsumo::Vehicle::add("above", "north", "DEFAULT_VEHTYPE", "0", "0", "0", "10");
  session.step();
  // Both boxes over the point where the roads cross, (1.6, −4.8) in the plane.
  libsumo::Vehicle::moveTo("below", "mw_e_0", 401.6 + 2.5);
  libsumo::Vehicle::moveTo("above", "br_n_0", 395.2 + 2.5);
  Pipeline p(t);
  for (int n = 0; n < 10; ++n) {
    session.step();
    p.step(session.time());
  }
  EXPECT_TRUE(libsumo::Simulation::getCollisions().empty());
  // In the plane their boxes met: without the topology that is a collision.
  const std::vector<risk::Episode> plane = p.unfiltered.flush();
  ASSERT_EQ(plane.size(), 1u);
  EXPECT_TRUE(plane[0].contact);
  EXPECT_EQ(p.detector.flush().size(), 0u);
}

const fs::path kCross = "/usr/share/sumo/tools/game/cross";

TEST(LaneTopologySumo, CrossGameJunctionRelatesFoesAndNotParallelTurns) {
  if (!fs::exists(kCross / "cross.net.xml")) GTEST_SKIP() << "no " << kCross;
  SumoSession session(sumo_on(kCross / "cross.net.xml"), scratch() / "err.log");
  const LaneTopology t = LaneTopology::from_simulation();
  auto rel = [&t](const char* a, const char* b) {
    return t.related(t.lane_index(a), t.lane_index(b));
  };
  // Every foe SUMO lists for the left turn :0_2_0 (1si_2 → 3o) is related to it.
  for (const std::string& foe : libsumo::Lane::getInternalFoes(":0_2_0")) {
    EXPECT_TRUE(rel(":0_2_0", foe.c_str())) << foe;
  }
  EXPECT_FALSE(rel(":0_0_0", ":0_6_0"));  // right turns from opposite approaches
  EXPECT_FALSE(rel("1si_0", "2si_0"));    // opposite approaches
}

// Cars on the curved junction lanes of `cross` predicted at constant yaw rate run into the
// lanes beside and opposite theirs; along their road they do not. Everything else equal
// (same snapshots, no pair filter), count the episodes of two agents heading more than 150°
// apart at the episode's first hot step whose lanes cannot meet (not a left turn against
// oncoming traffic, which is a real conflict).
TEST(RoadContextSumo, CrossGameCurvedJunctionLanesGiveNoOppositeLaneConflicts) {
  if (!fs::exists(kCross / "cross.net.xml")) GTEST_SKIP() << "no " << kCross;
  SumoSession session(sumo_on(kCross / "cross.net.xml",
                              {"-r", (kCross / "cross.rou.xml").string(), "-a",
                               (kCross / "cross.tls.add.xml").string(), "--seed", "1"}),
                      scratch() / "err.log");
  const LaneTopology t = LaneTopology::from_simulation();
  AgentReader reader;
  risk::TrajectoryStore store{30.0};
  risk::ConflictDetector yaw{risk::DetectorConfig{}};
  risk::ConflictDetector along{risk::DetectorConfig{}};
  RoadContext road(t, along.prediction_span());
  std::vector<risk::AgentObservation> observations;
  std::map<std::pair<int, int>, bool> opposite;  // open pair → opposite at its first hot step
  auto count_opposite = [&](risk::ConflictDetector& d, const std::vector<risk::AgentSnapshot>& s,
                            std::map<std::pair<int, int>, bool>& seen) {
    for (const auto& [a, b] : d.open_pairs()) {
      if (seen.contains({a, b})) continue;
      const risk::AgentSnapshot* x = nullptr;
      const risk::AgentSnapshot* y = nullptr;
      for (const auto& q : s) {
        if (q.handle == a) x = &q;
        if (q.handle == b) y = &q;
      }
      if (x == nullptr || y == nullptr) continue;
      const double dpsi = std::abs(risk::wrap_angle(x->box.heading - y->box.heading));
      seen[{a, b}] = dpsi > 150.0 * 3.14159265358979 / 180.0 && !road.may_meet(a, b);

    }
  };
  std::map<std::pair<int, int>, bool> seen_yaw, seen_along;
  int yaw_opposite = 0, along_opposite = 0;
  for (int n = 0; n < 3000; ++n) {
    session.step();
    const double time = session.time();
    const std::vector<SumoAgent>& agents = reader.read(time);
    observations.clear();
    for (const SumoAgent& a : agents) {
      observations.push_back({a.id, a.type, a.length, a.width, a.state.x, a.state.y,
                              a.state.heading, a.state.speed});
    }
    const auto span = store.record(time, observations);
    const std::vector<risk::AgentSnapshot> snapshots(span.begin(), span.end());
    road.update(time, agents, snapshots);
    yaw.step(time, snapshots);
    along.step(time, snapshots, nullptr, &road);
    count_opposite(yaw, snapshots, seen_yaw);
    count_opposite(along, snapshots, seen_along);
  }
  for (const auto& [pair, opp] : seen_yaw) yaw_opposite += opp;
  for (const auto& [pair, opp] : seen_along) along_opposite += opp;
  EXPECT_GE(yaw_opposite, 5) << "the artefact this test guards against no longer shows";
  EXPECT_EQ(along_opposite, 0);
}

}  // namespace
}  // namespace fraccol::sumo_bridge
