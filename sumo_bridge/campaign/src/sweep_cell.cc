// cell_scenario: the complete scenario of one sweep run. A scenario network starts from its
// scenario; any other from the network, the generated demand and the ADS's route. Then the
// run's coordinates are applied: name, release (the ADS's policy, parameters, vType), seed,
// end, demand, and the mix's actors placed along the ADS's route.
#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <stdexcept>

#include "fraccol/campaign/sweep_axes.h"
#include "fraccol/campaign/sweep_inputs.h"
#include "fraccol/scenario/scenario_fields.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;

/// A SUMO departLane or departPos that is a plain number, else nullopt ("best", "base", …).
template <class T>
std::optional<T> plain_number(const std::string& text) {
  T value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

const EdgeShape& shape_of(const NetworkShape& shape, const std::string& edge, const fs::path& net) {
  const auto it = shape.edges.find(edge);
  if (it == shape.edges.end()) {
    throw std::runtime_error("edge '" + edge + "' of the ADS's route is not in " + net.string());
  }
  return it->second;
}

void check_lane(const NetworkShape& shape, const std::string& edge, const std::string& lane,
                const std::string& who, const fs::path& net) {
  const std::optional<int> index = plain_number<int>(lane);
  const int lanes = shape_of(shape, edge, net).lanes;
  if (index && *index >= lanes) {
    throw std::runtime_error(who + " departs in lane " + lane + " of edge '" + edge + "', which has " +
                             std::to_string(lanes) + " lane(s), in " + net.string());
  }
}

/// How many further edges of `route` (from edge `i`, lane `lane`) a vehicle drives without
/// changing lanes, following the network's connections.
std::size_t reach(const NetworkShape& shape, const std::vector<std::string>& route, std::size_t i,
                  int lane, std::map<std::pair<std::size_t, int>, std::size_t>& memo) {
  if (i + 1 == route.size()) return 0;
  if (const auto it = memo.find({i, lane}); it != memo.end()) return it->second;
  std::size_t best = 0;
  if (const auto it = shape.connections.find({route[i], lane, route[i + 1]});
      it != shape.connections.end()) {
    for (int next : it->second) best = std::max(best, 1 + reach(shape, route, i + 1, next, memo));
  }
  return memo[{i, lane}] = best;
}

/// The departure lane on route[start] for a vehicle that must stay in it: the lane that
/// drives furthest along the route without a lane change (as SUMO's departLane "best"), the
/// rightmost of equals — SUMO breaks those ties by occupancy, which puts a lead and the ADS
/// behind it in two lanes. SUMO's "first" (the rightmost lane a car may use) on the route's
/// last edge, or where no lane leads on.
std::string staying_lane(const NetworkShape& shape, const std::vector<std::string>& route,
                         std::size_t start, const fs::path& net) {
  std::map<std::pair<std::size_t, int>, std::size_t> memo;
  std::optional<int> lane;
  std::size_t best = 0;
  for (int l = 0; l < shape_of(shape, route[start], net).lanes; ++l) {
    const std::size_t r = reach(shape, route, start, l, memo);
    if (r > best) {
      best = r;
      lane = l;
    }
  }
  return lane ? std::to_string(*lane) : "first";
}

/// Where a point `distance` m along `route` from the start of its first edge lies: the index
/// of its edge and the position on it. The lengths of the junctions between edges are not
/// counted (the point is then a few metres further on).
std::pair<std::size_t, double> along(const std::vector<std::string>& route, double distance,
                                     const NetworkShape& shape, const fs::path& net) {
  for (std::size_t i = 0;; ++i) {
    const double length = shape_of(shape, route[i], net).length;
    if (distance <= length) return {i, distance};
    if (i + 1 == route.size()) {
      throw std::runtime_error("the ADS's route (" + std::to_string(route.size()) +
                               " edges) is too short to place an actor that far ahead, in " +
                               net.string());
    }
    distance -= length;
  }
}

/// The mix's actors, placed relative to the ADS (whose departure lane they may set).
std::vector<ScriptedInitiator> place_actors(const MixDef& mix, AdsConfig& ads, const fs::path& net) {
  std::vector<ScriptedInitiator> out;
  if (mix.actors.empty()) return out;
  const NetworkShape shape = network_shape(net);
  // The ADS departs in a cut_in's ads_lane, in its own lane index (a scenario's), or in the
  // lane that keeps it on its route longest, so that a lead can share it.
  if (!plain_number<int>(ads.depart_lane)) ads.depart_lane = staying_lane(shape, ads.route, 0, net);
  for (const ActorTemplate& a : mix.actors) {
    if (a.kind == ActorTemplate::Kind::kCutIn) ads.depart_lane = std::to_string(a.ads_lane);
  }
  check_lane(shape, ads.route.front(), ads.depart_lane, "the ADS", net);
  const double ads_pos = plain_number<double>(ads.depart_pos).value_or(0.0);
  for (std::size_t i = 0; i < mix.actors.size(); ++i) {
    const ActorTemplate& a = mix.actors[i];
    const bool lead = a.kind == ActorTemplate::Kind::kLeadBrake;
    ScriptedInitiator s;
    s.id = (lead ? "lead_brake_" : "cut_in_") + std::to_string(i);
    s.vtype = a.vtype;
    const auto [start, pos] = along(ads.route, ads_pos + a.gap, shape, net);
    s.route.assign(ads.route.begin() + static_cast<std::ptrdiff_t>(start), ads.route.end());
    s.depart = ads.depart;
    s.depart_pos = exact_number_text(pos);
    s.trigger.ads_within = a.ads_within;
    if (lead) {
      s.depart_lane = start == 0 ? ads.depart_lane : staying_lane(shape, ads.route, start, net);
      s.depart_speed = "max";
      s.action.brake = a.decel;
    } else {
      s.depart_lane = std::to_string(a.from_lane);
      s.depart_speed = exact_number_text(a.speed);
      s.action.lane_change = a.ads_lane - a.from_lane;
      s.action.lane_change_duration = kCutInDuration;
    }
    check_lane(shape, s.route.front(), s.depart_lane, "actor '" + s.id + "'", net);
    out.push_back(std::move(s));
  }
  return out;
}

bool has_cut_in(const MixDef& mix) {
  return std::any_of(mix.actors.begin(), mix.actors.end(),
                     [](const ActorTemplate& a) { return a.kind == ActorTemplate::Kind::kCutIn; });
}

}  // namespace

