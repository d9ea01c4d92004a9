// load_sweep: reads and validates a sweep file (format at the top of
// scenarios/sweeps/smoke.yaml) into its axes, rejects the combinations no run can be made of,
// and expands the matrix. Every error names the file, the line and the key path.
#include <algorithm>
#include <array>
#include <regex>
#include <set>
#include <string_view>

#include "fraccol/risk/error.h"
#include "fraccol/risk/message_text.h"
#include "fraccol/risk/nearest_names.h"
#include "fraccol/risk/yaml_reader.h"
#include "fraccol/scenario/scenario.h"
#include "fraccol/campaign/sweep_plan.h"
#include "fraccol/campaign/sweep_axes.h"
#include "fraccol/scenario/external_ads_reader.h"
#include "fraccol/risk/input_file.h"
#include "fraccol/scenario/scenario_fields.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;

/// The name of the demand level and mix that keep a scenario network's own.
constexpr std::string_view kOwn = "scenario";

/// A matrix coordinate's name: it names directories and is joined into run ids with '-'; unique
/// within its list (`seen`: the names so far, with their lines).
std::string axis_name(const Reader& reader, const Entries& entries, const Field& parent,
                      std::map<std::string, std::size_t>& seen) {
  const Field& f = reader.required(parent, entries, "name", "every entry needs a name");
  std::string name = reader.text(f);
  static const std::regex kSafe("[A-Za-z0-9_.]+");
  if (!std::regex_match(name, kSafe) || name.find_first_not_of('.') == std::string::npos) {
    reader.fail(f, "must be made of A-Z a-z 0-9 _ . (it names directories and is joined into "
                    "run ids with '-'), got '" + name + "'");
  }
  if (const auto [it, inserted] = seen.emplace(name, f.line); !inserted) {
    reader.fail(f, "'" + name + "' is already the name of an earlier entry (line " +
                        std::to_string(it->second) + ")");
  }
  return name;
}

std::vector<std::uint64_t> read_seeds(const Reader& reader, const Field& field) {
  std::vector<std::uint64_t> seeds;
  if (field.node.IsMap()) {
    static constexpr std::array<std::string_view, 2> kKeys = {"from", "count"};
    const Entries entries = reader.entries(field, kKeys);
    const Field& from = reader.required(field, entries, "from", "the first seed");
    const Field& count = reader.required(field, entries, "count", "how many consecutive seeds");
    const std::uint64_t first = reader.whole(from);
    const std::uint64_t n = reader.whole(count);
    constexpr std::uint64_t kMost = 1'000'000;
    if (n == 0 || n > kMost) {
      reader.fail(count, "must be in [1, " + std::to_string(kMost) + "], got " + std::to_string(n));
    }
    for (std::uint64_t i = 0; i < n; ++i) seeds.push_back(first + i);
    return seeds;
  }
  if (!field.node.IsSequence()) reader.fail(field, "expected a list [1, 2] or {from: 1, count: 8}");
  std::map<std::uint64_t, std::size_t> seen;
  for (const Field& element : reader.elements(field)) {
    const std::uint64_t seed = reader.whole(element);
    if (const auto [it, inserted] = seen.emplace(seed, element.line); !inserted) {
      reader.fail(element, "seed " + std::to_string(seed) + " is already given (line " +
                               std::to_string(it->second) + ")");
    }
    seeds.push_back(seed);
  }
  if (seeds.empty()) reader.fail(field, "give at least one seed");
  return seeds;
}

/// The entries of a required, non-empty list.
std::vector<Field> required_list(const Reader& reader, const Field& root, const Entries& top,
                                 std::string_view key, const std::string& what) {
  const Field& f = reader.required(root, top, key, what);
  std::vector<Field> elements = reader.elements(f);
  if (elements.empty()) reader.fail(f, "give at least one entry: " + what);
  return elements;
}

