#include "fraccol/risk/model_variation.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>

#include "fraccol/risk/csv.h"
#include "fraccol/risk/error.h"
#include "fraccol/risk/message_text.h"
#include "fraccol/risk/nearest_names.h"

namespace fraccol::risk {
namespace {

constexpr int kMaxValues = 1000;

constexpr std::array<ParameterInfo, 13> kParameters = {{
    {ModelParameter::kHrtScale, "hrt_scale", "every fixed-timing reaction time (hrt) x s, s > 0",
     Rescoring::kKernel},
    {ModelParameter::kHrtShift, "hrt_shift",
     "every fixed-timing reaction time (hrt) + s seconds (no HRT below 0)", Rescoring::kKernel},
    {ModelParameter::kDecelScale, "decel_scale", "every steady deceleration x s, s > 0",
     Rescoring::kKernel},
    {ModelParameter::kJerkScale, "jerk_scale", "every brake jerk x s, s > 0", Rescoring::kKernel},
    {ModelParameter::kInattentiveShare, "inattentive_share",
     "the inattentive mixture's weight w in [0, 1] (needs its extra_delay)", Rescoring::kReweight},
    {ModelParameter::kMarkkulaAlpha, "markkula_alpha",
     "every Markkula-2016 alpha x s, s > 0 (timing: markkula2016 groups)", Rescoring::kKernel},
    {ModelParameter::kRestitution, "restitution", "the impact's restitution e in [0, 1]",
     Rescoring::kSeverity},
    {ModelParameter::kMu, "mu", "the impact's friction limit mu >= 0 (the model's not null)",
     Rescoring::kSeverity},
    {ModelParameter::kL0Threshold, "l0_threshold",
     "vehicle_l0_mph: larger delta-v at or above it is L0 (vehicles only)", Rescoring::kReweight},
    {ModelParameter::kL1Threshold, "l1_threshold",
     "vehicle_l1_mph: larger delta-v at or above it is L1 (vehicles only)", Rescoring::kReweight},
    {ModelParameter::kVruL0Threshold, "vru_l0_threshold",
     "vru_l0_mph: contact speed above it is L0 (pedestrians, cyclists)", Rescoring::kReweight},
    {ModelParameter::kVruL1Threshold, "vru_l1_threshold",
     "vru_l1_mph: contact speed at or above it is L1 (pedestrians, cyclists)",
     Rescoring::kReweight},
    {ModelParameter::kHrtTilt, "hrt_tilt",
     "the fixed-timing HRT PMF's weights x exp(t * hrt), renormalised; t in [-10, 10] per "
     "second, > 0 slower (points stay)",
     Rescoring::kReweight},
}};

constexpr double kMaxTilt = 10;  // [1/s]: exp(10·HRT) stays finite for any plausible HRT

[[noreturn]] void fail(const std::string& field, std::string_view text, const std::string& why) {
  throw InputError("", 0, field, "'" + std::string(text) + "': " + why);
}

bool is_scale(ModelParameter p) {
  return p == ModelParameter::kHrtScale || p == ModelParameter::kDecelScale ||
         p == ModelParameter::kJerkScale || p == ModelParameter::kMarkkulaAlpha;
}

// A whole text that is one finite number, as a CSV cell is read (csv::parse_number).
std::optional<double> number_in(std::string_view text) {
  const csv::ParsedNumber parsed = csv::parse_number(text);
  if (!parsed.problem.empty()) return std::nullopt;
  return parsed.value;
}

std::vector<std::string_view> parameter_names() {
  std::vector<std::string_view> names;
  for (const ParameterInfo& p : kParameters) names.push_back(p.name);
  return names;
}

// The scope after '@' into `scope`; what is wrong with it otherwise.
std::string parse_scope(std::string_view text, ParameterScope& scope) {
  const std::size_t slash = text.find('/');
  const std::string_view type = text.substr(0, slash);
  std::vector<std::string_view> types;
  for (AgentType t : kAllAgentTypes) types.push_back(to_string(t));
  if (type != "*") {
    scope.responder = parse_agent_type(type);
    if (!scope.responder) {
      return "unknown agent type '" + std::string(type) +
             "' in the scope (allowed: " + join_names(types) + ", or * for any)" +
             did_you_mean(type, types);
    }
  }
  if (slash == std::string_view::npos) return "";
  const std::string_view group = text.substr(slash + 1);
  std::vector<std::string_view> groups;
  for (ConflictGroup g : kAllConflictGroups) groups.push_back(to_string(g));
  if (group != "*") {
    scope.group = parse_conflict_group(group);
    if (!scope.group) {
      return "unknown conflict group '" + std::string(group) +
             "' in the scope (allowed: " + join_names(groups) + ", or * for any)" +
             did_you_mean(group, groups);
    }
  }
  if (!scope.responder && !scope.group) return "the scope */* is all: leave it out";
  return "";
}

// The range any model allows ("" inside it).
std::string outside_range(ModelParameter p, double v) {
  if (is_scale(p) && !(v > 0)) return "a scale must be > 0";
  switch (p) {
    case ModelParameter::kInattentiveShare:
    case ModelParameter::kRestitution:
      if (v < 0 || v > 1) return "must lie in [0, 1]";
      break;
    case ModelParameter::kMu:
      if (v < 0) return "must be >= 0";
      break;
    case ModelParameter::kHrtTilt:
      if (std::abs(v) > kMaxTilt) return "must lie in [-10, 10] per second";
      break;
    case ModelParameter::kL0Threshold:
    case ModelParameter::kL1Threshold:
    case ModelParameter::kVruL0Threshold:
    case ModelParameter::kVruL1Threshold:
      if (!(v > 0)) return "a threshold must be > 0 mph";
      break;
    default:
      break;
  }
  return "";
}

template <typename F>
void for_each_grid(BehaviourModel& model, const ParameterScope& scope, F&& f) {
  for (auto& [key, response] : model.responders) {
    if (!scope.covers(key.first, key.second)) continue;
    f(response.grid, false);
    if (response.kinematic_grid) f(*response.kinematic_grid, true);
  }
}

// The attentive part of a grid of the model (README "Behaviour model YAML": the mixture is
// (1 − w)·attentive + w·(attentive delayed by each extra-delay bin), attentive block first).
std::vector<Reaction> attentive_part(const BehaviourModel& model,
                                     const std::vector<Reaction>& grid) {
  const double w = model.inattentive.weight;
  if (w == 0) return grid;
  const Pmf& extra = model.inattentive.extra_delay;
  const std::size_t blocks = extra.values.size() + (w < 1 ? 1 : 0);
  const std::size_t n = grid.size() / blocks;
  if (w < 1) {
    std::vector<Reaction> attentive(grid.begin(), grid.begin() + static_cast<std::ptrdiff_t>(n));
    for (Reaction& r : attentive) r.weight /= 1 - w;
    return attentive;
  }
  // Only delayed blocks: undo the one of largest probability.
  const std::size_t k = static_cast<std::size_t>(
      std::max_element(extra.probs.begin(), extra.probs.end()) - extra.probs.begin());
  std::vector<Reaction> attentive(grid.begin() + static_cast<std::ptrdiff_t>(k * n),
                                  grid.begin() + static_cast<std::ptrdiff_t>((k + 1) * n));
  for (Reaction& r : attentive) {
    r.extra_delay = 0;
    r.weight /= w * extra.probs[k];
  }
  return attentive;
}

// The smallest fixed-timing HRT of the responders in scope.
double smallest_hrt(const BehaviourModel& model, const ParameterScope& scope) {
  double least = std::numeric_limits<double>::infinity();
  for (const auto& [key, response] : model.responders) {
    if (!scope.covers(key.first, key.second)) continue;
    for (const Reaction& r : response.grid) least = std::min(least, r.timing);
  }
  return least;
}

}  // namespace

std::string_view to_string(Rescoring rescoring) {
  switch (rescoring) {
    case Rescoring::kReweight:
      return "reweight";
    case Rescoring::kSeverity:
      return "severity";
    case Rescoring::kKernel:
      return "kernel";
  }
  return "?";
}

std::span<const ParameterInfo> model_parameters() { return kParameters; }

const ParameterInfo& parameter_info(ModelParameter parameter) {
  return kParameters[static_cast<std::size_t>(parameter)];
}

bool ParameterScope::covers(AgentType responder_type, ConflictGroup conflict_group) const {
  return (!responder || *responder == responder_type) && (!group || *group == conflict_group);
}

std::string ParameterScope::text() const {
  if (!responder && !group) return "all";
  const std::string type = responder ? std::string(to_string(*responder)) : "*";
  return group ? type + "/" + std::string(to_string(*group)) : type;
}

std::vector<double> Variation::values() const {
  std::vector<double> v;
  for (int i = 0; i + 1 < count; ++i) v.push_back(lo + (hi - lo) * i / (count - 1));
  v.push_back(hi);
  return v;
}

std::string parse_target(std::string_view target, ModelParameter& parameter,
                         ParameterScope& scope) {
  const std::size_t at = target.find('@');
  const std::string_view name = target.substr(0, at);
  const std::vector<std::string_view> names = parameter_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    return "unknown parameter '" + std::string(name) + "' (allowed: " + join_names(names) + ")" +
           did_you_mean(name, names);
  }
  parameter = kParameters[static_cast<std::size_t>(it - names.begin())].parameter;
  scope = {};
  return at == std::string_view::npos ? "" : parse_scope(target.substr(at + 1), scope);
}