Scenario cell_scenario(const SweepPlan& plan, const SweepRun& run, const CellInputs& inputs) {
  const SweepAxes& axes = *plan.axes;
  const NetworkDef& network = named(axes.networks, run.network);
  const MixDef& mix = named(axes.mixes, run.mix);
  const ReleaseDef& release = named(axes.releases, run.release);

  Scenario s;
  if (network.scenario) {
    s = *network.scenario;
    s.file.clear();
  } else {
    s.net = inputs.net;
    s.additional = {axes.vtypes};
    s.ads.vtype = "ads_car";
    s.ads.route = inputs.ads_route;
    s.ads.depart = axes.ads_depart;
    s.ads.depart_pos = "0";
    s.ads.depart_speed = "max";
  }
  s.name = run.scenario;
  s.release = run.release;
  s.seed = run.seed;
  s.end = plan.end;
  if (axes.step_length) s.step_length = *axes.step_length;
  if (inputs.routes) s.routes = {*inputs.routes};
  s.ads.policy = release.policy;
  s.ads.params = release.params;
  s.ads.external = release.external;
  if (release.vtype) s.ads.vtype = *release.vtype;
  if (!mix.own) {
    s.initiators = place_actors(mix, s.ads, inputs.net);
    if (!mix.actors.empty() &&
        std::find(s.additional.begin(), s.additional.end(), axes.vtypes) == s.additional.end()) {
      s.additional.push_back(axes.vtypes);
    }
  }
  // A cut-in is a lane change over time, not a jump (as in scenarios/cut_in.yaml).
  if (has_cut_in(mix) && std::find(s.sumo_args.begin(), s.sumo_args.end(),
                                    "--lanechange.duration") == s.sumo_args.end()) {
    s.sumo_args.insert(s.sumo_args.end(),
                       {"--lanechange.duration", exact_number_text(kCutInDuration)});
  }
  s.sumo_args.insert(s.sumo_args.end(), axes.sumo_args.begin(), axes.sumo_args.end());
  return s;
}

}  // namespace fraccol::sumo_bridge
