#pragma once
// A two-agent conflict ready for scoring: the two logged trajectories, who initiated, the
// point of reaction, and the conflict type. Types follow the 32-type proposal in
// shared/reference/taxonomy.md; groups select the responder behaviour model.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fraccol/risk/trajectory.h"

namespace fraccol::risk {

/// Behaviour-model groups; model YAML keys `rear_end`, `cut_in`, `crossing`,
/// `opposite_direction`, `vru`.
enum class ConflictGroup { kRearEnd, kCutIn, kCrossing, kOppositeDirection, kVru };
inline constexpr std::array<ConflictGroup, 5> kAllConflictGroups = {
    ConflictGroup::kRearEnd, ConflictGroup::kCutIn, ConflictGroup::kCrossing,
    ConflictGroup::kOppositeDirection, ConflictGroup::kVru};
std::optional<ConflictGroup> parse_conflict_group(std::string_view name);
std::string_view to_string(ConflictGroup group);

/// The 32 types of taxonomy.md (a), numbered as there.
enum class ConflictType {
  kRearEndLeadStopped = 1,
  kRearEndLeadDecelerating,
  kRearEndLeadSlower,
  kRearEndLeadAcceleratingThenBraking,
  kRearEndFollowerManoeuvre,
  kRearEndFollowerClosing,
  kLaneChangeSideswipe,
  kCutIn,
  kMerge,
  kPullOut,
  kDrift,
  kSameDirectionTurn,
  kMotorcycleFiltering,
  kHeadOn,
  kOppositeOvertaking,
  kLeftTurnAcrossPathOpposite,
  kLeftTurnAcrossPathLateral,
  kLeftTurnIntoPath,
  kRightTurnIntoPath,
  kStraightCrossingPath,
  kSignalViolation,
  kUTurn,
  kBacking,
  kPedestrianCrosswalkStraight,
  kPedestrianCrosswalkTurning,
  kPedestrianMidblock,
  kPedestrianAlongRoad,
  kCyclistCrossing,
  kCyclistTurnHook,
  kCyclistSameDirection,
  kParkedObstacle,
  kOther,
};

/// snake_case names, e.g. "rear_end_lead_stopped", "cut_in", "straight_crossing_path".
std::optional<ConflictType> parse_conflict_type(std::string_view name);
std::string_view to_string(ConflictType type);
/// Every type's name, in taxonomy order (for messages and help texts).
std::vector<std::string_view> conflict_type_names();
ConflictGroup group_of(ConflictType type);

struct ConflictCase {
  std::string scene_id;
  Trajectory initiator;
  Trajectory responder;
  double por = 0;  ///< point of reaction [s], within the responder's logged time span
  ConflictType type = ConflictType::kOther;
};

/// Why the PoR needs states that were never logged (empty: it does not): a rollout starts
/// from the responder's logged state at the PoR and replays the initiator from the PoR on,
/// so the PoR must lie in the responder's logged span and the initiator must be logged at
/// it. Nothing is invented before a log's start; past a log's end the rollout extends it
/// (rollout.h).
std::string por_outside_logs(const ConflictCase& conflict);

}  // namespace fraccol::risk
