// `fraccol sensitivity`: one-at-a-time sweeps of model quantities over a scene set or a
// corpus; Σ fc per level at each value, elasticities, the tornado.
#include <iostream>
#include <memory>

#include "fraccol/assessment/sensitivity_command.h"
#include "fraccol/cli/commands.h"
#include "fraccol/cli/help_text.h"

namespace fraccol::cli {

Subcommand add_sensitivity(CLI::App& app) {
  struct Options {
    sumo_bridge::SensitivityArgs args;
    std::string kernel = "fast";
    bool no_reweight = false;
  };
  auto o = std::make_shared<Options>();
  sumo_bridge::SensitivityArgs& a = o->args;
  CLI::App* cmd = app.add_subcommand(
      "sensitivity", "Sweep model parameters one at a time: sum of fc per level, tornado");
  cmd->add_option("dir", a.dir, "Run, sweep or merge directory (holds corpus.sqlite); or --scenes");
  cmd->add_option("--scenes", a.scenes, "Scene CSV (instead of DIR)");
  cmd->add_option("--meta", a.meta, "Meta CSV for --scenes (roles, PoR, type)");
  cmd->add_option("--model", a.model, "Behaviour model YAML (default: embedded)");
  add_kernel_option(*cmd, o->kernel);
  cmd->add_option("--vary", a.vary,
                  "PARAM[@TYPE[/GROUP]]=LO:HI:N, repeatable: N equally spaced values from LO "
                  "to HI, the others at the model's values; TYPE the responder's agent type, "
                  "GROUP the conflict group, as the model file spells them (* for any). "
                  "PARAM [what a change re-runs]:\n" +
                      sumo_bridge::sensitivity_parameters_text() +
                      "reweight: the model's own rollouts' outcomes (their delta-v) reweighted "
                      "or re-levelled, no rollout run; severity: the crash severity of the "
                      "model's own rollouts again, no rollout run; kernel: every rollout run "
                      "again for each value");
  cmd->add_option("--prior", a.prior,
                  "Prior YAML: a distribution per parameter, K seeded draws; the median and "
                  "90 % interval of the sum of fc per level over the drawn models "
                  "(thresholds and the inattentive share reweight, any other re-scores)");
  cmd->add_flag("--no-reweight", o->no_reweight,
                "Score every value in full, weight-only changes too (the same numbers; for "
                "checking)");
  cmd->add_option("--out", a.out, "Output directory (sensitivity.csv, sensitivity.json)")
      ->required();
  return {cmd, [o] {
            o->args.options.kernel =
                o->kernel == "fast" ? risk::Kernel::kFast : risk::Kernel::kReference;
            o->args.reweight = !o->no_reweight;
            std::cout << sumo_bridge::run_sensitivity(o->args);
            return 0;
          }};
}

}  // namespace fraccol::cli
