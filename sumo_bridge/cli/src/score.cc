// `fraccol score`: a scene CSV scored offline into RESULTS.csv.
#include <iostream>
#include <memory>

#include "fraccol/cli/commands.h"
#include "fraccol/cli/help_text.h"
#include "fraccol/offline/score_command.h"

namespace fraccol::cli {

Subcommand add_score(CLI::App& app) {
  struct Options {
    sumo_bridge::ScoreArgs score;
    std::string kernel = "fast";
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("score", "Score a scene CSV into RESULTS.csv");
  cmd->add_option("--scenes", o->score.scenes, "Scene CSV")->required();
  cmd->add_option("--meta", o->score.meta, "Meta CSV (roles, PoR, type, GT severity)");
  cmd->add_option("--model", o->score.model, "Behaviour model YAML (default: embedded)");
  add_kernel_option(*cmd, o->kernel);
  o->score.threads = all_cores();
  add_threads_option(*cmd, o->score.threads);
  cmd->add_option("--step", o->score.options.rollout.step, "Rollout sample step [s]")
      ->check(CLI::Range(1e-4, 1.0))
      ->capture_default_str();
  cmd->add_option("--horizon", o->score.options.rollout.horizon,
                  "Rollout horizon after the point of reaction [s]")
      ->check(CLI::Range(0.1, 120.0))
      ->capture_default_str();
  cmd->add_option("--out", o->score.out, "RESULTS.csv to write")->required();
  cmd->add_option("--rollouts", o->score.rollouts, "Also write every rollout to this CSV");
  cmd->add_flag("--json", o->json,
                "Print a JSON summary on stdout (a switch here; `impact --json` takes a file)");
  return {cmd, [o] {
            o->score.options.kernel =
                o->kernel == "fast" ? risk::Kernel::kFast : risk::Kernel::kReference;
            const std::string summary = sumo_bridge::run_score(o->score);
            if (o->json) std::cout << summary << '\n';
            return 0;
          }};
}

}  // namespace fraccol::cli
