// scenario_yaml: a Scenario as a scenario file (the format at the top of
// scenarios/default.yaml), for the scenario a sweep writes into each run directory. Every
// value is written explicitly, numbers in their shortest exact form, so that parse_scenario
// reads back the same Scenario.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "fraccol/scenario/scenario.h"
#include "fraccol/scenario/sumo_config.h"
#include "fraccol/scenario/scenario_fields.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;

void key_number(YAML::Emitter& out, const char* key, double value) {
  out << YAML::Key << key << YAML::Value << exact_number_text(value);
}

void key_texts(YAML::Emitter& out, const char* key, const std::vector<std::string>& values) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const std::string& value : values) out << value;
  out << YAML::EndSeq;
}

void key_paths(YAML::Emitter& out, const char* key, std::span<const fs::path> paths) {
  out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
  for (const fs::path& path : paths) out << path.string();
  out << YAML::EndSeq;
}

/// The keys the ADS and an initiator share.
template <class Agent>
void departure(YAML::Emitter& out, const Agent& agent) {
  out << YAML::Key << "id" << YAML::Value << agent.id;
  out << YAML::Key << "vtype" << YAML::Value << agent.vtype;
  key_number(out, "depart", agent.depart);
  out << YAML::Key << "depart_lane" << YAML::Value << agent.depart_lane;
  out << YAML::Key << "depart_pos" << YAML::Value << agent.depart_pos;
  out << YAML::Key << "depart_speed" << YAML::Value << agent.depart_speed;
}

void ads(YAML::Emitter& out, const AdsConfig& ads) {
  out << YAML::Key << "ads" << YAML::Value << YAML::BeginMap;
  departure(out, ads);
  if (ads.from) {
    out << YAML::Key << "from" << YAML::Value << *ads.from;
    out << YAML::Key << "to" << YAML::Value << ads.to.value_or("");
  } else {
    key_texts(out, "route", ads.route);
  }
  out << YAML::Key << "policy" << YAML::Value << ads.policy;
  if (!ads.params.empty()) {
    out << YAML::Key << "params" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const auto& [key, value] : ads.params) key_number(out, key.c_str(), value);
    out << YAML::EndMap;
  }
  if (const auto& x = ads.external) {
    out << YAML::Key << "external" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "listen" << YAML::Value << YAML::DoubleQuoted << x->listen;
    if (!x->command.empty()) {
      out << YAML::Key << "command" << YAML::Value << YAML::DoubleQuoted << x->command;
    }
    out << YAML::Key << "workdir" << YAML::Value << x->workdir.string();
    key_number(out, "connect_timeout", x->connect_timeout);
    key_number(out, "step_timeout", x->step_timeout);
    key_number(out, "radius", x->radius);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

void initiator(YAML::Emitter& out, const ScriptedInitiator& s) {
  out << YAML::BeginMap;
  departure(out, s);
  if (s.person) out << YAML::Key << "person" << YAML::Value << true;
  key_texts(out, "route", s.route);
  if (s.ignore_rules) out << YAML::Key << "ignore_rules" << YAML::Value << true;
  if (s.trigger.time || s.trigger.ads_within) {  // a person without an action has none
    out << YAML::Key << "trigger" << YAML::Value << YAML::Flow << YAML::BeginMap;
    if (s.trigger.time) key_number(out, "time", *s.trigger.time);
    if (s.trigger.ads_within) key_number(out, "ads_within", *s.trigger.ads_within);
    out << YAML::EndMap;
  }
  const Action& a = s.action;
  if (a.brake || a.lane_change || a.speed) {
    out << YAML::Key << "action" << YAML::Value << YAML::Flow << YAML::BeginMap;
    if (a.brake) key_number(out, "brake", *a.brake);
    if (a.lane_change) {
      out << YAML::Key << "lane_change" << YAML::Value << std::to_string(*a.lane_change);
      key_number(out, "duration", a.lane_change_duration);
    }
    if (a.speed) key_number(out, "speed", *a.speed);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

/// The additional files the scenario names itself: with a sumocfg, those after the
/// configuration's own (parse_scenario puts those first).
std::span<const fs::path> own_additional(const Scenario& s) {
  std::span<const fs::path> all(s.additional);
  if (!s.sumocfg) return all;
  const std::vector<fs::path> configured = read_sumo_config(*s.sumocfg).additional;
  if (configured.size() <= all.size() &&
      std::equal(configured.begin(), configured.end(), all.begin())) {
    return all.subspan(configured.size());
  }
  return all;
}

}  // namespace

std::string scenario_yaml(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::Comment("Written by fraccol; format: scenarios/default.yaml") << YAML::Newline;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << s.name;
  if (!s.release.empty()) out << YAML::Key << "release" << YAML::Value << s.release;
  if (s.sumocfg) {
    out << YAML::Key << "sumocfg" << YAML::Value << s.sumocfg->string();
  } else {
    out << YAML::Key << "network" << YAML::Value << s.net.string();
    if (!s.routes.empty()) key_paths(out, "routes", s.routes);
  }
  if (const auto own = own_additional(s); !own.empty()) key_paths(out, "additional", own);
  key_number(out, "step_length", s.step_length);
  key_number(out, "end", s.end);
  out << YAML::Key << "seed" << YAML::Value << std::to_string(s.seed);
  if (!s.sumo_args.empty()) key_texts(out, "sumo_args", s.sumo_args);
  ads(out, s.ads);
  if (!s.initiators.empty()) {
    out << YAML::Key << "initiators" << YAML::Value << YAML::BeginSeq;
    for (const ScriptedInitiator& i : s.initiators) initiator(out, i);
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace fraccol::sumo_bridge
