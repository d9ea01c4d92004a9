// `fraccol benchmark`: labelled synthetic conflict scenes generated in SUMO.
#include <memory>
#include <sstream>

#include "fraccol/cli/commands.h"

namespace fraccol::cli {

Subcommand add_benchmark(CLI::App& app, CarryOutBenchmark carry_out) {
  struct Options {
    sumo_bridge::BenchmarkArgs bench;
    std::string families;
  };
  auto o = std::make_shared<Options>();
  sumo_bridge::BenchmarkArgs& bench = o->bench;
  CLI::App* cmd = app.add_subcommand(
      "benchmark", "Generate labelled synthetic conflict scenes in SUMO (verify/score input)");
  cmd->add_option("--out", bench.out, "Output directory")->required();
  cmd->add_option("--scenes", bench.scenes, "Scenes to keep")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--collision-share", bench.collision_share,
                  "Keep exactly this share of colliding scenes (selection on outcome)");
  cmd->add_option("--population", bench.population,
                  "Behaviour-model YAML, sumo:krauss or sumo:eidm "
                  "(default: scenarios/populations/nieon.yaml)");
  cmd->add_option("--families", o->families,
                  "Comma-separated: rear_end,cut_in,crossing,vru (default: all)");
  cmd->add_option("--responder-log", bench.responder_log,
                  "Scenes carry the reacted episode or its no-reaction twin")
      ->check(CLI::IsMember({"reacted", "unreacted"}))
      ->capture_default_str();
  cmd->add_option("--seed", bench.seed, "Seed")->capture_default_str();
  cmd->add_option("--calibrate-on", bench.calibrate_on,
                  "Fit/test split: calibrate on the unselected stream of this seed (into "
                  "DIR/fit), verify these scenes with the literature and calibrated models");
  cmd->add_option("--calibrate-scenes", bench.calibrate_scenes,
                  "Scenes of the fit sample (default: --scenes); needs --calibrate-on")
      ->check(CLI::PositiveNumber);
  return {cmd, [o, carry_out = std::move(carry_out)] {
            o->bench.source_dir = source_dir();
            std::stringstream names(o->families);
            for (std::string name; std::getline(names, name, ',');) o->bench.families.push_back(name);
            return carry_out(o->bench);
          }};
}

}  // namespace fraccol::cli
