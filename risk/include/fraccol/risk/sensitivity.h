#pragma once
// One-at-a-time sensitivity of Σ fractional collisions to the model (issue 15): every
// variation (model_variation.h) is evaluated at its N values and at two probes around the
// model's value, the other parameters at the model's values, summed over conflicts added one
// at a time in a fixed order. A weight-only change (inattentive share, thresholds) reweights
// or re-levels the stored outcomes of the model's own rollouts; an impact change
// (restitution, μ) re-runs only the severity stage, inside the model's own scoring of the
// conflict (ScoreOptions::also_severities); any other runs the scoring again with the
// changed model (all of a conflict's changed models at once, score_responses: one setup of
// its windows and kernel). A value equal to the model's (within 1e-12, relative) is the
// model's own score, so every sweep holds the plain score exactly there.
#include <cstddef>
#include <optional>
#include <vector>

#include "fraccol/risk/aggregate.h"
#include "fraccol/risk/behaviour_model.h"
#include "fraccol/risk/conflict.h"
#include "fraccol/risk/model_variation.h"
#include "fraccol/risk/scorer.h"

namespace fraccol::risk {

/// Sums over conflicts of what a score gives per level.
struct SweepTotals {
  LevelSums fc;            ///< Σ P(Lx)
  double unresolved = 0;   ///< Σ p_unresolved
  double injury_risk = 0;  ///< Σ expected injury risk
  /// A ConflictScore or a SeverityVariantScore.
  template <typename Score>
  void add(const Score& score) {
    fc.add(score.pmf);
    unresolved += score.p_unresolved;
    injury_risk += score.expected_injury_risk;
  }
};

/// One evaluation point of a variation.
struct SweepPoint {
  double value = 0;
  bool model_value = false;  ///< the model's own value: the plain score
  SweepTotals totals;
};

/// The elasticity's difference quotient around the model's value v0: probes at v0 ± h with
/// h = 5 % of |v0| (0.05 in the parameter's unit when v0 = 0); where v0 − h (v0 + h) is not
/// admissible the model's value stands in for it (a one-sided difference).
inline constexpr double kProbeStep = 0.05;

struct VariationResult {
  Variation variation;
  double model_value = 0;
  Rescoring rescoring = Rescoring::kKernel;  ///< what the parameter needs (model_variation.h)
  Rescoring method = Rescoring::kKernel;     ///< what was done (kKernel also under --no-reweight)
  std::size_t conflicts_in_scope = 0;
  std::vector<SweepPoint> points;  ///< the N values
  SweepPoint below, above;         ///< the probes (model_value flags the one-sided side)
};

struct SensitivityOptions {
  ScoreOptions score;
  /// false: every value scored in full, weight-only changes too (the same numbers, bit for
  /// bit; for checking).
  bool reweight = true;
};

class SensitivitySweep {
 public:
  /// Checks every variation against the model (check_variation: InputError naming `field`).
  SensitivitySweep(const BehaviourModel& model, std::vector<Variation> variations,
                   const SensitivityOptions& options, const std::string& field = "--vary");
  ~SensitivitySweep();
  SensitivitySweep(const SensitivitySweep&) = delete;
  SensitivitySweep& operator=(const SensitivitySweep&) = delete;

  /// The options to score the model's own conflicts with: options.score with the severity
  /// settings of the severity-only variations (valid while the sweep lives).
  ScoreOptions base_options() const;

  /// Adds one conflict and its score under the model, with its rollouts kept:
  /// score_conflict(conflict, model, base_options(), true); std::invalid_argument otherwise.
  void add(const ConflictCase& conflict, const ConflictScore& base);

  const SweepTotals& base() const { return base_; }
  std::size_t conflicts() const { return conflicts_; }
  const std::vector<VariationResult>& results() const { return results_; }

 private:
  struct Prepared;  // per variation: the changed models, the carrier
  bool in_scope(std::size_t v, const ConflictCase& conflict) const;
  /// Adds the conflict to variation v; its kernel points take their scores from `rescored`
  /// (score_responses of every variation's changed models, in order), advancing it.
  void add_to(std::size_t v, const ConflictCase& conflict, const ConflictScore& base,
              std::vector<ConflictScore>::const_iterator& rescored);

  const BehaviourModel& model_;
  SensitivityOptions options_;
  std::vector<VariationResult> results_;
  std::vector<Prepared> prepared_;
  std::vector<SeverityConfig> severities_;  ///< of every severity-only point, in order
  SweepTotals base_;
  std::size_t conflicts_ = 0;
};

/// Σ P(L0), Σ P(L1), Σ P(L2) for `which` 0, 1, 2; Σ fc for 3.
double level_total(const SweepTotals& totals, std::size_t which);

/// The derivative of a level's sum at the model's value v0 and the elasticity
/// (dF/dv)·v0/F, from the probes: (F(above) − F(below)) / (above − below).
struct Elasticity {
  std::optional<double> slope;       ///< nullopt when no probe could move off v0
  std::optional<double> elasticity;  ///< nullopt also when v0 = 0 or F(v0) = 0
  bool central = false;              ///< both probes off v0 (else one-sided)
};
Elasticity elasticity(const VariationResult& result, const SweepTotals& base, std::size_t which);

/// Relative size below which two sums count as equal (a reordered sum of the same
/// probabilities, e.g. Σ fc when only thresholds move).
inline constexpr double kSumRounding = 1e-12;

/// max − min of a level's sum (`which` as level_total) over the N values; 0 when within
/// kSumRounding of the larger.
double swing(const VariationResult& result, std::size_t which);

/// The tornado: indices of `results` by decreasing swing of Σ fc, ties by the swing of
/// Σ P(L0), then in the order given.
std::vector<std::size_t> tornado_order(const std::vector<VariationResult>& results);

/// The model's rollouts of a conflict at every point of the inattentive mixture (attentive
/// block, then the delayed blocks; mixture_weights' layout): `base` (the model's own score,
/// rollouts kept) joined with the missing component's rollouts, scored under `carrier`
/// (inattentive_carrier); `base` itself when there is no carrier.
ConflictScore all_share_rollouts(const BehaviourModel& model,
                                 const std::optional<BehaviourModel>& carrier,
                                 const ConflictCase& conflict, const ConflictScore& base,
                                 const ScoreOptions& options);

/// The score of a conflict from the stored outcomes of `rollouts` (score_conflict with
/// keep_rollouts) with each grid point weighing `weights[i]` (nullopt: its own weight) and,
/// when `thresholds` is given, each collision re-levelled under them (`vru`: the conflict
/// has a pedestrian or cyclist). Summed in grid order as score_conflict sums, so that it
/// equals, bit for bit, scoring the model those weights and thresholds belong to.
ConflictScore reweighted_score(const ConflictScore& stored, const std::vector<double>* weights,
                               const SeverityThresholds* thresholds, bool vru);

}  // namespace fraccol::risk
