#pragma once
// `fraccol compare A B --prior FILE` (issue 15, "decisions that survive it"): the paired runs
// of a comparison re-scored under every model a prior draws (risk/model_prior.h), the same
// draws for both sides, and per level the share of drawn models under which B has more
// fractional collisions than A, with the median and 90 % interval of Σ (fc_B − fc_A).
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "fraccol/assessment/compare_command.h"

namespace fraccol::sumo_bridge {

struct PriorComparison {
  std::string file;  ///< the prior file
  std::size_t draws = 0;
  bool reweighted = false;  ///< the prior's draws reweighted stored outcomes (else re-scored)
  /// Per level L0, L1, L2, total: the share of draws with Σ over pairs (fc_B − fc_A) > 0.
  std::array<double, 4> b_worse_share{0, 0, 0, 0};
  /// Per level: the median, 5 % and 95 % quantile of that difference over the draws.
  std::array<std::array<double, 3>, 4> difference{};
};

/// Re-scores every paired run's conflicts (their stored trajectories) under the model
/// (`model`, default the embedded one) and each draw of the prior. risk::InputError on a bad
/// prior (file, line, key) or model.
PriorComparison compare_under_prior(const Comparison& comparison,
                                    const std::filesystem::path& corpus_a,
                                    const std::filesystem::path& corpus_b,
                                    const std::filesystem::path& prior,
                                    const std::optional<std::filesystem::path>& model);

/// {"file", "draws", "method", "b_worse_share": {L0, L1, L2, total}, "difference": {level:
/// {"median", "q05", "q95"}}}.
nlohmann::ordered_json prior_comparison_json(const PriorComparison& p);
/// The lines `fraccol compare` prints for it.
std::string prior_comparison_text(const PriorComparison& p);

}  // namespace fraccol::sumo_bridge
