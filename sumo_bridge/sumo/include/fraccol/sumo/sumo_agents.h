#pragma once
// Reads every vehicle and person in the simulation each step with plain libsumo getters
// (measured here: cheaper in-process than subscriptions) and converts them at the SUMO
// boundary. Per-agent constants (class, length, width) are read once and cached.
#include <string>
#include <unordered_map>
#include <vector>

#include "fraccol/risk/agent.h"
#include "fraccol/risk/geometry.h"
#include "fraccol/risk/trajectory.h"

namespace fraccol::sumo_bridge {

struct SumoAgent {
  std::string id;
  risk::AgentType type = risk::AgentType::kPassenger;
  double length = 0;
  double width = 0;
  bool person = false;
  risk::AgentState state;  ///< box centre, heading CCW from +x
  risk::Vec2 u = risk::Vec2::UnitX();  ///< risk::direction(state.heading), computed once
};

class AgentReader {
 public:
  /// All agents present at time t: vehicles in SUMO's order, then persons.
  const std::vector<SumoAgent>& read(double t);

 private:
  struct Known {
    risk::AgentType type;
    double length, width;
    double t;  ///< last time seen
  };
  void read_one(const std::string& id, bool person, double t);

  std::unordered_map<std::string, Known> known_;
  std::vector<SumoAgent> agents_;
};

/// SUMO context of one agent now (lane, next link's direction and state), for the few agents
/// in open conflicts. A person on a crossing, or on a walking area with a crossing next, is
/// `at_crossing`, and its link state is that crossing's (its pedestrian signal, or M / m).
/// A vehicle inside a junction (on an internal lane) has its connection's direction and no
/// link state.
struct LinkContext {
  std::string lane;
  std::string link_dir;
  std::string link_state;
  bool at_crossing = false;
};
LinkContext read_link_context(const std::string& id, bool person);

}  // namespace fraccol::sumo_bridge
