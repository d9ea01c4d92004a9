// Model priors (risk/model_prior.h): reading with file, line and key on every improper
// distribution; seeded, reproducible draws inside their support; quantiles; and each drawn
// model's sums equal to scoring that model in full.
#include "fraccol/risk/model_prior.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fraccol/risk/error.h"
#include "scene_builders.h"

namespace fraccol::risk {
namespace {

const BehaviourModel& default_model() {
  static const BehaviourModel model =
      parse_behaviour_model(default_model_yaml(), "<default model>");
  return model;
}

ModelPrior parse(const std::string& yaml) {
  return parse_model_prior(yaml, "prior.yaml", default_model());
}

// Parsing `yaml` fails at prior.yaml, `line`, key path `key`, with `why` in the message.
void expect_bad(const std::string& yaml, std::size_t line, const std::string& key,
                const std::string& why) {
  try {
    parse(yaml);
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "prior.yaml") << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.field(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  }
}

TEST(ModelPrior, ReadsEveryFamily) {
  const ModelPrior p = parse(
      "draws: 7\nseed: 4\nparameters:\n"
      "  hrt_scale: {lognormal: [0.0, 0.1]}\n"
      "  decel_scale@truck: {normal: [1.0, 0.1], clip: [0.6, 1.4]}\n"
      "  restitution: {uniform: [0.05, 0.2]}\n");
  EXPECT_EQ(p.draws, 7u);
  EXPECT_EQ(p.seed, 4u);
  ASSERT_EQ(p.entries.size(), 3u);
  EXPECT_EQ(p.entries[1].parameter, ModelParameter::kDecelScale);
  EXPECT_EQ(p.entries[1].scope.text(), "truck");
  EXPECT_EQ(p.entries[2].family, PriorFamily::kUniform);
}

TEST(ModelPrior, AnUnknownParameterNamesItsLineAndKey) {
  expect_bad("draws: 5\nparameters:\n  hrt_scal: {uniform: [0.9, 1.1]}\n", 3, "parameters.hrt_scal",
             "did you mean 'hrt_scale'?");
}

TEST(ModelPrior, TheHrtTiltIsForVaryOnly) {
  expect_bad("draws: 5\nparameters:\n  hrt_tilt: {uniform: [-1, 1]}\n", 3, "parameters.hrt_tilt",
             "hrt_tilt is not accepted in a prior (only by --vary)");
}

TEST(ModelPrior, ANonPositiveSigmaIsNotProper) {
  expect_bad(
      "draws: 5\nparameters:\n  decel_scale:\n    normal: [1.0, 0.0]\n    clip: [0.5, 1.5]\n", 4,
      "parameters.decel_scale.normal", "sigma must be > 0");
}

TEST(ModelPrior, AUniformNeedsLoBelowHi) {
  expect_bad("draws: 5\nparameters:\n  restitution: {uniform: [0.3, 0.1]}\n", 3,
             "parameters.restitution.uniform", "uniform needs lo < hi");
}

TEST(ModelPrior, AClipWithoutMassIsNotProper) {
  expect_bad("draws: 5\nparameters:\n  decel_scale:\n    normal: [1.0, 0.01]\n    clip: [2, 3]\n",
             5, "parameters.decel_scale.clip", "holds no probability mass");
}

TEST(ModelPrior, ADistributionReachingValuesTheModelCannotTakeMustBeClipped) {
  expect_bad("draws: 5\nparameters:\n  hrt_scale: {normal: [1.0, 0.1]}\n", 3,
             "parameters.hrt_scale.normal", "a scale must be > 0; clip it");
  expect_bad("draws: 5\nparameters:\n  inattentive_share: {uniform: [0.5, 1.5]}\n", 3,
             "parameters.inattentive_share.uniform", "must lie in [0, 1]");
}

TEST(ModelPrior, DrawsAndParametersAreRequired) {
  expect_bad("parameters:\n  hrt_scale: {uniform: [0.9, 1.1]}\n", 0, "draws", "needs 'draws");
  expect_bad("draws: 0\nparameters:\n  hrt_scale: {uniform: [0.9, 1.1]}\n", 1, "draws",
             "1 … 100000");
  expect_bad("draws: 3\n", 0, "parameters", "names no parameters");
  expect_bad("draws: 3\nparameter: {}\n", 2, "parameter", "did you mean 'parameters'?");
}

TEST(ModelPrior, TwoFamiliesOrOverlappingScopesAreRefused) {
  expect_bad("draws: 3\nparameters:\n  hrt_scale: {uniform: [0.9, 1.1], lognormal: [0, 0.1]}\n", 3,
             "parameters.hrt_scale", "exactly one of");
  expect_bad(
      "draws: 3\nparameters:\n  hrt_scale@passenger: {uniform: [0.9, 1.1]}\n"
      "  hrt_scale@*/rear_end: {uniform: [0.9, 1.1]}\n",
      4, "parameters.hrt_scale@*/rear_end", "both cover some conflicts");
}

TEST(ModelPrior, DrawsAreSeededAndInsideTheirSupport) {
  const ModelPrior p = parse(
      "draws: 2000\nseed: 9\nparameters:\n"
      "  decel_scale: {normal: [1.0, 0.2], clip: [0.8, 1.1]}\n"
      "  restitution: {uniform: [0.05, 0.2]}\n"
      "  hrt_scale: {lognormal: [0.0, 0.1]}\n");
  const auto a = draw_prior(p), b = draw_prior(p);
  EXPECT_EQ(a, b);
  std::vector<double> decel, e, hrt;
  for (const auto& d : a) {
    EXPECT_GE(d[0], 0.8);
    EXPECT_LE(d[0], 1.1);
    EXPECT_GE(d[1], 0.05);
    EXPECT_LT(d[1], 0.2);
    decel.push_back(d[0]);
    e.push_back(d[1]);
    hrt.push_back(d[2]);
  }
  // Medians: the uniform's 0.125; the lognormal's e^0 = 1; the clipped normal's solves
  // Φ((m − 1)/0.2) = (Φ(−1) + Φ(0.5))/2 = (0.158655 + 0.691462)/2 = 0.425059, m = 0.962.
  EXPECT_NEAR(quantile(e, 0.5), 0.125, 0.005);
  EXPECT_NEAR(quantile(hrt, 0.5), 1.0, 0.01);
  EXPECT_NEAR(quantile(decel, 0.5), 1.0 + 0.2 * -0.18957, 0.006);
  ModelPrior other = p;
  other.seed = 10;
  EXPECT_NE(draw_prior(other), a);
}

TEST(ModelPrior, QuantilesAreLinearBetweenOrderStatistics) {
  std::vector<double> v = {4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.05), 1.15);  // h = 0.15
  EXPECT_DOUBLE_EQ(quantile(v, 0.95), 3.85);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 4.0);
}

