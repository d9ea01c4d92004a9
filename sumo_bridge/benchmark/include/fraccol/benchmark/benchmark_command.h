#pragma once
// `fraccol benchmark --out DIR --scenes N [--collision-share P] [--population P]
// [--families F,…] [--responder-log reacted|unreacted] [--seed S] [--calibrate-on SEED
// [--calibrate-scenes M]]`: a synthetic naturalistic benchmark (issue 5), with an optional
// fit/test split (issue 16, benchmark_split.h).
// Generates labelled conflict scenes in SUMO (benchmark_generator.h) and writes, each file
// complete or absent:
//   DIR/scenes.csv      the scenes in the SCENES.csv format (README "Formats")
//   DIR/meta.csv        META.csv with initiator, responder, PoR, conflict type and the ground
//                       truth gt_severity of every scene: `fraccol score` / `verify` input
//   DIR/benchmark.json  population, seed, families, requested and realised collision share,
//                       counts by family and level for the scenes kept and for every candidate
//                       generated, the episode settings and the ranges of every drawn
//                       condition, and notes on what the selection does to the comparison
//
// Without --collision-share the first N candidates are kept (no selection). With it, the
// candidate stream is read until round(N·P) colliding and N − round(N·P) non-colliding
// scenes are kept, in stream order: selection on the outcome, like SHRP2's crash and
// near-crash selection (benchmark.json "notes" says why that biases Σfc against GT).
//
// --responder-log unreacted (population models only) writes each scene's no-reaction
// episode — the same scene with the responder never reacting — labelled with the reacting
// human's outcome: logs that do not already hold the reaction the scorer models, as in a
// replay where the responder did not respond. The default, reacted, writes what happened.
// --calibrate-on SEED adds the out-of-sample check of a calibrated responder model
// (benchmark_split.h): DIR/fit/ (the fit sample, its model.yaml and calibration.json, the
// timing-only model_timing.yaml and calibration_timing.json), DIR/verify-literature/,
// DIR/verify-calibrated/ and DIR/verify-calibrated-timing/ (`fraccol verify` of DIR's scenes
// by each model), and benchmark.json "out_of_sample" with the rows; the summary prints them.
// Same arguments ⇒ byte-identical outputs.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fraccol::sumo_bridge {

struct BenchmarkArgs {
  std::filesystem::path out;              ///< output directory (created when missing)
  std::size_t scenes = 0;                 ///< N ≥ 1
  std::optional<double> collision_share;  ///< P ∈ [0, 1]
  /// A behaviour-model file, sumo:krauss or sumo:eidm (benchmark_population.h); empty: the
  /// shipped scenarios/populations/nieon.yaml.
  std::string population;
  std::vector<std::string> families;      ///< empty: all four
  std::string responder_log = "reacted";  ///< "reacted" or "unreacted"
  std::uint64_t seed = 1;
  /// The fit sample's seed (≠ seed): calibrate on it, verify on these scenes.
  std::optional<std::uint64_t> calibrate_on;
  std::optional<std::size_t> calibrate_scenes;  ///< the fit sample's size; nullopt: scenes
  std::filesystem::path source_dir;       ///< holds networks/ and scenarios/
};

/// Generates and writes the benchmark; returns a one-paragraph summary for stdout.
/// risk::InputError (exit 2) on a bad argument or population file, before SUMO starts;
/// std::runtime_error (exit 3) when SUMO fails, an output cannot be written, or the stream
/// yields too few scenes of one outcome for the requested share.
std::string run_benchmark(const BenchmarkArgs& args);

}  // namespace fraccol::sumo_bridge
