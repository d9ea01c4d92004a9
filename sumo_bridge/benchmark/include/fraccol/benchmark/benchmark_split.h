#pragma once
// The benchmark's fit/test split (`fraccol benchmark --calibrate-on SEED`, issue 16): does a
// responder model calibrated on one sample of a population predict the conflicts of another?
//
// The fit sample is the unselected stream of the first M candidates (--calibrate-scenes, by
// default --scenes) of the same population and families under seed SEED, with the reactions
// as logged — what `fraccol benchmark --out DIR/fit --scenes M --seed SEED --population P
// --families F` writes (a seed mixes into every candidate's streams, benchmark_random.h, so
// another seed draws other initial conditions and other drivers). `fraccol calibrate`'s engine
// (offline/calibrate_command.h, default options) fits DIR/fit/model.yaml and
// DIR/fit/calibration.json on it. The benchmark's own scenes, the test sample, are then
// verified (assessment/verify_command.h, default kernel and bootstrap, no table.png) with
// the literature model (the embedded default) into DIR/verify-literature/ and with the
// calibrated one into DIR/verify-calibrated/, and a third row calibrates the timing only
// (`calibrate --keep jerk --keep decel`: the literature's braking magnitude, the measured
// one being what SUMO's drivers chose in mild conflicts) into DIR/fit/model_timing.yaml,
// DIR/fit/calibration_timing.json and DIR/verify-calibrated-timing/ — the same numbers as
// `fraccol calibrate` and `fraccol verify` run by hand on those files. Each row: GT collisions, Σfc and Σfc − GT
// with verify's percentile-bootstrap 95 % intervals, how many scenes' most probable level
// is GT, and the no-reaction model's total.
#include <string>

#include <nlohmann/json.hpp>

#include "fraccol/benchmark/benchmark_command.h"

namespace fraccol::sumo_bridge {

/// The fit sample's arguments: DIR/fit, M scenes, seed SEED, no selection, reacted logs,
/// the population and families of `test`. `test.calibrate_on` is set.
BenchmarkArgs fit_sample_args(const BenchmarkArgs& test);

/// Calibrates on the generated fit sample (DIR/fit), fully and the timing only; returns
/// `fraccol calibrate`'s summaries as {"calibrated": …, "calibrated_timing": …}.
/// risk::InputError (exit 2) when no agent type can be fitted, nothing of the model written.
nlohmann::ordered_json calibrate_fit_sample(const BenchmarkArgs& test);

struct OutOfSample {
  nlohmann::ordered_json json;  ///< benchmark.json "out_of_sample"
  std::string text;             ///< lines for the command's summary
};

/// Verifies the written test sample (DIR/scenes.csv, DIR/meta.csv) with both models.
OutOfSample score_out_of_sample(const BenchmarkArgs& test,
                                const nlohmann::ordered_json& calibrations);

}  // namespace fraccol::sumo_bridge