std::vector<DemandDef> read_demand(const Reader& reader, const std::vector<Field>& elements) {
  static constexpr std::array<std::string_view, 2> kKeys = {"name", "period"};
  std::vector<DemandDef> out;
  std::map<std::string, std::size_t> seen;
  for (const Field& element : elements) {
    const Entries entries = reader.entries(element, kKeys);
    DemandDef d{axis_name(reader, entries, element, seen), std::nullopt, element.line};
    const Field* period = find(entries, "period");
    if (d.name == kOwn) {
      if (period) reader.fail(*period, "demand 'scenario' keeps a scenario's own routes: no period");
    } else {
      if (!period) reader.missing(element, "period", "seconds between two vehicles (randomTrips -p)");
      d.period = reader.number(*period, Sign::kPositive);
    }
    out.push_back(std::move(d));
  }
  return out;
}

ReleaseDef read_release(const Reader& reader, const Field& element,
                        std::map<std::string, std::size_t>& seen, const fs::path& base) {
  static constexpr std::array<std::string_view, 5> kKeys = {"name", "policy", "vtype", "params",
                                                            "external"};
  const Entries entries = reader.entries(element, kKeys);
  ReleaseDef r;
  r.name = axis_name(reader, entries, element, seen);
  if (const Field* f = find(entries, "vtype")) r.vtype = reader.text(*f);
  read_policy(reader, element, entries, r.policy, r.params);
  r.external = read_external_ads(reader, entries, r.policy, base);
  return r;
}

int lane_index(const Reader& reader, const Field& field) {
  const std::uint64_t lane = reader.whole(field);
  if (lane > 100) reader.fail(field, "must be a lane index in [0, 100], got " + std::to_string(lane));
  return static_cast<int>(lane);
}

ActorTemplate read_actor(const Reader& reader, const Field& element) {
  static constexpr std::array<std::string_view, 2> kKinds = {"lead_brake", "cut_in"};
  static constexpr std::array<std::string_view, 5> kLeadKeys = {"kind", "vtype", "gap", "decel",
                                                                "ads_within"};
  static constexpr std::array<std::string_view, 7> kCutInKeys = {
      "kind", "vtype", "gap", "ads_lane", "from_lane", "speed", "ads_within"};
  if (!element.node.IsMap()) reader.fail(element, "expected a mapping {kind: ..., ...}");
  const Entries any = reader.entries(element, {});
  const Field& kind = reader.required(element, any, "kind", "one of: " + risk::join_names(kKinds));
  ActorTemplate a;
  a.kind = reader.choice(kind, kKinds, "kind") == "lead_brake" ? ActorTemplate::Kind::kLeadBrake
                                                                 : ActorTemplate::Kind::kCutIn;
  const bool lead = a.kind == ActorTemplate::Kind::kLeadBrake;
  const Entries entries = lead ? reader.entries(element, kLeadKeys)
                               : reader.entries(element, kCutInKeys);
  const auto required = [&](std::string_view key, const std::string& what) -> const Field& {
    return reader.required(element, entries, key, what);
  };
  if (const Field* f = find(entries, "vtype")) a.vtype = reader.text(*f);
  a.gap = reader.number(required("gap", "how far ahead of the ADS it departs [m]"), Sign::kPositive);
  a.ads_within =
      reader.number(required("ads_within", "it acts when the ADS is this close [m]"), Sign::kPositive);
  if (lead) {
    a.decel = reader.number(required("decel", "its braking rate [m/s²]"), Sign::kPositive);
    return a;
  }
  a.ads_lane = lane_index(reader, required("ads_lane", "the lane the ADS departs in"));
  const Field& from = required("from_lane", "the lane it departs in");
  a.from_lane = lane_index(reader, from);
  if (a.from_lane == a.ads_lane) reader.fail(from, "must differ from ads_lane");
  a.speed = reader.number(required("speed", "its departure speed [m/s]"), Sign::kNonNegative);
  return a;
}

