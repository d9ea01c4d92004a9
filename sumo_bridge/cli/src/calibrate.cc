// `fraccol calibrate`: the responder model fitted to the reactions in labelled conflicts.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "fraccol/cli/commands.h"
#include "fraccol/offline/calibrate_command.h"
#include "fraccol/risk/error.h"

namespace fraccol::cli {

Subcommand add_calibrate(CLI::App& app) {
  struct Options {
    sumo_bridge::CalibrateArgs calibrate;
    std::vector<std::string> families;
  };
  auto o = std::make_shared<Options>();
  sumo_bridge::CalibrateArgs& c = o->calibrate;
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "Fit the responder behaviour model to the reactions in labelled scenes");
  cmd->add_option("--scenes", c.scenes, "Scene CSV")->required();
  cmd->add_option("--meta", c.meta, "Meta CSV (roles, PoR, conflict type)")->required();
  cmd->add_option("--out", c.out, "Behaviour model YAML to write")->required();
  cmd->add_option("--report", c.report,
                  "Measurements and goodness of fit (JSON; default: calibration.json beside "
                  "--out)");
  cmd->add_option("--family", o->families,
                  "PARAM=FAMILY: hrt, jerk, decel or alpha fitted as auto (normal or "
                  "lognormal, lower AIC; alpha: normal), normal, lognormal or pmf")
      ->type_name("PARAM=FAMILY");
  cmd->add_option("--bins", c.bins, "Bins of every written distribution")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--min-conflicts", c.min_conflicts,
                  "Uncensored measurements a type or group needs for its own fit")
      ->check(CLI::Range(3, 100000000))
      ->capture_default_str();
  cmd->add_option("--inattentive", c.inattentive,
                  "auto: fit the inattentive mixture and keep it if its BIC is lower; none")
      ->check(CLI::IsMember({"auto", "none"}))
      ->capture_default_str();
  cmd->add_option("--keep", c.keep,
                  "jerk or decel: write the embedded literature model's value instead of the "
                  "fit (the fit is still reported)")
      ->type_name("PARAM");
  return {cmd, [o] {
            for (const std::string& f : o->families) {
              const std::size_t eq = f.find('=');
              if (eq == std::string::npos) {
                throw risk::InputError("", 0, "--family", "'" + f + "' is not PARAM=FAMILY");
              }
              o->calibrate.families[f.substr(0, eq)] = f.substr(eq + 1);
            }
            std::cout << sumo_bridge::run_calibrate(o->calibrate);
            return 0;
          }};
}

}  // namespace fraccol::cli
