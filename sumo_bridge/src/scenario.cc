#include "fraccol/sumo_bridge/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <unordered_set>

#include "fraccol/risk/error.h"
#include "fraccol/risk/message_text.h"
#include "fraccol/risk/yaml_document.h"
#include "fraccol/sumo_bridge/ads_policy.h"
#include "xml_scan.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;
using risk::InputError;

constexpr std::string_view kDefaultName = "scenarios/default.yaml (embedded)";


std::string read_text(const fs::path& file, const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "", "cannot open the " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A value with the key path naming it in messages (`initiators[0].trigger.time`) and the
/// 1-based line to point at (0: the whole file): a mapping entry's key, a list element, or
/// the element of a SUMO configuration an option came from.
struct Field {
  YAML::Node node;
  std::string path;
  std::size_t line = 0;
};

using Entries = std::map<std::string, Field, std::less<>>;

const Field* find(const Entries& entries, std::string_view key) {
  auto it = entries.find(key);
  return it == entries.end() ? nullptr : &it->second;
}

enum class Sign { kAny, kNonNegative, kPositive };

/// Reads the values of one file; every error names the file, the line and the key path.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const Field& at, const std::string& message) const {
    throw InputError(file_, at.line, at.path, message);
  }

  [[noreturn]] void missing(const Field& parent, std::string_view key,
                            const std::string& what) const {
    fail({{}, child_path(parent, key), parent.line}, "missing '" + std::string(key) + "': " + what);
  }

  /// A mapping's entries, each key checked against `allowed` (an empty span allows any key)
  /// and given once.
  Entries entries(const Field& map, std::span<const std::string_view> allowed) const {
    if (!map.node.IsMap()) {
      fail(map, allowed.empty() ? "expected a mapping"
                                : "expected a mapping with keys among: " + risk::join_names(allowed));
    }
    Entries out;
    for (auto it = map.node.begin(); it != map.node.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
      Field entry{it->second, child_path(map, key), line_of(it->first.Mark())};
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        fail(entry, "unknown key '" + key + "' (allowed: " + risk::join_names(allowed) + ")");
      }
      if (out.contains(key)) fail(entry, "'" + key + "' is given twice");
      out.emplace(key, std::move(entry));
    }
    return out;
  }

  std::vector<Field> elements(const Field& seq) const {
    if (!seq.node.IsSequence()) fail(seq, "expected a list like [a, b]");
    std::vector<Field> out;
    for (std::size_t i = 0; i < seq.node.size(); ++i) {
      const YAML::Node element = seq.node[i];
      const std::size_t line = line_of(element.Mark());
      out.push_back({element, seq.path + "[" + std::to_string(i) + "]", line ? line : seq.line});
    }
    return out;
  }

  std::string text(const Field& field) const {
    if (!field.node.IsScalar() || field.node.Scalar().empty()) fail(field, "expected a string");
    return field.node.Scalar();
  }

  std::vector<std::string> texts(const Field& seq) const {
    std::vector<std::string> out;
    for (const Field& element : elements(seq)) out.push_back(text(element));
    return out;
  }

  double number(const Field& field, Sign sign = Sign::kAny) const {
    double value = 0;
    if (const auto problem = risk::read_yaml_number(field.node, value)) fail(field, *problem);
    if (sign == Sign::kNonNegative && value < 0) fail(field, "must be ≥ 0, got " + risk::number_text(value));
    if (sign == Sign::kPositive && value <= 0) fail(field, "must be > 0, got " + risk::number_text(value));
    return value;
  }

  bool boolean(const Field& field) const {
    try {
      if (field.node.IsScalar()) return field.node.as<bool>();
    } catch (const YAML::BadConversion&) {
    }
    fail(field, "expected true or false");
  }

  std::uint64_t whole(const Field& field) const {
    const std::string s = field.node.IsScalar() ? field.node.Scalar() : std::string();
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (s.empty() || error != std::errc{} || end != s.data() + s.size()) {
      fail(field, "must be a whole number ≥ 0, got '" + s + "'");
    }
    return value;
  }

  /// A file that must exist; relative to `base`, the directory of the file naming it. The
  /// path is made canonical (as the OS resolves `..` after a symbolic link), so that messages
  /// and SUMO's command line show where the file really is.
  fs::path existing_file(const Field& field, const std::string& value, const fs::path& base) const {
    const fs::path given(value);
    std::error_code error;
    fs::path file = given.is_absolute() || base.empty() ? given : base / given;
    if (fs::path canonical = fs::weakly_canonical(file, error); !error) file = std::move(canonical);
    if (!fs::is_regular_file(file, error)) {
      fail(field,
           (fs::exists(file, error) ? "not a regular file: " : "file not found: ") + file.string());
    }
    return file;
  }

  fs::path existing_file(const Field& field, const fs::path& base) const {
    return existing_file(field, text(field), base);
  }

 private:
  static std::size_t line_of(const YAML::Mark& mark) {
    return mark.is_null() ? 0 : static_cast<std::size_t>(mark.line) + 1;
  }

  static std::string child_path(const Field& parent, std::string_view key) {
    return parent.path.empty() ? std::string(key) : parent.path + "." + std::string(key);
  }

  std::string file_;
};

