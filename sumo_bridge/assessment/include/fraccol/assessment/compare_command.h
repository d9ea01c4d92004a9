#pragma once
// `fraccol compare DIR_A DIR_B` (README "Comparing releases"): how many more (or fewer)
// fractional collisions release B has than release A on the same scenarios and seeds.
// Runs are paired by (scenario, seed); per level L0, L1, L2 and total the difference
// Σ over pairs (fc_B − fc_A) with a paired percentile-bootstrap 95 % interval (pairs drawn
// with replacement, bootstrap.h), the mean per pair and its interval (the sum's divided by
// the number of pairs). Runs in only one directory are listed and left out. Then the pairs
// where B is worse than A, largest total difference first, each with B's conflicts that
// carry its fractional collisions.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "fraccol/risk/aggregate.h"
#include "fraccol/assessment/bootstrap.h"
#include "fraccol/assessment/budget.h"

namespace fraccol::sumo_bridge {

struct CompareArgs {
  std::filesystem::path a, b;  ///< directories holding corpus.sqlite (run, sweep or merge);
                               ///< an empty b is a: one directory, two releases
  /// --release-a, --release-b: only that release's runs of a side (a sweep of several
  /// releases compared with itself); risk::InputError when the side has no such run.
  std::optional<std::string> release_a, release_b;
  BootstrapOptions bootstrap;  ///< --resamples, --seed (level 0.95)
  std::optional<std::filesystem::path> json;  ///< --json FILE
  /// --prior FILE: also re-score the paired runs under every drawn model (prior_comparison.h)
  std::optional<std::filesystem::path> prior;
  std::optional<std::filesystem::path> model;  ///< --model, the model the prior varies
};

/// One run's fractional collisions as compare needs them.
struct RunFc {
  std::string run_id, scenario, release;
  std::uint64_t seed = 0;
  risk::LevelSums fc;             ///< Σ of its conflicts' PMFs, in scene order
  std::vector<Culprit> conflicts; ///< those with fc > 0, largest fc first
};

/// The runs of a corpus file, ordered by run id.
std::vector<RunFc> read_run_fcs(const std::filesystem::path& corpus_file);

struct RunPair {
  const RunFc* a = nullptr;
  const RunFc* b = nullptr;
  /// fc_B − fc_A per level L0, L1, L2, then total.
  std::array<double, 4> difference{0, 0, 0, 0};
};

struct LevelDifference {
  Interval sum;   ///< Σ over pairs of fc_B − fc_A, and its bootstrap interval
  Interval mean;  ///< the same divided by the number of pairs
};

struct Comparison {
  std::vector<RunPair> pairs;              ///< ordered by scenario, then seed
  std::vector<const RunFc*> only_a, only_b;
  std::array<LevelDifference, 4> levels;   ///< L0, L1, L2, total
  /// Indices into `pairs` of those where B's fc exceeds A's in total or at some level:
  /// largest total difference first (ties by scenario and seed).
  std::vector<std::size_t> worse;
};

/// Pairs and compares; risk::InputError when a directory has two runs of the same scenario
/// and seed (`a_name`, `b_name` name the sides in the message) or no run has a partner.
/// The comparison points into `a` and `b`.
Comparison compare_runs(const std::vector<RunFc>& a, const std::vector<RunFc>& b,
                        const BootstrapOptions& options, const std::string& a_name = "A",
                        const std::string& b_name = "B");

/// The JSON document of --json (the same numbers as the table).
nlohmann::ordered_json comparison_json(const Comparison& c, const CompareArgs& args);

/// Only the runs of `release` (all when nullopt; "" is the runs without one); `side` names
/// the directory in the message when none is of that release.
std::vector<RunFc> runs_of_release(std::vector<RunFc> runs, const std::optional<std::string>& release,
                                   const std::string& side, std::string_view option);

/// Reads both corpora, prints the table on `out`, writes --json atomically. Returns 0.
/// risk::InputError (exit 2) when a directory has no corpus.sqlite, or as compare_runs.
int run_compare(const CompareArgs& args, std::ostream& out);

}  // namespace fraccol::sumo_bridge
