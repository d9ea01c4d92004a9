#include "fraccol/risk/model_prior.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "fraccol/risk/error.h"
#include "fraccol/risk/message_text.h"
#include "fraccol/risk/sensitivity.h"
#include "fraccol/risk/input_file.h"
#include "fraccol/risk/yaml_reader.h"

namespace fraccol::risk {
namespace {

constexpr std::size_t kMaxDraws = 100'000;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A list of exactly two numbers, e.g. [mean, sd].
std::pair<double, double> pair(const Reader& reader, const Field& field) {
  const std::vector<Field> values = reader.elements(field, 2);
  return {reader.number(values[0]), reader.number(values[1])};
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

// The support [lo, hi] of an entry's draws (the clip's, or the family's own).
std::pair<double, double> support(const PriorEntry& e) {
  if (e.family == PriorFamily::kUniform) return {e.a, e.b};
  if (e.clip) return *e.clip;
  if (e.family == PriorFamily::kLognormal) return {std::numeric_limits<double>::denorm_min(), kInf};
  return {-kInf, kInf};
}

PriorEntry entry(const Reader& reader, const std::string& key, const Field& field,
                 const BehaviourModel& model) {
  PriorEntry e;
  e.key = key;
  if (const std::string why = parse_target(key, e.parameter, e.scope); !why.empty()) {
    reader.fail(field, why);
  }
  if (e.parameter == ModelParameter::kHrtTilt) {
    reader.fail(field, "hrt_tilt is not accepted in a prior (only by --vary)");
  }
  static constexpr std::array<std::string_view, 4> kKeys = {"uniform", "normal", "lognormal",
                                                            "clip"};
  const auto keys = reader.entries(field, kKeys);
  std::vector<const Field*> families;
  for (const auto& [k, n] : keys) {
    if (k != "clip") families.push_back(&n);
  }
  if (families.size() != 1) {
    reader.fail(field,
                "give exactly one of uniform: [lo, hi], normal: [mean, sd], "
                "lognormal: [mu, sigma]");
  }
  const Field& family = *families.front();
  const std::string name = family.path.substr(family.path.rfind('.') + 1);
  e.family = name == "uniform"  ? PriorFamily::kUniform
             : name == "normal" ? PriorFamily::kNormal
                                : PriorFamily::kLognormal;
  std::tie(e.a, e.b) = pair(reader, family);
  if (e.family == PriorFamily::kUniform && !(e.a < e.b)) {
    reader.fail(family, "uniform needs lo < hi, got " + number_text(e.a) + ", " + number_text(e.b));
  }
  if (e.family != PriorFamily::kUniform && !(e.b > 0)) {
    reader.fail(family, "sigma must be > 0, got " + number_text(e.b));
  }
  if (const Field* clip = find(keys, "clip")) {
    if (e.family == PriorFamily::kUniform) reader.fail(*clip, "a uniform needs no clip");
    e.clip = pair(reader, *clip);
    if (!(e.clip->first < e.clip->second)) reader.fail(*clip, "clip needs lo < hi");
    const double mu = e.a, sd = e.b;
    const auto z = [&](double x) {
      return e.family == PriorFamily::kNormal ? (x - mu) / sd
                                              : (x > 0 ? (std::log(x) - mu) / sd : -kInf);
    };
    if (!(normal_cdf(z(e.clip->second)) - normal_cdf(z(e.clip->first)) > 1e-12)) {
      reader.fail(*clip, "the clip holds no probability mass of the distribution");
    }
  }
  const auto [lo, hi] = support(e);
  for (double end : {lo, hi}) {
    const std::string why = inadmissible(model, e.parameter, e.scope, end);
    if (!why.empty()) {
      reader.fail(family, "can draw " + number_text(end) + ", where " +
                              std::string(parameter_info(e.parameter).name) + " " + why +
                              (e.family == PriorFamily::kUniform ? "" : "; clip it"));
    }
  }
  return e;
}

// Inverse CDF of an entry at u ∈ [0, 1).
double inverse(const PriorEntry& e, double u) {
  if (e.family == PriorFamily::kUniform) return e.a + (e.b - e.a) * u;
  const bool log = e.family == PriorFamily::kLognormal;
  const auto z = [&](double x) {
    return log ? (x > 0 ? (std::log(x) - e.a) / e.b : -kInf) : (x - e.a) / e.b;
  };
  double lo_z = -9, hi_z = 9;  // Φ(±9) is 0 and 1 to double precision
  if (e.clip) {
    lo_z = std::max(lo_z, z(e.clip->first));
    hi_z = std::min(hi_z, z(e.clip->second));
  }
  const double target = normal_cdf(lo_z) + u * (normal_cdf(hi_z) - normal_cdf(lo_z));
  for (int i = 0; i < 200 && hi_z - lo_z > 1e-13; ++i) {
    const double mid = 0.5 * (lo_z + hi_z);
    (normal_cdf(mid) < target ? lo_z : hi_z) = mid;
  }
  const double x = e.a + e.b * 0.5 * (lo_z + hi_z);
  double value = log ? std::exp(x) : x;
  if (e.clip) value = std::clamp(value, e.clip->first, e.clip->second);
  return value;
}

bool reweightable(ModelParameter p) { return parameter_info(p).rescoring == Rescoring::kReweight; }

bool is_grid(ModelParameter p) {
  return parameter_info(p).rescoring == Rescoring::kKernel ||
         p == ModelParameter::kInattentiveShare;
}

}  // namespace

ModelPrior parse_model_prior(const std::string& yaml, const std::string& name,
                             const BehaviourModel& model) {
  const YAML::Node root = load_yaml_document(yaml, name, "prior");
  const Reader reader(name);
  static constexpr std::array<std::string_view, 3> kKeys = {"draws", "seed", "parameters"};
  const Entries top = reader.entries({root, "", line_of(root)}, kKeys);
  ModelPrior prior;
  prior.file = name;
  const Field* draws = find(top, "draws");
  if (!draws) throw InputError(name, 0, "draws", "the prior needs 'draws: K' (1 … 100000)");
  const double k = reader.number(*draws);
  if (k < 1 || k > static_cast<double>(kMaxDraws) || k != std::floor(k)) {
    reader.fail(*draws, "draws must be a whole number in 1 … 100000, got " + number_text(k));
  }
  prior.draws = static_cast<std::size_t>(k);
  if (const Field* seed = find(top, "seed")) {
    const double s = reader.number(*seed);
    if (s < 0 || s != std::floor(s) || s > 9e15)
      reader.fail(*seed, "seed must be a whole number ≥ 0");
    prior.seed = static_cast<std::uint64_t>(s);
  }
  const Field* parameters = find(top, "parameters");
  if (!parameters) throw InputError(name, 0, "parameters", "the prior names no parameters");
  for (const auto& [key, field] : reader.entries(*parameters, {})) {
    PriorEntry e = entry(reader, key, field, model);
    for (const PriorEntry& other : prior.entries) {
      const bool types = !e.scope.responder || !other.scope.responder ||
                         *e.scope.responder == *other.scope.responder;
      const bool groups =
          !e.scope.group || !other.scope.group || *e.scope.group == *other.scope.group;
      if (e.parameter == other.parameter && types && groups) {
        reader.fail(field,
                    "'" + key + "' and '" + other.key +
                        "' both cover some conflicts; give each parameter once per conflict");
      }
    }
    prior.entries.push_back(std::move(e));
  }
  if (prior.entries.empty()) reader.fail(*parameters, "the prior names no parameters");
  return prior;
}

ModelPrior load_model_prior(const std::filesystem::path& file, const BehaviourModel& model) {
  return parse_model_prior(read_text(file, "prior file"), file.string(), model);
}

std::vector<std::vector<double>> draw_prior(const ModelPrior& prior) {
  std::mt19937_64 rng(prior.seed);
  std::vector<std::vector<double>> draws(prior.draws);
  for (std::vector<double>& d : draws) {
    for (const PriorEntry& e : prior.entries) {
      d.push_back(inverse(e, static_cast<double>(rng() >> 11) * 0x1.0p-53));
    }
  }
  return draws;
}

double quantile(std::vector<double>& values, double p) {
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * p;
  const std::size_t i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= values.size()) return values.back();
  return values[i] + (h - static_cast<double>(i)) * (values[i + 1] - values[i]);
}

PriorSweep::PriorSweep(const BehaviourModel& model, ModelPrior prior, const ScoreOptions& options)
    : model_(model), prior_(std::move(prior)), options_(options) {
  values_ = draw_prior(prior_);
  sums_.resize(values_.size());
  reweighted_ = std::all_of(prior_.entries.begin(), prior_.entries.end(),
                            [](const PriorEntry& e) { return reweightable(e.parameter); });
  const bool share = std::any_of(
      prior_.entries.begin(), prior_.entries.end(),
      [](const PriorEntry& e) { return e.parameter == ModelParameter::kInattentiveShare; });
  if (reweighted_ && share) carrier_ = inattentive_carrier(model);
  if (reweighted_) return;
  grid_only_ = std::all_of(prior_.entries.begin(), prior_.entries.end(),
                           [](const PriorEntry& e) { return is_grid(e.parameter); });
  for (const std::vector<double>& d : values_) {
    BehaviourModel m = model;
    for (std::size_t i = 0; i < prior_.entries.size(); ++i) {
      const PriorEntry& e = prior_.entries[i];
      if (is_grid(e.parameter)) m = varied_model(m, e.parameter, d[i], e.scope);
    }
    models_.push_back(std::move(m));
  }
}

PriorSweep::~PriorSweep() = default;

void PriorSweep::add(const ConflictCase& conflict, const ConflictScore& base) {
  const ConflictGroup group = group_of(conflict.type);
  const bool vru = is_vulnerable(conflict.initiator.type) || is_vulnerable(conflict.responder.type);
  std::optional<ConflictScore> joined;
  if (carrier_) joined = all_share_rollouts(model_, carrier_, conflict, base, options_);
  const ConflictScore& carrier = joined ? *joined : base;
  if (grid_only_) {  // every draw keeps the model's severity: one setup for all their grids
    std::vector<const ResponseModel*> responses;
    for (const BehaviourModel& m : models_) responses.push_back(&m.response(conflict.responder.type, group));
    const std::vector<ConflictScore> scores =
        score_responses(conflict, model_.severity, responses, options_);
    for (std::size_t d = 0; d < scores.size(); ++d) sums_[d].add(scores[d].pmf);
    return;
  }
  for (std::size_t d = 0; d < values_.size(); ++d) {
    // The severity settings and share of the entries that cover this conflict, in file order.
    BehaviourModel severity_only;
    severity_only.severity = model_.severity;
    std::optional<double> share;
    for (std::size_t i = 0; i < prior_.entries.size(); ++i) {
      const PriorEntry& e = prior_.entries[i];
      if (!e.scope.covers(conflict.responder.type, group)) continue;
      if (e.parameter == ModelParameter::kInattentiveShare) share = values_[d][i];
      if (!is_grid(e.parameter)) {
        severity_only = varied_model(severity_only, e.parameter, values_[d][i]);
      }
    }
    if (reweighted_) {
      std::vector<double> weights;
      if (share) {
        const ResponseModel& response = model_.response(conflict.responder.type, group);
        weights = mixture_weights(
            model_, carrier.kinematic_timing ? *response.kinematic_grid : response.grid, *share);
      }
      const ConflictScore& stored = share ? carrier : base;
      sums_[d].add(reweighted_score(stored, share ? &weights : nullptr,
                                    &severity_only.severity.thresholds, vru)
                       .pmf);
      continue;
    }
    BehaviourModel& m = models_[d];
    m.severity = severity_only.severity;
    sums_[d].add(score_conflict(conflict, m, options_, false).pmf);
  }
}

}  // namespace fraccol::risk
