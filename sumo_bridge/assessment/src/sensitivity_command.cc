#include "fraccol/assessment/sensitivity_command.h"

#include <array>
#include <sstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "fraccol/assessment/prior_summary.h"
#include "fraccol/common/atomic_file.h"
#include "fraccol/corpus/corpus.h"
#include "fraccol/corpus/results_csv.h"
#include "fraccol/corpus/run_outputs.h"
#include "fraccol/offline/score_command.h"
#include "fraccol/risk/conflict_analysis.h"
#include "fraccol/risk/error.h"
#include "fraccol/risk/model_prior.h"
#include "fraccol/risk/sensitivity.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using risk::InputError;

constexpr const char* kCsvName = "sensitivity.csv";
constexpr const char* kJsonName = "sensitivity.json";
constexpr std::array<const char*, 4> kLevelKeys = {"L0", "L1", "L2", "total"};

void check_sources(const SensitivityArgs& args) {
  if (args.dir && args.scenes) {
    throw InputError("", 0, "--scenes",
                     "give either a directory with a corpus.sqlite or --scenes, not both");
  }
  if (!args.dir && !args.scenes) {
    throw InputError("", 0, "--scenes",
                     "give a directory with a corpus.sqlite, or --scenes (and --meta)");
  }
  if (args.meta && !args.scenes) {
    throw InputError("", 0, "--meta", "--meta goes with --scenes (a corpus has its own roles)");
  }
}

// The conflicts in the order `fraccol score` (scene file order) or the corpus (run, scene
// id) gives them, each with its score under the model and its rollouts.
void feed(const SensitivityArgs& args, const risk::BehaviourModel& model,
          risk::SensitivitySweep& sweep, risk::PriorSweep* prior) {
  const auto add = [&](const risk::ConflictCase& conflict, const risk::ConflictScore& score) {
    sweep.add(conflict, score);
    if (prior) prior->add(conflict, score);
  };
  if (args.scenes) {
    ScoreInputs inputs;
    inputs.scenes = *args.scenes;
    inputs.meta = args.meta;
    inputs.model = args.model;
    inputs.options = sweep.base_options();
    inputs.keep_rollouts = true;
    score_scenes(inputs, [&](const risk::ConflictCase& conflict, const risk::ConflictScore& score,
                             const risk::SceneMeta*) { add(conflict, score); });
    return;
  }
  const Corpus corpus = open_corpus_in(*args.dir);
  for (const ConflictRecord& record : corpus.conflicts()) {
    add(record.conflict, risk::score_conflict(record.conflict, model, sweep.base_options(), true));
  }
}

ordered_json levels(const risk::SweepTotals& t) { return levels_json(t.fc); }

ordered_json optional_levels(const risk::VariationResult& r, const risk::SweepTotals& base,
                             bool elasticity) {
  ordered_json out;
  for (std::size_t i = 0; i < kLevelKeys.size(); ++i) {
    const risk::Elasticity e = risk::elasticity(r, base, i);
    const std::optional<double>& v = elasticity ? e.elasticity : e.slope;
    out[kLevelKeys[i]] = v ? ordered_json(rounded_number(*v)) : ordered_json(nullptr);
  }
  return out;
}

ordered_json point_json(const risk::SweepPoint& p) {
  return {{"value", rounded_number(p.value)},
          {"model_value", p.model_value},
          {"fc", levels(p.totals)},
          {"p_unresolved", rounded_number(p.totals.unresolved)},
          {"injury_risk", rounded_number(p.totals.injury_risk)}};
}

// What was done: "reweight", "severity" (the severity stage alone) or "rescore" (in full).
std::string method(const risk::VariationResult& r) {
  return r.method == risk::Rescoring::kKernel ? "rescore" : std::string(risk::to_string(r.method));
}

std::string method(const risk::VariationResult& r, const risk::SweepPoint& p) {
  return p.model_value ? "model" : method(r);
}

