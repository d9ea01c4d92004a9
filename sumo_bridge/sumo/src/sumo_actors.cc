#include "fraccol/sumo/sumo_actors.h"

#include <algorithm>
#include <cmath>

#include <libsumo/libsumo.h>
#include <spdlog/spdlog.h>

namespace fraccol::sumo_bridge {
namespace {

std::string number(double v) { return std::to_string(v); }

const SumoAgent* find(const std::vector<SumoAgent>& agents, const std::string& id) {
  for (const SumoAgent& a : agents) {
    if (a.id == id) return &a;
  }
  return nullptr;
}

bool contains(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

// A route for a vehicle: the given edges, or SUMO's route from `from` to `to`.
std::string add_route(const std::string& vehicle, const std::vector<std::string>& edges,
                      const std::string& from, const std::string& to, const std::string& vtype) {
  const std::string route_id = "fraccol_route_" + vehicle;
  std::vector<std::string> route = edges;
  if (route.empty()) route = libsumo::Simulation::findRoute(from, to, vtype).edges;
  libsumo::Route::add(route_id, route);
  return route_id;
}

// The lateral speed [m/s] that moves `vehicle` by `lanes` lanes of its edge in `duration`
// seconds: the distance between the lane centres over the duration. SUMO's continuous lane
// change (--lanechange.duration > 0, which sumo_command turns on for a scenario's lane changes)
// moves a vehicle whose maxSpeedLat is set at that speed, one lane at a time
// (MSAbstractLaneChangeModel::computeSpeedLat); without it every lane takes the global duration.
double lane_change_speed(const std::string& vehicle, int lanes, double duration) {
  const std::string lane = libsumo::Vehicle::getLaneID(vehicle);
  const std::string edge = libsumo::Lane::getEdgeID(lane);
  const int from = libsumo::Vehicle::getLaneIndex(vehicle);
  const int count = libsumo::Edge::getLaneNumber(edge);
  const int to = std::clamp(from + lanes, 0, count - 1);
  const auto width = [&](int index) {
    return libsumo::Lane::getWidth(edge + "_" + std::to_string(index));
  };
  double distance = 0;
  for (int k = std::min(from, to); k < std::max(from, to); ++k) {
    distance += (width(k) + width(k + 1)) / 2;
  }
  // SUMO rounds the steps up (ceil(distance / (speed · step))): a hair faster keeps a whole
  // number of steps from becoming one more.
  return distance / duration * (1 + 1e-9);
}

}  // namespace

std::optional<SeenLeader> read_leader(const std::string& ego, double range) {
  const auto [leader, dist] = libsumo::Vehicle::getLeader(ego, range);
  if (leader.empty()) return std::nullopt;
  // getLeader measures from the ego's front bumper plus its minGap.
  return SeenLeader{leader, dist + libsumo::Vehicle::getMinGap(ego), libsumo::Vehicle::getSpeed(leader)};
}

AdsDriver::AdsDriver(AdsConfig config, std::unique_ptr<AdsPolicy> policy, double step_length)
    : config_(std::move(config)), policy_(std::move(policy)), step_length_(step_length) {}

void AdsDriver::insert() {
  const std::string route = add_route(config_.id, config_.route, config_.from.value_or(""),
                                      config_.to.value_or(""), config_.vtype);
  libsumo::Vehicle::add(config_.id, route, config_.vtype, number(config_.depart),
                        config_.depart_lane, config_.depart_pos, config_.depart_speed);
  if (policy_->takes_control()) {
    // Speed mode 0 works before insertion (sumo-notes.md): no safety net under the policy.
    libsumo::Vehicle::setSpeedMode(config_.id, kSpeedModeCommanded);
    libsumo::Vehicle::setLaneChangeMode(config_.id, kLaneChangeModeRouteOnly);
  }
}

void AdsDriver::after_step(double t, const std::vector<SumoAgent>& agents) {
  const SumoAgent* self = find(agents, config_.id);
  if (self && !inserted_) {
    inserted_ = true;
    insertion_delay_ = std::max(0.0, t - step_length_ - config_.depart);
    if (insertion_delay_ > step_length_) {
      spdlog::warn("ADS inserted {:.1f} s late (t = {:.1f} s)", insertion_delay_, t);
    }
  }
  if (contains(libsumo::Simulation::getStartingTeleportIDList(), config_.id)) {
    teleported_ = true;
    spdlog::warn("ADS teleported at t = {:.1f} s", t);
  }
  if (present_ && !self && removed_.empty()) {
    removed_ = contains(libsumo::Simulation::getArrivedIDList(), config_.id) ? "arrived"
                                                                               : "removed";
  }
  present_ = self != nullptr;
  if (!self) return;
  distance_m_ = libsumo::Vehicle::getDistance(config_.id);
  EgoObservation obs;
  obs.t = t;
  obs.speed = self->state.speed;
  obs.speed_limit = libsumo::Vehicle::getAllowedSpeed(config_.id);
  obs.step_length = step_length_;
  if (const std::optional<SeenLeader> leader = read_leader(config_.id)) {
    obs.leader_gap = leader->gap;
    obs.leader_speed = leader->speed;
  }
  if (const AdsControl control = policy_->step(obs); control.speed) {
    libsumo::Vehicle::setSpeed(config_.id, *control.speed);
  }
}

ScriptedActors::ScriptedActors(std::vector<ScriptedInitiator> initiators, std::string ads_id,
                               double step_length)
    : ads_id_(std::move(ads_id)), step_length_(step_length) {
  for (ScriptedInitiator& spec : initiators) actors_.push_back(Actor{std::move(spec)});
}

void ScriptedActors::insert() {
  for (const Actor& a : actors_) {
    const ScriptedInitiator& s = a.spec;
    if (s.person) {
      libsumo::Person::add(s.id, s.route.front(), std::stod(s.depart_pos == "base" ? "0" : s.depart_pos),
                           s.depart, s.vtype);
      libsumo::Person::appendWalkingStage(s.id, s.route, -1);
      continue;
    }
    const std::string route = add_route(s.id, s.route, "", "", s.vtype);
    libsumo::Vehicle::add(s.id, route, s.vtype, number(s.depart), s.depart_lane, s.depart_pos,
                          s.depart_speed);
    libsumo::Vehicle::setLaneChangeMode(s.id, kLaneChangeModeRouteOnly);
    if (s.ignore_rules) libsumo::Vehicle::setSpeedMode(s.id, kSpeedModeIgnoreRules);
  }
}

void ScriptedActors::start_action(Actor& actor) {
  const ScriptedInitiator& s = actor.spec;
  actor.triggered = true;
  if (s.person) {
    // A person walks its route from its depart time; its action changes its walking speed.
    if (s.action.speed) libsumo::Person::setSpeed(s.id, *s.action.speed);
    return;
  }
  if (s.action.brake) {
    libsumo::Vehicle::setSpeedMode(s.id, kSpeedModeCommanded);
  } else if (s.action.lane_change) {
    libsumo::Vehicle::setLaneChangeMode(s.id, 0);
    const double speed = lane_change_speed(s.id, *s.action.lane_change, s.action.lane_change_duration);
    if (speed > 0) libsumo::Vehicle::setMaxSpeedLat(s.id, speed);
    libsumo::Vehicle::changeLaneRelative(s.id, *s.action.lane_change, s.action.lane_change_duration);
  } else if (s.action.speed) {
    libsumo::Vehicle::setSpeedMode(s.id, kSpeedModeIgnoreRules);
  }
}

void ScriptedActors::continue_action(const Actor& actor, const SumoAgent& self) {
  const ScriptedInitiator& s = actor.spec;
  if (s.person) return;
  if (s.action.brake) {
    libsumo::Vehicle::setSpeed(s.id, std::max(0.0, self.state.speed - *s.action.brake * step_length_));
  } else if (s.action.speed) {
    libsumo::Vehicle::setSpeed(s.id, *s.action.speed);
  }
}

void ScriptedActors::after_step(double t, const std::vector<SumoAgent>& agents) {
  const SumoAgent* ads = find(agents, ads_id_);
  for (Actor& a : actors_) {
    const SumoAgent* self = find(agents, a.spec.id);
    a.present = self != nullptr;
    if (!self) continue;
    if (!a.triggered) {
      const Trigger& trigger = a.spec.trigger;
      const bool by_time = trigger.time && t >= *trigger.time;
      const bool by_distance =
          trigger.ads_within && ads &&
          std::hypot(ads->state.x - self->state.x, ads->state.y - self->state.y) <= *trigger.ads_within;
      if (!by_time && !by_distance) continue;
      spdlog::info("initiator {} triggered at t = {:.2f} s", a.spec.id, t);
      start_action(a);
    }
    continue_action(a, *self);
  }
}

}  // namespace fraccol::sumo_bridge
