#pragma once
// The `prior` block (README "Formats"): Σ per level over the models a prior draws
// (risk/model_prior.h), as a median and the quantiles kPriorQuantiles, with what was drawn
// and each draw's sums. One block for sensitivity.json (`fraccol sensitivity --prior`) and for
// a run's or sweep's summary.json (`fraccol run|sweep --prior`), whose quantiles budgets can
// bound (`fc.total.q90<=1.0`, budget.h).
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "fraccol/risk/behaviour_model.h"
#include "fraccol/risk/model_prior.h"
#include "fraccol/risk/scorer.h"

namespace fraccol::sumo_bridge {

/// The quantiles each level of the block carries besides its median (= q50), each the
/// type-7 quantile (risk::quantile) of Σ over the drawn models at p = NN / 100.
inline constexpr std::array<std::string_view, 9> kPriorQuantiles = {
    "q01", "q05", "q10", "q25", "q50", "q75", "q90", "q95", "q99"};

/// p of a name of kPriorQuantiles ("q90" → 0.9); nullopt for any other name.
std::optional<double> prior_quantile(std::string_view name);

/// The block of a prior whose conflicts have all been added.
nlohmann::ordered_json prior_block(const risk::PriorSweep& prior);

/// "prior P.yaml (200 drawn models): sum of fc median … [90 %: …, …], L0 median … [… , …]"
/// and a newline, for standard output.
std::string prior_line(const nlohmann::ordered_json& block);

/// The block of `prior` over every conflict of dir's corpus.sqlite (a run, sweep or merge
/// directory), each re-scored from its stored trajectories under `model` as `fraccol
/// sensitivity DIR --prior` re-scores it, in the corpus's order (run, scene id).
nlohmann::ordered_json corpus_prior_block(const std::filesystem::path& dir,
                                          const risk::BehaviourModel& model,
                                          risk::ModelPrior prior,
                                          const risk::ScoreOptions& options = {});

}  // namespace fraccol::sumo_bridge
