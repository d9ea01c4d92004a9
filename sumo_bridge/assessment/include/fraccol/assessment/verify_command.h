#pragma once
// `fraccol verify`: the paper's verification (§4) of the framework on a labelled corpus —
// every scene of SCENES.csv scored as by `fraccol score`, its META.csv row giving the
// ground-truth level (gt_severity, required for every scene). Writes into the output
// directory, each file complete or absent:
//   checks.csv   one row per scene: the three scene checks (verify_checks.h) and the levels
//   table.csv    the aggregate table (verify_table.h), header model,gt_collision,L0,L1,L2,NC,Total
//   table.txt    the same as aligned text, with the bootstrap intervals of the totals
//   verify.json  counts and shares per check, the failing scenes of each, the table and the
//                bootstrap intervals
//   table.png    the figure (scripts/plot_table.py), when /usr/bin/python3 can draw it
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "fraccol/assessment/bootstrap.h"
#include "fraccol/offline/score_command.h"

namespace fraccol::sumo_bridge {

struct VerifyArgs : ScoreInputs {
  std::filesystem::path out;  ///< output directory (created when missing)
  BootstrapOptions bootstrap;
  /// scripts/plot_table.py; run as `/usr/bin/python3 SCRIPT DIR` when both exist. A failing
  /// plot is a warning, never a failure of the command.
  std::optional<std::filesystem::path> plot_script;
};

/// The checks.csv header (a contract: columns may be appended, never reordered).
const std::string& checks_csv_header();

/// Verifies every scene and writes the outputs. Throws risk::InputError on bad input (a
/// scene without gt_severity names the meta file, its row and the field), before any output
/// is written; std::runtime_error when an output cannot be written. Returns the text for
/// stdout: the per-check summary, the table and the bootstrap intervals.
std::string run_verify(const VerifyArgs& args);

/// What run_verify writes and prints: its stdout text and verify.json's content (for a
/// command that verifies as part of its work, `fraccol benchmark --calibrate-on`).
struct VerifyOutcome {
  std::string text;
  nlohmann::ordered_json summary;
};
/// run_verify, returning the summary too (same outputs, same errors).
VerifyOutcome verify_and_write(const VerifyArgs& args);

}  // namespace fraccol::sumo_bridge
