#pragma once
// Prediction along the road: an agent that keeps its lane moves its front-bumper centre along
// the lane's centre line (and on into the next lanes of its route), and its footprint is the
// box SUMO draws: the axis from the rear-bumper point, `length` behind the front along the
// line, to the front (MSVehicle::getBoundingBox). On a curved junction lane this box turns
// with the lane, where constant-yaw-rate prediction would run it off into the opposite lane.
// World frame, metres.
#include <cstddef>
#include <span>

#include "fraccol/risk/geometry.h"

namespace fraccol::risk {

/// A polyline the agent's front-bumper centre follows, and where the front is on it now.
/// Outside [arclength.front(), arclength.back()] the line continues straight along its first
/// or last segment.
struct RoadPath {
  std::span<const Vec2> points;       ///< ≥ 2 points, consecutive ones distinct [m]
  std::span<const double> arclength;  ///< cumulative length at each point, arclength[0] = 0
  double front = 0;                   ///< arclength of the front bumper now [m]
};

/// How the detector predicts an agent.
enum class PathKind {
  kYawRate,   ///< constant speed and yaw rate (no road information)
  kStraight,  ///< the road ahead is straight: constant speed and heading, yaw rate ignored
  kAlong,     ///< along `RoadPath` at constant speed
};

struct PathPrediction {
  PathKind kind = PathKind::kYawRate;
  RoadPath path;  ///< meaningful for kAlong
};

/// Per-agent predictions for one step, by detector handle (the simulator side implements it).
class PathSource {
 public:
  virtual ~PathSource() = default;
  virtual PathPrediction prediction(int handle) const = 0;
};

/// Point at arclength `s` on the path's line (extended straight at both ends).
Vec2 point_at(const RoadPath& path, double s);

/// Centre and heading unit vector of the footprint whose front-bumper centre is at arclength
/// `front` and whose rear-bumper centre is on the line `length` before it in arclength: the
/// axis is the chord from rear to front, the centre `length`/2 behind the front along it.
struct RoadPose {
  Vec2 center;
  Vec2 u;
};
RoadPose pose_on_path(const RoadPath& path, double front, double length);

/// pose_on_path for fronts that never decrease (an agent's samples ahead at constant speed):
/// each search for the front's and the rear's segment starts where the previous call's
/// ended, so a row of poses along a path of n points costs O(n + samples), not a binary
/// search per point. Bit for bit pose_on_path's result.
class PathWalker {
 public:
  PathWalker(const RoadPath& path, double length) : path_(path), length_(length) {}
  RoadPose pose(double front);

 private:
  const RoadPath& path_;
  double length_;
  std::size_t front_segment_ = 0, rear_segment_ = 0;
};

}  // namespace fraccol::risk
