// Prediction along the road (road_path) and the detector's use of road information: a pair
// filter that rules pairs out, and agents predicted along their lane's line.
#include "fraccol/risk/road_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "fraccol/risk/conflict_detector.h"
#include "fraccol/risk/pair_filter.h"

namespace fraccol::risk {
namespace {

using std::numbers::pi;

struct Polyline {
  std::vector<Vec2> points;
  std::vector<double> arclength;

  void add(const Vec2& p) {
    arclength.push_back(points.empty() ? 0 : arclength.back() + (p - points.back()).norm());
    points.push_back(p);
  }
  RoadPath path(double front) const { return {points, arclength, front}; }
};

// A left turn: a quarter circle of radius `r` about (−r, 0) from heading east at (0, −r)...
// written for the front bumper: from (−r, −r) heading east to (0, 0) heading north, then
// straight north for `straight` metres. Chords of 1.5°.
Polyline left_turn_then_north(double r, double straight) {
  Polyline l;
  for (int k = 0; k <= 60; ++k) {
    const double a = -pi / 2 + k * (pi / 2) / 60;
    l.add(Vec2(-r + r * std::cos(a), r * std::sin(a)));
  }
  l.add(Vec2(0, straight));
  return l;
}

TEST(RoadPath, PoseOnAStraightLineIsTheBoxBehindTheFront) {
  Polyline l;
  l.add(Vec2(0, 0));
  l.add(Vec2(20, 0));
  const RoadPose p = pose_on_path(l.path(0), 10, 4);
  EXPECT_NEAR(p.center.x(), 8, 1e-12);
  EXPECT_NEAR(p.center.y(), 0, 1e-12);
  EXPECT_NEAR(p.u.x(), 1, 1e-12);
  // Beyond either end the line goes on straight.
  const RoadPose ahead = pose_on_path(l.path(0), 30, 4);
  EXPECT_NEAR(ahead.center.x(), 28, 1e-12);
  const RoadPose behind = pose_on_path(l.path(0), 1, 4);
  EXPECT_NEAR(behind.center.x(), -1, 1e-12);
}

TEST(RoadPath, OnACurveTheAxisIsTheChordFromRearToFront) {
  const Polyline l = left_turn_then_north(10, 50);
  const double quarter = l.arclength[60];
  const double length = 4.5;
  const RoadPath path = l.path(0);
  for (double front : {length, 0.5 * quarter, quarter - 1.0, quarter + 1.0}) {
    const Vec2 f = point_at(path, front);
    const Vec2 r = point_at(path, front - length);
    const RoadPose p = pose_on_path(path, front, length);
    EXPECT_NEAR(cross(p.u, f - r), 0, 1e-9) << front;
    EXPECT_GT(p.u.dot(f - r), 0) << front;
    EXPECT_NEAR((f - p.center).norm(), 0.5 * length, 1e-9) << front;
    // On the arc, the front and rear points are on the circle (to the chords' sag).
    if (front <= quarter) {
      EXPECT_NEAR((f - Vec2(-10, 0)).norm(), 10, 2e-3) << front;
      EXPECT_NEAR((r - Vec2(-10, 0)).norm(), 10, 2e-3) << front;
    }
  }
}

// The walker's poses against pose_on_path's, bit for bit, at non-decreasing fronts.
void expect_walker_equals_pose_on_path(const RoadPath& path, double length,
                                       const std::vector<double>& fronts) {
  PathWalker walk(path, length);
  for (double front : fronts) {
    const RoadPose want = pose_on_path(path, front, length);
    const RoadPose got = walk.pose(front);
    ASSERT_EQ(got.center.x(), want.center.x()) << front;
    ASSERT_EQ(got.center.y(), want.center.y()) << front;
    ASSERT_EQ(got.u.x(), want.u.x()) << front;
    ASSERT_EQ(got.u.y(), want.u.y()) << front;
  }
}

// From behind the line's start, through every segment (steps smaller and larger than one),
// to beyond its end.
TEST(RoadPath, WalkerGivesPoseOnPathBitForBit) {
  const Polyline l = left_turn_then_north(10, 50);
  for (double step : {0.05, 0.7, 3.1}) {
    std::vector<double> fronts;
    for (double front = -6; front < l.arclength.back() + 8; front += step) fronts.push_back(front);
    expect_walker_equals_pose_on_path(l.path(0), 4.5, fronts);
  }
}

// A line folded back on itself: at front 12.25 the rear point (7.75) is the front point, and
// both take the front segment's tangent.
TEST(RoadPath, WalkerTakesTheTangentWhereTheLineFoldsBack) {
  Polyline l;
  for (const Vec2& p : {Vec2(0, 0), Vec2(10, 0), Vec2(0, 0), Vec2(-10, 0)}) l.add(p);
  EXPECT_EQ(pose_on_path(l.path(0), 12.25, 4.5).u, Vec2(-1, 0));
  expect_walker_equals_pose_on_path(l.path(0), 4.5, {1, 9, 12, 12.25, 12.25, 14, 25, 40});
}

// ---------------------------------------------------------------------------------------------
// The detector with road information.

AgentSnapshot agent(int handle, const Vec2& c, double heading, double speed,
                    double yaw_rate = 0) {
  return {handle, AgentType::kPassenger, OrientedBox{c, heading, 4.5, 1.8}, speed, yaw_rate};
}

struct Filter final : PairFilter {
  std::vector<std::pair<int, int>> apart;  // pairs that cannot meet
  mutable int asked = 0;
  bool may_meet(int a, int b) const override {
    ++asked;
    for (const auto& [x, y] : apart) {
      if ((x == a && y == b) || (x == b && y == a)) return false;
    }
    return true;
  }
};

struct Paths final : PathSource {
  std::map<int, PathPrediction> by_handle;
  PathPrediction prediction(int handle) const override {
    const auto it = by_handle.find(handle);
    return it == by_handle.end() ? PathPrediction{} : it->second;
  }
};

// Two cars 30 m from the origin heading for it at 10 m/s (TTC 2.685 s with a 3 s threshold).
std::vector<AgentSnapshot> crossing() {
  return {agent(0, Vec2(-30, 0), 0, 10), agent(1, Vec2(0, -30), pi / 2, 10)};
}

TEST(ConflictDetectorRoad, APairTheFilterRulesOutIsNeverTested) {
  Filter filter;
  filter.apart = {{1, 0}};
  ConflictDetector detector{DetectorConfig{}};
  detector.step(0.0, crossing(), &filter);
  EXPECT_EQ(detector.open_episodes(), 0u);
  EXPECT_EQ(detector.last_filtered_pairs(), 1u);
  EXPECT_EQ(detector.last_narrow_pairs(), 0u);
  EXPECT_EQ(filter.asked, 1);
  // A filter that lets the pair through changes nothing.
  Filter open;
  ConflictDetector again{DetectorConfig{}};
  again.step(0.0, crossing(), &open);
  EXPECT_EQ(again.open_episodes(), 1u);
  EXPECT_EQ(again.last_filtered_pairs(), 0u);
}

TEST(ConflictDetectorRoad, FilterIsNotAskedAboutPairsFarApart) {
  Filter filter;
  ConflictDetector detector{DetectorConfig{}};
  detector.step(0.0, std::vector{agent(0, Vec2(0, 0), 0, 10), agent(1, Vec2(500, 500), 0, 10)},
                &filter);
  EXPECT_EQ(filter.asked, 0);
}

// A car leaving a left turn (radius 12 m) onto a road north, at 10 m/s and the turn's yaw rate,
// and a car standing where constant-yaw-rate prediction puts the turner 1.4 s later — in the
// lane beside the turner's exit lane. Along its road the turner goes north and passes it.
struct LeftTurnExit {
  Polyline line = left_turn_then_north(12, 80);
  double front = line.arclength[60];  // the front at the turn's end, (0, 0)
  AgentSnapshot turner;
  AgentSnapshot beside;

