#include "fraccol/risk/sensitivity.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace fraccol::risk {
namespace {

bool is_threshold(ModelParameter p) {
  return p == ModelParameter::kL0Threshold || p == ModelParameter::kL1Threshold ||
         p == ModelParameter::kVruL0Threshold || p == ModelParameter::kVruL1Threshold;
}

// Equal to the model's value up to the rounding of LO + (HI − LO)·i/(N − 1).
bool same_value(double value, double model_value) {
  return std::abs(value - model_value) <= 1e-12 * std::max(1.0, std::abs(model_value));
}

SweepPoint point_at(double value, double model_value) {
  SweepPoint p;
  p.model_value = same_value(value, model_value);
  p.value = p.model_value ? model_value : value;
  return p;
}

RolloutOutcome relevelled(RolloutOutcome o, const SeverityThresholds* thresholds, bool vru) {
  if (thresholds && o.collision)
    o.level = collision_level(vru, o.contact_speed, o.delta_v, *thresholds);
  return o;
}

bool has_vru(const ConflictCase& conflict) {
  return is_vulnerable(conflict.initiator.type) || is_vulnerable(conflict.responder.type);
}

}  // namespace


ConflictScore reweighted_score(const ConflictScore& stored, const std::vector<double>* weights,
                               const SeverityThresholds* thresholds, bool vru) {
  ConflictScore score;
  score.nrm = relevelled(stored.nrm, thresholds, vru);
  score.logged = relevelled(stored.logged, thresholds, vru);
  score.kinematic_timing = stored.kinematic_timing;
  for (std::size_t i = 0; i < stored.rollouts.size(); ++i) {
    const ScoredRollout& r = stored.rollouts[i];
    const double weight = weights ? (*weights)[i] : r.reaction.weight;
    add_outcome(score, weight, relevelled(r.outcome, thresholds, vru));
  }
  return score;
}

struct SensitivitySweep::Prepared {
  /// Per evaluation point (the N values, then below, above): the changed model where it is
  /// scored in full, else nullopt.
  std::vector<std::optional<BehaviourModel>> models;
  /// Per evaluation point: the thresholds a re-levelling uses.
  std::vector<SeverityThresholds> thresholds;
  /// Per evaluation point of a severity-only variation: its index in severities_.
  std::vector<std::size_t> severity;
  /// The inattentive share's missing component (inattentive_carrier).
  std::optional<BehaviourModel> carrier;
};

SensitivitySweep::SensitivitySweep(const BehaviourModel& model, std::vector<Variation> variations,
                                   const SensitivityOptions& options, const std::string& field)
    : model_(model), options_(options) {
  // Severity settings alone, to learn a threshold's effect without copying the grids.
  BehaviourModel severity_only;
  severity_only.severity = model.severity;
  for (Variation& variation : variations) {
    check_variation(model, variation, field);
    VariationResult result;
    result.model_value = model_value(model, variation, field);
    result.rescoring = parameter_info(variation.parameter).rescoring;
    result.method = options.reweight ? result.rescoring : Rescoring::kKernel;
    const double v0 = result.model_value;
    for (double value : variation.values()) result.points.push_back(point_at(value, v0));
    const double h = v0 == 0 ? kProbeStep : kProbeStep * std::abs(v0);
    const auto probe = [&](double value) {
      return inadmissible(model, variation.parameter, variation.scope, value).empty()
                 ? point_at(value, v0)
                 : point_at(v0, v0);
    };
    result.below = probe(v0 - h);
    result.above = probe(v0 + h);
    Prepared prepared;
    std::vector<const SweepPoint*> points;
    for (const SweepPoint& p : result.points) points.push_back(&p);
    points.push_back(&result.below);
    points.push_back(&result.above);
    for (const SweepPoint* p : points) {
      const bool full = !p->model_value && result.method == Rescoring::kKernel;
      prepared.models.push_back(
          full ? std::optional(varied_model(model, variation.parameter, p->value)) : std::nullopt);
      const SeverityConfig severity =
          varied_model(severity_only, variation.parameter, p->value).severity;
      prepared.thresholds.push_back(severity.thresholds);
      prepared.severity.push_back(severities_.size());
      if (result.method == Rescoring::kSeverity) severities_.push_back(severity);
    }
    if (result.method == Rescoring::kReweight &&
        variation.parameter == ModelParameter::kInattentiveShare) {
      prepared.carrier = inattentive_carrier(model);
    }
    result.variation = std::move(variation);
    results_.push_back(std::move(result));
    prepared_.push_back(std::move(prepared));
  }
}

