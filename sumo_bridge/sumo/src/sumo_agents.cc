#include "fraccol/sumo/sumo_agents.h"

#include <libsumo/libsumo.h>

#include "fraccol/sumo/lane_topology.h"
#include "fraccol/sumo/sumo_boundary.h"

namespace fraccol::sumo_bridge {
namespace {

// The state of the link onto a crossing, which SUMO lists from one of its junction's walking
// areas: the pedestrian signal at a signalised crossing, M at a prioritised one, m at an
// unprioritised one (vehicles keep right of way). Empty when not found.
std::string crossing_link_state(const std::string& crossing) {
  const std::string lane = crossing + "_0";
  const std::string walking_areas = crossing.substr(0, crossing.rfind('_')) + "_w";
  for (const std::string& candidate : libsumo::Lane::getIDList()) {
    if (candidate.compare(0, walking_areas.size(), walking_areas) != 0 ||
        lane_kind_of_edge(libsumo::Lane::getEdgeID(candidate)) != LaneKind::kWalkingArea) {
      continue;
    }
    for (const libsumo::TraCIConnection& link : libsumo::Lane::getLinks(candidate)) {
      if (link.approachedLane == lane) return link.state;
    }
  }
  return "";
}

}  // namespace

void AgentReader::read_one(const std::string& id, bool person, double t) {
  auto it = known_.find(id);
  if (it == known_.end()) {
    const std::string vclass = person ? std::string("pedestrian")
                                      : libsumo::Vehicle::getVehicleClass(id);
    const double length = person ? libsumo::Person::getLength(id) : libsumo::Vehicle::getLength(id);
    const double width = person ? libsumo::Person::getWidth(id) : libsumo::Vehicle::getWidth(id);
    it = known_.emplace(id, Known{agent_type_from_vclass(vclass), length, width, t}).first;
  }
  Known& k = it->second;
  const libsumo::TraCIPosition p =
      person ? libsumo::Person::getPosition(id) : libsumo::Vehicle::getPosition(id);
  const double angle = person ? libsumo::Person::getAngle(id) : libsumo::Vehicle::getAngle(id);
  const double speed = person ? libsumo::Person::getSpeed(id) : libsumo::Vehicle::getSpeed(id);
  SumoAgent a;
  a.id = id;
  a.type = k.type;
  a.length = k.length;
  a.width = k.width;
  a.person = person;
  const SumoState s = sumo_state_from_pose(t, SumoPose{p.x, p.y, angle}, speed, k.length);
  a.state = s.state;
  a.u = s.u;
  k.t = t;
  agents_.push_back(std::move(a));
}

const std::vector<SumoAgent>& AgentReader::read(double t) {
  agents_.clear();
  for (const std::string& id : libsumo::Vehicle::getIDList()) read_one(id, false, t);
  for (const std::string& id : libsumo::Person::getIDList()) read_one(id, true, t);
  // Forget agents that left, so an id reused later starts afresh.
  if (known_.size() > 2 * agents_.size() + 64) {
    for (auto it = known_.begin(); it != known_.end();) {
      it = it->second.t < t ? known_.erase(it) : std::next(it);
    }
  }
  return agents_;
}

LinkContext read_link_context(const std::string& id, bool person) {
  LinkContext c;
  if (person) {
    c.lane = libsumo::Person::getLaneID(id);
    // The crossing it is on, or the one it steps onto next from the walking area it is on.
    std::string crossing = libsumo::Person::getRoadID(id);
    if (lane_kind_of_edge(crossing) == LaneKind::kWalkingArea) {
      crossing = libsumo::Person::getNextEdge(id);
    }
    if (lane_kind_of_edge(crossing) == LaneKind::kCrossing) {
      c.at_crossing = true;
      c.link_state = crossing_link_state(crossing);
    }
    return c;
  }
  c.lane = libsumo::Vehicle::getLaneID(id);
  const int index = libsumo::Vehicle::getRouteIndex(id);
  const std::vector<std::string> route = libsumo::Vehicle::getRoute(id);
  if (!c.lane.empty() && c.lane[0] != ':' && index >= 0 &&
      static_cast<std::size_t>(index) + 1 < route.size()) {
    for (const libsumo::TraCIConnection& link : libsumo::Lane::getLinks(c.lane)) {
      const std::string& next = route[static_cast<std::size_t>(index) + 1];
      if (link.approachedLane.size() > next.size() &&
          link.approachedLane.compare(0, next.size(), next) == 0 &&
          link.approachedLane[next.size()] == '_') {
        c.link_dir = link.direction;
        c.link_state = link.state;
        break;
      }
    }
  } else if (!c.lane.empty() && c.lane[0] == ':') {
    // Inside the junction: the direction of the connection it is on (an internal lane's one
    // link keeps its connection's dir). Its state there is the internal junction's, not the
    // right of way the vehicle entered with, so it stays unknown.
    const std::vector<libsumo::TraCIConnection> links = libsumo::Lane::getLinks(c.lane);
    if (!links.empty()) c.link_dir = links.front().direction;
  }
  return c;
}

}  // namespace fraccol::sumo_bridge
