#include "fraccol/assessment/prior_comparison.h"

#include <vector>

#include <fmt/format.h>

#include "fraccol/corpus/corpus.h"
#include "fraccol/corpus/results_csv.h"
#include "fraccol/offline/score_command.h"
#include "fraccol/risk/model_prior.h"

namespace fraccol::sumo_bridge {
namespace {

constexpr std::array<const char*, 4> kLevelKeys = {"L0", "L1", "L2", "total"};

double level_of(const risk::LevelSums& s, std::size_t i) {
  return i < 3 ? s.by_level[i] : s.total();
}

// Every conflict of the runs `ids` (in that order) added to the sweep.
void add_runs(const std::filesystem::path& corpus_file, const std::vector<std::string>& ids,
              const risk::BehaviourModel& model, risk::PriorSweep& sweep) {
  const Corpus corpus(corpus_file, Corpus::Mode::kReadOnly);
  for (const std::string& id : ids) {
    for (const ConflictRecord& r : corpus.conflicts(id)) {
      sweep.add(r.conflict, risk::score_conflict(r.conflict, model, {}, true));
    }
  }
}

}  // namespace

PriorComparison compare_under_prior(const Comparison& comparison,
                                    const std::filesystem::path& corpus_a,
                                    const std::filesystem::path& corpus_b,
                                    const std::filesystem::path& prior_file,
                                    const std::optional<std::filesystem::path>& model_file) {
  const risk::BehaviourModel model = load_model(model_file);
  const risk::ModelPrior prior = risk::load_model_prior(prior_file, model);
  std::vector<std::string> ids_a, ids_b;
  for (const RunPair& p : comparison.pairs) {
    ids_a.push_back(p.a->run_id);
    ids_b.push_back(p.b->run_id);
  }
  risk::PriorSweep a(model, prior, {}), b(model, prior, {});
  add_runs(corpus_a, ids_a, model, a);
  add_runs(corpus_b, ids_b, model, b);
  PriorComparison out;
  out.file = prior.file;
  out.draws = prior.draws;
  out.reweighted = a.reweighted();
  for (std::size_t i = 0; i < 4; ++i) {
    std::vector<double> differences;
    std::size_t worse = 0;
    for (std::size_t d = 0; d < prior.draws; ++d) {
      const double diff = level_of(b.sums()[d], i) - level_of(a.sums()[d], i);
      differences.push_back(diff);
      worse += diff > 0;
    }
    out.b_worse_share[i] = static_cast<double>(worse) / static_cast<double>(prior.draws);
    out.difference[i] = {risk::quantile(differences, 0.5), risk::quantile(differences, 0.05),
                         risk::quantile(differences, 0.95)};
  }
  return out;
}

nlohmann::ordered_json prior_comparison_json(const PriorComparison& p) {
  nlohmann::ordered_json share, difference;
  for (std::size_t i = 0; i < 4; ++i) {
    share[kLevelKeys[i]] = rounded_number(p.b_worse_share[i]);
    difference[kLevelKeys[i]] = {{"median", rounded_number(p.difference[i][0])},
                                 {"q05", rounded_number(p.difference[i][1])},
                                 {"q95", rounded_number(p.difference[i][2])}};
  }
  return {{"file", p.file},
          {"draws", p.draws},
          {"method", p.reweighted ? "reweight" : "rescore"},
          {"b_worse_share", share},
          {"difference", difference}};
}

std::string prior_comparison_text(const PriorComparison& p) {
  std::string out =
      fmt::format("under the prior {} ({} drawn models, both sides re-scored):\n", p.file, p.draws);
  for (std::size_t i = 0; i < 4; ++i) {
    out += fmt::format(
        "  {:<5} B worse under {:5.1f} % of the models; B - A median {:+.4g} "
        "[90 %: {:+.4g}, {:+.4g}]\n",
        kLevelKeys[i], 100 * p.b_worse_share[i], p.difference[i][0], p.difference[i][1],
        p.difference[i][2]);
  }
  return out;
}

}  // namespace fraccol::sumo_bridge
