#include "fraccol/sumo/run_command.h"

#include <chrono>
#include <exception>
#include <memory>
#include <string_view>

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>

#include <fmt/format.h>

#include "fraccol/risk/aggregate.h"
#include "fraccol/risk/behaviour_model.h"
#include "fraccol/risk/error.h"
#include "fraccol/risk/model_prior.h"
#include "fraccol/common/atomic_file.h"
#include "fraccol/common/run_directory.h"
#include "fraccol/common/temp_files.h"
#include "fraccol/assessment/budget.h"
#include "fraccol/assessment/prior_summary.h"
#include "fraccol/corpus/corpus.h"
#include "fraccol/common/exit_codes.h"
#include "fraccol/corpus/run_outputs.h"
#include "fraccol/sumo/external_ads.h"
#include "fraccol/sumo/runner.h"
#include "fraccol/scenario/scenario.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;


// The corpus and conflicts.csv of a run, filled a conflict at a time while it runs, under
// temporary names renamed once complete.
class RunSinks {
 public:
  RunSinks(const fs::path& dir, const std::string& run_id)
      : corpus_file_(dir / "corpus.sqlite"),
        corpus_temp_(corpus_file_.string() + ".tmp"),
        corpus_guard_(corpus_temp_),
        csv_(dir / "conflicts.csv") {
    fs::remove(corpus_temp_);
    corpus_ = std::make_unique<Corpus>(corpus_temp_);
    corpus_->begin_run(run_id);
    write_conflicts_header(csv_.stream());
  }

  void add(const ConflictRecord& record) {
    corpus_->add_conflict(record);
    write_conflict_row(csv_.stream(), record);
  }

  void commit(const RunInfo& info) {
    corpus_->end_run(info);
    corpus_.reset();
    try {
      durable_rename(corpus_temp_, corpus_file_);
    } catch (...) {
      std::error_code ignored;
      fs::remove(corpus_temp_, ignored);
      throw;
    }
    csv_.commit();
  }

  ~RunSinks() {
    if (!corpus_) return;
    corpus_.reset();  // rolls back
    std::error_code ignored;
    fs::remove(corpus_temp_, ignored);
  }

 private:
  fs::path corpus_file_, corpus_temp_;
  TempFileGuard corpus_guard_;
  AtomicFile csv_;
  std::unique_ptr<Corpus> corpus_;
};

// "1 conflict", "2 conflicts".
std::string count_of(std::size_t n, std::string_view noun) {
  return fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s");
}

// What the run found, then where its outputs are and what to do with them next.
void print_table(std::ostream& out, const RunResult& r, const RunSummary& acc,
                 const nlohmann::ordered_json& summary, const fs::path& dir) {
  const RunInfo& info = r.info;
  out << fmt::format("run {} (scenario {}, release {}, seed {}): {:.0f} s simulated, ADS drove "
                     "{:.2f} km{}\n",
                     info.run_id, info.scenario, info.release.empty() ? "none" : info.release,
                     info.seed, info.sim_seconds, info.ads_distance_km,
                     info.complete ? "" : " (interrupted)");
  out << fmt::format("{:<34} {:>9} {:>9} {:>9}\n", "conflict type", "ADS init", "ADS resp",
                     "others");
  for (const auto& [type, roles] : acc.type_roles()) {
    out << fmt::format("{:<34} {:>9} {:>9} {:>9}\n", risk::to_string(type),
                       roles[static_cast<int>(AdsRole::kInitiator)],
                       roles[static_cast<int>(AdsRole::kResponder)],
                       roles[static_cast<int>(AdsRole::kNeither)]);
  }
  const auto& fc = summary["fc"];
  out << fmt::format("{}; fractional collisions: L0 {:.3f}  L1 {:.3f}  L2 {:.3f}  total {:.3f}\n",
                     count_of(acc.conflicts(), "conflict"), fc["L0"].get<double>(),
                     fc["L1"].get<double>(), fc["L2"].get<double>(), fc["total"].get<double>());
  out << fmt::format("collisions in the logged trajectories: {}, the ADS in {} "
                     "(logged_collisions, ads_logged_collisions); SUMO reported {} "
                     "(sumo_collisions)\n",
                     acc.logged_collisions(), acc.ads_logged_collisions(), info.sumo_collisions);
  const auto& ai = summary["agent_initiated"];
  const auto& ads = ai["ads_outcomes"];
  out << fmt::format(
      "agent-initiated ({}): modelled humans in the ADS's place fc {:.3f}; the ADS itself "
      "collided L0 {} L1 {} L2 {}, worse than the humans' most probable outcome in {}\n",
      count_of(ai["count"].get<std::size_t>(), "conflict"), ai["fc_human"]["total"].get<double>(),
      ads["L0"].get<int>(), ads["L1"].get<int>(), ads["L2"].get<int>(),
      count_of(ai["human_better"].get<std::size_t>(), "conflict"));
  out << fmt::format("ADS-initiated ({}): fc {:.3f}\n",
                     count_of(summary["ads_initiated"]["count"].get<std::size_t>(), "conflict"),
                     summary["ads_initiated"]["fc"]["total"].get<double>());
  const std::string d = dir.string();
  out << fmt::format("outputs in {}/: summary.json, conflicts.csv, corpus.sqlite, "
                     "sumo-collisions.xml\n",
                     d);
  out << fmt::format("next: fraccol report {}  (the figures, in {}/report.html)\n", d, d);
  out << fmt::format("      sqlite3 {}/corpus.sqlite  (the conflicts, their outcomes and "
                     "trajectories: README, \"Corpus schema\")\n",
                     d);
}

