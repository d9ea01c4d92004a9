// `fraccol verify`: scores checked against ground-truth labels (scene checks, table,
// bootstrap intervals).
#include <iostream>
#include <memory>

#include "fraccol/assessment/verify_command.h"
#include "fraccol/cli/commands.h"
#include "fraccol/cli/help_text.h"

namespace fraccol::cli {

Subcommand add_verify(CLI::App& app) {
  struct Options {
    sumo_bridge::VerifyArgs verify;
    std::string kernel = "fast";
  };
  auto o = std::make_shared<Options>();
  sumo_bridge::VerifyArgs& verify = o->verify;
  CLI::App* cmd = app.add_subcommand(
      "verify", "Check the scores against ground-truth labels: scene checks, table, intervals");
  cmd->add_option("--scenes", verify.scenes, "Scene CSV")->required();
  cmd->add_option("--meta", verify.meta, "Meta CSV with gt_severity for every scene")
      ->required();
  cmd->add_option("--model", verify.model, "Behaviour model YAML (default: embedded)");
  add_kernel_option(*cmd, o->kernel);
  verify.threads = all_cores();
  add_threads_option(*cmd, verify.threads);
  cmd->add_option("--resamples", verify.bootstrap.resamples, "Bootstrap resamples")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--seed", verify.bootstrap.seed, "Bootstrap seed")->capture_default_str();
  cmd->add_option("--out", verify.out, "Output directory")->required();
  return {cmd, [o] {
            o->verify.options.kernel =
                o->kernel == "fast" ? risk::Kernel::kFast : risk::Kernel::kReference;
            o->verify.plot_script = source_dir() / "scripts" / "plot_table.py";
            std::cout << sumo_bridge::run_verify(o->verify);
            return 0;
          }};
}

}  // namespace fraccol::cli
