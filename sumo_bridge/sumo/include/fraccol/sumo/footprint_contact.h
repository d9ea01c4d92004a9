#pragma once
// Logged contact as SUMO's own geometry shows it (issue 11): SUMO checks collisions at
// junctions with each vehicle's footprint along the chord from its back position to its front
// (and, against another vehicle, with cut corners for passenger shapes:
// MSVehicle::getBoundingPoly, sumo_boundary.h), and only at its steps. fraccol's logged trajectories keep the full-length box behind the
// front along SUMO's angle, which contains SUMO's footprint and on a curved junction lane
// reaches farther back; their contact is also searched between the steps. So a pair of
// vehicles whose logged boxes touch while one of them is on a junction lane has a logged
// collision only if, at one of SUMO's steps of the episode, their footprints overlap —
// SUMO's footprint for a vehicle on or partly on a junction lane, the logged box otherwise.
#include <optional>
#include <span>
#include <vector>

#include "fraccol/risk/geometry.h"
#include "fraccol/sumo/sumo_agents.h"

namespace fraccol::sumo_bridge {

/// Whether two convex polygons (corners in order, either orientation) overlap by more than
/// risk::kTouchTolerance (separating-axis test over both polygons' edge normals): polygons
/// that only touch do not.
bool convex_polygons_overlap(std::span<const risk::Vec2> a, std::span<const risk::Vec2> b);

/// An agent's footprint at one step: for a vehicle whose back position is given, SUMO's
/// (sumo_footprint: its front, that back position, its width, corners cut when
/// `cut_corners`); otherwise its logged box.
std::vector<risk::Vec2> agent_footprint(const SumoAgent& a, const std::optional<risk::Vec2>& back,
                                        bool cut_corners);

/// What the steps of one episode of a pair show, one note per step.
class EpisodeFootprints {
 public:
  /// One step: whether either vehicle is on a junction lane, whether the footprints overlap.
  void note(bool junction, bool overlap) {
    junction_ = junction_ || junction;
    shown_ = shown_ || overlap;
  }
  /// Whether a logged collision of the pair stands: at a junction only if a step showed it.
  bool logged_contact_stands() const { return !junction_ || shown_; }
  bool junction() const { return junction_; }
  bool shown() const { return shown_; }

 private:
  bool junction_ = false;
  bool shown_ = false;
};

}  // namespace fraccol::sumo_bridge