ordered_json variation_json(const risk::VariationResult& r, const risk::SweepTotals& base,
                            std::size_t rank) {
  ordered_json values = ordered_json::array();
  for (const risk::SweepPoint& p : r.points) values.push_back(point_json(p));
  ordered_json swing;
  for (std::size_t i = 0; i < kLevelKeys.size(); ++i) {
    swing[kLevelKeys[i]] = rounded_number(risk::swing(r, i));
  }
  const risk::Elasticity e = risk::elasticity(r, base, 3);
  return {{"vary", r.variation.text},
          {"parameter", risk::parameter_info(r.variation.parameter).name},
          {"scope", r.variation.scope.text()},
          {"model_value", rounded_number(r.model_value)},
          {"rescoring", risk::to_string(r.rescoring)},
          {"method", method(r)},
          {"conflicts_in_scope", r.conflicts_in_scope},
          {"values", values},
          {"elasticity",
           {{"below", point_json(r.below)},
            {"above", point_json(r.above)},
            {"difference", !e.slope    ? "none"
                           : e.central ? "central"
                                       : "one-sided"},
            {"slope", optional_levels(r, base, false)},
            {"elasticity", optional_levels(r, base, true)}}},
          {"swing", swing},
          {"rank", rank}};
}

ordered_json sensitivity_json(const SensitivityArgs& args, const risk::SensitivitySweep& sweep,
                              const std::vector<std::size_t>& order,
                              const risk::PriorSweep* prior) {
  std::vector<std::size_t> rank(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = i + 1;
  ordered_json variations = ordered_json::array();
  for (std::size_t v = 0; v < sweep.results().size(); ++v) {
    variations.push_back(variation_json(sweep.results()[v], sweep.base(), rank[v]));
  }
  ordered_json tornado = ordered_json::array();
  for (std::size_t v : order) {
    const risk::VariationResult& r = sweep.results()[v];
    tornado.push_back({{"vary", r.variation.text},
                       {"swing", rounded_number(risk::swing(r, 3))},
                       {"at_lo", rounded_number(r.points.front().totals.fc.total())},
                       {"at_hi", rounded_number(r.points.back().totals.fc.total())}});
  }
  ordered_json source;
  if (args.dir) {
    source["corpus"] = (*args.dir / "corpus.sqlite").string();
  } else {
    source["scenes"] = args.scenes->string();
    source["meta"] = args.meta ? ordered_json(args.meta->string()) : ordered_json(nullptr);
  }
  return {{"conflicts", sweep.conflicts()},
          {"source", source},
          {"model", args.model ? args.model->string() : std::string("<default model>")},
          {"kernel", args.options.kernel == risk::Kernel::kFast ? "fast" : "reference"},
          {"fc", levels(sweep.base())},
          {"p_unresolved", rounded_number(sweep.base().unresolved)},
          {"injury_risk", rounded_number(sweep.base().injury_risk)},
          {"probe_step", risk::kProbeStep},
          {"variations", variations},
          {"tornado", tornado},
          {"prior", prior ? prior_block(*prior) : ordered_json(nullptr)}};
}

void write_csv(std::ostream& out, const risk::SensitivitySweep& sweep) {
  out << "vary,parameter,scope,value,model_value,method,conflicts_in_scope,fc_L0,fc_L1,fc_L2,"
         "fc_total,p_unresolved,injury_risk\n";
  for (const risk::VariationResult& r : sweep.results()) {
    for (const risk::SweepPoint& p : r.points) {
      const risk::SweepTotals& t = p.totals;
      out << csv_cell(r.variation.text) << ',' << risk::parameter_info(r.variation.parameter).name
          << ',' << csv_cell(r.variation.scope.text()) << ',' << format_number(p.value) << ','
          << (p.model_value ? 1 : 0) << ',' << method(r, p) << ',' << r.conflicts_in_scope;
      for (std::size_t i = 0; i < kLevelKeys.size(); ++i) {
        out << ',' << format_number(risk::level_total(t, i));
      }
      out << ',' << format_number(t.unresolved) << ',' << format_number(t.injury_risk) << '\n';
    }
  }
}

std::string tornado_text(const risk::SensitivitySweep& sweep,
                         const std::vector<std::size_t>& order) {
  std::ostringstream out;
  out << fmt::format("{} conflicts, model sum of fc {:.6g} (L0 {:.6g})\n", sweep.conflicts(),
                     sweep.base().fc.total(), sweep.base().fc[risk::Level::kL0]);
  if (order.empty()) return out.str();
  out << fmt::format("{:>4}  {:<40} {:>12} {:>12} {:>12} {:>10}\n", "rank", "vary", "fc at LO",
                     "fc at HI", "swing", "elasticity");
  for (std::size_t i = 0; i < order.size(); ++i) {
    const risk::VariationResult& r = sweep.results()[order[i]];
    const risk::Elasticity e = risk::elasticity(r, sweep.base(), 3);
    out << fmt::format("{:>4}  {:<40} {:>12.6g} {:>12.6g} {:>12.6g} {:>10}\n", i + 1,
                       r.variation.text, r.points.front().totals.fc.total(),
                       r.points.back().totals.fc.total(), risk::swing(r, 3),
                       e.elasticity ? fmt::format("{:.4g}", *e.elasticity) : "-");
  }
  return out.str();
}

}  // namespace

