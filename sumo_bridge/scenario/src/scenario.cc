#include "fraccol/scenario/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string_view>
#include <unordered_set>

#include "fraccol/risk/error.h"
#include "fraccol/risk/message_text.h"
#include "fraccol/risk/nearest_names.h"
#include "fraccol/risk/yaml_reader.h"
#include "fraccol/scenario/external_ads_reader.h"
#include "fraccol/scenario/sumo_config.h"
#include "fraccol/scenario/xml_scan.h"
#include "fraccol/risk/input_file.h"
#include "fraccol/scenario/scenario_fields.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;
using risk::InputError;

constexpr std::string_view kDefaultName = "scenarios/default.yaml (embedded)";

// ---- SUMO files -----------------------------------------------------------------------------

/// The edge ids of a network, for checking the edges a scenario names.
struct Network {
  fs::path file;
  std::vector<std::string> edge_ids;  ///< in the network's order, for "nearest edges"
  std::unordered_set<std::string> edges;
  std::unordered_set<std::string> vtypes;  ///< defined by the route and additional files, or built in
};

/// The vTypes a scenario's agents may name: SUMO's built-in ones and every vType or
/// vTypeDistribution the route and additional files define.
std::unordered_set<std::string> known_vtypes(const std::vector<fs::path>& files) {
  static constexpr std::array<std::string_view, 2> kTypes = {"vType", "vTypeDistribution"};
  std::unordered_set<std::string> ids = {"DEFAULT_VEHTYPE", "DEFAULT_PEDTYPE", "DEFAULT_BIKETYPE",
                                         "DEFAULT_TAXITYPE", "DEFAULT_RAILTYPE",
                                         "DEFAULT_CONTAINERTYPE"};
  for (const fs::path& file : files) {
    for (const XmlElement& e : xml_elements(risk::read_text(file, "SUMO file"), kTypes, file.string())) {
      if (const std::string* id = e.attribute("id")) ids.insert(*id);
    }
  }
  return ids;
}

/// A departure attribute as SUMO would accept it (sumo.dlr.de "Definition of Vehicles":
/// departLane, departPos, departSpeed): one of `keywords`, or a plain decimal number — not
/// `1_000`, `.inf`, a denormal — that is whole and ≥ 0 for a lane, ≥ 0 for a speed.
std::string departure_value(const Reader& reader, const Field& field,
                            std::span<const std::string_view> keywords, bool whole,
                            bool signed_ok) {
  std::string text = reader.text(field);
  if (std::find(keywords.begin(), keywords.end(), text) != keywords.end()) return text;
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  const bool number = !text.empty() && error == std::errc{} && end == text.data() + text.size() &&
                      std::isfinite(value) && (value == 0 || std::isnormal(value));
  if (!number || (whole && value != std::floor(value)) || (!signed_ok && value < 0)) {
    reader.fail(field, "expected " +
                           std::string(whole ? "a lane index (0, 1, …)"
                                             : signed_ok ? "a distance [m]" : "a speed [m/s] ≥ 0") +
                           " or one of " + risk::join_names(keywords) + ", got '" + text + "'" +
                           risk::did_you_mean(text, keywords));
  }
  return text;
}

std::string edge(const Reader& reader, const Field& field, const Network& net) {
  std::string id = reader.text(field);
  if (!net.edges.contains(id)) {
    reader.fail(field, "edge '" + id + "' is not in the network " + net.file.string() +
                           nearest_edges(id, net.edge_ids));
  }
  return id;
}

std::vector<std::string> route(const Reader& reader, const Field& field, const Network& net) {
  const std::vector<Field> elements = reader.elements(field);
  if (elements.empty()) reader.fail(field, "a route needs at least one edge");
  std::vector<std::string> edges;
  for (const Field& element : elements) edges.push_back(edge(reader, element, net));
  return edges;
}

// ---- scenario sections ----------------------------------------------------------------------

