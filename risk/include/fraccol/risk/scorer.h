#pragma once
// Fractional collisions of one conflict (paper §3.4): every point of the responder's
// behaviour grid is rolled out, each collision mapped to a loss level, and the weights
// summed per level, P(Lx) = Σ weight·[level = Lx]. Every score also carries the
// no-reaction model (NRM) and the logged outcome.
#include <array>
#include <chrono>
#include <cstddef>
#include <span>
#include <vector>

#include "fraccol/risk/behaviour_model.h"
#include "fraccol/risk/conflict.h"
#include "fraccol/risk/rollout.h"
#include "fraccol/risk/rollout_kernel.h"

namespace fraccol::risk {

struct SeverityPmf {
  std::array<double, 4> p{0, 0, 0, 0};  ///< indexed by Level: L0, L1, L2, none

  double operator[](Level level) const { return p[static_cast<int>(level)]; }
  double& operator[](Level level) { return p[static_cast<int>(level)]; }
  /// Fractional collision fc = P(L0) + P(L1) + P(L2).
  double fc() const { return p[0] + p[1] + p[2]; }
  /// Level of largest probability (the more severe one on ties).
  Level most_probable() const;
  /// Most severe level with non-zero probability.
  Level most_severe() const;
};

/// Thread CPU time of each stage of score_conflict, accumulated over calls (benchmarks).
struct ScoreTimings {
  std::chrono::nanoseconds setup{0};     ///< rollout setup and the grid's motions
  std::chrono::nanoseconds kernel{0};    ///< first-hit kernels (baselines and grid)
  std::chrono::nanoseconds severity{0};  ///< contact refinement, crash severity, PMF
};

struct ScoreOptions {
  Kernel kernel = Kernel::kFast;
  RolloutOptions rollout;
  ScoreTimings* timings = nullptr;  ///< not owned; when set, score_conflict adds to it
  /// Further crash-severity settings to score on the same rollouts (`fraccol sensitivity`:
  /// restitution, μ): the setup and kernels run once, the severity stage once more for each.
  /// Not owned. Fills ConflictScore::under_severities.
  std::span<const SeverityConfig> also_severities;
};

/// What a conflict's grid sums to under another crash-severity setting.
struct SeverityVariantScore {
  SeverityPmf pmf;
  double p_unresolved = 0;
  double expected_injury_risk = 0;
};

/// Adds one grid point's outcome, of probability `weight`, to a grid's sums (a ConflictScore
/// or a SeverityVariantScore): the one reduction every score is summed by, in grid order.
template <typename Sums>
void add_outcome(Sums& sums, double weight, const RolloutOutcome& outcome) {
  sums.pmf[outcome.level] += weight;
  if (!outcome.resolved) sums.p_unresolved += weight;
  sums.expected_injury_risk += weight * outcome.injury_risk;
}

/// One grid point's rollout, for plots and inspection.
struct ScoredRollout {
  Reaction reaction;
  double hrt = 0;  ///< resolved reaction time after PoR [s]; +∞ when it never reacts
  RolloutOutcome outcome;
};

struct ConflictScore {
  /// P(L0), P(L1), P(L2), P(none); an unresolved rollout (resolution.h) is in P(none).
  SeverityPmf pmf;
  /// The weight of the grid's rollouts that could not be resolved: no contact by PoR +
  /// horizon, but one still possible after it. Part of pmf[kNone], never of fc.
  double p_unresolved = 0;
  double expected_injury_risk = 0;  ///< Σ weight·injury_risk over colliding rollouts
  RolloutOutcome nrm;               ///< no-reaction model
  RolloutOutcome logged;            ///< both agents as logged
  bool kinematic_timing = false;    ///< Markkula-2016 timing was applicable and used
  std::vector<ScoredRollout> rollouts;  ///< filled only when requested
  /// One per ScoreOptions::also_severities, in its order: the same sums as score_conflict
  /// with the model's severity replaced by that setting gives, bit for bit.
  std::vector<SeverityVariantScore> under_severities;
};

ConflictScore score_conflict(const ConflictCase& conflict, const BehaviourModel& model,
                             const ScoreOptions& options, bool keep_rollouts = false);

/// The conflict scored under each of several responder models with one crash-severity
/// setting (`fraccol sensitivity`'s kernel parameters: HRT, jerk, deceleration, α change
/// only the response grid), the rollout windows, the fast kernel's blocked intervals, the
/// two baselines and the outcomes shared by rollouts built once for all of them. Score r
/// equals score_conflict under a model with `severity` and responses[r] for this conflict,
/// bit for bit (score_conflict is this with one response).
std::vector<ConflictScore> score_responses(const ConflictCase& conflict,
                                           const SeverityConfig& severity,
                                           std::span<const ResponseModel* const> responses,
                                           const ScoreOptions& options,
                                           bool keep_rollouts = false);

/// Markkula et al. 2016 brake onset: t_B = t_0.2 + α·(t_C − t_0.2), where t_0.2 is the
/// first sample at which the looming τ⁻¹ = closing speed / gap of the no-reaction responder
/// reaches 0.2 s⁻¹, and t_C its collision time. Returns t_0.2, or a negative value when
/// looming never reaches 0.2 s⁻¹ before t_C.
double markkula_t02(const RolloutSetup& setup, const ResponderMotion& nrm, double t_collision);

}  // namespace fraccol::risk