SensitivitySweep::~SensitivitySweep() = default;

ScoreOptions SensitivitySweep::base_options() const {
  ScoreOptions options = options_.score;
  options.also_severities = severities_;
  return options;
}

void SensitivitySweep::add(const ConflictCase& conflict, const ConflictScore& base) {
  // Reweighting reads the stored rollouts, the severity variants their sums: a score
  // without them would add zeros silently.
  if (base.under_severities.size() != severities_.size() || base.rollouts.empty()) {
    throw std::invalid_argument("SensitivitySweep::add: conflict '" + conflict.scene_id +
                                "' not scored with base_options() and its rollouts kept");
  }
  ++conflicts_;
  base_.add(base);
  // Every point of every variation of a grid parameter (which moves only the response
  // grid), scored together: they share the conflict's windows, kernel intervals and
  // baselines (score_responses). Others scored in full (--no-reweight) change the severity.
  const ConflictGroup group = group_of(conflict.type);
  std::vector<const ResponseModel*> responses;
  for (std::size_t v = 0; v < results_.size(); ++v) {
    if (!in_scope(v, conflict) || results_[v].rescoring != Rescoring::kKernel) continue;
    for (const std::optional<BehaviourModel>& m : prepared_[v].models) {
      if (m) responses.push_back(&m->response(conflict.responder.type, group));
    }
  }
  const std::vector<ConflictScore> rescored =
      responses.empty() ? std::vector<ConflictScore>()
                        : score_responses(conflict, model_.severity, responses, options_.score);
  auto next = rescored.begin();
  for (std::size_t v = 0; v < results_.size(); ++v) add_to(v, conflict, base, next);
}

bool SensitivitySweep::in_scope(std::size_t v, const ConflictCase& conflict) const {
  return results_[v].variation.scope.covers(conflict.responder.type, group_of(conflict.type));
}

void SensitivitySweep::add_to(std::size_t v, const ConflictCase& conflict,
                              const ConflictScore& base,
                              std::vector<ConflictScore>::const_iterator& rescored) {
  VariationResult& result = results_[v];
  const Prepared& prepared = prepared_[v];
  std::vector<SweepPoint*> points;
  for (SweepPoint& p : result.points) points.push_back(&p);
  points.push_back(&result.below);
  points.push_back(&result.above);
  const ConflictGroup group = group_of(conflict.type);
  if (!in_scope(v, conflict)) {
    for (SweepPoint* p : points) p->totals.add(base);
    return;
  }
  ++result.conflicts_in_scope;
  const bool vru = has_vru(conflict);
  const bool share = result.variation.parameter == ModelParameter::kInattentiveShare;
  std::optional<ConflictScore> joined;
  if (result.method == Rescoring::kReweight && share && prepared.carrier) {
    joined = all_share_rollouts(model_, prepared.carrier, conflict, base, options_.score);
  }
  const ConflictScore& carrier = joined ? *joined : base;
  for (std::size_t k = 0; k < points.size(); ++k) {
    SweepPoint& p = *points[k];
    if (p.model_value) {
      p.totals.add(base);
    } else if (result.method == Rescoring::kKernel) {
      p.totals.add(result.rescoring == Rescoring::kKernel
                       ? *rescored++  // prepared.models[k]'s, in the order add() listed them
                       : score_conflict(conflict, *prepared.models[k], options_.score, false));
    } else if (result.method == Rescoring::kSeverity) {
      p.totals.add(base.under_severities[prepared.severity[k]]);
    } else if (is_threshold(result.variation.parameter)) {
      p.totals.add(reweighted_score(base, nullptr, &prepared.thresholds[k], vru));
    } else if (result.variation.parameter == ModelParameter::kHrtTilt) {
      // The tilt moves only fixed-timing grids: a Markkula-timed score stays the model's.
      if (base.kinematic_timing) {
        p.totals.add(base);
        continue;
      }
      std::vector<const Reaction*> grid;
      for (const ScoredRollout& r : base.rollouts) grid.push_back(&r.reaction);
      const std::vector<double> weights = tilted_weights(grid, p.value);
      p.totals.add(reweighted_score(base, &weights, nullptr, vru));
    } else {
      const ResponseModel& response = model_.response(conflict.responder.type, group);
      const std::vector<Reaction>& grid =
          carrier.kinematic_timing ? *response.kinematic_grid : response.grid;
      const std::vector<double> weights = mixture_weights(model_, grid, p.value);
      p.totals.add(reweighted_score(carrier, &weights, nullptr, vru));
    }
  }
}

