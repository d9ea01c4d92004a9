#pragma once
// What the subcommands' --help shares: the --kernel and --threads options, the names an option accepts,
// `--help-format` (the scenario and sweep file formats, printed from the documentation the
// binary embeds at build time: the comment block at the top of scenarios/default.yaml and
// scenarios/sweeps/smoke.yaml, so that the text has one source) and the version.
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

namespace fraccol::cli {

/// "fraccol 0.1.0": the project version of this build.
std::string version_text();

/// --kernel fast|reference (default fast) into `kernel`.
void add_kernel_option(CLI::App& cmd, std::string& kernel);

/// --threads N (1..256) into `threads`, whose value on entry is the default shown.
void add_threads_option(CLI::App& cmd, int& threads);

/// The CPUs this process may run on (at least 1): the --threads default of the commands that
/// only score (score, verify).
int all_cores();

/// "rear_end_lead_stopped, …": the 32 conflict types, comma-separated.
std::string conflict_types_text();

/// The "---- … format ----" section of a YAML file's leading comments, without the "# ":
/// from that line to the end of its comment block.
std::string documented_format(std::string_view yaml);

/// --help-format: prints `text` (a `what` file's documented format) and exits 0, even when
/// required options are missing (as --help does).
void add_help_format(CLI::App& cmd, const std::string& what, std::string text);

/// The embedded text of scenarios/sweeps/smoke.yaml (generated at build time).
const std::string& sweep_example_yaml();

}  // namespace fraccol::cli
