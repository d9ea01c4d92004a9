#pragma once
// Online two-agent conflict detection (DESIGN.md §5 "Conflict detection"). Each step every
// agent is predicted over a short horizon at constant speed and yaw rate; a uniform grid over
// the predicted swept footprints finds the nearby pairs, and only those whose footprints meet
// within one time slice are tested precisely (oriented-box overlap at sampled future times →
// time to collision). Cost grows with the number of nearby pairs, not with n². Pairs whose TTC
// falls below a threshold, or whose boxes touch, form episodes that close after a grace period
// clear.
// World frame, SI units, headings in radians counter-clockwise from +x.
#include <cstddef>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "fraccol/risk/agent.h"
#include "fraccol/risk/geometry.h"
#include "fraccol/risk/pair_filter.h"
#include "fraccol/risk/road_path.h"

namespace fraccol::risk {

/// One agent at one step.
struct AgentSnapshot {
  int handle = 0;  ///< dense small integer ≥ 0, stable per agent (TrajectoryStore assigns it)
  AgentType type = AgentType::kPassenger;
  OrientedBox box;      ///< footprint now; `box.center` is the box centre
  double speed = 0;     ///< [m/s], signed along `box.heading`
  double yaw_rate = 0;  ///< [rad/s], counter-clockwise positive
  /// direction(box.heading) when the caller has it (TrajectoryStore hands on the simulator
  /// side's), so that the detector needs no sine and cosine of its own; zero: it computes it.
  Vec2 u = Vec2::Zero();
};

struct DetectorConfig {
  /// Prediction horizon [s], constant speed and yaw rate. Predictions stop at the first sample
  /// past `ttc_threshold`: a later first overlap could not make a step hot.
  double horizon = 4.0;
  double sample = 0.1;   ///< prediction sample step [s]; the horizon holds ⌊horizon/sample⌋ steps
  /// An episode opens, or stays hot, at a step whose TTC is below this or whose boxes overlap
  /// [s]. 3 s is the default TTC threshold of SUMO's SSM device.
  double ttc_threshold = 3.0;
  /// An episode closes at the first step at least this long after its last hot step [s].
  double grace = 1.0;
  /// Broad-phase grid cell size [m]; 0 picks the mean extent of the swept footprints, and
  /// picks it again when that mean drifts by more than a factor 2 (the pairs found do not
  /// depend on it).
  double cell = 0.0;
};

/// A pair's stretch of hot steps, from the first to the last step before it cleared.
struct Episode {
  int a = 0;             ///< handle, a < b
  int b = 0;             ///< handle
  double t_first = 0;    ///< first hot step [s]
  double t_last = 0;     ///< last hot step [s]
  double min_ttc = 0;    ///< least TTC over the hot steps [s]; 0 at contact
  double t_min_ttc = 0;  ///< first step at which `min_ttc` was reached [s]
  bool contact = false;  ///< the boxes overlapped at some step
  double t_contact = 0;  ///< first step with overlapping boxes [s]; meaningful if `contact`
};

/// A pair's TTC at a step is the first time within the horizon at which the predicted boxes
/// overlap: the boxes are tested at the times k·sample (boxes_overlap) and the first overlap is
/// bisected until it is bracketed this tightly [s]; the upper end of the bracket is the TTC.
inline constexpr double kTtcResolution = 1e-3;

/// Predicted box of `agent` `t` seconds ahead at constant speed and yaw rate (exact circular
/// arc: the centre moves along the chord speed·t·sinc(yaw_rate·t/2) at the mid heading).
OrientedBox predicted_box(const AgentSnapshot& agent, double t);

class ConflictDetector {
 public:
  /// Throws std::invalid_argument naming the field when a setting is out of range.
  explicit ConflictDetector(DetectorConfig config);
  ~ConflictDetector();
  ConflictDetector(ConflictDetector&&) noexcept;
  ConflictDetector& operator=(ConflictDetector&&) noexcept;

  /// Runs one step at simulation time `t` (increasing from call to call) over all agents
  /// present (distinct handles). Returns the episodes that closed at this step, ordered by
  /// (t_first, a, b): those clear for `grace`, and those of agents absent from `agents`.
  /// With a `filter`, only pairs it says may meet are tested; with `paths`, each agent is
  /// predicted as its PathPrediction says (along its road, straight, or at its yaw rate; an
  /// agent moving backwards always at its yaw rate). Both are read during the call only.
  std::vector<Episode> step(double t, std::span<const AgentSnapshot> agents,
                            const PairFilter* filter = nullptr, const PathSource* paths = nullptr);
  /// Closes all open episodes (end of run), same order.
  std::vector<Episode> flush();

  std::size_t open_episodes() const;
  /// Handle pairs (a < b) of the open episodes, sorted.
  std::vector<std::pair<int, int>> open_pairs() const;
  /// The open episodes as they stand (min_ttc so far, t_last the last hot step), ordered by
  /// (t_first, a, b).
  std::vector<Episode> open_episode_list() const;
  /// Candidate pairs the broad phase handed to the narrow phase at the last step.
  std::size_t last_narrow_pairs() const;
  /// Of the broad phase's pairs whose swept footprints meet, those the filter ruled out at
  /// the last step.
  std::size_t last_filtered_pairs() const;
  const DetectorConfig& config() const;
  /// How far ahead agents are predicted [s]: the last sample time, at most the horizon.
  double prediction_span() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fraccol::risk