std::vector<MixDef> read_mixes(const Reader& reader, const std::vector<Field>& elements) {
  static constexpr std::array<std::string_view, 2> kKeys = {"name", "actors"};
  std::vector<MixDef> out;
  std::map<std::string, std::size_t> seen;
  for (const Field& element : elements) {
    const Entries entries = reader.entries(element, kKeys);
    MixDef m;
    m.name = axis_name(reader, entries, element, seen);
    m.line = element.line;
    const Field* actors = find(entries, "actors");
    m.own = m.name == kOwn;
    if (m.own) {
      if (actors) reader.fail(*actors, "mix 'scenario' keeps a scenario's own initiators: no actors");
      out.push_back(std::move(m));
      continue;
    }
    if (!actors) reader.missing(element, "actors", "a list of {kind: lead_brake | cut_in, ...}, or []");
    std::optional<int> ads_lane;
    for (const Field& actor : reader.elements(*actors)) {
      m.actors.push_back(read_actor(reader, actor));
      const ActorTemplate& a = m.actors.back();
      if (a.kind != ActorTemplate::Kind::kCutIn) continue;
      if (ads_lane && *ads_lane != a.ads_lane) {
        reader.fail({actor.node, actor.path + ".ads_lane", actor.line},
                    "the ADS departs in one lane: every cut_in of a mix needs the same ads_lane (" +
                        std::to_string(*ads_lane) + ")");
      }
      ads_lane = a.ads_lane;
    }
    out.push_back(std::move(m));
  }
  return out;
}

/// netgenerate options: names as SUMO spells them, not those load_sweep sets itself.
std::vector<std::pair<std::string, std::string>> read_options(const Reader& reader,
                                                              const Field& field,
                                                              const std::string& kind) {
  static const std::set<std::string, std::less<>> kReserved = {
      "grid", "g", "spider", "s", "rand", "r", "seed", "random", "output-file", "o", "output",
      "configuration-file", "c", "save-configuration", "save-template"};
  static const std::regex kOption("[A-Za-z0-9][A-Za-z0-9._-]*");
  const std::string family = kind == "random" ? "rand" : kind;
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [key, entry] : reader.entries(field, {})) {
    if (!std::regex_match(key, kOption)) reader.fail(entry, "not a netgenerate option name: '" + key + "'");
    if (kReserved.contains(key)) {
      reader.fail(entry, "'" + key + "' is set by the sweep (kind, seed, output): leave it out");
    }
    for (std::string_view other : {"grid", "spider", "rand"}) {
      if (key.starts_with(std::string(other) + ".") && other != family) {
        reader.fail(entry, "a " + std::string(other) + " option, but the kind is " + kind);
      }
    }
    if (!entry.node.IsScalar()) reader.fail(entry, "expected a value (a number, text or true)");
    out.emplace_back(key, reader.text(entry));
  }
  return out;
}

/// A network's `demand:` or `initiators:`: names among the top-level list's, as indices in
/// that list's order; all of them when absent.
template <class Def>
std::vector<std::size_t> selection(const Reader& reader, const Field* field,
                                   const std::vector<Def>& defs, std::string_view what) {
  std::vector<std::size_t> out;
  if (!field) {
    for (std::size_t i = 0; i < defs.size(); ++i) out.push_back(i);
    return out;
  }
  std::vector<std::string_view> names;
  for (const Def& d : defs) names.push_back(d.name);
  for (const Field& element : reader.elements(*field)) {
    const std::string name = reader.text(element);
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      reader.fail(element, "unknown " + std::string(what) + " '" + name +
                               "' (defined: " + risk::join_names(names) + ")" +
                               risk::did_you_mean(name, names));
    }
    const std::size_t index = static_cast<std::size_t>(it - names.begin());
    if (std::find(out.begin(), out.end(), index) != out.end()) {
      reader.fail(element, "'" + name + "' is listed twice");
    }
    out.push_back(index);
  }
  if (out.empty()) reader.fail(*field, "select at least one " + std::string(what));
  std::sort(out.begin(), out.end());
  return out;
}

/// The field to point at for a selected entry: its element in the network's selection, or
/// the network when it selects everything.
Field selected_at(const Reader& reader, const Field& network, const Field* selection,
                  const std::string& name) {
  if (selection) {
    for (const Field& element : reader.elements(*selection)) {
      if (reader.text(element) == name) return element;
    }
  }
  return network;
}

/// A scenario network's times must fall inside the sweep's runs.
void check_times(const Reader& reader, const Field& at, const Scenario& s, double end) {
  const auto check = [&](double t, const std::string& what) {
    if (t >= end) {
      reader.fail(at, "the runs end at " + risk::number_text(end) + " s, not after " + what +
                          " (" + risk::number_text(t) + " s) of " + s.file.string());
    }
  };
  check(s.ads.depart, "the ADS's departure");
  for (const ScriptedInitiator& i : s.initiators) {
    check(i.depart, "the departure of initiator '" + i.id + "'");
    if (i.trigger.time) check(*i.trigger.time, "the trigger time of initiator '" + i.id + "'");
  }
}

