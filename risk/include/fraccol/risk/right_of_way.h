#pragma once
// Right of way from the road context of both agents (taxonomy.md (a), initiator rule 1): the
// agent whose link must yield or stop while the other's has priority initiates a crossing
// conflict, a vehicle entering a crossing against a pedestrian's priority initiates a
// crosswalk conflict, and an initiator on red makes it a signal violation. The context is
// optional: SUMO gives it online (sumo_bridge), META.csv's optional context columns offline.
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "fraccol/risk/conflict.h"

namespace fraccol::risk {

/// What the road says about one agent at the conflict's onset.
struct RoadContext {
  std::string link_dir;      ///< its next link's direction: s, t, l, r, L, R ("" unknown)
  std::string link_state;    ///< its next link's state: G g y r o O M m = s u w ("" unknown);
                             ///< for a person at a crossing, the crossing's
  bool at_crossing = false;  ///< a person on a crossing, or on a walking area stepping onto one
  bool operator==(const RoadContext&) const = default;
};

/// The two agents' contexts, in the order the analysis takes the agents; either may be unknown.
using SceneContext = std::array<std::optional<RoadContext>, 2>;

/// Right-of-way rank of a link state (SUMO_Road_Networks, "link state"): 2 priority (G, M, O),
/// 1 must yield (g, m, y, o, =), 0 must stop (r, s, u, w); nullopt for anything else.
std::optional<int> priority_rank(std::string_view link_state);

/// The agent (0 or 1) whose link ranks below the other's; nullopt when either is unknown or
/// both rank the same.
std::optional<int> right_of_way_violator(const SceneContext& context);

/// A link direction is one of SUMO's: s, t, l, r, L, R.
bool is_link_direction(std::string_view dir);

/// What the right of way fixes of a conflict first classified as `type`.
struct RightOfWay {
  std::optional<int> initiator;        ///< the violator, where the rule decides the roles
  std::optional<ConflictType> type;    ///< a crosswalk type, where the violator is a vehicle
                                       ///< entering a crossing a person is on
};
/// The rule decides crossing conflicts and, with a person at a crossing, VRU conflicts; in a
/// rear end the lead at a red light is still the lead.
RightOfWay right_of_way(ConflictType type, const SceneContext& context);

/// `type` as the police would code it once the initiator is known: a crossing conflict whose
/// initiator had red is a signal violation.
ConflictType with_signal_violation(ConflictType type, int initiator, const SceneContext& context);

}  // namespace fraccol::risk
