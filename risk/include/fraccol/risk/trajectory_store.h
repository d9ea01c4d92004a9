#pragma once
// Recent history of every agent in a running simulation (DESIGN.md §2), kept step by step in
// a ring of frames bounded by a retention time so that memory does not grow with the length of
// the run. Assigns the dense handles the ConflictDetector works with and hands it each step's
// snapshot; extracts windowed trajectories of a pair for scoring.
// World frame, SI units, headings in radians counter-clockwise from +x, box centres.
#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "fraccol/risk/conflict_detector.h"
#include "fraccol/risk/trajectory.h"

namespace fraccol::risk {

/// One agent as observed at one step.
struct AgentObservation {
  std::string_view id;  ///< the simulator's id; only read during TrajectoryStore::record
  AgentType type = AgentType::kPassenger;
  double length = 0;   ///< [m]; type, length and width are taken from an agent's first step
  double width = 0;    ///< [m]
  double x = 0;        ///< box centre [m]
  double y = 0;        ///< box centre [m]
  double heading = 0;  ///< [rad]
  double speed = 0;    ///< [m/s], signed along the heading
  /// direction(heading) when the simulator side has it already (handed on to the detector);
  /// zero: the detector computes it.
  Vec2 u = Vec2::Zero();
};

class TrajectoryStore {
 public:
  /// Samples older than `retention` seconds before the latest step are dropped.
  /// Throws std::invalid_argument unless retention > 0.
  explicit TrajectoryStore(double retention = 30.0);
  ~TrajectoryStore();
  TrajectoryStore(TrajectoryStore&&) noexcept;
  TrajectoryStore& operator=(TrajectoryStore&&) noexcept;

  /// Appends the step at time `t` (increasing from call to call; ids distinct). An id not
  /// present at the previous step starts a new agent with a new handle; agents absent from
  /// `agents` have left. Returns the snapshot for ConflictDetector::step in the order of
  /// `agents`, valid until the next call; the yaw rate is the heading change since the
  /// agent's previous sample (0 at its first).
  ///
  /// A handle stays bound to its agent until the agent's last sample is older than the
  /// retention: an episode's handles are valid for `retention` seconds after it closes.
  /// Freed handles are reused smallest first, from the step after they were freed.
  std::span<const AgentSnapshot> record(double t, std::span<const AgentObservation> agents);

  /// The agent's samples with t0 ≤ t ≤ t1 as a Trajectory (id, type, length, width).
  /// Throws std::out_of_range for an unknown handle or when no stored sample is in [t0, t1].
  Trajectory window(int handle, double t0, double t1) const;

  /// The handle has history (the agent is present, or left less than `retention` ago).
  bool known(int handle) const;
  /// The agent was present at the latest step.
  bool present(int handle) const;
  /// The simulator's id of a known handle.
  const std::string& id(int handle) const;

  /// Samples held over all agents.
  std::size_t stored_samples() const;
  /// Handles bound to an agent.
  std::size_t handles_in_use() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fraccol::risk