std::string sensitivity_parameters_text() {
  std::string out;
  for (const risk::ParameterInfo& p : risk::model_parameters()) {
    out += fmt::format("  {:<18} {} [{}]\n", p.name, p.meaning, risk::to_string(p.rescoring));
  }
  return out;
}

std::string run_sensitivity(const SensitivityArgs& args) {
  check_sources(args);
  if (args.vary.empty() && !args.prior) {
    throw InputError("", 0, "--vary", "give at least one --vary PARAM=LO:HI:N or a --prior FILE");
  }
  std::vector<risk::Variation> variations;
  for (const std::string& text : args.vary) variations.push_back(risk::parse_variation(text));
  const fs::path corpus_file = args.dir ? *args.dir / "corpus.sqlite" : fs::path();
  const fs::path* scenes = args.scenes ? &*args.scenes : nullptr;
  const fs::path* meta = args.meta ? &*args.meta : nullptr;
  const fs::path* model_file = args.model ? &*args.model : nullptr;
  const fs::path* corpus = args.dir ? &corpus_file : nullptr;
  const fs::path* prior_file = args.prior ? &*args.prior : nullptr;
  require_not_an_input(args.out, {kCsvName, kJsonName}, "--out",
                       {scenes, meta, model_file, corpus, prior_file});
  const risk::BehaviourModel model = load_model(args.model);
  risk::SensitivityOptions options;
  options.score = args.options;
  options.reweight = args.reweight;
  risk::SensitivitySweep sweep(model, std::move(variations), options);
  std::optional<risk::PriorSweep> prior;
  if (args.prior) prior.emplace(model, risk::load_model_prior(*args.prior, model), args.options);
  feed(args, model, sweep, prior ? &*prior : nullptr);
  const std::vector<std::size_t> order = risk::tornado_order(sweep.results());

  std::error_code error;
  fs::create_directories(args.out, error);
  if (error) {
    throw std::runtime_error("cannot create output directory " + args.out.string() + ": " +
                             error.message());
  }
  AtomicFile csv(args.out / kCsvName);
  write_csv(csv.stream(), sweep);
  AtomicFile json(args.out / kJsonName);
  json.stream() << sensitivity_json(args, sweep, order, prior ? &*prior : nullptr).dump(2) << '\n';
  csv.commit();
  json.commit();
  std::string text = tornado_text(sweep, order);
  if (prior) text += prior_line(prior_block(*prior));
  return text;
}

}  // namespace fraccol::sumo_bridge