NetworkDef read_network(const Reader& reader, const Field& element, const SweepAxes& axes,
                        double end, const fs::path& base, std::map<std::string, std::size_t>& seen) {
  static constexpr std::array<std::string_view, 7> kKeys = {
      "name", "file", "generate", "scenario", "ads_route", "demand", "initiators"};
  static constexpr std::array<std::string_view, 3> kForms = {"file", "generate", "scenario"};
  static constexpr std::array<std::string_view, 3> kGenerateKeys = {"kind", "seed", "options"};
  static constexpr std::array<std::string_view, 3> kKinds = {"grid", "spider", "random"};
  const Entries entries = reader.entries(element, kKeys);
  NetworkDef n;
  n.name = axis_name(reader, entries, element, seen);
  n.line = element.line;
  one_of(reader, element, entries, kForms);
  const Field* ads_route = find(entries, "ads_route");
  if (const Field* f = find(entries, "file")) {
    n.source = NetworkDef::Source::kFile;
    n.file = reader.existing_file(*f, base);
    if (ads_route) {
      const std::vector<std::string> edges = network_edges(n.file);
      const std::set<std::string, std::less<>> known(edges.begin(), edges.end());
      for (const Field& edge : reader.elements(*ads_route)) {
        n.ads_route.push_back(reader.text(edge));
        if (!known.contains(n.ads_route.back())) {
          reader.fail(edge, "edge '" + n.ads_route.back() + "' is not in the network " +
                                n.file.string() +
                                nearest_edges(n.ads_route.back(), edges));
        }
      }
      if (n.ads_route.empty()) reader.fail(*ads_route, "a route needs at least one edge");
    }
  } else {
    if (ads_route) {
      reader.fail(*ads_route, "only a network 'file' takes an ads_route: a generated network's is "
                              "drawn from its demand, a scenario's is its own");
    }
  }
  if (const Field* f = find(entries, "generate")) {
    n.source = NetworkDef::Source::kGenerate;
    const Entries g = reader.entries(*f, kGenerateKeys);
    n.kind = reader.choice(reader.required(*f, g, "kind", "one of: " + risk::join_names(kKinds)),
                           kKinds, "kind");
    if (const Field* seed = find(g, "seed")) n.generate_seed = reader.whole(*seed);
    if (const Field* options = find(g, "options")) n.options = read_options(reader, *options, n.kind);
  }
  if (const Field* f = find(entries, "scenario")) {
    n.source = NetworkDef::Source::kScenario;
    n.scenario = load_scenario(reader.existing_file(*f, base));
    check_times(reader, *f, *n.scenario, end);
  }
  const Field* demand = find(entries, "demand");
  const Field* mixes = find(entries, "initiators");
  n.demand = selection(reader, demand, axes.demand, "demand level");
  n.mixes = selection(reader, mixes, axes.mixes, "initiator mix");

  // The combinations no run can be made of: an error, never a silent skip.
  const bool scenario = n.source == NetworkDef::Source::kScenario;
  for (std::size_t i : n.demand) {
    const DemandDef& d = axes.demand[i];
    const Field at = selected_at(reader, element, demand, d.name);
    if (!d.period && !scenario) {
      reader.fail(at, "demand 'scenario' keeps a scenario network's own routes, and '" + n.name +
                          "' is not one: list its levels with 'demand: [...]'");
    }
    if (d.period && scenario && n.scenario->sumocfg) {
      reader.fail(at, "'" + n.name + "' runs a SUMO configuration unchanged, with its own demand: "
                      "give it 'demand: [scenario]'");
    }
  }
  for (std::size_t i : n.mixes) {
    const MixDef& m = axes.mixes[i];
    const Field at = selected_at(reader, element, mixes, m.name);
    if (m.own && !scenario) {
      reader.fail(at, "mix 'scenario' keeps a scenario network's own initiators, and '" + n.name +
                          "' is not one: list its mixes with 'initiators: [...]'");
    }
    if (!m.actors.empty() && scenario && n.scenario->ads.route.empty()) {
      reader.fail(at, "mix '" + m.name + "' places actors along the ADS's route, and the scenario "
                      "of '" + n.name + "' routes its ADS from/to: give it another mix");
    }
  }
  return n;
}

}  // namespace

