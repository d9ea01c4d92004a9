#include "fraccol/assessment/prior_summary.h"

#include <algorithm>

#include <fmt/format.h>
#include <string>
#include <vector>

#include "fraccol/corpus/corpus.h"
#include "fraccol/corpus/results_csv.h"
#include "fraccol/corpus/run_outputs.h"

namespace fraccol::sumo_bridge {
namespace {

using nlohmann::ordered_json;

constexpr std::array<const char*, 4> kLevelKeys = {"L0", "L1", "L2", "total"};

ordered_json entries_json(const risk::ModelPrior& prior) {
  ordered_json entries = ordered_json::array();
  for (const risk::PriorEntry& e : prior.entries) {
    static constexpr std::array<const char*, 3> kFamilies = {"uniform", "normal", "lognormal"};
    ordered_json entry = {{"key", e.key},
                          {"family", kFamilies[static_cast<std::size_t>(e.family)]},
                          {"parameters", {e.a, e.b}}};
    entry["clip"] = e.clip ? ordered_json({e.clip->first, e.clip->second}) : ordered_json(nullptr);
    entries.push_back(entry);
  }
  return entries;
}

// Per level the median, q05 and q95 (sensitivity.json's keys since issue 15), then the others.
ordered_json quantiles_json(std::vector<double> sums) {
  ordered_json out = {{"median", rounded_number(risk::quantile(sums, 0.5))}};
  for (const std::string_view name : kPriorQuantiles) {
    out[std::string(name)] = rounded_number(risk::quantile(sums, *prior_quantile(name)));
  }
  return out;
}

}  // namespace

std::optional<double> prior_quantile(std::string_view name) {
  if (std::find(kPriorQuantiles.begin(), kPriorQuantiles.end(), name) == kPriorQuantiles.end()) {
    return std::nullopt;
  }
  return std::stoi(std::string(name.substr(1))) / 100.0;
}

ordered_json prior_block(const risk::PriorSweep& prior) {
  ordered_json fc;
  for (std::size_t i = 0; i < kLevelKeys.size(); ++i) {
    std::vector<double> sums;
    for (const risk::LevelSums& s : prior.sums()) sums.push_back(i < 3 ? s.by_level[i] : s.total());
    fc[kLevelKeys[i]] = quantiles_json(std::move(sums));
  }
  ordered_json draws = ordered_json::array();
  for (std::size_t d = 0; d < prior.sums().size(); ++d) {
    ordered_json values = ordered_json::array();
    for (double v : prior.values()[d]) values.push_back(rounded_number(v));
    draws.push_back({{"values", values}, {"fc", levels_json(prior.sums()[d])}});
  }
  return {{"file", prior.prior().file},
          {"draws", prior.prior().draws},
          {"seed", prior.prior().seed},
          {"method", prior.reweighted() ? "reweight" : "rescore"},
          {"parameters", entries_json(prior.prior())},
          {"quantiles", "linear between order statistics, h = (K - 1) p"},
          {"fc", fc},
          {"each_draw", draws}};
}

std::string prior_line(const ordered_json& block) {
  const ordered_json& fc = block["fc"];
  return fmt::format(
      "prior {} ({} drawn models): sum of fc median {} [90 %: {}, {}], L0 median {} [{}, {}]\n",
      block["file"].get<std::string>(), block["draws"].dump(), fc["total"]["median"].dump(),
      fc["total"]["q05"].dump(), fc["total"]["q95"].dump(), fc["L0"]["median"].dump(),
      fc["L0"]["q05"].dump(), fc["L0"]["q95"].dump());
}

ordered_json corpus_prior_block(const std::filesystem::path& dir,
                                const risk::BehaviourModel& model, risk::ModelPrior prior,
                                const risk::ScoreOptions& options) {
  risk::PriorSweep sweep(model, std::move(prior), options);
  const Corpus corpus = open_corpus_in(dir);
  for (const ConflictRecord& record : corpus.conflicts()) {
    sweep.add(record.conflict, risk::score_conflict(record.conflict, model, options, true));
  }
  return prior_block(sweep);
}

}  // namespace fraccol::sumo_bridge
