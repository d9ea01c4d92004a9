// Recovery on SUMO benchmark scenes (issue 16): synthetic humans drawn from a known model
// (test/data/calibration_population.yaml) answer 800 benchmark conflicts (200 per family);
// `fraccol calibrate` on their logs recovers the model — each parameter's mean within 5 %
// and spread within 15 % of the population's (both as the scorer's discretised grids);
// Markkula's α, whose mean is near 0.2, within 0.05 absolute (its standard error here is
// 0.3/√200 = 0.021; 5 % of 0.2 would be half of one).
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace fraccol::risk
