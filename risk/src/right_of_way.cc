#include "fraccol/risk/right_of_way.h"

namespace fraccol::risk {

std::optional<int> priority_rank(std::string_view link_state) {
  if (link_state.size() != 1) return std::nullopt;
  switch (link_state[0]) {
    case 'G': case 'M': case 'O': return 2;
    case 'g': case 'm': case 'y': case 'o': case '=': return 1;
    case 'r': case 's': case 'u': case 'w': return 0;
    default: return std::nullopt;
  }
}

std::optional<int> right_of_way_violator(const SceneContext& context) {
  if (!context[0] || !context[1]) return std::nullopt;
  const auto r0 = priority_rank(context[0]->link_state);
  const auto r1 = priority_rank(context[1]->link_state);
  if (!r0 || !r1 || *r0 == *r1) return std::nullopt;
  return *r0 < *r1 ? 0 : 1;
}

bool is_link_direction(std::string_view dir) {
  return dir == "s" || dir == "t" || dir == "l" || dir == "r" || dir == "L" || dir == "R";
}

namespace {

// Taxonomy.md types 24 and 25, by the vehicle's link direction.
ConflictType crosswalk_type(const RoadContext& vehicle) {
  const bool straight = vehicle.link_dir == "s" || vehicle.link_dir.empty();
  return straight ? ConflictType::kPedestrianCrosswalkStraight
                  : ConflictType::kPedestrianCrosswalkTurning;
}

}  // namespace

RightOfWay right_of_way(ConflictType type, const SceneContext& context) {
  const std::optional<int> violator = right_of_way_violator(context);
  if (!violator) return {};
  const ConflictGroup group = group_of(type);
  const bool at_crossing = context[0]->at_crossing || context[1]->at_crossing;
  if (group == ConflictGroup::kCrossing) return {violator, std::nullopt};
  if (group != ConflictGroup::kVru || !at_crossing) return {};
  // A person who steps out against the crossing's signal keeps the type analysed (a
  // dart-out); a vehicle that does not yield to one on it makes it a crosswalk conflict.
  const RoadContext& v = *context[static_cast<std::size_t>(*violator)];
  if (v.at_crossing) return {violator, std::nullopt};
  return {violator, crosswalk_type(v)};
}

ConflictType with_signal_violation(ConflictType type, int initiator, const SceneContext& context) {
  const auto& c = context[static_cast<std::size_t>(initiator)];
  if (!right_of_way_violator(context) || !c || c->link_state != "r") return type;
  return group_of(type) == ConflictGroup::kCrossing ? ConflictType::kSignalViolation : type;
}

}  // namespace fraccol::risk
