#include "fraccol/benchmark/benchmark_split.h"

#include <optional>

#include <fmt/format.h>

#include "fraccol/assessment/verify_command.h"
#include "fraccol/offline/calibrate_command.h"

namespace fraccol::sumo_bridge {
namespace {

using nlohmann::ordered_json;

// The models of the rows: the literature one, the calibrated one and the calibrated timing
// with the literature's braking magnitude (calibrate --keep jerk --keep decel).
struct SplitModel {
  const char* name;
  const char* model_file;   ///< under DIR/fit; nullptr: the embedded literature model
  const char* report_file;  ///< calibrate's report under DIR/fit
  const char* verify_dir;   ///< under DIR
  bool keep_magnitude;
};
constexpr SplitModel kSplitModels[] = {
    {"literature", nullptr, nullptr, "verify-literature", false},
    {"calibrated", "model.yaml", "calibration.json", "verify-calibrated", false},
    {"calibrated_timing", "model_timing.yaml", "calibration_timing.json",
     "verify-calibrated-timing", true},
};

std::filesystem::path fit_dir(const BenchmarkArgs& test) { return test.out / "fit"; }

// One model's row from its verify.json.
ordered_json row_json(const char* model, const ordered_json& verify, const std::string& dir) {
  const ordered_json& iv = verify["bootstrap"]["intervals"];
  const ordered_json& mp = verify["checks"]["most_probable_is_gt"];
  return {{"model", model},
          {"model_file", verify["model"]},
          {"verify", dir},
          {"scenes", verify["scenes"]},
          {"gt_collisions", iv["ground_truth"]["point"]},
          {"fc", iv["fractional"]},
          {"fc_minus_gt", iv["fractional_minus_ground_truth"]},
          {"most_probable_is_gt", {{"passed", mp["passed"]}, {"share", mp["share_passed"]}}},
          {"nrm", iv["no_reaction"]},
          {"nrm_minus_gt", iv["no_reaction_minus_ground_truth"]}};
}

std::string row_text(const ordered_json& row) {
  const auto interval = [](const ordered_json& i, bool sign) {
    const double p = i["point"].get<double>(), lo = i["lo"].get<double>(), hi = i["hi"].get<double>();
    return sign ? fmt::format("{:+.1f} [{:+.1f}, {:+.1f}]", p, lo, hi)
                : fmt::format("{:.1f} [{:.1f}, {:.1f}]", p, lo, hi);
  };
  return fmt::format(
      "  {:<17}  Sum(fc) {}  Sum(fc) - GT {}  most probable = GT {} ({:.1f} %)  NRM {:.0f}\n",
      row["model"].get<std::string>(), interval(row["fc"], false),
      interval(row["fc_minus_gt"], true), row["most_probable_is_gt"]["passed"].get<std::size_t>(),
      100 * row["most_probable_is_gt"]["share"].get<double>(), row["nrm"]["point"].get<double>());
}

}  // namespace

BenchmarkArgs fit_sample_args(const BenchmarkArgs& test) {
  BenchmarkArgs fit = test;
  fit.out = fit_dir(test);
  fit.scenes = test.calibrate_scenes.value_or(test.scenes);
  fit.collision_share = std::nullopt;
  fit.responder_log = "reacted";
  fit.seed = *test.calibrate_on;
  fit.calibrate_on = std::nullopt;
  fit.calibrate_scenes = std::nullopt;
  return fit;
}

ordered_json calibrate_fit_sample(const BenchmarkArgs& test) {
  ordered_json summaries;
  for (const SplitModel& m : kSplitModels) {
    if (!m.model_file) continue;
    CalibrateArgs args;
    args.scenes = fit_dir(test) / "scenes.csv";
    args.meta = fit_dir(test) / "meta.csv";
    args.out = fit_dir(test) / m.model_file;
    args.report = fit_dir(test) / m.report_file;
    if (m.keep_magnitude) args.keep = {"jerk", "decel"};
    summaries[m.name] = ordered_json::parse(run_calibrate(args));
  }
  return summaries;
}

OutOfSample score_out_of_sample(const BenchmarkArgs& test, const ordered_json& calibrations) {
  ordered_json rows = ordered_json::array();
  ordered_json bootstrap;
  std::string text;
  for (const SplitModel& m : kSplitModels) {
    VerifyArgs verify;
    verify.scenes = test.out / "scenes.csv";
    verify.meta = test.out / "meta.csv";
    if (m.model_file) verify.model = calibrations[m.name]["model"].get<std::string>();
    verify.out = test.out / m.verify_dir;
    const VerifyOutcome outcome = verify_and_write(verify);
    rows.push_back(row_json(m.name, outcome.summary, verify.out.string()));
    bootstrap = outcome.summary["bootstrap"];
    bootstrap.erase("intervals");
    text += row_text(rows.back());
  }
  const ordered_json& calibration = calibrations["calibrated"];
  const ordered_json& onset = calibration["counts"]["onset"];
  const auto count = [&](const char* reason) {
    return onset.contains(reason) ? onset[reason].get<std::size_t>() : std::size_t{0};
  };
  const BenchmarkArgs fit = fit_sample_args(test);
  ordered_json json = {
      {"fit", {{"dir", fit.out.string()},
               {"seed", fit.seed},
               {"scenes", fit.scenes},
               {"selection", "none: the first N candidates, reactions as logged"},
               {"model", calibration["model"]},
               {"report", calibration["report"]},
               {"model_timing", calibrations["calibrated_timing"]["model"]},
               {"report_timing", calibrations["calibrated_timing"]["report"]},
               {"counts", calibration["counts"]},
               {"types", calibration["types"]},
               {"inattentive", calibration["inattentive"]}}},
      {"test", {{"seed", test.seed}, {"scenes", test.scenes}}},
      {"literature_model", "<default model> (the embedded NIEON literature model)"},
      {"bootstrap", bootstrap},
      {"rows", rows}};
  text = fmt::format(
             "out of sample: calibrated on seed {} ({} scenes: {} usable reactions, braking at "
             "PoR {}, poor fit {}, not reacted {}) -> {}; scored on these {} scenes (seed {}), GT "
             "{:.0f} collisions:\n",
             fit.seed, fit.scenes, count("usable"), count("braking_at_por"), count("poor_fit"),
             count("not_reacted"), calibration["model"].get<std::string>(), test.scenes, test.seed,
             rows[0]["gt_collisions"].get<double>()) +
         text;
  return {json, text};
}

}  // namespace fraccol::sumo_bridge