Variation parse_variation(std::string_view text, const std::string& field) {
  Variation v;
  v.text = std::string(text);
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos) {
    fail(field, text, "expected PARAM=LO:HI:N or PARAM@TYPE/GROUP=LO:HI:N");
  }
  if (const std::string why = parse_target(text.substr(0, eq), v.parameter, v.scope);
      !why.empty()) {
    fail(field, text, why);
  }
  const std::string_view name = parameter_info(v.parameter).name;

  std::string_view range = text.substr(eq + 1);
  std::array<std::string_view, 3> parts;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t colon = range.find(':');
    if ((i < 2) == (colon == std::string_view::npos)) {
      fail(field, text, "expected LO:HI:N after '=' (e.g. 0.8:1.2:5)");
    }
    parts[i] = range.substr(0, colon);
    range = i < 2 ? range.substr(colon + 1) : std::string_view();
  }
  const std::optional<double> lo = number_in(parts[0]), hi = number_in(parts[1]);
  if (!lo) fail(field, text, "LO '" + std::string(parts[0]) + "' is not a number");
  if (!hi) fail(field, text, "HI '" + std::string(parts[1]) + "' is not a number");
  int count = 0;
  const auto [end, ec] = std::from_chars(parts[2].data(), parts[2].data() + parts[2].size(), count);
  if (ec != std::errc() || end != parts[2].data() + parts[2].size()) {
    fail(field, text, "N '" + std::string(parts[2]) + "' is not a whole number");
  }
  if (!(*lo < *hi)) {
    fail(field, text, "LO " + number_text(*lo) + " must be below HI " + number_text(*hi));
  }
  if (count < 2 || count > kMaxValues) {
    fail(field, text,
         "N " + std::to_string(count) + " must be at least 2 and at most " +
             std::to_string(kMaxValues));
  }
  v.lo = *lo;
  v.hi = *hi;
  v.count = count;
  for (double end_value : {v.lo, v.hi}) {
    const std::string why = outside_range(v.parameter, end_value);
    if (!why.empty())
      fail(field, text, std::string(name) + " " + number_text(end_value) + ": " + why);
  }
  return v;
}