/// The keys the ADS and an initiator share: identity and insertion.
/// Every value is checked as SUMO would check it, before SUMO starts (exit 2 with the line).
template <class Agent>
void read_departure(const Reader& reader, const Entries& entries, const Network& net, double end,
                    Agent& agent) {
  static constexpr std::array<std::string_view, 5> kLanes = {"random", "free", "allowed", "best",
                                                             "first"};
  static constexpr std::array<std::string_view, 6> kPositions = {"random", "free", "random_free",
                                                                 "base", "last", "stop"};
  static constexpr std::array<std::string_view, 6> kSpeeds = {"random", "max", "desired",
                                                              "speedLimit", "last", "avg"};
  if (const Field* f = find(entries, "id")) agent.id = reader.text(*f);
  if (const Field* f = find(entries, "vtype")) {
    agent.vtype = reader.text(*f);
    if (!net.vtypes.contains(agent.vtype)) {
      std::vector<std::string> known(net.vtypes.begin(), net.vtypes.end());
      std::sort(known.begin(), known.end());
      reader.fail(*f, "vType '" + agent.vtype +
                          "' is defined by none of the route and additional files, nor built in "
                          "(DEFAULT_VEHTYPE, DEFAULT_PEDTYPE, DEFAULT_BIKETYPE, …)" +
                          risk::did_you_mean(agent.vtype, known));
    }
  }
  if (const Field* f = find(entries, "depart")) agent.depart = time_before_end(reader, *f, end);
  if (const Field* f = find(entries, "depart_lane")) {
    agent.depart_lane = departure_value(reader, *f, kLanes, true, false);
  }
  if (const Field* f = find(entries, "depart_pos")) {
    agent.depart_pos = departure_value(reader, *f, kPositions, false, true);
  }
  if (const Field* f = find(entries, "depart_speed")) {
    agent.depart_speed = departure_value(reader, *f, kSpeeds, false, false);
  }
}

AdsConfig read_ads(const Reader& reader, const Field& field, const Network& net, double end,
                   const fs::path& base_dir) {
  static constexpr std::array<std::string_view, 12> kKeys = {
      "id",          "vtype",      "route",        "from",   "to",     "depart",
      "depart_lane", "depart_pos", "depart_speed", "policy", "params", "external"};
  static constexpr std::array<std::string_view, 2> kRouteForms = {"route", "from"};
  const Entries entries = reader.entries(field, kKeys);
  AdsConfig ads;
  read_departure(reader, entries, net, end, ads);
  one_of(reader, field, entries, kRouteForms);
  const Field* to = find(entries, "to");
  if (const Field* f = find(entries, "route")) {
    if (to) reader.fail(*to, "'to' goes with 'from', not with 'route'");
    ads.route = route(reader, *f, net);
  } else {
    if (!to) reader.missing(field, "to", "the edge SUMO routes the ADS to from 'from'");
    ads.from = edge(reader, *find(entries, "from"), net);
    ads.to = edge(reader, *to, net);
  }
  read_policy(reader, field, entries, ads.policy, ads.params);
  ads.external = read_external_ads(reader, entries, ads.policy, base_dir);
  return ads;
}

Trigger read_trigger(const Reader& reader, const Field& field, double end) {
  static constexpr std::array<std::string_view, 2> kKeys = {"time", "ads_within"};
  const Entries entries = reader.entries(field, kKeys);
  one_of(reader, field, entries, kKeys);
  Trigger trigger;
  if (const Field* f = find(entries, "time")) trigger.time = time_before_end(reader, *f, end);
  if (const Field* f = find(entries, "ads_within")) {
    trigger.ads_within = reader.number(*f, Sign::kPositive);
  }
  return trigger;
}

Action read_action(const Reader& reader, const Field& field, bool person) {
  static constexpr std::array<std::string_view, 4> kKeys = {"brake", "lane_change", "speed",
                                                            "duration"};
  static constexpr std::array<std::string_view, 3> kActions = {"brake", "lane_change", "speed"};
  const Entries entries = reader.entries(field, kKeys);
  one_of(reader, field, entries, kActions);
  Action action;
  if (const Field* f = find(entries, "brake")) {
    if (person) reader.fail(*f, "a person can only be given a speed");
    action.brake = reader.number(*f, Sign::kPositive);
  }
  if (const Field* f = find(entries, "lane_change")) {
    if (person) reader.fail(*f, "a person can only be given a speed");
    const double lanes = reader.number(*f);
    if (lanes == 0 || lanes != std::round(lanes) || std::abs(lanes) > 100) {
      reader.fail(
          *f, "must be a whole, non-zero number of lanes (+1 left, -1 right), got " + risk::number_text(lanes));
    }
    action.lane_change = static_cast<int>(lanes);
  }
  if (const Field* f = find(entries, "speed")) action.speed = reader.number(*f, Sign::kNonNegative);
  if (const Field* f = find(entries, "duration")) {
    if (!action.lane_change) reader.fail(*f, "'duration' goes with 'lane_change' only");
    action.lane_change_duration = reader.number(*f, Sign::kPositive);
  }
  return action;
}

