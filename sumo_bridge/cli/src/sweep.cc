// `fraccol sweep`: a sweep's matrix of runs, one `fraccol run` process per run.
#include <unistd.h>

#include <iostream>
#include <memory>

#include "fraccol/campaign/sweep_command.h"
#include "fraccol/cli/commands.h"
#include "fraccol/cli/help_text.h"

namespace fraccol::cli {

Subcommand add_sweep(CLI::App& app) {
  auto sweep = std::make_shared<sumo_bridge::SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a sweep's matrix of scenarios, one process per run, N at once");
  cmd->add_option("sweep", sweep->sweep, "Sweep YAML")->required();
  add_help_format(*cmd, "sweep", documented_format(sweep_example_yaml()));
  cmd->add_option("--out", sweep->out, "Sweep directory")->required();
  cmd->add_option("--jobs", sweep->jobs, "Runs at once")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--shard", sweep->shard, "Only shard I of N (runs I, I+N, ...), as I/N");
  cmd->add_flag("--resume", sweep->resume,
                "Continue the sweep in --out: keep complete runs, redo the others");
  cmd->add_option("--budget", sweep->budgets,
                  "CI budget on each run's summary.json, e.g. 'fc.total<=1.0' "
                  "(repeatable; exit 1 when one is exceeded)");
  cmd->add_option("--junit", sweep->junit,
                  "Write a JUnit XML report, one case per run (and one for the sweep's quantile "
                  "budgets)");
  cmd->add_option("--prior", sweep->prior,
                  "Model prior YAML (as sensitivity --prior): re-score the merged corpus under "
                  "each drawn model; summary.json gets their quantiles, which budgets can bound, "
                  "e.g. 'fc.total.q90<=1.0' (on the sweep, not each run)");
  return {cmd, [sweep] {
            sweep->source_dir = source_dir();
            sweep->binary = std::filesystem::read_symlink("/proc/self/exe");
            sweep->terminal = ::isatty(STDERR_FILENO) != 0;
            stop_on_signals();
            return sumo_bridge::run_sweep(*sweep, stop_requested(), std::cout, std::cerr);
          }};
}

}  // namespace fraccol::cli
