#pragma once
// Model uncertainty (issue 15, `fraccol sensitivity --prior FILE`): a distribution per model
// quantity (model_variation.h), K seeded draws of all of them at once, and Σ fc per level
// under each drawn model, summarised as a median and a 90 % interval over the draws — the
// spread that comes from not knowing the model, apart from the scene-resampling interval of
// `fraccol verify`. The file:
//
//   draws: 200          K, 1 … 100000
//   seed: 1             optional (1)
//   parameters:         PARAM[@TYPE[/GROUP]] as --vary names them (not hrt_tilt), each one of
//     hrt_scale: {lognormal: [0, 0.1]}                 mu, sigma of ln x (sigma > 0)
//     decel_scale: {normal: [1, 0.1], clip: [0.6, 1.4]} mean, sd (> 0); clip optional
//     inattentive_share: {uniform: [0, 0.3]}            lo < hi
//
// A distribution is proper when its parameters are (sigma > 0, lo < hi, a clip with
// lo < hi holding probability mass) and every value it can draw is one the model can take
// (inadmissible(): an unclipped normal never is). One parameter may be given for several
// scopes (hrt_scale@passenger, hrt_scale@truck) that do not overlap.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fraccol/risk/aggregate.h"
#include "fraccol/risk/behaviour_model.h"
#include "fraccol/risk/model_variation.h"
#include "fraccol/risk/scorer.h"

namespace fraccol::risk {

enum class PriorFamily { kUniform, kNormal, kLognormal };

struct PriorEntry {
  std::string key;  ///< as the file gives it
  ModelParameter parameter = ModelParameter::kHrtScale;
  ParameterScope scope;
  PriorFamily family = PriorFamily::kUniform;
  double a = 0, b = 1;  ///< uniform: lo, hi; normal: mean, sd; lognormal: mu, sigma of ln x
  std::optional<std::pair<double, double>> clip;
};

struct ModelPrior {
  std::string file;
  std::size_t draws = 0;
  std::uint64_t seed = 1;
  std::vector<PriorEntry> entries;
};

/// Reads and checks a prior against the model; InputError naming the file, line and key
/// path (`parameters.hrt_scale.normal[1]`) on anything improper.
ModelPrior load_model_prior(const std::filesystem::path& file, const BehaviourModel& model);
ModelPrior parse_model_prior(const std::string& yaml, const std::string& name,
                             const BehaviourModel& model);

/// The K draws, each a value per entry: a uniform on [0, 1) from the top 53 bits of
/// std::mt19937_64 (fully specified by the standard, so the same on every platform) put
/// through the inverse CDF (truncated to the clip; the normal's by bisection on erfc).
std::vector<std::vector<double>> draw_prior(const ModelPrior& prior);

/// Quantile p of `values` (sorted in place), linear between order statistics:
/// x[⌊h⌋] + (h − ⌊h⌋)·(x[⌊h⌋+1] − x[⌊h⌋]) with h = (K − 1)·p.
double quantile(std::vector<double>& values, double p);

/// Σ per level under every drawn model, conflicts added one at a time in a fixed order.
class PriorSweep {
 public:
  PriorSweep(const BehaviourModel& model, ModelPrior prior, const ScoreOptions& options);
  ~PriorSweep();
  PriorSweep(const PriorSweep&) = delete;
  PriorSweep& operator=(const PriorSweep&) = delete;

  /// Adds one conflict and its score under the model with rollouts kept.
  void add(const ConflictCase& conflict, const ConflictScore& base);

  const ModelPrior& prior() const { return prior_; }
  const std::vector<std::vector<double>>& values() const { return values_; }
  /// Σ P(L0), Σ P(L1), Σ P(L2), Σ P(none) of each draw.
  const std::vector<LevelSums>& sums() const { return sums_; }
  /// true: every entry is a threshold or the inattentive share, and each draw reweights or
  /// re-levels the model's own rollouts; false: each draw scores every conflict in full.
  bool reweighted() const { return reweighted_; }

 private:
  const BehaviourModel& model_;
  ModelPrior prior_;
  ScoreOptions options_;
  std::vector<std::vector<double>> values_;
  std::vector<BehaviourModel> models_;  ///< per draw, when scored in full
  std::optional<BehaviourModel> carrier_;
  std::vector<LevelSums> sums_;
  bool reweighted_ = false;
  /// Scored in full with the model's severity (every entry moves only the grids): a
  /// conflict's draws scored together (score_responses).
  bool grid_only_ = false;
};

}  // namespace fraccol::risk
