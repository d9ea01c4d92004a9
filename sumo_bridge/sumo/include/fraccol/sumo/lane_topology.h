#pragma once
// The static road topology of the loaded SUMO network, read once per network through libsumo:
// every lane's centre line, its links to the lanes after it, and which lanes are related — an
// agent on one can meet an agent on the other (issue 11):
//   - the same lane, or two lanes of one edge (side by side: lane changes, sidewalks);
//   - consecutive: a lane, the internal lanes of each of its links and the lane they lead to;
//   - foes at a junction: internal lanes (and pedestrian crossings) SUMO's junction logic
//     lists as conflicting (libsumo Lane::getInternalFoes), made symmetric;
//   - a walking area and the crossings and sidewalks it links.
// Nothing else is related. Roads that cross without a junction — a bridge over a motorway, a
// flyover, a tunnel, whatever their z coordinates — share no lane relation, so agents on them
// never conflict. Lanes of the two directions of a road are not related either: in SUMO a
// vehicle leaves its lane only by changing lanes on its edge.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "fraccol/risk/geometry.h"

namespace fraccol::sumo_bridge {

enum class LaneKind : std::uint8_t { kNormal, kInternal, kCrossing, kWalkingArea };

/// netconvert's naming: ":<junction>_c<n>" crossings, ":<junction>_w<n>" walking areas,
/// ":<junction>_<n>" other internal edges.
LaneKind lane_kind_of_edge(std::string_view edge_id);

struct LaneLink {
  int first = -1;   ///< the lane entered from this one: the link's internal lane, else its target
  int target = -1;  ///< the normal (or pedestrian) lane the link ends on
  int target_edge = -1;
};

struct TopologyLane {
  std::string id;
  int edge = -1;
  LaneKind kind = LaneKind::kNormal;
  double width = 0;                ///< [m]
  double total_length = 0;         ///< arclength.back(), kept beside width (read every step) [m]
  std::vector<risk::Vec2> shape;   ///< centre line, network coordinates [m]
  std::vector<double> arclength;   ///< cumulative along `shape`, from 0
  std::vector<int> person_reach;   ///< sorted: where a person on it may be within seconds

  double length() const { return total_length; }
};

/// One lane as libsumo reports it (the input of LaneTopology; tests build them by hand).
struct LaneRecord {
  std::string id;
  std::string edge;
  double width = 0;
  std::vector<risk::Vec2> shape;
  struct Link {
    std::string lane;      ///< approached lane
    std::string internal;  ///< via internal lane, empty when none
  };
  std::vector<Link> links;
  std::vector<std::string> internal_foes;
};

class LaneTopology {
 public:
  explicit LaneTopology(std::vector<LaneRecord> lanes);
  /// Reads every lane of the running simulation (libsumo Lane::getIDList, getEdgeID, getWidth,
  /// getShape, getLinks, getInternalFoes).
  static LaneTopology from_simulation();

  /// Index of a lane id; −1 when unknown (e.g. the empty id of an agent on no lane).
  int lane_index(std::string_view id) const;
  /// Index of an edge id; −1 when unknown.
  int edge_index(std::string_view id) const;
  const TopologyLane& lane(int index) const { return lanes_[static_cast<std::size_t>(index)]; }
  /// lane(index).length() and .kind, and the lane's links in SUMO's order, from tables packed
  /// for what reads them every step (the walk along each vehicle's route, the pair filter): a
  /// cache line holds several lanes' entries, where each TopologyLane spreads over several
  /// lines of its own.
  double length(int index) const { return packed_[static_cast<std::size_t>(index)].length; }
  LaneKind kind(int index) const { return packed_[static_cast<std::size_t>(index)].kind; }
  std::span<const LaneLink> links(int index) const {
    const Packed& p = packed_[static_cast<std::size_t>(index)];
    return {links_.data() + p.first_link, p.links};
  }
  std::size_t lane_count() const { return lanes_.size(); }
  /// Whether agents on lanes a and b can meet (symmetric; a lane is related to itself).
  bool related(int a, int b) const;
  /// Any lane of `a` related to any lane of `b`.
  bool any_related(std::span<const int> a, std::span<const int> b) const;

 private:
  struct Hash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  struct Packed {
    double length;
    std::uint32_t first_link, first_related;  // into links_, related_
    std::uint16_t links, related;
    LaneKind kind;
  };
  // Sorted lane indices, the lane itself included.
  std::span<const int> related_lanes(int index) const {
    const Packed& p = packed_[static_cast<std::size_t>(index)];
    return {related_.data() + p.first_related, p.related};
  }

  std::vector<TopologyLane> lanes_;
  std::vector<Packed> packed_;     // by lane
  std::vector<LaneLink> links_;    // every lane's links, lane after lane
  std::vector<int> related_;       // every lane's related lanes, lane after lane
  std::unordered_map<std::string, int, Hash, std::equal_to<>> lane_ids_;
  std::unordered_map<std::string, int, Hash, std::equal_to<>> edge_ids_;
};

}  // namespace fraccol::sumo_bridge
