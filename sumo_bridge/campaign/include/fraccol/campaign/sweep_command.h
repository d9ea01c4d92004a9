#pragma once
// `fraccol sweep SWEEP.yaml --out DIR [--jobs N] [--shard I/N] [--resume] [--budget EXPR]...
// [--junit FILE]`: the runs of a sweep's matrix (sweep_plan.h), each its own `fraccol run`
// process (libsumo holds one simulation per process), N at once, then their merged outputs
// (merge_command.h). The sweep directory:
//
//   plan.json            the expanded plan of this shard: sweep name, shard, and per run (in
//                        run order) its id, coordinates and `fraccol run` arguments; written
//                        first, compared on --resume
//   inputs/              generated networks and demand, shared by the runs
//   runs/<run_id>/       scenario.yaml, log.txt (the child's stdout and stderr), the run's
//                        outputs, then done.json {"run_id", "status": "ok" | "failed",
//                        "message", "exit_code", "wall_seconds"} written atomically last:
//                        a run directory without done.json is unfinished
//   corpus.sqlite, summary.json, runs.csv   at the end, of the shard's complete runs
//
// The children run in DIR (`env -C DIR`), with paths relative to it, so what they record
// (the corpus's scenario_file) does not depend on where DIR is. --resume keeps the runs
// whose done.json says ok and reruns every other one (failed runs included: a failure may
// have been transient, and a deterministic one fails again with the same message).
// A child is killed when the sweep dies (PR_SET_PDEATHSIG); SIGINT stops the children and
// exits 130 without the final outputs (rerun with --resume).
#include <atomic>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace fraccol::sumo_bridge {

struct SweepArgs {
  std::filesystem::path sweep;                ///< the sweep YAML
  std::filesystem::path out;                  ///< the sweep directory
  std::size_t jobs = 1;                       ///< runs at once
  std::optional<std::string> shard;           ///< "I/N"; nullopt: every run
  bool resume = false;
  std::vector<std::string> budgets;           ///< --budget texts (budget.h)
  std::optional<std::filesystem::path> junit; ///< JUnit report: one case per run of the shard
  /// --prior: a model prior (risk/model_prior.h); the sweep's summary.json gets its `prior`
  /// block over the merged corpus, and quantile budgets (fc.total.q90) bound that block.
  std::optional<std::filesystem::path> prior;
  std::filesystem::path source_dir;           ///< networks/ and scenarios/
  std::filesystem::path binary;               ///< the fraccol executable to run children with
  bool terminal = false;                      ///< progress as a redrawn bar (else log lines)
};

/// Runs the sweep; progress and failures on `err`, totals on `out`. Returns 0; 3 when a run
/// failed ("k of N runs failed"); 1 when a budget is exceeded (3 wins over 1); 130 when
/// `stop` was set (SIGINT). risk::InputError (exit 2) for a bad sweep file, shard, budget,
/// an existing DIR without --resume, or a DIR whose plan.json differs from this plan.
int run_sweep(const SweepArgs& args, const std::atomic<bool>& stop, std::ostream& out,
              std::ostream& err);

}  // namespace fraccol::sumo_bridge
