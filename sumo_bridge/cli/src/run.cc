// `fraccol run`: one SUMO run of a scenario into a run directory.
#include <memory>

#include "fraccol/cli/commands.h"
#include "fraccol/cli/help_text.h"
#include "fraccol/scenario/scenario.h"

namespace fraccol::cli {

Subcommand add_run(CLI::App& app, CarryOutRun carry_out) {
  struct Options {
    sumo_bridge::RunArgs run;
    bool no_detect = false;
  };
  auto o = std::make_shared<Options>();
  sumo_bridge::RunArgs& run = o->run;
  run.out = "out/run";
  CLI::App* cmd = app.add_subcommand("run", "Run a SUMO scenario and score its conflicts");
  cmd->add_option("scenario", run.scenario, "Scenario YAML (default: the embedded default)");
  cmd->add_option("--out", run.out, "Run directory")->capture_default_str();
  cmd->add_option("--seed", run.seed, "SUMO seed (overrides the scenario's)");
  add_help_format(*cmd, "scenario", documented_format(sumo_bridge::default_scenario_yaml()));
  cmd->add_option("--end", run.end, "Simulation end [s] (default: the scenario's end, 120 if it gives none)")
      ->check(CLI::PositiveNumber);
  add_threads_option(*cmd, run.threads);
  cmd->add_flag("--no-detect", o->no_detect, "Step SUMO and read agents only (speed baseline)");
  cmd->add_option("--model", run.model, "Behaviour model YAML (default: embedded)");
  cmd->add_option("--sumo-arg", run.sumo_args,
                  "Extra SUMO option, repeatable; use --sumo-arg=--option")
      ->allow_extra_args(false);
  cmd->add_option("--ttc", run.ttc_threshold, "Conflict when TTC drops below this [s]")
      ->check(CLI::Range(0.1, 10.0))
      ->capture_default_str();
  cmd->add_option("--release", run.release, "ADS release name (overrides the scenario's)");
  cmd->add_option("--keep-type", run.keep.types,
                  "Keep only conflicts of this type (repeatable), one of: " + conflict_types_text())
      ->type_name("TYPE");
  cmd->add_option("--keep-role", run.keep.roles,
                  "Keep only conflicts with this ADS role (repeatable): initiator, responder "
                  "or neither")
      ->type_name("ROLE");
  cmd->add_option("--keep-min-fc", run.keep.min_fc, "Keep only conflicts with fc at least this");
  run.keep.type_field = "--keep-type";
  run.keep.role_field = "--keep-role";
  run.keep.min_fc_field = "--keep-min-fc";
  cmd->add_option("--budget", run.budgets,
                  "CI budget PATH OP NUMBER on summary.json, e.g. 'fc.total<=1.0' "
                  "(repeatable; exit 1 when one is exceeded)");
  cmd->add_option("--junit", run.junit, "Write the budgets' JUnit XML report here");
  cmd->add_option("--prior", run.prior,
                  "Model prior YAML (as sensitivity --prior): re-score the run's conflicts under "
                  "each drawn model; summary.json gets their quantiles, which budgets can bound, "
                  "e.g. 'fc.total.q90<=1.0'");
  cmd->add_option("--ads-listen", run.ads_listen,
                  "External ADS: listen on HOST:PORT (port 0: a free one; implies policy "
                  "external)");
  cmd->add_option("--ads-command", run.ads_command,
                  "External ADS: start this shell command, which connects to "
                  "$FRACCOL_ADS_HOST:$FRACCOL_ADS_PORT (implies policy external)");
  return {cmd, [o, carry_out = std::move(carry_out)] {
            o->run.detect = !o->no_detect;
            o->run.source_dir = source_dir();
            return carry_out(o->run);
          }};
}

}  // namespace fraccol::cli
