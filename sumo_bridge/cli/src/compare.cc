// `fraccol compare`: two releases' runs paired by scenario and seed, B − A.
#include <iostream>
#include <memory>

#include "fraccol/assessment/compare_command.h"
#include "fraccol/cli/commands.h"

namespace fraccol::cli {

Subcommand add_compare(CLI::App& app) {
  auto compare = std::make_shared<sumo_bridge::CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Compare two releases' runs paired by scenario and seed (B - A)");
  cmd->add_option("dir_a", compare->a, "Directory A (holds corpus.sqlite)")->required();
  cmd->add_option("dir_b", compare->b,
                  "Directory B (default: DIR_A, then with --release-a and --release-b)");
  cmd->add_option("--release-a", compare->release_a, "Only the runs of this release on side A");
  cmd->add_option("--release-b", compare->release_b, "Only the runs of this release on side B");
  cmd->add_option("--resamples", compare->bootstrap.resamples, "Bootstrap resamples")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--seed", compare->bootstrap.seed, "Bootstrap seed")->capture_default_str();
  cmd->add_option("--json", compare->json, "Also write the comparison as JSON here");
  cmd->add_option("--prior", compare->prior,
                  "Prior YAML (as sensitivity --prior): re-score the paired runs under every "
                  "drawn model; the share of models under which B is worse, per level");
  cmd->add_option("--model", compare->model,
                  "Behaviour model the --prior varies (default: embedded)");
  return {cmd, [compare] { return sumo_bridge::run_compare(*compare, std::cout); }};
}

}  // namespace fraccol::cli