// Per-step wall times of the stepping thread, for speed measurements (scripts/speed_run.sh),
// and CPU times, which a busy machine does not inflate (scripts/speed_ads.sh).
nlohmann::ordered_json timing_json(const RunTiming& t, const ExternalAds* external) {
  const double steps = static_cast<double>(std::max(1L, t.steps));
  nlohmann::ordered_json j = {{"steps", t.steps},
                              {"sumo_ms_per_step", 1e3 * t.sumo_s / steps},
                              {"read_ms_per_step", 1e3 * t.read_s / steps},
                              {"detect_ms_per_step", 1e3 * t.detect_s / steps},
                              {"case_ms_per_step", 1e3 * t.case_s / steps},
                              {"sink_ms_per_step", 1e3 * t.sink_s / steps},
                              {"pool_wait_s", t.wait_s},
                              {"step_cpu_ms_per_step", 1e3 * t.step_cpu_s / steps},
                              {"detect_cpu_ms_per_step", 1e3 * t.detect_cpu_s / steps},
                              {"scored_conflicts", t.scored},
                              {"pool_cpu_s", t.pool_cpu_s},
                              {"pool_cpu_ms_per_conflict",
                               1e3 * t.pool_cpu_s / static_cast<double>(std::max(1L, t.scored))}};
  if (external) {
    const ExternalAdsTiming& x = external->timing();
    j["ads_ms_per_step"] = 1e3 * t.ads_s / steps;
    j["ads_observe_ms_per_step"] = 1e3 * x.observe_s / steps;
    j["ads_exchange_ms_per_step"] = 1e3 * x.exchange_s / steps;
    j["ads_apply_ms_per_step"] = 1e3 * x.apply_s / steps;
    j["ads_ego_steps"] = x.ego_steps;
    const double ego_steps = static_cast<double>(std::max(1L, x.ego_steps));
    j["ads_ms_per_ego_step"] = 1e3 * x.ego_s / ego_steps;
    j["ads_cpu_ms_per_ego_step"] = 1e3 * x.ego_cpu_s / ego_steps;
    if (x.client_cpu_s) j["ads_client_cpu_ms_per_step"] = 1e3 * *x.client_cpu_s / steps;
  }
  return j;
}

// --ads-listen / --ads-command: the ADS becomes an external one (README "Bring your own
// ADS"); the command then runs in the current directory.
void override_external_ads(const RunArgs& args, AdsConfig& ads) {
  if (!args.ads_listen && !args.ads_command) return;
  if (ads.policy != "external") {
    ads.policy = "external";
    ads.params.clear();
    ads.external = ExternalAdsConfig{};
  }
  if (args.ads_listen) {
    try {
      parse_listen_address(*args.ads_listen);
    } catch (const std::invalid_argument& e) {
      throw risk::InputError("<command line>", 0, "--ads-listen", e.what());
    }
    ads.external->listen = *args.ads_listen;
  }
  if (args.ads_command) {
    ads.external->command = *args.ads_command;
    ads.external->workdir = fs::current_path();
  }
}

// The CI gate (README "The CI gate"): checks the finished run directory against the
// budgets, prints what broke, writes the JUnit report; exit_code::kBudgetBroken when any broke.
int gate(const RunArgs& args, const std::vector<Budget>& budgets, double seconds,
         std::ostream& out) {
  if (budgets.empty() && !args.junit) return 0;
  JunitCase report = gate_run(args.out, budgets);
  report.seconds = seconds;
  for (const JunitFailure& f : report.failures) out << "budget " << f.message << '\n';
  out << fmt::format("budgets: {} of {} held\n", budgets.size() - report.failures.size(),
                     budgets.size());
  if (args.junit) write_junit(*args.junit, "fraccol run", {report});
  return report.failures.empty() ? exit_code::kOk : exit_code::kBudgetBroken;
}

}  // namespace

