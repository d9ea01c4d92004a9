#pragma once
// The subcommands of `fraccol`, one file each in cli/src/<name>.cc. `run` and `benchmark`
// need libsumo: what carries them out is passed in, so that the front end (`fraccol`, no
// libsumo) hands the command line over to `fraccol-sumo` and `fraccol-sumo` does the work.
#include <functional>

#include "fraccol/benchmark/benchmark_command.h"
#include "fraccol/cli/subcommand.h"
#include "fraccol/sumo/run_command.h"

namespace fraccol::cli {

Subcommand add_score(CLI::App& app);
Subcommand add_impact(CLI::App& app);
Subcommand add_compare(CLI::App& app);
Subcommand add_sweep(CLI::App& app);
Subcommand add_merge(CLI::App& app);
Subcommand add_export(CLI::App& app);
Subcommand add_verify(CLI::App& app);
Subcommand add_report(CLI::App& app);
Subcommand add_calibrate(CLI::App& app);
Subcommand add_sensitivity(CLI::App& app);

using CarryOutRun = std::function<int(const sumo_bridge::RunArgs&)>;
using CarryOutBenchmark = std::function<int(const sumo_bridge::BenchmarkArgs&)>;
Subcommand add_run(CLI::App& app, CarryOutRun carry_out);
Subcommand add_benchmark(CLI::App& app, CarryOutBenchmark carry_out);

}  // namespace fraccol::cli