ScriptedInitiator read_initiator(const Reader& reader, const Field& field, const Network& net,
                                 double end) {
  static constexpr std::array<std::string_view, 11> kKeys = {
      "id",         "vtype",        "person",       "route",   "depart", "depart_lane",
      "depart_pos", "depart_speed", "ignore_rules", "trigger", "action"};
  const Entries entries = reader.entries(field, kKeys);
  ScriptedInitiator s;
  s.line = field.line;
  reader.required(field, entries, "id", "every initiator needs an id");
  if (const Field* f = find(entries, "person")) s.person = reader.boolean(*f);
  if (s.person) s.vtype = "DEFAULT_PEDTYPE";
  read_departure(reader, entries, net, end, s);
  if (const Field* f = find(entries, "depart_pos");
      f && s.person && s.depart_pos != "base" && !risk::is_number(f->node)) {
    reader.fail(*f, "a person departs at a distance along its first edge [m] or at 'base', got '" +
                        s.depart_pos + "'");
  }
  s.route = route(reader, reader.required(field, entries, "route", "the edges it drives or walks"),
                  net);
  if (const Field* f = find(entries, "ignore_rules")) {
    // SUMO's person API has no right-of-way switch: a person's regard for signals and
    // priority is its vType's junction model.
    if (s.person) {
      reader.fail(*f, "a person keeps to the rules of its vtype: give it a vType with "
                      "jmIgnoreFoeProb and jmDriveAfterRedTime (scenarios/vtypes.add.xml, "
                      "reckless_ped) instead");
    }
    s.ignore_rules = reader.boolean(*f);
  }
  const Field* trigger = find(entries, "trigger");
  const Field* action = find(entries, "action");
  // A vehicle's trigger starts its action; a person walks from its depart time, and a trigger
  // can only start its action (a speed), so a person without one has no use for it.
  if (s.person && trigger && !action) {
    reader.fail(*trigger, "a person's trigger starts its action and it has none: give "
                          "action {speed: v} or drop the trigger (it walks from 'depart')");
  }
  if (!trigger && (!s.person || action)) {
    reader.missing(field, "trigger", "{time: t} or {ads_within: d}");
  }
  if (trigger) s.trigger = read_trigger(reader, *trigger, end);
  if (action) {
    s.action = read_action(reader, *action, s.person);
  } else if (!s.person) {
    reader.missing(field, "action", "{brake: a}, {lane_change: n, duration: d} or {speed: v}");
  }
  return s;
}


}  // namespace

