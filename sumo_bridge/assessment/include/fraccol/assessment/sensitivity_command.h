#pragma once
// `fraccol sensitivity`: how much Σ fractional collisions depends on the model (issue 15).
// One-at-a-time sweeps (risk/sensitivity.h) of the model quantities `--vary` names, over a
// scene set (--scenes/--meta, scored as `fraccol score` scores them) or over the conflicts of
// a run, sweep or merge directory (re-scored from the trajectories its corpus.sqlite
// stores). Writes, each complete or absent (README "Formats"):
//   sensitivity.csv   one row per variation and value: Σ P(L0), Σ P(L1), Σ P(L2), Σ fc, …
//   sensitivity.json  the model's own sums, per variation its values, elasticity at the
//                     model's value, swing and rank, and the tornado (ranked by swing); with
//                     --prior, Σ fc per level over the drawn models (median, 90 % interval)
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fraccol/risk/scorer.h"

namespace fraccol::sumo_bridge {

struct SensitivityArgs {
  std::optional<std::filesystem::path> dir;     ///< a directory with corpus.sqlite
  std::optional<std::filesystem::path> scenes;  ///< or a scene CSV …
  std::optional<std::filesystem::path> meta;    ///< … with its meta CSV
  std::optional<std::filesystem::path> model;   ///< nullopt: the embedded default model
  risk::ScoreOptions options;
  std::vector<std::string> vary;               ///< `PARAM[@TYPE[/GROUP]]=LO:HI:N`, each as given
  std::optional<std::filesystem::path> prior;  ///< --prior FILE (risk/model_prior.h)
  bool reweight = true;                        ///< false: --no-reweight, every value scored in full
  std::filesystem::path out;                   ///< output directory
};

/// The parameters `--vary` accepts, one line each with what a change of it costs (for
/// --help and the README).
std::string sensitivity_parameters_text();

/// Runs the sweeps and writes DIR/sensitivity.csv and DIR/sensitivity.json. Returns the
/// tornado as a table for standard output. risk::InputError (exit 2) on a bad --vary (naming
/// it and its text) or prior (its file, line and key), neither of them, both or neither of DIR and
/// --scenes, --meta without --scenes, or bad input files; nothing is written then.
std::string run_sensitivity(const SensitivityArgs& args);

}  // namespace fraccol::sumo_bridge
