#include "fraccol/risk/behaviour_model.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string_view>

#include "fraccol/risk/error.h"
#include "fraccol/risk/message_text.h"
#include "fraccol/risk/input_file.h"
#include "fraccol/risk/yaml_reader.h"

namespace fraccol::risk {
namespace {

constexpr std::string_view kDefaultGroup = "default";
constexpr std::size_t kDefaultBins = 10;
/// Bounds that keep any model file within memory and a scoring time a user can wait for:
/// at most 10,000 bins per parameter, and 1,000,000 points in one responder's joint grid
/// (with the inattentive mixture), a million rollouts per conflict; the shipped model has
/// 1,331.
constexpr std::size_t kMaxBins = 10'000;
constexpr std::size_t kMaxGridPoints = 1'000'000;


/// The model file's own rules on top of the YAML field reader (yaml_reader.h).
std::pair<double, double> number_pair(const Reader& reader, const Field& seq) {
  const std::vector<Field> two = reader.elements(seq, 2);
  return {reader.number(two[0]), reader.number(two[1])};
}

std::size_t count(const Reader& reader, const Field& field) {
  const double value = reader.number(field);
  if (value < 1 || value != std::floor(value)) {
    reader.fail(field, "must be a whole number ≥ 1, got " + number_text(value));
  }
  return static_cast<std::size_t>(value);
}

/// A `bins` count: whole, ≥ 1 and at most kMaxBins.
std::size_t bins(const Reader& reader, const Field& field) {
  const double value = reader.number(field);
  if (value > static_cast<double>(kMaxBins)) {
    reader.fail(field, "at most " + std::to_string(kMaxBins) + " bins, got " + number_text(value));
  }
  return count(reader, field);
}

double in_unit_interval(const Reader& reader, const Field& field) {
  const double value = reader.number(field);
  if (value < 0 || value > 1) reader.fail(field, "must be in [0, 1], got " + number_text(value));
  return value;
}

// ---- parameters ---------------------------------------------------------------------------

/// Physical sign of a parameter. Reaction times count from the PoR and cannot be negative
/// (Markkula's α can); jerk and deceleration are magnitudes.
struct ParameterRule {
  std::string_view key;
  Sign sign;
};

constexpr std::array<ParameterRule, 4> kGroupParameters = {{
    {"hrt", Sign::kNonNegative},
    {"jerk", Sign::kPositive},
    {"decel", Sign::kPositive},
    {"alpha", Sign::kAny},
}};
constexpr ParameterRule kExtraDelay = {"extra_delay", Sign::kNonNegative};

constexpr std::string_view kParameterForms =
    "give either `values` + `probs`, or one of `normal` / `lognormal` (with `clip`, `bins`)";
constexpr std::array<std::string_view, 6> kParameterKeys = {"values",    "probs", "normal",
                                                            "lognormal", "clip",  "bins"};

void check_explicit_sign(const Reader& reader, const Field& at, double value,
                         const ParameterRule& rule) {
  const std::string name(rule.key);
  if (rule.sign == Sign::kNonNegative && value < 0) {
    reader.fail(at, name + " cannot be negative, got " + number_text(value));
  }
  if (rule.sign == Sign::kPositive && value <= 0) {
    reader.fail(at, name + " must be > 0 (a magnitude), got " + number_text(value));
  }
}

Pmf explicit_pmf(const Reader& reader, const Field& param, const Field& values_field,
                 const Field& probs_field, const ParameterRule& rule) {
  std::vector<double> values;
  for (const Field& f : reader.elements(values_field)) {
    values.push_back(reader.number(f));
    check_explicit_sign(reader, f, values.back(), rule);
  }
  std::vector<double> probs;
  for (const Field& f : reader.elements(probs_field)) probs.push_back(reader.number(f));
  if (values.empty()) reader.fail(values_field, "needs at least one value");
  if (values.size() != probs.size()) {
    reader.fail(param, "values has " + std::to_string(values.size()) + " entries but probs has " +
                           std::to_string(probs.size()));
  }
  try {
    return make_pmf(std::move(values), std::move(probs));
  } catch (const std::invalid_argument& e) {
    reader.fail(probs_field, e.what());
  }
}

Pmf parametric_pmf(const Reader& reader, const Entries& keys, const Field& param,
                   const ParameterRule& rule, std::size_t default_bins) {
  const Field* normal = find(keys, "normal");
  const Field* lognormal = find(keys, "lognormal");
  if ((normal == nullptr) == (lognormal == nullptr)) {
    reader.fail(param, std::string(kParameterForms));
  }
  const Field& family = normal ? *normal : *lognormal;
  ParametricSpec spec;
  spec.family = normal ? Family::kNormal : Family::kLognormal;
  const std::vector<Field> mu_sigma = reader.elements(family, 2);
  spec.mu = reader.number(mu_sigma[0]);
  spec.sigma = reader.number(mu_sigma[1]);
  if (spec.sigma <= 0) reader.fail(mu_sigma[1], "sigma must be > 0, got " + number_text(spec.sigma));
  const Field* clip = find(keys, "clip");
  if (clip) {
    spec.clip = number_pair(reader, *clip);
    if (spec.clip->first >= spec.clip->second) {
      reader.fail(*clip, "clip needs lo < hi, got [" + number_text(spec.clip->first) + ", " +
                             number_text(spec.clip->second) + "]");
    }
  }
  const Field* bins_field = find(keys, "bins");
  spec.bins = bins_field ? bins(reader, *bins_field) : default_bins;
  // Explicit values are checked one by one; here the discretised range must respect the sign.
  const double lo = discretisation_range(spec).first;
  if (rule.sign != Sign::kAny && lo < 0) {
    reader.fail(clip ? *clip : family,
                std::string(rule.key) + " cannot be negative, but " +
                    (clip ? "the clip starts at " + number_text(lo)
                          : "the distribution's range (mu − 3.719·sigma) reaches " + number_text(lo)) +
                    "; add `clip: [0, ...]`");
  }
  try {
    return discretise(spec);
  } catch (const std::invalid_argument& e) {
    reader.fail(param, e.what());
  }
}

/// `{values: [...], probs: [...]}` or `{normal|lognormal: [mu, sigma], clip: [lo, hi], bins: N}`.
Pmf parameter(const Reader& reader, const Field& param, const ParameterRule& rule,
              std::size_t default_bins) {
  const Entries keys = reader.entries(param, kParameterKeys);
  const Field* values = find(keys, "values");
  const Field* probs = find(keys, "probs");
  if (!values && !probs) return parametric_pmf(reader, keys, param, rule, default_bins);
  if (!values || !probs) reader.fail(param, "an explicit PMF needs both `values` and `probs`");
  if (keys.size() > 2) reader.fail(param, std::string(kParameterForms));
  return explicit_pmf(reader, param, *values, *probs, rule);
}

// ---- groups -------------------------------------------------------------------------------

enum class Timing { kFixed, kMarkkula2016 };

/// What one group entry of the file gives; absent parameters are inherited from `default`.
struct GroupSpec {
  Field where;
  std::map<std::string, Pmf, std::less<>> parameters;
  std::optional<std::pair<Timing, Field>> timing;
};

Timing timing(const Reader& reader, const Field& field) {
  static constexpr std::array<std::string_view, 2> kTimings = {"fixed", "markkula2016"};
  return reader.choice(field, kTimings, "timing") == "fixed" ? Timing::kFixed
                                                             : Timing::kMarkkula2016;
}

GroupSpec group_spec(const Reader& reader, const Field& group, std::size_t default_bins) {
  static constexpr std::array<std::string_view, 5> kKeys = {"timing", "hrt", "jerk", "decel",
                                                            "alpha"};
  GroupSpec spec{group, {}, std::nullopt};
  for (const auto& [key, entry] : reader.entries(group, kKeys)) {
    if (key == "timing") {
      spec.timing = std::pair{timing(reader, entry), entry};
      continue;
    }
    const auto rule = std::find_if(kGroupParameters.begin(), kGroupParameters.end(),
                                   [&key = key](const ParameterRule& r) { return r.key == key; });
    spec.parameters.emplace(key, parameter(reader, entry, *rule, default_bins));
  }
  return spec;
}

/// Group keys override `default` key by key.
GroupSpec inherit(GroupSpec group, const GroupSpec& fallback) {
  for (const auto& [key, pmf] : fallback.parameters) group.parameters.try_emplace(key, pmf);
  if (!group.timing) group.timing = fallback.timing;
  return group;
}

struct Inattention {
  double weight = 0;
  Pmf extra_delay;
};

/// Product grid timing × jerk × decel, weights multiplied; timing outermost.
std::vector<Reaction> joint_grid(const Pmf& timing, const Pmf& jerk, const Pmf& decel) {
  std::vector<Reaction> grid;
  grid.reserve(timing.values.size() * jerk.values.size() * decel.values.size());
  for (std::size_t t = 0; t < timing.values.size(); ++t) {
    for (std::size_t j = 0; j < jerk.values.size(); ++j) {
      for (std::size_t d = 0; d < decel.values.size(); ++d) {
        grid.push_back({timing.values[t], 0.0, jerk.values[j], decel.values[d],
                        timing.probs[t] * jerk.probs[j] * decel.probs[d]});
      }
    }
  }
  return grid;
}

/// The grid mixed with the file's inattentive share; w = 0 leaves it as it is.
std::vector<Reaction> with_inattention(std::vector<Reaction> attentive,
                                       const Inattention& inattention) {
  if (inattention.weight == 0) return attentive;
  return inattentive_mixture(attentive, inattention.weight, inattention.extra_delay, false);
}

ResponseModel resolve(const Reader& reader, const GroupSpec& spec, AgentType type,
                      ConflictGroup group, const Inattention& inattention) {
  auto required = [&](std::string_view key) -> const Pmf& {
    auto it = spec.parameters.find(key);
    if (it == spec.parameters.end()) {
      reader.fail(spec.where, "agent type '" + std::string(to_string(type)) + "', group '" +
                                  std::string(to_string(group)) + "' has no '" +
                                  std::string(key) + "': give it here or under 'default'");
    }
    return it->second;
  };
  const Pmf& jerk = required("jerk");
  const Pmf& decel = required("decel");
  const std::size_t points = required("hrt").values.size() * jerk.values.size() *
                             decel.values.size() *
                             (inattention.weight > 0 ? inattention.extra_delay.values.size() + 1 : 1);
  if (points > kMaxGridPoints) {
    reader.fail(spec.where, "agent type '" + std::string(to_string(type)) + "', group '" +
                                std::string(to_string(group)) + "' has a joint grid of " +
                                std::to_string(points) + " points; at most " +
                                std::to_string(kMaxGridPoints) + " are allowed");
  }
  ResponseModel model;
  model.grid = with_inattention(joint_grid(required("hrt"), jerk, decel), inattention);
  if (spec.timing && spec.timing->first == Timing::kMarkkula2016) {
    if (!spec.parameters.contains("alpha")) {
      reader.fail(spec.timing->second, "timing: markkula2016 needs 'alpha' (brake onset "
                                       "t_B = t_0.2 + alpha·(t_C − t_0.2))");
    }
    model.kinematic_grid =
        with_inattention(joint_grid(spec.parameters.find("alpha")->second, jerk, decel),
                         inattention);
  }
  return model;
}

/// One agent type's entries: every group the file names, and all groups when it gives
/// `default`.
void add_responders(const Reader& reader, const Field& type_field, AgentType type,
                    std::size_t default_bins, const Inattention& inattention,
                    BehaviourModel& model) {
  static const std::vector<std::string_view> kGroupKeys = [] {
    std::vector<std::string_view> keys{kDefaultGroup};
    for (ConflictGroup g : kAllConflictGroups) keys.push_back(to_string(g));
    return keys;
  }();
  std::optional<GroupSpec> fallback;
  std::map<ConflictGroup, GroupSpec> given;
  for (const auto& [key, entry] : reader.entries(type_field, kGroupKeys, "conflict group")) {
    GroupSpec spec = group_spec(reader, entry, default_bins);
    if (key == kDefaultGroup) {
      fallback = std::move(spec);
    } else {
      given.emplace(*parse_conflict_group(key), std::move(spec));
    }
  }
  for (ConflictGroup group : kAllConflictGroups) {
    auto it = given.find(group);
    if (it == given.end() && !fallback) continue;
    const GroupSpec spec =
        it == given.end() ? *fallback : (fallback ? inherit(it->second, *fallback) : it->second);
    model.responders.emplace(std::pair{type, group},
                             resolve(reader, spec, type, group, inattention));
  }
}

// ---- top level ----------------------------------------------------------------------------

constexpr std::array<std::pair<std::string_view, double SeverityThresholds::*>, 4> kThresholds = {{
    {"vehicle_l1_mph", &SeverityThresholds::vehicle_l1_mph},
    {"vehicle_l0_mph", &SeverityThresholds::vehicle_l0_mph},
    {"vru_l1_mph", &SeverityThresholds::vru_l1_mph},
    {"vru_l0_mph", &SeverityThresholds::vru_l0_mph},
}};

SeverityThresholds thresholds(const Reader& reader, const Field& field) {
  static constexpr std::array<std::string_view, 4> kKeys = {
      kThresholds[0].first, kThresholds[1].first, kThresholds[2].first, kThresholds[3].first};
  SeverityThresholds t;
  for (const auto& [key, entry] : reader.entries(field, kKeys)) {
    const double value = reader.number(entry);
    if (value <= 0) reader.fail(entry, "must be > 0 mph, got " + number_text(value));
    for (const auto& [name, member] : kThresholds) {
      if (name == key) t.*member = value;
    }
  }
  if (!(t.vehicle_l1_mph < t.vehicle_l0_mph) || !(t.vru_l1_mph <= t.vru_l0_mph)) {
    reader.fail(field, "thresholds need vehicle_l1_mph < vehicle_l0_mph and "
                       "vru_l1_mph ≤ vru_l0_mph");
  }
  return t;
}

SeverityConfig severity(const Reader& reader, const Field& field) {
  static constexpr std::array<std::string_view, 3> kKeys = {"restitution", "mu", "thresholds"};
  SeverityConfig config;
  for (const auto& [key, entry] : reader.entries(field, kKeys)) {
    if (key == "restitution") config.restitution = in_unit_interval(reader, entry);
    if (key == "thresholds") config.thresholds = thresholds(reader, entry);
    if (key == "mu" && entry.node.IsNull()) config.mu.reset();
    if (key == "mu" && !entry.node.IsNull()) {
      config.mu = reader.number(entry);
      if (*config.mu < 0) reader.fail(entry, "mu must be ≥ 0 or null, got " + number_text(*config.mu));
    }
  }
  return config;
}

Inattention inattention(const Reader& reader, const Field& field, std::size_t default_bins) {
  static constexpr std::array<std::string_view, 2> kKeys = {"weight", "extra_delay"};
  const Entries entries = reader.entries(field, kKeys);
  Inattention out;
  if (const Field* weight = find(entries, "weight")) out.weight = in_unit_interval(reader, *weight);
  if (const Field* delay = find(entries, "extra_delay")) {
    out.extra_delay = parameter(reader, *delay, kExtraDelay, default_bins);
  } else if (out.weight > 0) {
    reader.fail(field, "weight > 0 needs an extra_delay distribution");
  }
  return out;
}

}  // namespace

const ResponseModel& BehaviourModel::response(AgentType type, ConflictGroup group) const {
  auto it = responders.find({type, group});
  if (it != responders.end()) return it->second;
  const std::string type_name(to_string(type));
  const bool type_known = std::any_of(responders.begin(), responders.end(),
                                      [&](const auto& entry) { return entry.first.first == type; });
  if (!type_known) {
    throw InputError("", 0, "responders." + type_name,
                     "the behaviour model defines no responder of agent type '" + type_name + "'");
  }
  throw InputError("", 0, "responders." + type_name,
                   "the behaviour model gives agent type '" + type_name + "' neither group '" +
                       std::string(to_string(group)) + "' nor 'default'");
}

BehaviourModel parse_behaviour_model(const std::string& yaml, const std::string& name) {
  const YAML::Node root = load_yaml_document(yaml, name, "behaviour model");
  const Reader reader(name);
  static constexpr std::array<std::string_view, 4> kKeys = {"bins", "severity", "inattentive",
                                                            "responders"};
  const Entries top = reader.entries({root, "", line_of(root)}, kKeys);

  const Field* bins_field = find(top, "bins");
  const std::size_t default_bins = bins_field ? bins(reader, *bins_field) : kDefaultBins;
  BehaviourModel model;
  if (const Field* f = find(top, "severity")) model.severity = severity(reader, *f);
  const Field* inattentive_field = find(top, "inattentive");
  const Inattention mix =
      inattentive_field ? inattention(reader, *inattentive_field, default_bins) : Inattention{};
  model.inattentive = {mix.weight, mix.extra_delay};

  const Field* responders = find(top, "responders");
  if (!responders) throw InputError(name, 0, "responders", "the model defines no responders");
  static const std::vector<std::string_view> kTypeKeys = [] {
    std::vector<std::string_view> keys;
    for (AgentType t : kAllAgentTypes) keys.push_back(to_string(t));
    return keys;
  }();
  const Entries types = reader.entries(*responders, kTypeKeys, "agent type");
  if (types.empty()) reader.fail(*responders, "the model defines no responders");
  for (const auto& [key, type] : types) {
    add_responders(reader, type, *parse_agent_type(key), default_bins, mix, model);
  }
  return model;
}

std::vector<Reaction> inattentive_mixture(const std::vector<Reaction>& attentive, double w,
                                          const Pmf& extra_delay, bool all_blocks) {
  std::vector<Reaction> mixed;
  mixed.reserve(attentive.size() * (extra_delay.values.size() + 1));
  if (w < 1 || all_blocks) {
    for (Reaction r : attentive) {
      r.weight *= 1 - w;
      mixed.push_back(r);
    }
  }
  if (w == 0 && !all_blocks) return mixed;
  for (std::size_t k = 0; k < extra_delay.values.size(); ++k) {
    for (Reaction r : attentive) {
      r.extra_delay = extra_delay.values[k];
      r.weight *= w * extra_delay.probs[k];
      mixed.push_back(r);
    }
  }
  return mixed;
}

BehaviourModel load_behaviour_model(const std::filesystem::path& file) {
  return parse_behaviour_model(read_text(file, "behaviour model file"), file.string());
}

}  // namespace fraccol::risk