double model_value(const BehaviourModel& model, const Variation& variation,
                   const std::string& field) {
  const SeverityThresholds& t = model.severity.thresholds;
  switch (variation.parameter) {
    case ModelParameter::kHrtShift:
    case ModelParameter::kHrtTilt:
      return 0;
    case ModelParameter::kInattentiveShare:
      return model.inattentive.weight;
    case ModelParameter::kRestitution:
      return model.severity.restitution;
    case ModelParameter::kMu:
      if (!model.severity.mu) {
        fail(field, variation.text,
             "the model's mu is null (common tangential velocity), which has no value to vary "
             "around; give the model a mu");
      }
      return *model.severity.mu;
    case ModelParameter::kL0Threshold:
      return t.vehicle_l0_mph;
    case ModelParameter::kL1Threshold:
      return t.vehicle_l1_mph;
    case ModelParameter::kVruL0Threshold:
      return t.vru_l0_mph;
    case ModelParameter::kVruL1Threshold:
      return t.vru_l1_mph;
    default:
      return 1;  // the scales
  }
}

std::string inadmissible(const BehaviourModel& model, ModelParameter parameter,
                         const ParameterScope& scope, double value) {
  if (std::string why = outside_range(parameter, value); !why.empty()) return why;
  const SeverityThresholds& t = model.severity.thresholds;
  switch (parameter) {
    case ModelParameter::kHrtShift: {
      const double least = smallest_hrt(model, scope);
      if (std::isfinite(least) && least + value < 0) {
        return "makes the model's smallest HRT (" + number_text(least) + " s) negative";
      }
      return "";
    }
    case ModelParameter::kInattentiveShare:
      if (model.inattentive.extra_delay.values.empty()) {
        return "the model's inattentive mixture has no extra_delay distribution to weigh";
      }
      return "";
    case ModelParameter::kL0Threshold:
      return value > t.vehicle_l1_mph
                 ? ""
                 : "must stay above the model's vehicle_l1_mph " + number_text(t.vehicle_l1_mph);
    case ModelParameter::kL1Threshold:
      return value < t.vehicle_l0_mph
                 ? ""
                 : "must stay below the model's vehicle_l0_mph " + number_text(t.vehicle_l0_mph);
    case ModelParameter::kVruL0Threshold:
      return value >= t.vru_l1_mph
                 ? ""
                 : "must not fall below the model's vru_l1_mph " + number_text(t.vru_l1_mph);
    case ModelParameter::kVruL1Threshold:
      return value <= t.vru_l0_mph
                 ? ""
                 : "must not exceed the model's vru_l0_mph " + number_text(t.vru_l0_mph);
    default:
      return "";
  }
}