int run_run(const RunArgs& args, const std::atomic<bool>& stop, std::ostream& out) {
  const auto started = std::chrono::steady_clock::now();
  const std::vector<Budget> budgets = parse_budgets(args.budgets);  // before SUMO starts
  require_prior_for_quantiles(budgets, args.prior.has_value());
  const std::filesystem::path* scenario_file = args.scenario ? &*args.scenario : nullptr;
  const std::filesystem::path* model_file = args.model ? &*args.model : nullptr;
  const std::filesystem::path* prior_file = args.prior ? &*args.prior : nullptr;
  require_not_an_input(args.out,
                       {"conflicts.csv", "corpus.sqlite", "summary.json", "timing.json",
                        "sumo-collisions.xml", "sumo-errors.log", "ads.log", "report.html"},
                       "--out", {scenario_file, model_file, prior_file});
  Scenario scenario =
      args.scenario ? load_scenario(*args.scenario) : default_scenario(args.source_dir);
  if (args.seed) scenario.seed = *args.seed;
  if (args.release) scenario.release = *args.release;
  override_external_ads(args, scenario.ads);
  const ConflictFilter keep = parse_conflict_filter(args.keep);
  scenario.sumo_args.insert(scenario.sumo_args.end(), args.sumo_args.begin(), args.sumo_args.end());
  const risk::BehaviourModel model =
      args.model ? risk::load_behaviour_model(*args.model)
                 : risk::parse_behaviour_model(risk::default_model_yaml(), "<default model>");
  std::optional<risk::ModelPrior> prior;
  if (args.prior) prior = risk::load_model_prior(*args.prior, model);
  const RunDirectory directory(args.out);  // ours alone until the run ends; stale files gone

  RunOptions options;
  options.out_dir = args.out;
  options.end = args.end.value_or(scenario.end);
  options.threads = args.threads;
  options.detect = args.detect;
  options.ttc_threshold = args.ttc_threshold;
  RunSinks sinks(args.out, run_id(scenario));
  std::unique_ptr<ExternalAds> external;
  if (scenario.ads.external) {
    external = std::make_unique<ExternalAds>(*scenario.ads.external, scenario.ads,
                                             run_id(scenario), scenario.step_length, args.out,
                                             stop);
    options.ads_step = [&external](const AdsStep& step) { return external->step(step); };
  }
  RunSummary accumulated;
  // Scored conflicts are written on a thread of their own, in the order they arrive (a
  // one-thread pool runs its handlers in order), so the stepping thread never waits on I/O.
  std::exception_ptr write_error;
  boost::asio::thread_pool writer(1);
  options.on_conflict = [&](ConflictRecord&& record) {
    boost::asio::post(writer, [&, r = std::move(record)] {
      if (write_error) return;
      if (!keep.keeps(r)) return accumulated.drop();
      try {
        sinks.add(r);
        accumulated.add(r);
      } catch (...) {
        write_error = std::current_exception();
      }
    });
  };
  // SUMO writes its collision output under this name, renamed once SUMO has closed it; a
  // run that fails leaves no partial one.
  const fs::path collisions = args.out / "sumo-collisions.xml";
  const TempFileGuard collisions_guard(collisions.string() + ".part");
  const auto drop_partial = [&] {
    std::error_code ignored;
    fs::remove(collisions.string() + ".part", ignored);
  };
  RunResult result;
  try {
    result = run_scenario(scenario, model, options, stop);
  } catch (...) {
    writer.join();
    drop_partial();
    throw;
  }
  writer.join();
  if (write_error) {
    drop_partial();
    std::rethrow_exception(write_error);
  }
  durable_rename(collisions.string() + ".part", collisions);
  nlohmann::ordered_json summary = accumulated.json(result.info);
  sinks.commit(result.info);
  // --prior: the run's conflicts re-scored from the corpus under each drawn model.
  if (prior) summary["prior"] = corpus_prior_block(args.out, model, std::move(*prior));
  write_summary_json(args.out / "summary.json", summary);
  // timing.json after finish(), which reads the ADS process's CPU time as the run ends.
  if (external) external->finish(!result.info.complete, summary);
  write_summary_json(args.out / "timing.json", timing_json(result.timing, external.get()));
  print_table(out, result, accumulated, summary, args.out);
  if (summary.contains("prior")) out << prior_line(summary["prior"]);
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - started;
  const int gated = gate(args, budgets, seconds.count(), out);
  if (external && external->fault()) {
    out << "the ADS failed at " << *external->fault() << '\n';
    return exit_code::kRuntime;
  }
  return result.info.complete ? gated : exit_code::kInterrupted;
}

}  // namespace fraccol::sumo_bridge
