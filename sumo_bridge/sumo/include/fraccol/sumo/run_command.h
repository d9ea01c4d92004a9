#pragma once
// `fraccol run`: one SUMO run of a scenario (or the embedded default) into a run directory
// holding summary.json, conflicts.csv, corpus.sqlite and sumo-collisions.xml.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "fraccol/corpus/conflict_filter.h"

namespace fraccol::sumo_bridge {

struct RunArgs {
  std::optional<std::filesystem::path> scenario;  ///< nullopt: the embedded default
  std::filesystem::path out;                      ///< run directory (created)
  std::optional<std::uint64_t> seed;
  std::optional<double> end;                      ///< [s]
  int threads = 1;
  bool detect = true;
  double ttc_threshold = 1.5;                     ///< [s], see RunOptions
  std::optional<std::filesystem::path> model;     ///< nullopt: the embedded default model
  std::filesystem::path source_dir;               ///< where networks/ and scenarios/ live
  std::vector<std::string> sumo_args;             ///< appended to the scenario's sumo_args
  std::optional<std::string> release;             ///< overrides the scenario's release
  ConflictFilterText keep;                        ///< --keep-*: conflicts to keep (default all)
  std::vector<std::string> budgets;               ///< --budget texts (budget.h), checked first
  std::optional<std::filesystem::path> junit;     ///< --junit: JUnit XML report of the gate
  /// --prior: a model prior (risk/model_prior.h); summary.json gets its `prior` block
  /// (assessment/prior_summary.h) and budgets may bound its quantiles (fc.total.q90).
  std::optional<std::filesystem::path> prior;
  /// --ads-listen / --ads-command: drive the ADS from an external program (policy external,
  /// README "Bring your own ADS"), overriding the scenario's `external` settings.
  std::optional<std::string> ads_listen;
  std::optional<std::string> ads_command;
};

/// Runs and writes every output; prints a short table on `out`; then gates the run
/// directory against the budgets and writes the JUnit report (one case). Returns the exit
/// code: 0; 1 when a budget is broken; 130 when `stop` ended the run early (outputs then
/// say "complete": false; this wins over 1); 3 when the external ADS failed (outputs written,
/// "complete": false; wins over 130). Throws risk::InputError (exit 2; a bad budget
/// before SUMO starts) and SumoError (exit 3).
int run_run(const RunArgs& args, const std::atomic<bool>& stop, std::ostream& out);

}  // namespace fraccol::sumo_bridge
