// Recovery on SUMO benchmark scenes (issue 16): synthetic humans drawn from a known model
// (test/data/calibration_population.yaml) answer 800 benchmark conflicts (200 per family);
// `fraccol calibrate` on their logs recovers the model — each parameter's mean within 5 %
// and spread within 15 % of the population's (both as the scorer's discretised grids);
// Markkula's α, whose mean is near 0.2, within 0.05 absolute (its standard error here is
// 0.3/√200 = 0.021; 5 % of 0.2 would be half of one).
// The fit/test split (`fraccol benchmark --calibrate-on`): the fit sample is another seed's
// stream, disjoint from the test scenes, and its rows are `fraccol calibrate` + `fraccol
// verify` run by hand on the same files.
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fraccol/risk/behaviour_model.h"
#include "fraccol_process.h"
#include "test_dir.h"

namespace fraccol::risk {
namespace {

namespace fs = std::filesystem;

std::pair<double, double> moments(const std::vector<Reaction>& grid, double Reaction::*field) {
  double m1 = 0, m2 = 0;
  for (const Reaction& r : grid) m1 += r.weight * (r.*field), m2 += r.weight * (r.*field) * (r.*field);
  return {m1, std::sqrt(m2 - m1 * m1)};
}

TEST(CalibrationBenchmark, RecoversThePopulationsParameters) {
  const fs::path dir = test::fresh_test_dir("calibration_benchmark");
  const std::string population =
      std::string(FRACCOL_SOURCE_DIR) + "/test/data/calibration_population.yaml";
  ASSERT_EQ(test::run_fraccol("benchmark --out " + (dir / "b").string() +
                                  " --scenes 800 --seed 3 --population " + population,
                              dir),
            0)
      << test::slurp(dir / "stderr.txt");
  ASSERT_EQ(test::run_fraccol("calibrate --scenes " + (dir / "b/scenes.csv").string() +
                                  " --meta " + (dir / "b/meta.csv").string() + " --out " +
                                  (dir / "model.yaml").string() + " --family jerk=pmf",
                              dir),
            0)
      << test::slurp(dir / "stderr.txt");
  const BehaviourModel truth = load_behaviour_model(population);
  const BehaviourModel fitted = load_behaviour_model(dir / "model.yaml");
  // opposite_direction has no conflicts here: both models answer it with `default`, the
  // calibrated one fitted on all fixed-timing conflicts (HRT) or all of them (jerk, decel).
  const auto group = ConflictGroup::kOppositeDirection;
  const auto& t = truth.response(AgentType::kPassenger, group).grid;
  const auto& f = fitted.response(AgentType::kPassenger, group).grid;
  for (double Reaction::*field : {&Reaction::timing, &Reaction::jerk, &Reaction::decel}) {
    const auto [tm, ts] = moments(t, field);
    const auto [fm, fs_] = moments(f, field);
    EXPECT_NEAR(fm, tm, 0.05 * tm);
    EXPECT_NEAR(fs_, ts, 0.15 * ts);
  }
  const auto& ta = *truth.response(AgentType::kPassenger, ConflictGroup::kRearEnd).kinematic_grid;
  const auto& fa = fitted.response(AgentType::kPassenger, ConflictGroup::kRearEnd).kinematic_grid;
  ASSERT_TRUE(fitted.response(AgentType::kPassenger, ConflictGroup::kRearEnd).kinematic_grid);
  const auto [tm, ts] = moments(ta, &Reaction::timing);
  const auto [fm, fs_] = moments(*fa, &Reaction::timing);
  EXPECT_NEAR(fm, tm, 0.05);
  EXPECT_NEAR(fs_, ts, 0.15 * ts);
  // The population has no inattentive share, and the criterion finds none.
  EXPECT_NE(test::slurp(dir / "model.yaml").find("no mixture"), std::string::npos);
}

// Each scene's rows of a scenes.csv without its scene id: what the scene is, not its name.
std::set<std::string> scene_contents(const fs::path& scenes_csv) {
  std::map<std::string, std::string> by_id;
  std::istringstream in(test::slurp(scenes_csv));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const std::size_t comma = line.find(',');
    by_id[line.substr(0, comma)] += line.substr(comma) + "\n";
  }
  std::set<std::string> contents;
  for (const auto& [id, rows] : by_id) contents.insert(rows);
  return contents;
}

TEST(CalibrationBenchmark, FitTestSplitCalibratesOnOneSeedAndVerifiesAnothersScenes) {
  const fs::path dir = test::fresh_test_dir("calibration_split");
  const std::string b = (dir / "b").string();
  const std::string common = " --population sumo:eidm";
  ASSERT_EQ(test::run_fraccol("benchmark --out " + b + " --scenes 60 --seed 5 --calibrate-on 4 "
                                  "--calibrate-scenes 200" + common,
                              dir),
            0)
      << test::slurp(dir / "stderr.txt");
  const std::string printed = test::slurp(dir / "stdout.txt");
  EXPECT_NE(printed.find("out of sample: calibrated on seed 4 (200 scenes"), std::string::npos)
      << printed;

  // The fit sample is seed 4's unselected stream, the test sample seed 5's: each is what
  // `benchmark` writes for its seed alone, and no scene of one is a scene of the other.
  ASSERT_EQ(test::run_fraccol("benchmark --out " + (dir / "fit").string() +
                                  " --scenes 200 --seed 4" + common, dir), 0);
  ASSERT_EQ(test::run_fraccol("benchmark --out " + (dir / "test").string() +
                                  " --scenes 60 --seed 5" + common, dir), 0);
  for (const char* file : {"scenes.csv", "meta.csv"}) {
    EXPECT_EQ(test::slurp(dir / "b/fit" / file), test::slurp(dir / "fit" / file)) << file;
    EXPECT_EQ(test::slurp(dir / "b" / file), test::slurp(dir / "test" / file)) << file;
  }
  const std::set<std::string> fit = scene_contents(dir / "b/fit/scenes.csv");
  const std::set<std::string> tested = scene_contents(dir / "b/scenes.csv");
  ASSERT_EQ(fit.size(), 200u);
  ASSERT_EQ(tested.size(), 60u);
  for (const std::string& scene : tested) EXPECT_FALSE(fit.count(scene));

  // calibrate and verify by hand on the same files give the same models and the same rows:
  // the full calibration and the timing only (the literature's braking magnitude).
  const std::string calibrate =
      "calibrate --scenes " + b + "/fit/scenes.csv --meta " + b + "/fit/meta.csv --out ";
  ASSERT_EQ(test::run_fraccol(calibrate + (dir / "model.yaml").string(), dir), 0)
      << test::slurp(dir / "stderr.txt");
  ASSERT_EQ(test::run_fraccol(calibrate + (dir / "model_timing.yaml").string() + " --report " +
                                  (dir / "calibration_timing.json").string() +
                                  " --keep jerk --keep decel",
                              dir),
            0)
      << test::slurp(dir / "stderr.txt");
  EXPECT_EQ(test::slurp(dir / "model.yaml"), test::slurp(dir / "b/fit/model.yaml"));
  EXPECT_EQ(test::slurp(dir / "model_timing.yaml"), test::slurp(dir / "b/fit/model_timing.yaml"));
  const nlohmann::json split =
      nlohmann::json::parse(test::slurp(dir / "b/benchmark.json"))["out_of_sample"];
  EXPECT_EQ(split["fit"]["seed"], 4);
  EXPECT_EQ(split["test"]["seed"], 5);
  const struct {
    const char* name;
    std::string model;
    const char* split_dir;
  } models[] = {{"literature", "", "verify-literature"},
                {"calibrated", " --model " + (dir / "model.yaml").string(), "verify-calibrated"},
                {"calibrated_timing", " --model " + (dir / "model_timing.yaml").string(),
                 "verify-calibrated-timing"}};
  ASSERT_EQ(split["rows"].size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const fs::path out = dir / ("verify" + std::to_string(i));
    ASSERT_EQ(test::run_fraccol("verify --scenes " + b + "/scenes.csv --meta " + b +
                                    "/meta.csv --out " + out.string() + models[i].model,
                                dir),
              0)
        << test::slurp(dir / "stderr.txt");
    const nlohmann::json v = nlohmann::json::parse(test::slurp(out / "verify.json"));
    const nlohmann::json& iv = v["bootstrap"]["intervals"];
    const nlohmann::json& row = split["rows"][i];
    EXPECT_EQ(row["model"], models[i].name);
    EXPECT_EQ(row["gt_collisions"], iv["ground_truth"]["point"]);
    EXPECT_EQ(row["fc"], iv["fractional"]);
    EXPECT_EQ(row["fc_minus_gt"], iv["fractional_minus_ground_truth"]);
    EXPECT_EQ(row["nrm"], iv["no_reaction"]);
    EXPECT_EQ(row["most_probable_is_gt"]["passed"], v["checks"]["most_probable_is_gt"]["passed"]);
    // The verify directories the split leaves are those of the by-hand runs.
    EXPECT_EQ(test::slurp(out / "checks.csv"),
              test::slurp(dir / "b" / models[i].split_dir / "checks.csv"));
  }
  // The three models differ on these scenes (else the comparison above proves little).
  EXPECT_NE(split["rows"][0]["fc"], split["rows"][1]["fc"]);
  EXPECT_NE(split["rows"][1]["fc"], split["rows"][2]["fc"]);
  EXPECT_NE(split["rows"][0]["fc"], split["rows"][2]["fc"]);
}

TEST(CalibrationBenchmark, FitSampleOfTheTestSeedOrWithoutASeedIsBadInput) {
  const fs::path dir = test::fresh_test_dir("calibration_split_bad");
  const std::string out = " --out " + (dir / "b").string() + " --scenes 5 --population sumo:eidm";
  EXPECT_EQ(test::run_fraccol("benchmark" + out + " --seed 3 --calibrate-on 3", dir), 2);
  EXPECT_NE(test::slurp(dir / "stderr.txt").find("--calibrate-on"), std::string::npos);
  EXPECT_EQ(test::run_fraccol("benchmark" + out + " --calibrate-scenes 50", dir), 2);
  EXPECT_NE(test::slurp(dir / "stderr.txt").find("needs --calibrate-on"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "b"));
  // A fit sample too small to fit any type: exit 2, no model and no test sample written.
  EXPECT_EQ(test::run_fraccol("benchmark" + out + " --calibrate-on 4 --calibrate-scenes 20", dir), 2);
  EXPECT_NE(test::slurp(dir / "stderr.txt").find("b/fit/scenes.csv"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "b/fit/model.yaml"));
  EXPECT_FALSE(fs::exists(dir / "b/scenes.csv"));
}

}  // namespace
}  // namespace fraccol::risk