bool is_number(const YAML::Node& node) {
  double value = 0;
  return node.IsScalar() && YAML::convert<double>::decode(node, value);
}

/// Fails unless exactly one of `keys` is present.
void one_of(const Reader& reader, const Field& parent, const Entries& entries,
            std::span<const std::string_view> keys) {
  std::vector<const Field*> given;
  for (std::string_view key : keys) {
    if (const Field* f = find(entries, key)) given.push_back(f);
  }
  if (given.size() > 1) reader.fail(*given[1], "give only one of: " + risk::join_names(keys));
  if (given.empty()) reader.missing(parent, keys[0], "give one of: " + risk::join_names(keys));
}

// ---- SUMO files -----------------------------------------------------------------------------

/// The edge ids of a network, for checking the edges a scenario names.
struct Network {
  fs::path file;
  std::unordered_set<std::string> edges;
};

std::string edge(const Reader& reader, const Field& field, const Network& net) {
  std::string id = reader.text(field);
  if (!net.edges.contains(id)) {
    reader.fail(field, "edge '" + id + "' is not in the network " + net.file.string());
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

/// What a scenario takes from a SUMO configuration.
struct SumoConfig {
  Reader reader;  ///< names the configuration in messages
  fs::path net;
  std::vector<fs::path> routes;
  std::vector<fs::path> additional;
  Entries options;  ///< the options read, by name, as YAML scalars
};

/// The files of a list option (`a.rou.xml, b.rou.xml`), relative to the configuration.
std::vector<fs::path> config_files(const SumoConfig& config, std::string_view option,
                                   const fs::path& base) {
  std::vector<fs::path> out;
  const Field* field = find(config.options, option);
  if (!field) return out;
  std::istringstream list(field->node.Scalar());
  for (std::string item; std::getline(list, item, ',');) {
    const std::size_t first = item.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) continue;
    const std::size_t last = item.find_last_not_of(" \t\r\n");
    out.push_back(config.reader.existing_file(*field, item.substr(first, last - first + 1), base));
  }
  return out;
}

/// Reads the input files and timing options of a .sumocfg (`<net-file value="…"/>`; SUMO also
/// accepts `v="…"`), never writing next to it: its directory may be read-only.
SumoConfig read_sumo_config(const fs::path& file) {
  static constexpr std::array<std::string_view, 6> kOptions = {
      "net-file", "route-files", "additional-files", "step-length", "end", "seed"};
  SumoConfig config{Reader(file.string()), {}, {}, {}, {}};
  for (const XmlElement& element :
       xml_elements(read_text(file, "SUMO configuration"), kOptions, file.string())) {
    const std::string* value = element.attribute("value");
    if (!value) value = element.attribute("v");
    const Field field{YAML::Node(value ? *value : std::string()), element.name, element.line};
    if (!value) config.reader.fail(field, "expected <" + element.name + " value=\"...\"/>");
    if (config.options.contains(element.name)) config.reader.fail(field, "given twice");
    config.options.emplace(element.name, field);
  }
  const fs::path base = file.parent_path();
  const std::vector<fs::path> nets = config_files(config, "net-file", base);
  if (nets.size() != 1) {
    const Field* field = find(config.options, "net-file");
    config.reader.fail(field ? *field : Field{{}, "net-file", 0},
                       "the configuration must name exactly one network (net-file)");
  }
  config.net = nets.front();
  config.routes = config_files(config, "route-files", base);
  config.additional = config_files(config, "additional-files", base);
  return config;
}

// ---- scenario sections ----------------------------------------------------------------------

double step_length(const Reader& reader, const Field& field) {
  const double value = reader.number(field, Sign::kPositive);
  if (value > 1) reader.fail(field, "must be in (0, 1] s, got " + risk::number_text(value));
  return value;
}

double time_before_end(const Reader& reader, const Field& field, double end) {
  const double t = reader.number(field, Sign::kNonNegative);
  if (t >= end) {
    reader.fail(field, "must be before the end of the run (" + risk::number_text(end) + " s), got " + risk::number_text(t));
  }
  return t;
}

/// The keys the ADS and an initiator share: identity and insertion.
template <class Agent>
void read_departure(const Reader& reader, const Entries& entries, double end, Agent& agent) {
  if (const Field* f = find(entries, "id")) agent.id = reader.text(*f);
  if (const Field* f = find(entries, "vtype")) agent.vtype = reader.text(*f);
  if (const Field* f = find(entries, "depart")) agent.depart = time_before_end(reader, *f, end);
  if (const Field* f = find(entries, "depart_lane")) agent.depart_lane = reader.text(*f);
  if (const Field* f = find(entries, "depart_pos")) agent.depart_pos = reader.text(*f);
  if (const Field* f = find(entries, "depart_speed")) agent.depart_speed = reader.text(*f);
}

/// Checks a policy and parameters with the policy factory itself, so that the names it
/// accepts are listed in one place.
void check_policy(const Reader& reader, const Field& field, const std::string& policy,
                  const std::map<std::string, double>& params) {
  try {
    make_policy(policy, params);
  } catch (const std::invalid_argument& e) {
    reader.fail(field, e.what());
  }
}

AdsConfig read_ads(const Reader& reader, const Field& field, const Network& net, double end) {
  static constexpr std::array<std::string_view, 11> kKeys = {
      "id",          "vtype",      "route",        "from",   "to",    "depart",
      "depart_lane", "depart_pos", "depart_speed", "policy", "params"};
  static constexpr std::array<std::string_view, 2> kRouteForms = {"route", "from"};
  const Entries entries = reader.entries(field, kKeys);
  AdsConfig ads;
  read_departure(reader, entries, end, ads);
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
  const Field* policy = find(entries, "policy");
  if (policy) ads.policy = reader.text(*policy);
  check_policy(reader, policy ? *policy : field, ads.policy, {});
  if (const Field* f = find(entries, "params")) {
    // Each parameter alone first, to point at its line; then all together.
    for (const auto& [key, value] : reader.entries(*f, {})) {
      ads.params[key] = reader.number(value);
      check_policy(reader, value, ads.policy, {{key, ads.params[key]}});
    }
    check_policy(reader, *f, ads.policy, ads.params);
  }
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
  if (!find(entries, "id")) reader.missing(field, "id", "every initiator needs an id");
  if (const Field* f = find(entries, "person")) s.person = reader.boolean(*f);
  if (s.person) s.vtype = "DEFAULT_PEDTYPE";
  read_departure(reader, entries, end, s);
  if (const Field* f = find(entries, "depart_pos");
      f && s.person && s.depart_pos != "base" && !is_number(f->node)) {
    reader.fail(*f, "a person departs at a distance along its first edge [m] or at 'base', got '" +
                        s.depart_pos + "'");
  }
  const Field* route_field = find(entries, "route");
  if (!route_field) reader.missing(field, "route", "the edges it drives or walks");
  s.route = route(reader, *route_field, net);
  if (const Field* f = find(entries, "ignore_rules")) s.ignore_rules = reader.boolean(*f);
  const Field* trigger = find(entries, "trigger");
  if (!trigger) reader.missing(field, "trigger", "{time: t} or {ads_within: d}");
  s.trigger = read_trigger(reader, *trigger, end);
  const Field* action = find(entries, "action");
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
  const Network net{s.net, {edges.begin(), edges.end()}};
  const Field* ads = find(top, "ads");
  if (!ads) reader.missing(root, "ads", "the vehicle under test");
  s.ads = read_ads(reader, *ads, net, s.end);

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
  Scenario s = parse_scenario(read_text(file, "scenario file"), file.string(), file.parent_path());
  s.file = file;
  return s;
}

Scenario default_scenario(const fs::path& source_dir) {
  return parse_scenario(default_scenario_yaml(), std::string(kDefaultName),
                        source_dir / "scenarios");
}

std::vector<std::string> network_edges(const fs::path& net) {
  static constexpr std::array<std::string_view, 1> kEdge = {"edge"};
  const std::string file = net.string();
  const std::string text = read_text(net, "network file");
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