SweepPlan load_sweep(const fs::path& file, const fs::path& source_dir) {
  static constexpr std::array<std::string_view, 11> kKeys = {
      "name",     "end",    "step_length", "ads_depart", "seeds",     "sumo_args",
      "networks", "demand", "releases",    "initiators", "filters"};
  static constexpr std::array<std::string_view, 3> kFilterKeys = {"types", "ads_role", "min_fc"};
  const std::string name = file.string();
  const Reader reader(name);
  const Field root{risk::load_yaml_document(risk::read_text(file, "sweep file"), name, "sweep"), "", 0};
  const Entries top = reader.entries(root, kKeys);

  SweepPlan plan;
  auto axes = std::make_shared<SweepAxes>();
  plan.file = file;
  plan.name = file.stem().string();
  if (const Field* f = find(top, "name")) plan.name = reader.text(*f);
  plan.end = reader.number(reader.required(root, top, "end", "simulated seconds per run"),
                           Sign::kPositive);
  if (const Field* f = find(top, "step_length")) axes->step_length = step_length(reader, *f);
  if (const Field* f = find(top, "ads_depart")) axes->ads_depart = time_before_end(reader, *f, plan.end);
  if (const Field* f = find(top, "sumo_args")) axes->sumo_args = reader.texts(*f);
  axes->seeds =
      read_seeds(reader, reader.required(root, top, "seeds", "[1, 2, ...] or {from: 1, count: 8}"));

  axes->vtypes = source_dir / "scenarios" / "vtypes.add.xml";
  std::error_code error;
  if (fs::path canonical = fs::weakly_canonical(axes->vtypes, error); !error) {
    axes->vtypes = std::move(canonical);
  }
  if (!fs::is_regular_file(axes->vtypes, error)) {
    throw risk::InputError(axes->vtypes.string(), 0, "",
                           "not found: the vTypes of generated sweep scenarios (is the source "
                           "directory right?)");
  }

  axes->demand = read_demand(
      reader, required_list(reader, root, top, "demand", "background demand levels {name, period}"));
  axes->mixes = read_mixes(
      reader, required_list(reader, root, top, "initiators", "initiator mixes {name, actors}"));
  std::map<std::string, std::size_t> seen;
  const fs::path base = file.parent_path();
  for (const Field& element :
       required_list(reader, root, top, "releases", "ADS configurations {name, policy, params}")) {
    axes->releases.push_back(read_release(reader, element, seen, base));
  }
  seen.clear();
  for (const Field& element :
       required_list(reader, root, top, "networks", "networks {name, file | generate | scenario}")) {
    axes->networks.push_back(read_network(reader, element, *axes, plan.end, base, seen));
  }

  if (const Field* f = find(top, "filters")) {
    const Entries entries = reader.entries(*f, kFilterKeys);
    ConflictFilterText& t = axes->filter_text;
    t.file = name;
    t.type_field = "filters.types";
    t.role_field = "filters.ads_role";
    t.min_fc_field = "filters.min_fc";
    // Each part alone first, to point at its line.
    ConflictFilterText part = t;
    if (const Field* types = find(entries, "types")) {
      part.line = types->line;
      part.types = t.types = reader.texts(*types);
      parse_conflict_filter(part);
      part.types.clear();
    }
    if (const Field* roles = find(entries, "ads_role")) {
      part.line = roles->line;
      part.roles = t.roles = reader.texts(*roles);
      parse_conflict_filter(part);
      part.roles.clear();
    }
    if (const Field* min_fc = find(entries, "min_fc")) {
      part.line = min_fc->line;
      part.min_fc = t.min_fc = reader.number(*min_fc);
      parse_conflict_filter(part);
    }
    t.line = f->line;
    plan.filters = parse_conflict_filter(t);
  }
  plan.runs = expand_matrix(*axes);
  plan.axes = std::move(axes);
  return plan;
}

}  // namespace fraccol::sumo_bridge