Scenario parse_scenario(const std::string& yaml, const std::string& name,
                        const fs::path& base_dir) {
  static constexpr std::array<std::string_view, 12> kKeys = {
      "name", "release", "network", "sumocfg",   "routes",    "additional",
      "step_length", "end", "seed", "ads", "sumo_args", "initiators"};
  static constexpr std::array<std::string_view, 2> kNetworkForms = {"network", "sumocfg"};
  const Reader reader(name);
  const Field root{risk::load_yaml_document(yaml, name, "scenario"), "", 0};
  const Entries top = reader.entries(root, kKeys);
  one_of(reader, root, top, kNetworkForms);

  Scenario s;
  s.name = fs::path(name).stem().string();
  if (const Field* f = find(top, "name")) s.name = reader.text(*f);
  if (const Field* f = find(top, "release")) s.release = reader.text(*f);
  // A value the scenario sets wins over its SUMO configuration's (read with its own reader).
  std::optional<SumoConfig> config;
  using Source = std::pair<const Reader*, const Field*>;
  const auto source = [&](std::string_view key, std::string_view option) -> Source {
    if (const Field* f = find(top, key)) return {&reader, f};
    if (const Field* f = config ? find(config->options, option) : nullptr) {
      return {&config->reader, f};
    }
    return {nullptr, nullptr};
  };

  if (const Field* f = find(top, "network")) {
    s.net = reader.existing_file(*f, base_dir);
    if (const Field* routes = find(top, "routes")) {
      for (const Field& element : reader.elements(*routes)) {
        s.routes.push_back(reader.existing_file(element, base_dir));
      }
    }
  } else {
    if (const Field* routes = find(top, "routes")) {
      reader.fail(*routes,
                  "with 'sumocfg' the background demand is the configuration's "
                  "route-files");
    }
    s.sumocfg = reader.existing_file(*find(top, "sumocfg"), base_dir);
    config = read_sumo_config(*s.sumocfg);
    s.net = config->net;
    s.routes = config->routes;
    s.additional = config->additional;
  }
  if (const Field* f = find(top, "additional")) {
    for (const Field& element : reader.elements(*f)) {
      s.additional.push_back(reader.existing_file(element, base_dir));
    }
  }
  if (auto [r, f] = source("step_length", "step-length"); f) s.step_length = step_length(*r, *f);
  if (auto [r, f] = source("end", "end"); f) s.end = r->number(*f, Sign::kPositive);
  if (auto [r, f] = source("seed", "seed"); f) s.seed = r->whole(*f);
  if (const Field* f = find(top, "sumo_args")) s.sumo_args = reader.texts(*f);

  const std::vector<std::string> edges = network_edges(s.net);
  std::vector<fs::path> vtype_files = s.routes;
  vtype_files.insert(vtype_files.end(), s.additional.begin(), s.additional.end());
  const Network net{s.net, edges, {edges.begin(), edges.end()}, known_vtypes(vtype_files)};
  s.ads = read_ads(reader, reader.required(root, top, "ads", "the vehicle under test"), net, s.end,
                   base_dir);

  std::unordered_set<std::string> ids{s.ads.id};
  if (const Field* f = find(top, "initiators")) {
    for (const Field& element : reader.elements(*f)) {
      s.initiators.push_back(read_initiator(reader, element, net, s.end));
      if (!ids.insert(s.initiators.back().id).second) {
        reader.fail({{}, element.path + ".id", element.line},
                    "id '" + s.initiators.back().id +
                        "' is already used by the ADS or an "
                        "earlier initiator");
      }
    }
  }
  return s;
}

Scenario load_scenario(const fs::path& file) {
  Scenario s = parse_scenario(risk::read_text(file, "scenario file"), file.string(), file.parent_path());
  s.file = file;
  return s;
}

Scenario default_scenario(const fs::path& source_dir) {
  return parse_scenario(default_scenario_yaml(), std::string(kDefaultName),
                        source_dir / "scenarios");
}

std::string nearest_edges(std::string_view id, const std::vector<std::string>& edges) {
  std::vector<std::string> candidates;
  const bool internal = id.starts_with(':');
  for (const std::string& e : edges) {
    if (internal || !e.starts_with(':')) candidates.push_back(e);
  }
  return risk::nearest_list(id, candidates, "edges");
}

std::vector<std::string> network_edges(const fs::path& net) {
  static constexpr std::array<std::string_view, 1> kEdge = {"edge"};
  const std::string file = net.string();
  const std::string text = risk::read_text(net, "network file");
  if (text.starts_with("\x1f\x8b")) {
    throw InputError(file, 0, "", "the network is gzip-compressed; give the uncompressed .net.xml");
  }
  std::vector<std::string> ids;
  for (const XmlElement& element : xml_elements(text, kEdge, file)) {
    const std::string* id = element.attribute("id");
    if (!id) throw InputError(file, element.line, "id", "an <edge> without an id");
    const std::string* function = element.attribute("function");
    if (!function || *function != "internal") ids.push_back(*id);
  }
  if (ids.empty()) throw InputError(file, 0, "", "the network has no edges (is it a .net.xml?)");
  return ids;
}

}  // namespace fraccol::sumo_bridge