  LeftTurnExit() {
    const RoadPose p = pose_on_path(line.path(front), front, 4.5);
    turner = agent(0, p.center, std::atan2(p.u.y(), p.u.x()), 10, 10.0 / 12);
    const OrientedBox predicted = predicted_box(turner, 1.4);
    beside = agent(1, predicted.center, -pi / 2, 0);
  }
  PathPrediction along() const { return {PathKind::kAlong, line.path(front)}; }
};

TEST(ConflictDetectorRoad, ConstantYawRateRunsATurnerIntoTheNextLane) {
  const LeftTurnExit s;
  EXPECT_LT(s.beside.box.center.x(), -4.0);  // a lane and more to the west of the exit lane
  ConflictDetector detector{DetectorConfig{}};
  detector.step(0.0, std::vector{s.turner, s.beside});
  EXPECT_EQ(detector.open_episodes(), 1u);
}

TEST(ConflictDetectorRoad, AlongItsRoadTheTurnerPassesTheCarBeside) {
  const LeftTurnExit s;
  Paths paths;
  paths.by_handle[0] = s.along();
  ConflictDetector detector{DetectorConfig{}};
  detector.step(0.0, std::vector{s.turner, s.beside}, nullptr, &paths);
  EXPECT_EQ(detector.open_episodes(), 0u);
}

TEST(ConflictDetectorRoad, AlongItsRoadTheTurnerStillFindsTheCarStoppedAhead) {
  // A car stopped on the exit lane, its rear 9.5 m ahead of the turner's front: along the
  // road the turner's front reaches it after 0.95 s.
  const LeftTurnExit s;
  Paths paths;
  paths.by_handle[0] = s.along();
  ConflictDetector detector{DetectorConfig{}};
  detector.step(0.0, std::vector{s.turner, agent(2, Vec2(0, 9.5 + 2.25), pi / 2, 0)}, nullptr,
                &paths);
  const std::vector<Episode> e = detector.flush();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_GE(e[0].min_ttc, 0.95 - 1e-6);
  EXPECT_LE(e[0].min_ttc, 0.95 + kTtcResolution + 1e-6);
}

TEST(ConflictDetectorRoad, StraightRoadIgnoresTheReportedYawRate) {
  // A yaw rate read off a heading that jumped (a lane change, a correction) would swing the
  // car into one standing beside the road ahead.
  const AgentSnapshot a = agent(0, Vec2(0, 0), 0, 15, 0.8);
  const AgentSnapshot b = agent(1, predicted_box(a, 1.0).center, 0, 0);
  EXPECT_GT(b.box.center.y(), 4.0);
  ConflictDetector yaw{DetectorConfig{}};
  yaw.step(0.0, std::vector{a, b});
  EXPECT_EQ(yaw.open_episodes(), 1u);
  Paths paths;
  paths.by_handle[0] = {PathKind::kStraight, {}};
  ConflictDetector road{DetectorConfig{}};
  road.step(0.0, std::vector{a, b}, nullptr, &paths);
  EXPECT_EQ(road.open_episodes(), 0u);
}

TEST(ConflictDetectorRoad, ContactNowIsFoundWhateverThePrediction) {
  const LeftTurnExit s;
  Paths paths;
  paths.by_handle[0] = s.along();
  AgentSnapshot touching = s.turner;
  touching.handle = 3;
  touching.box.center += Vec2(1.0, 0);
  touching.speed = 0;
  touching.yaw_rate = 0;
  ConflictDetector detector{DetectorConfig{}};
  detector.step(0.0, std::vector{s.turner, touching}, nullptr, &paths);
  const std::vector<Episode> e = detector.flush();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_TRUE(e[0].contact);
  EXPECT_EQ(e[0].min_ttc, 0);
}

}  // namespace
}  // namespace fraccol::risk