ConflictScore all_share_rollouts(const BehaviourModel& model,
                                 const std::optional<BehaviourModel>& carrier,
                                 const ConflictCase& conflict, const ConflictScore& base,
                                 const ScoreOptions& options) {
  if (!carrier) return base;
  ScoreOptions plain = options;
  plain.also_severities = {};
  const ConflictScore missing = score_conflict(conflict, *carrier, plain, true);
  ConflictScore joined = base;
  const bool attentive_missing = model.inattentive.weight == 1;
  joined.rollouts = attentive_missing ? missing.rollouts : base.rollouts;
  const std::vector<ScoredRollout>& rest = attentive_missing ? base.rollouts : missing.rollouts;
  joined.rollouts.insert(joined.rollouts.end(), rest.begin(), rest.end());
  return joined;
}

double level_total(const SweepTotals& totals, std::size_t which) {
  return which < 3 ? totals.fc.by_level[which] : totals.fc.total();
}

Elasticity elasticity(const VariationResult& result, const SweepTotals& base, std::size_t which) {
  Elasticity e;
  const double dv = result.above.value - result.below.value;
  if (dv <= 0) return e;
  e.central = !result.below.model_value && !result.above.model_value;
  const double hi = level_total(result.above.totals, which);
  const double lo = level_total(result.below.totals, which);
  const bool equal = std::abs(hi - lo) <= kSumRounding * std::max(std::abs(lo), std::abs(hi));
  e.slope = equal ? 0.0 : (hi - lo) / dv;
  const double f = level_total(base, which);
  if (result.model_value != 0 && f != 0) e.elasticity = *e.slope * result.model_value / f;
  return e;
}

double swing(const VariationResult& result, std::size_t which) {
  if (result.points.empty()) return 0;
  double lo = level_total(result.points.front().totals, which), hi = lo;
  for (const SweepPoint& p : result.points) {
    lo = std::min(lo, level_total(p.totals, which));
    hi = std::max(hi, level_total(p.totals, which));
  }
  // Sums of the same probabilities in another grouping differ in their last bits.
  return hi - lo <= kSumRounding * std::max(std::abs(lo), std::abs(hi)) ? 0 : hi - lo;
}

std::vector<std::size_t> tornado_order(const std::vector<VariationResult>& results) {
  std::vector<std::size_t> order(results.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double ta = swing(results[a], 3), tb = swing(results[b], 3);
    if (ta != tb) return ta > tb;
    return swing(results[a], 0) > swing(results[b], 0);
  });
  return order;
}

}  // namespace fraccol::risk