void check_variation(const BehaviourModel& model, const Variation& variation,
                     const std::string& field) {
  model_value(model, variation, field);
  const std::string_view name = parameter_info(variation.parameter).name;
  for (double value : {variation.lo, variation.hi}) {
    const std::string why = inadmissible(model, variation.parameter, variation.scope, value);
    if (!why.empty()) {
      fail(field, variation.text, std::string(name) + " " + number_text(value) + " " + why);
    }
  }
}

BehaviourModel varied_model(const BehaviourModel& model, ModelParameter parameter, double value,
                            const ParameterScope& scope) {
  BehaviourModel out = model;
  SeverityConfig& severity = out.severity;
  switch (parameter) {
    case ModelParameter::kHrtScale:
      for_each_grid(out, scope, [&](std::vector<Reaction>& grid, bool kinematic) {
        if (!kinematic)
          for (Reaction& r : grid) r.timing *= value;
      });
      break;
    case ModelParameter::kHrtShift:
      for_each_grid(out, scope, [&](std::vector<Reaction>& grid, bool kinematic) {
        if (!kinematic)
          for (Reaction& r : grid) r.timing += value;
      });
      break;
    case ModelParameter::kMarkkulaAlpha:
      for_each_grid(out, scope, [&](std::vector<Reaction>& grid, bool kinematic) {
        if (kinematic)
          for (Reaction& r : grid) r.timing *= value;
      });
      break;
    case ModelParameter::kDecelScale:
      for_each_grid(out, scope, [&](std::vector<Reaction>& grid, bool) {
        for (Reaction& r : grid) r.decel *= value;
      });
      break;
    case ModelParameter::kJerkScale:
      for_each_grid(out, scope, [&](std::vector<Reaction>& grid, bool) {
        for (Reaction& r : grid) r.jerk *= value;
      });
      break;
    case ModelParameter::kInattentiveShare:
      if (value == model.inattentive.weight) break;
      for_each_grid(out, scope, [&](std::vector<Reaction>& grid, bool) {
        grid = inattentive_mixture(attentive_part(model, grid), value,
                                   model.inattentive.extra_delay, false);
      });
      if (!scope.responder && !scope.group) out.inattentive.weight = value;
      break;
    case ModelParameter::kHrtTilt:
      for_each_grid(out, scope, [&](std::vector<Reaction>& grid, bool kinematic) {
        if (kinematic) return;
        std::vector<const Reaction*> points;
        for (const Reaction& r : grid) points.push_back(&r);
        const std::vector<double> weights = tilted_weights(points, value);
        for (std::size_t i = 0; i < grid.size(); ++i) grid[i].weight = weights[i];
      });
      break;
    case ModelParameter::kRestitution:
      severity.restitution = value;
      break;
    case ModelParameter::kMu:
      severity.mu = value;
      break;
    case ModelParameter::kL0Threshold:
      severity.thresholds.vehicle_l0_mph = value;
      break;
    case ModelParameter::kL1Threshold:
      severity.thresholds.vehicle_l1_mph = value;
      break;
    case ModelParameter::kVruL0Threshold:
      severity.thresholds.vru_l0_mph = value;
      break;
    case ModelParameter::kVruL1Threshold:
      severity.thresholds.vru_l1_mph = value;
      break;
  }
  return out;
}

std::optional<BehaviourModel> inattentive_carrier(const BehaviourModel& model) {
  const double w = model.inattentive.weight;
  if (w > 0 && w < 1) return std::nullopt;
  BehaviourModel out = model;
  for_each_grid(out, {}, [&](std::vector<Reaction>& grid, bool) {
    // At share 0 the grid is the attentive block; at 1 the delayed blocks.
    grid = inattentive_mixture(attentive_part(model, grid), w == 0 ? 1.0 : 0.0,
                               model.inattentive.extra_delay, false);
  });
  out.inattentive.weight = w == 0 ? 1.0 : 0.0;
  return out;
}

std::vector<double> mixture_weights(const BehaviourModel& model, const std::vector<Reaction>& grid,
                                    double w) {
  const std::vector<Reaction> mixed =
      inattentive_mixture(attentive_part(model, grid), w, model.inattentive.extra_delay, true);
  std::vector<double> weights;
  weights.reserve(mixed.size());
  for (const Reaction& r : mixed) weights.push_back(r.weight);
  return weights;
}

std::vector<double> tilted_weights(std::span<const Reaction* const> grid, double theta) {
  std::vector<double> weights;
  weights.reserve(grid.size());
  double sum = 0;
  for (const Reaction* r : grid) {
    weights.push_back(r->weight * std::exp(theta * r->timing));
    sum += weights.back();
  }
  for (double& w : weights) w /= sum;
  return weights;
}

}  // namespace fraccol::risk