// Each draw's sums against the drawn model scored in full, bit for bit.
void expect_each_draw_scored_in_full(const std::string& yaml, bool reweighted) {
  const ModelPrior prior = parse(yaml);
  std::vector<ConflictCase> conflicts;
  for (double gap : {10.0, 20.0, 35.0}) {
    test::RearEndSpec r;
    r.gap = gap;
    r.lead_speed = 5;
    conflicts.push_back(test::rear_end(r));
  }
  test::CrossingSpec c;
  c.offset = 0.3;
  conflicts.push_back(test::crossing(c));
  PriorSweep sweep(default_model(), prior, {});
  EXPECT_EQ(sweep.reweighted(), reweighted);
  for (const ConflictCase& conflict : conflicts) {
    sweep.add(conflict, score_conflict(conflict, default_model(), {}, true));
  }
  for (std::size_t d = 0; d < prior.draws; ++d) {
    BehaviourModel m = default_model();
    for (std::size_t i = 0; i < prior.entries.size(); ++i) {
      m = varied_model(m, prior.entries[i].parameter, sweep.values()[d][i]);
    }
    LevelSums full;
    for (const ConflictCase& conflict : conflicts) full.add(score_conflict(conflict, m, {}).pmf);
    for (int l = 0; l < 4; ++l) EXPECT_EQ(sweep.sums()[d].by_level[l], full.by_level[l]) << d;
  }
}

TEST(ModelPrior, AReweightedDrawEqualsScoringItsModelInFull) {
  expect_each_draw_scored_in_full(
      "draws: 6\nparameters:\n  l0_threshold: {uniform: [12, 30]}\n"
      "  inattentive_share: {uniform: [0, 0.5]}\n  l1_threshold: {uniform: [3, 9]}\n",
      true);
}

TEST(ModelPrior, ARescoredDrawEqualsScoringItsModelInFull) {
  expect_each_draw_scored_in_full(
      "draws: 4\nparameters:\n  hrt_scale: {lognormal: [0, 0.2]}\n"
      "  restitution: {uniform: [0, 0.3]}\n  l0_threshold: {uniform: [15, 25]}\n",
      false);
}

TEST(ModelPrior, DrawsMovingOnlyTheGridsScoredTogetherEqualEachScoredInFull) {
  // Every entry moves only the response grids: a conflict's draws share one setup
  // (score_responses), each draw's sums still those of its model alone.
  expect_each_draw_scored_in_full(
      "draws: 8\nseed: 3\nparameters:\n  hrt_scale: {lognormal: [0, 0.3]}\n"
      "  decel_scale: {uniform: [0.5, 1.3]}\n  markkula_alpha: {uniform: [0.7, 1.3]}\n"
      "  inattentive_share: {uniform: [0, 0.4]}\n",
      false);
}

TEST(ModelPrior, AScopedEntryChangesOnlyTheConflictsItCovers) {
  // l0_threshold@passenger/rear_end re-levels the rear-ends only; decel_scale@bicycle covers
  // no conflict here (every responder is a car).
  const ModelPrior prior = parse(
      "draws: 5\nparameters:\n  l0_threshold@passenger/rear_end: {uniform: [8, 14]}\n");
  const ModelPrior none = parse(
      "draws: 3\nparameters:\n  decel_scale@bicycle: {uniform: [0.5, 0.9]}\n");
  std::vector<ConflictCase> conflicts;
  test::RearEndSpec r;
  r.gap = 12;
  r.lead_speed = 0;
  conflicts.push_back(test::rear_end(r));
  test::CrossingSpec c;
  c.offset = 0.2;
  conflicts.push_back(test::crossing(c));
  PriorSweep scoped(default_model(), prior, {}), out_of_scope(default_model(), none, {});
  std::vector<ConflictScore> base;
  for (const ConflictCase& conflict : conflicts) {
    base.push_back(score_conflict(conflict, default_model(), {}, true));
    scoped.add(conflict, base.back());
    out_of_scope.add(conflict, base.back());
  }
  LevelSums plain;
  for (const ConflictScore& b : base) plain.add(b.pmf);
  for (const LevelSums& s : out_of_scope.sums()) EXPECT_EQ(s.by_level, plain.by_level);
  for (std::size_t d = 0; d < prior.draws; ++d) {
    const BehaviourModel m =
        varied_model(default_model(), ModelParameter::kL0Threshold, scoped.values()[d][0]);
    LevelSums expected;
    expected.add(score_conflict(conflicts[0], m, {}).pmf);
    expected.add(base[1].pmf);
    EXPECT_EQ(scoped.sums()[d].by_level, expected.by_level) << d;
  }
}

}  // namespace
}  // namespace fraccol::risk
