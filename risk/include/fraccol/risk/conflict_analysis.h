#pragma once
// Offline conflict analysis for scenes without labels: conflict type from geometry and
// kinematics, initiator/responder roles, and the point of reaction (PoR). Heuristics follow
// shared/reference/taxonomy.md (SSAM heading bands 30°/80°, a fourth band at 150°; rules
// for the initiator applied in order). Each result can be overridden by the meta file.
#include <optional>
#include <string>

#include "fraccol/risk/conflict.h"
#include "fraccol/risk/right_of_way.h"
#include "fraccol/risk/trajectory.h"

namespace fraccol::risk {

struct ConflictAnalysis {
  ConflictType type = ConflictType::kOther;
  int initiator = 0;  ///< index (0 or 1) of the initiator among the two trajectories
  double por = 0;     ///< [s]
  double onset = 0;   ///< conflict onset t0 [s]: first time of TTC < 3 s or overlap
};

/// What the user already fixed for a scene (from the meta file); unset fields are inferred.
struct AnalysisOverrides {
  std::optional<std::string> initiator;  ///< agent id
  std::optional<std::string> responder;  ///< agent id
  std::optional<double> por;
  std::optional<ConflictType> type;
};

/// A log with measurement noise (measurement_noise.h: its positions move sideways of its own
/// heading) smoothed until the noise left in each rate the analysis reads — lateral speed,
/// yaw rate, acceleration — is a sixth of that rate's cue; nullopt for a log without.
/// Offline scenes are read through it (score_scenes).
std::optional<Trajectory> denoised_for_analysis(const Trajectory& x);

/// Analyses two trajectories of one scene. Recognised types: rear-end (lead stopped /
/// decelerating / slower / accelerating then braking, follower manoeuvre), cut-in,
/// lane-change sideswipe, pull-out, drift, motorcycle filtering, same-direction turn, head-on,
/// straight crossing path, left turn across path (opposite and lateral direction), left and
/// right turn into path, U-turn, backing, pedestrian mid-block and along the road, cyclist
/// crossing, hook and same direction; with the road context also signal violation and the
/// crosswalk types; otherwise kOther with the ordered initiator rules. Overrides are honoured and the rest is inferred
/// consistently with them (e.g. a given initiator fixes the responder). A given PoR is kept
/// as it is (por_outside_logs() says whether it is usable); an inferred one lies in the
/// responder's log and, where the logs overlap, not before the initiator's first sample.
/// With the agents' road context (right_of_way.h) the right of way decides the initiator of
/// crossing conflicts (and of VRU conflicts at a crossing) and the type where it can; what the
/// overrides give still wins.
ConflictAnalysis analyse_conflict(const Trajectory& a, const Trajectory& b,
                                  const AnalysisOverrides& overrides = {},
                                  const SceneContext& context = {});

}  // namespace fraccol::risk
