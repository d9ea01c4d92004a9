// fraccol — the command line. Exit codes: 0 ok, 1 a --budget exceeded (the CI gate; the run's
// outputs and the --junit report are written), 2 bad input or usage, 3 runtime failure (SUMO
// refusing a file, an unwritable output), 130 interrupted (SIGINT; outputs say so; wins
// over 1).
//
// This front end does not link libsumo: the offline commands start without loading SUMO's
// shared libraries. `run` and `benchmark` are parsed here (usage errors, --help) and then
// handed, command line and all, to fraccol-sumo beside this executable.
#include "fraccol/cli/commands.h"
#include "fraccol/cli/sumo_hand_over.h"

int main(int argc, char** argv) {
  namespace cli = fraccol::cli;
  const auto hand_over = [argv](const auto&) -> int { cli::hand_over_to_sumo(argv); };
  return cli::drive(argc, argv,
                    {cli::add_score, cli::add_impact,
                     [&](CLI::App& app) { return cli::add_run(app, hand_over); },
                     cli::add_compare, cli::add_sweep, cli::add_merge, cli::add_export,
                     cli::add_verify, cli::add_report, cli::add_calibrate, cli::add_sensitivity,
                     [&](CLI::App& app) { return cli::add_benchmark(app, hand_over); }});
}
