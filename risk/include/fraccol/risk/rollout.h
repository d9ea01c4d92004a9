#pragma once
// Counterfactual rollouts of one conflict (paper §3.2–3.4): the initiator replays its
// logged trajectory (open loop), the responder slides along its logged path under a
// ResponderMotion. Every rollout runs from the PoR to PoR + horizon, whatever the logs'
// ends: past its log's end the initiator moves on at its last velocity along its last
// heading, and the responder's logged progress continues at its last speed along its path's
// straight extension (responder_motion.h, path.h). A rollout without contact in that window
// is resolved or not by resolution.h. Everything that does not depend on the rollout is precomputed once in a
// RolloutSetup; the two kernels (rollout_kernel.h) only find each rollout's first
// colliding sample, and resolve_outcome() refines the contact below the sample step and
// scores it with the crash severity model — the same code for both kernels.
#include <array>
#include <vector>

#include "fraccol/risk/conflict.h"
#include "fraccol/risk/geometry.h"
#include "fraccol/risk/path.h"
#include "fraccol/risk/responder_motion.h"
#include "fraccol/risk/severity.h"

namespace fraccol::risk {

struct RolloutOptions {
  double step = 0.02;     ///< sample step of the collision test [s]
  double horizon = 10.0;  ///< rollouts end at PoR + horizon [s] (logs are extended to it)
  double contact_time_tolerance = 1e-6;  ///< first-contact refinement [s]
};

struct RolloutSetup {
  const ConflictCase* conflict;  ///< not owned; outlives the setup
  Path path;                     ///< responder's logged centre path
  LoggedProgress logged;         ///< responder's logged progress along `path`
  std::vector<double> times;     ///< sample times, times[0] = PoR
  std::vector<double> s_logged;  ///< logged.s_at(times[k])
  std::vector<OrientedBox> initiator_boxes;  ///< initiator footprint at times[k]
  std::vector<double> initiator_speeds;      ///< initiator speed at times[k] [m/s]
  BodyProperties initiator_body;
  BodyProperties responder_body;
  double tolerance;
  std::vector<Vec2> initiator_axes;  ///< direction(initiator_boxes[k].heading)
  /// The responder's path segment at the last contact resolve_outcome refined, where the next
  /// refinement's segment search starts (the contacts of one conflict's rollouts lie close
  /// together on the path; any index gives the same segments). A hint kept across calls: it
  /// makes the setup, like its path, a one-thread object.
  mutable std::size_t contact_segment = 0;
  /// Per responder path segment j (empty until a refinement needs them): the face axes of the
  /// initiator's frame with the heading vector `initiator_axis` and the responder's frame on
  /// segment j, as the last refinement there computed them; a cache with the same proviso.
  struct SegmentAxes {
    bool known = false;
    Vec2 initiator_axis = Vec2::Zero();
    FaceAxes axes;
  };
  mutable std::vector<SegmentAxes> segment_axes;
};

/// Builds the setup; throws std::invalid_argument when por_outside_logs(conflict) objects.
RolloutSetup make_rollout_setup(const ConflictCase& conflict, const RolloutOptions& options);
/// make_rollout_setup(*prefix.conflict, options), bit for bit, for a window at least as long
/// as `prefix`'s with the same sample step: `prefix`'s path, logged progress and samples are
/// taken over, only the samples after them computed.
RolloutSetup extend_rollout_setup(const RolloutSetup& prefix, const RolloutOptions& options);

/// Responder footprint at arclength s (the one place that maps path poses to boxes).
OrientedBox responder_box(const RolloutSetup& setup, double s);
/// The same box with its heading vector, taken from the setup (no trigonometry).
FramedBox responder_frame(const RolloutSetup& setup, double s);

struct RolloutOutcome {
  bool collision = false;
  double t_contact = 0;                 ///< first contact [s], when collision
  Level level = Level::kNone;
  std::array<double, 2> delta_v{0, 0};  ///< initiator, responder CG Δv [m/s]
  double contact_speed = 0;             ///< relative contact-point speed [m/s]
  double responder_speed = 0;           ///< responder speed at contact [m/s]
  double responder_yaw_rate = 0;        ///< its path's curvature × its speed [rad/s]
  /// Outcome settled: contact, or none possible after the window (resolution.h).
  bool resolved = true;
  double injury_risk = 0;               ///< severity.h continuous risk
};

/// Outcome of a rollout whose first overlapping sample is `hit` (−1: none): refines the
/// first contact in (times[hit−1], times[hit]] (regula falsi on the box separation) and
/// applies the crash severity
/// model at that instant.
RolloutOutcome resolve_outcome(const RolloutSetup& setup, const ResponderMotion& motion, int hit,
                               const SeverityConfig& severity);

}  // namespace fraccol::risk
