#pragma once
// Each step, where every agent is on the road and where it is going (issue 11): its lane and
// the lanes of its route it can reach within the detector's horizon, for the detector's pair
// filter (two agents may meet only if some lane of one is related to some lane of the other,
// LaneTopology), and the centre line it will follow, for prediction along the road.
//
// Reading every vehicle's lane from libsumo each step would cost more than the whole
// detection, so each vehicle is tracked: its front advances along its lane's centre line by
// speed·step (SUMO's Euler update), and libsumo is asked again only when the front passes the
// lane's end or leaves the lane's width (a lane change). A vehicle's route is read once, and
// again when its edge is not where the route says. Persons are few: their lane is read each
// step. An agent on no known lane may meet anyone and is predicted at its yaw rate.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fraccol/risk/conflict_detector.h"
#include "fraccol/risk/pair_filter.h"
#include "fraccol/risk/road_path.h"
#include "fraccol/sumo/sumo_agents.h"
#include "fraccol/sumo/lane_topology.h"

namespace fraccol::sumo_bridge {

class RoadContext final : public risk::PairFilter, public risk::PathSource {
 public:
  /// `span`: how far ahead the detector predicts [s] (its last sample time).
  RoadContext(const LaneTopology& topology, double span);

  /// After TrajectoryStore::record: `agents[i]` has the handle `snapshots[i].handle`. A
  /// handle present at the previous update is the same agent (the store binds a handle to its
  /// agent until long after it left), so a track is kept by its handle alone.
  void update(double t, std::span<const SumoAgent> agents,
              std::span<const risk::AgentSnapshot> snapshots);

  bool may_meet(int a, int b) const override;
  risk::PathPrediction prediction(int handle) const override;

  /// SUMO's back position of a tracked vehicle of `length` (MSVehicle::getBackPosition): the
  /// point of its lane's centre line `length` behind its front, or of the lane before where
  /// the rear is still on it; nullopt for a person, an unknown lane, or a rear farther back.
  std::optional<risk::Vec2> back_position(int handle, double length) const;
  /// Whether the vehicle's front, or its rear (`length` behind), is on a junction's internal
  /// lane.
  bool on_junction_lane(int handle, double length) const;

  /// The lanes an agent may be on within the horizon (empty: unknown), for tests.
  std::span<const int> lanes(int handle) const;
  /// libsumo lane look-ups so far (tracking refreshes and persons).
  std::uint64_t lookups() const { return lookups_; }

 private:
  static constexpr std::size_t kMaxLanes = 12;
  static constexpr std::size_t kMaxWay = 7;  // its lane and at most 6 ahead
  // What every step reads comes first: a vehicle mid-way along its lane's segment reads and
  // writes the first two cache lines and nothing of its lane; a refresh reads the rest.
  struct alignas(64) Track {
    // The last step it was updated at; a new track was never (no step is its successor).
    std::uint64_t step = std::numeric_limits<std::uint64_t>::max() - 1;
    double s = 0;            // front's arclength on the lane's centre line [m]
    int lane = -1;           // lane index, −1 unknown
    int previous = -1;       // the lane before, while the rear may still be on it
    std::uint32_t segment = 0;  // segment of the centre line holding s
    int route_index = -1;
    std::uint32_t reach_size = 0;
    risk::PathKind kind = risk::PathKind::kYawRate;  // how the detector predicts it
    bool person = false;
    // The lane's segment `segment` (its end points and their arclengths), its length and
    // width, copied from the topology whenever the lane is read: on a lane whose line is one
    // segment, tracking needs nothing else of it.
    bool single = false;  // the lane's line is one segment
    risk::Vec2 from = risk::Vec2::Zero();
    risk::Vec2 to = risk::Vec2::Zero();
    double from_s = 0, to_s = 0;
    double lane_length = 0, lane_width = 0;
    std::array<int, kMaxLanes> reach{};
    double front = 0;  // its front's arclength on its path (kAlong) [m]
    std::uint32_t path_begin = 0, path_end = 0;  // its path's points in points_ (kAlong)
    std::vector<int> route;  // edge indices
  };

  void prefetch_track(int handle) const;
  void prefetch_line(int handle) const;
  void refresh(Track& k, const SumoAgent& a, const risk::Vec2& front);
  void locate(Track& k, const risk::Vec2& front, bool anywhere);
  void copy_segment(Track& k, const TopologyLane& lane) const;
  int next_lane(Track& k, int lane, int route_index);
  void gather(Track& k, const SumoAgent& a);
  const TopologyLane* lane_before(const Track& k) const;

  const LaneTopology& topology_;
  double span_;
  std::uint64_t step_ = 0;
  std::uint64_t lookups_ = 0;
  double offset_ = 0;  // distance of the last located front from its lane's line [m]
  double last_t_ = 0;  // the previous update's time [s]
  std::vector<Track> tracks_;  // by handle
  std::vector<risk::Vec2> points_;
  std::vector<double> arclength_;
};

}  // namespace fraccol::sumo_bridge
