// Sensitivity sweeps (risk/sensitivity.h, model_variation.h): hand-worked numbers, the
// reweighting against full re-scoring bit for bit, the model's own values against the plain
// score, and the monotonicity physics asks for.
#include "fraccol/risk/sensitivity.h"

#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fraccol/risk/aggregate.h"
#include "fraccol/risk/error.h"
#include "scene_builders.h"

namespace fraccol::risk {
namespace {

// Scorer.ReproducesAHandWorkedRearEnd's scene: follower at 20 m/s, lead stopped 55 m ahead,
// PoR 0. HRT 0.5 s stops short; HRT 2.0 s hits at 12.65 m/s, Δv 6.96 m/s = 15.6 mph (L1);
// an inattentive extra 3 s (HRT 3.5 s or 5 s) hits unbraked at 20 m/s, Δv 11 m/s = 24.6 mph
// (L0).
ConflictCase worked_rear_end() {
  test::RearEndSpec spec;
  spec.lead_speed = 0.0;
  spec.gap = 55.0;
  spec.t_brake = 0.0;
  return test::rear_end(spec);
}

const char* kWorkedModel = R"(
inattentive: {weight: 0.0, extra_delay: {values: [3.0], probs: [1.0]}}
responders:
  passenger:
    default:
      hrt: {values: [0.5, 2.0], probs: [0.5, 0.5]}
      jerk: {values: [10000], probs: [1.0]}
      decel: {values: [8.0], probs: [1.0]}
)";

// A fixed-timing model for every type (no Markkula timing, so HRT moves every rear-end).
std::string fixed_model(double inattentive_share) {
  const std::string group = R"(
    default:
      hrt: {lognormal: [0.0, 0.4], clip: [0.3, 3.0], bins: 6}
      jerk: {values: [6.0, 15.0], probs: [0.4, 0.6]}
      decel: {normal: [6.0, 1.5], clip: [3.0, 9.0], bins: 4}
)";
  return "inattentive: {weight: " + std::to_string(inattentive_share) +
         ", extra_delay: {lognormal: [-0.24, 0.5], clip: [0.1, 3.0], bins: 3}}\n"
         "responders:\n  passenger:" +
         group + "  pedestrian:" + group + "  bicycle:" + group;
}

Variation vary(const std::string& text) { return parse_variation(text); }

SweepTotals sweep_one(const BehaviourModel& model, const std::vector<ConflictCase>& conflicts,
                      const std::string& text, std::vector<VariationResult>* results = nullptr,
                      bool reweight = true) {
  SensitivityOptions options;
  options.reweight = reweight;
  SensitivitySweep sweep(model, {vary(text)}, options);
  for (const ConflictCase& c : conflicts)
    sweep.add(c, score_conflict(c, model, sweep.base_options(), true));
  if (results) *results = sweep.results();
  return sweep.base();
}

// Rear-ends, crossings (some with a pedestrian or cyclist) and random scenes.
std::vector<ConflictCase> mixed_conflicts() {
  std::vector<ConflictCase> out;
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 8; ++i) {
    test::RearEndSpec r;
    r.speed = 12 + 14 * u(rng);
    r.lead_speed = r.speed * u(rng);
    r.gap = 8 + 30 * u(rng);
    r.lead_decel = 3 + 6 * u(rng);
    out.push_back(test::rear_end(r));
  }
  for (int i = 0; i < 6; ++i) {
    test::CrossingSpec c;
    c.speed = 8 + 10 * u(rng);
    c.offset = -0.8 + 1.6 * u(rng);
    c.distance = 25 + 30 * u(rng);
    ConflictCase conflict = test::crossing(c);
    if (i % 3 == 1) {  // a pedestrian crossing in front of the car
      conflict.initiator.type = AgentType::kPedestrian;
      conflict.initiator.length = conflict.initiator.width = 0.6;
      conflict.type = ConflictType::kPedestrianMidblock;
    } else if (i % 3 == 2) {  // a car responding to a cyclist
      conflict.initiator.type = AgentType::kBicycle;
      conflict.initiator.length = 1.8;
      conflict.initiator.width = 0.6;
    }
    out.push_back(conflict);
  }
  for (int i = 0; i < 6; ++i) out.push_back(test::random_scene(rng));
  return out;
}

void expect_same(const SweepTotals& a, const SweepTotals& b, const std::string& what) {
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(a.fc.by_level[i], b.fc.by_level[i]) << what << " level " << i;
  EXPECT_EQ(a.unresolved, b.unresolved) << what;
  EXPECT_EQ(a.injury_risk, b.injury_risk) << what;
}

TEST(ScoreResponses, EachEqualsScoringItsModelAlone) {
  // One setup for several response grids (fixed and Markkula timing, grids reaching farther
  // and shorter than the first) gives each grid's score_conflict, rollouts and all.
  const BehaviourModel model = parse_behaviour_model(default_model_yaml(), "<default model>");
  const BehaviourModel fixed = parse_behaviour_model(fixed_model(0.2), "fixed.yaml");
  std::vector<BehaviourModel> models = {model, fixed};
  for (const auto& [parameter, value] :
       std::vector<std::pair<ModelParameter, double>>{{ModelParameter::kHrtScale, 1.6},
                                                      {ModelParameter::kHrtShift, -0.2},
                                                      {ModelParameter::kDecelScale, 0.5},
                                                      {ModelParameter::kJerkScale, 2.0},
                                                      {ModelParameter::kMarkkulaAlpha, 0.6}}) {
    models.push_back(varied_model(model, parameter, value));
    models.push_back(varied_model(fixed, parameter, value));
  }
  ScoreOptions options;
  for (const ConflictCase& c : mixed_conflicts()) {
    std::vector<const ResponseModel*> responses;
    for (const BehaviourModel& m : models) {
      responses.push_back(&m.response(c.responder.type, group_of(c.type)));
    }
    const std::vector<ConflictScore> together =
        score_responses(c, model.severity, responses, options, true);
    ASSERT_EQ(together.size(), models.size());
    for (std::size_t r = 0; r < models.size(); ++r) {
      const ConflictScore alone = score_conflict(c, models[r], options, true);
      const ConflictScore& t = together[r];
      const std::string what = c.scene_id + " model " + std::to_string(r);
      for (int i = 0; i < 4; ++i) EXPECT_EQ(t.pmf.p[i], alone.pmf.p[i]) << what;
      EXPECT_EQ(t.p_unresolved, alone.p_unresolved) << what;
      EXPECT_EQ(t.expected_injury_risk, alone.expected_injury_risk) << what;
      EXPECT_EQ(t.kinematic_timing, alone.kinematic_timing) << what;
      EXPECT_EQ(t.nrm.delta_v, alone.nrm.delta_v) << what;
      EXPECT_EQ(t.logged.level, alone.logged.level) << what;
      ASSERT_EQ(t.rollouts.size(), alone.rollouts.size()) << what;
      for (std::size_t i = 0; i < t.rollouts.size(); ++i) {
        EXPECT_EQ(t.rollouts[i].outcome.level, alone.rollouts[i].outcome.level) << what;
        EXPECT_EQ(t.rollouts[i].outcome.delta_v, alone.rollouts[i].outcome.delta_v) << what;
        EXPECT_EQ(t.rollouts[i].outcome.t_contact, alone.rollouts[i].outcome.t_contact) << what;
      }
    }
  }
}

TEST(Sensitivity, KernelPointsScoredTogetherEqualEachModelScoredAlone) {
  // Several kernel variations in one sweep (their points share each conflict's setup), one
  // scoped: every point is the sum of score_conflict under its changed model, bit for bit.
  const std::vector<ConflictCase> conflicts = mixed_conflicts();
  const BehaviourModel model = parse_behaviour_model(default_model_yaml(), "<default model>");
  const std::vector<std::string> texts = {"hrt_scale=0.8:1.2:3", "decel_scale=0.6:1.4:3",
                                          "markkula_alpha=0.8:1.2:3",
                                          "jerk_scale@passenger/crossing=0.5:1.5:3"};
  std::vector<Variation> variations;
  for (const std::string& t : texts) variations.push_back(vary(t));
  SensitivitySweep sweep(model, variations, {});
  for (const ConflictCase& c : conflicts) {
    sweep.add(c, score_conflict(c, model, sweep.base_options(), true));
  }
  for (const VariationResult& r : sweep.results()) {
    std::vector<const SweepPoint*> points;
    for (const SweepPoint& p : r.points) points.push_back(&p);
    points.push_back(&r.below);
    points.push_back(&r.above);
    for (const SweepPoint* p : points) {
      const BehaviourModel changed = varied_model(model, r.variation.parameter, p->value);
      SweepTotals alone;
      for (const ConflictCase& c : conflicts) {
        const bool covered = r.variation.scope.covers(c.responder.type, group_of(c.type));
        alone.add(score_conflict(c, covered ? changed : model, {}));
      }
      expect_same(p->totals, alone, r.variation.text + " at " + std::to_string(p->value));
    }
  }
}

TEST(Sensitivity, InattentiveShareOnAHandWorkedRearEnd) {
  // fc(w) = (1 − w)·0.5 + w·1, P(L0) = w, P(L1) = (1 − w)·0.5.
  const BehaviourModel model = parse_behaviour_model(kWorkedModel, "worked.yaml");
  std::vector<VariationResult> r;
  sweep_one(model, {worked_rear_end()}, "inattentive_share=0:1:5", &r);
  ASSERT_EQ(r[0].points.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const double w = 0.25 * static_cast<double>(i);
    EXPECT_NEAR(r[0].points[i].totals.fc.total(), 0.5 + 0.5 * w, 1e-12) << w;
    EXPECT_NEAR(r[0].points[i].totals.fc[Level::kL0], w, 1e-12) << w;
    EXPECT_NEAR(r[0].points[i].totals.fc[Level::kL1], 0.5 * (1 - w), 1e-12) << w;
  }
  EXPECT_TRUE(r[0].points[0].model_value);
  EXPECT_EQ(r[0].method, Rescoring::kReweight);
  // At w0 = 0 the probe below is not admissible: a forward difference, slope 0.5, and no
  // elasticity (v0 = 0).
  const Elasticity e =
      elasticity(r[0], sweep_one(model, {worked_rear_end()}, "hrt_scale=1:2:2"), 3);
  ASSERT_TRUE(e.slope);
  EXPECT_NEAR(*e.slope, 0.5, 1e-12);
  EXPECT_FALSE(e.central);
  EXPECT_FALSE(e.elasticity);
  EXPECT_NEAR(swing(r[0], 3), 0.5, 1e-12);
}

TEST(Sensitivity, HrtTiltOnAHandWorkedRearEnd) {
  // HRT 0.5 s (no collision) and 2.0 s (L1), 1/2 each. Tilted by θ: P(2.0) =
  // e^{2θ} / (e^{0.5θ} + e^{2θ}) = 1 / (1 + e^{-1.5θ}); θ = 1: 0.817574476193644,
  // θ = −1: 0.182425523806356; θ = 0 the model's 0.5. Elasticity undefined at θ0 = 0; the
  // slope is the central difference over ±0.05: (P(0.05) − P(−0.05)) / 0.1 = 0.374824… (the
  // derivative at 0 is 1.5/4 = 0.375).
  const BehaviourModel model = parse_behaviour_model(kWorkedModel, "worked.yaml");
  std::vector<VariationResult> r;
  const SweepTotals base = sweep_one(model, {worked_rear_end()}, "hrt_tilt=-1:1:3", &r);
  ASSERT_EQ(r[0].points.size(), 3u);
  EXPECT_EQ(r[0].method, Rescoring::kReweight);
  EXPECT_NEAR(r[0].points[0].totals.fc[Level::kL1], 0.182425523806356, 1e-12);
  EXPECT_TRUE(r[0].points[1].model_value);
  EXPECT_EQ(r[0].points[1].totals.fc[Level::kL1], 0.5);
  EXPECT_NEAR(r[0].points[2].totals.fc[Level::kL1], 0.817574476193644, 1e-12);
  EXPECT_EQ(r[0].points[2].totals.fc[Level::kL0], 0.0);
  const Elasticity e = elasticity(r[0], base, 3);
  ASSERT_TRUE(e.slope);
  EXPECT_TRUE(e.central);
  EXPECT_NEAR(*e.slope, 0.3748243176, 1e-9);
  EXPECT_FALSE(e.elasticity);  // θ0 = 0
}

TEST(Sensitivity, ElasticityIsTheCentralDifferenceAtTheModelsShare) {
  // Model share 0.2: F = 0.5 + 0.5·w = 0.6, dF/dw = 0.5, elasticity 0.5·0.2/0.6 = 1/6.
  std::string yaml = kWorkedModel;
  yaml.replace(yaml.find("weight: 0.0"), 11, "weight: 0.2");
  const BehaviourModel model = parse_behaviour_model(yaml, "worked.yaml");
  std::vector<VariationResult> r;
  const SweepTotals base = sweep_one(model, {worked_rear_end()}, "inattentive_share=0:1:3", &r);
  EXPECT_NEAR(base.fc.total(), 0.6, 1e-12);
  EXPECT_NEAR(r[0].below.value, 0.19, 1e-15);
  EXPECT_NEAR(r[0].above.value, 0.21, 1e-15);
  const Elasticity e = elasticity(r[0], base, 3);
  EXPECT_TRUE(e.central);
  EXPECT_NEAR(*e.slope, 0.5, 1e-9);
  EXPECT_NEAR(*e.elasticity, 1.0 / 6.0, 1e-9);
}

TEST(Sensitivity, ThresholdsReLevelTheStoredDeltaV) {
  // The L1 rollout's Δv is 15.6 mph: L0 under an L0 threshold of 10 or 15 mph, L1 at 20;
  // L2 under an L1 threshold of 16 mph or more.
  const BehaviourModel model = parse_behaviour_model(kWorkedModel, "worked.yaml");
  std::vector<VariationResult> r;
  sweep_one(model, {worked_rear_end()}, "l0_threshold=10:20:3", &r);
  EXPECT_NEAR(r[0].points[0].totals.fc[Level::kL0], 0.5, 1e-12);
  EXPECT_NEAR(r[0].points[1].totals.fc[Level::kL0], 0.5, 1e-12);
  EXPECT_NEAR(r[0].points[2].totals.fc[Level::kL0], 0.0, 1e-12);
  EXPECT_NEAR(r[0].points[2].totals.fc[Level::kL1], 0.5, 1e-12);
  sweep_one(model, {worked_rear_end()}, "l1_threshold=14:18:3", &r);
  EXPECT_NEAR(r[0].points[0].totals.fc[Level::kL1], 0.5, 1e-12);
  EXPECT_NEAR(r[0].points[1].totals.fc[Level::kL2], 0.5, 1e-12);
  EXPECT_NEAR(r[0].points[2].totals.fc[Level::kL2], 0.5, 1e-12);
  EXPECT_EQ(swing(r[0], 3), 0.0);  // thresholds move probability between levels only
}

// The weight-only changes and the severity-only ones (restitution, μ: the severity stage
// alone, on the model's own rollouts) against scoring the changed model in full.
TEST(Sensitivity, ReweightingEqualsFullRescoringForEveryWeightOnlyChange) {
  const std::vector<ConflictCase> conflicts = mixed_conflicts();
  const std::vector<std::string> texts = {"inattentive_share=0:1:6",
                                          "inattentive_share@passenger=0.1:0.9:3",
                                          "l0_threshold=8:30:7",
                                          "l1_threshold=2:18:5",
                                          "vru_l0_threshold=6:30:5",
                                          "vru_l1_threshold=1:14:5",
                                          "l0_threshold@*/rear_end=10:25:4",
                                          "restitution=0:1:5",
                                          "mu=0:2:5",
                                          "mu@pedestrian=0.1:1:3",
                                          "hrt_tilt=-2:2:5",
                                          "hrt_tilt@passenger/crossing=0.5:3:3"};
  for (double share : {0.0, 0.3, 1.0}) {
    const BehaviourModel model = parse_behaviour_model(fixed_model(share), "fixed.yaml");
    for (const std::string& text : texts) {
      std::vector<VariationResult> reweighted, full;
      sweep_one(model, conflicts, text, &reweighted, true);
      sweep_one(model, conflicts, text, &full, false);
      ASSERT_EQ(reweighted[0].method, parameter_info(reweighted[0].variation.parameter).rescoring)
          << text;
      ASSERT_EQ(full[0].method, Rescoring::kKernel) << text;
      for (std::size_t i = 0; i < full[0].points.size(); ++i) {
        expect_same(reweighted[0].points[i].totals, full[0].points[i].totals,
                    text + " share " + std::to_string(share) + " point " + std::to_string(i));
      }
      expect_same(reweighted[0].below.totals, full[0].below.totals, text + " below");
      expect_same(reweighted[0].above.totals, full[0].above.totals, text + " above");
    }
  }
}

TEST(Sensitivity, TheShareRebuildsTheGridAsTheModelFileDoes) {
  // varied_model(share w) against the file with weight w: the same points; weights the same
  // from a file at share 0 (exactly) and within rounding from one at 0.3.
  for (double from : {0.0, 0.3}) {
    const BehaviourModel model = parse_behaviour_model(fixed_model(from), "a.yaml");
    const BehaviourModel file = parse_behaviour_model(fixed_model(0.6), "b.yaml");
    const BehaviourModel varied = varied_model(model, ModelParameter::kInattentiveShare, 0.6);
    const auto& a = varied.responders.at({AgentType::kPassenger, ConflictGroup::kCrossing}).grid;
    const auto& b = file.responders.at({AgentType::kPassenger, ConflictGroup::kCrossing}).grid;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].timing, b[i].timing);
      EXPECT_EQ(a[i].extra_delay, b[i].extra_delay);
      if (from == 0.0) {
        EXPECT_EQ(a[i].weight, b[i].weight);
      }
      EXPECT_NEAR(a[i].weight, b[i].weight, 1e-15);
    }
  }
}

// A score without its rollouts, or without the severity variants the sweep asked for, has
// nothing to reweight: refused, not summed as zeros.
TEST(Sensitivity, AScoreWithoutWhatTheSweepReadsIsRefused) {
  const std::vector<ConflictCase> conflicts = mixed_conflicts();
  const BehaviourModel model = parse_behaviour_model(default_model_yaml(), "<default model>");
  SensitivitySweep thresholds(model, {vary("l0_threshold=15:25:3")}, {});
  EXPECT_THROW(thresholds.add(conflicts[0], score_conflict(conflicts[0], model, {}, false)),
               std::invalid_argument);
  SensitivitySweep severity(model, {vary("restitution=0:0.3:3")}, {});
  EXPECT_THROW(severity.add(conflicts[0], score_conflict(conflicts[0], model, {}, true)),
               std::invalid_argument);
  EXPECT_NO_THROW(
      severity.add(conflicts[0], score_conflict(conflicts[0], model, severity.base_options(), true)));
  EXPECT_EQ(severity.conflicts(), 1u);
}

TEST(Sensitivity, EverySweepHoldsThePlainScoreAtTheModelsValues) {
  const std::vector<ConflictCase> conflicts = mixed_conflicts();
  const BehaviourModel model = parse_behaviour_model(default_model_yaml(), "<default model>");
  ScoreTotals plain;
  for (const ConflictCase& c : conflicts) plain.add(score_conflict(c, model, {}), std::nullopt);
  // Every parameter, each range holding the model's value (inexactly: 0.7 + 0.3·i/… and
  // the like, snapped to it).
  const std::vector<std::string> texts = {"hrt_scale=0.7:1.3:7",
                                          "hrt_shift=-0.1:0.1:3",
                                          "decel_scale=0.4:1.3:10",
                                          "jerk_scale=0.1:1.3:5",
                                          "inattentive_share=0:0.3:4",
                                          "markkula_alpha=0.7:1.3:3",
                                          "restitution=0.0:0.3:4",
                                          "mu=0.2:0.8:3",
                                          "l0_threshold=14:26:7",
                                          "l1_threshold=3:9:7",
                                          "vru_l0_threshold=10:20:3",
                                          "vru_l1_threshold=2:8:7",
                                          "hrt_scale@passenger/crossing=0.1:1.9:19",
                                          "hrt_tilt=-1:1:5"};
  for (const std::string& text : texts) {
    std::vector<VariationResult> r;
    const SweepTotals base = sweep_one(model, conflicts, text, &r);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(base.fc.by_level[i], plain.fractional.by_level[i]);
    int at_model = 0;
    for (const SweepPoint& p : r[0].points) {
      if (!p.model_value) continue;
      ++at_model;
      for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(p.totals.fc.by_level[i], plain.fractional.by_level[i]) << text;
      }
      EXPECT_EQ(p.totals.unresolved, plain.unresolved) << text;
    }
    EXPECT_EQ(at_model, 1) << text;
  }
}

// Rear-ends with a lead braking to a stop or stopped, the follower at constant speed.
std::vector<ConflictCase> rear_end_set() {
  std::vector<ConflictCase> out;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 30; ++i) {
    test::RearEndSpec r;
    r.speed = 10 + 20 * u(rng);
    r.lead_speed = r.speed * u(rng);
    r.gap = 5 + 40 * u(rng);
    r.lead_decel = 2 + 7 * u(rng);
    r.t_brake = 0.5 + u(rng);
    out.push_back(test::rear_end(r));
  }
  return out;
}

std::vector<double> sums(const VariationResult& r, std::size_t which) {
  std::vector<double> out;
  for (const SweepPoint& p : r.points) out.push_back(level_total(p.totals, which));
  return out;
}

TEST(Sensitivity, TheTiltLeavesMarkkulaTimedConflictsAndEqualsFullRescoring) {
  // The default model times rear-ends by Markkula's α: the tilt reweights only the conflicts
  // scored on a fixed-timing grid, on both paths alike.
  const BehaviourModel model = parse_behaviour_model(default_model_yaml(), "<default model>");
  std::vector<ConflictCase> conflicts = rear_end_set();
  for (const ConflictCase& c : mixed_conflicts()) conflicts.push_back(c);
  std::vector<VariationResult> reweighted, full;
  sweep_one(model, conflicts, "hrt_tilt=-2:2:5", &reweighted, true);
  sweep_one(model, conflicts, "hrt_tilt=-2:2:5", &full, false);
  for (std::size_t i = 0; i < full[0].points.size(); ++i) {
    expect_same(reweighted[0].points[i].totals, full[0].points[i].totals,
                "hrt_tilt point " + std::to_string(i));
  }
  EXPECT_GT(swing(reweighted[0], 3), 0);  // the crossings move
  std::vector<ConflictCase> timed;  // the rear-ends whose looming reaches 0.2/s
  for (const ConflictCase& c : rear_end_set()) {
    if (score_conflict(c, model, {}).kinematic_timing) timed.push_back(c);
  }
  ASSERT_GE(timed.size(), 5u);
  std::vector<VariationResult> markkula;
  sweep_one(model, timed, "hrt_tilt=-2:2:5", &markkula);
  EXPECT_EQ(markkula[0].conflicts_in_scope, timed.size());
  EXPECT_EQ(swing(markkula[0], 3), 0);
  EXPECT_EQ(swing(markkula[0], 0), 0);
}

TEST(Sensitivity, ASlowerReactionNeverLowersTheRearEndSum) {
  const BehaviourModel model = parse_behaviour_model(fixed_model(0.0), "fixed.yaml");
  // hrt_tilt moves weight to the slower of the same reaction times (a likelihood-ratio
  // shift of the HRT marginal), so it is monotone too.
  for (const std::string text :
       {"hrt_scale=0.25:2.5:10", "hrt_shift=-0.3:1.5:10", "hrt_tilt=-3:3:10"}) {
    std::vector<VariationResult> r;
    sweep_one(model, rear_end_set(), text, &r);
    const std::vector<double> fc = sums(r[0], 3);
    for (std::size_t i = 1; i < fc.size(); ++i) EXPECT_GE(fc[i], fc[i - 1]) << text << " " << i;
    EXPECT_GT(fc.back(), fc.front()) << text;  // and it does move
  }
}

TEST(Sensitivity, AHarderSteadyDecelerationNeverRaisesTheRearEndSum) {
  const BehaviourModel model = parse_behaviour_model(fixed_model(0.0), "fixed.yaml");
  std::vector<VariationResult> r;
  sweep_one(model, rear_end_set(), "decel_scale=0.3:1.6:12", &r);
  const std::vector<double> fc = sums(r[0], 3);
  for (std::size_t i = 1; i < fc.size(); ++i) EXPECT_LE(fc[i], fc[i - 1]) << i;
  EXPECT_LT(fc.back(), fc.front());
}

TEST(Sensitivity, ALowerL0ThresholdNeverLowersTheL0Sum) {
  const BehaviourModel model = parse_behaviour_model(default_model_yaml(), "<default model>");
  std::vector<ConflictCase> conflicts = rear_end_set();
  for (const ConflictCase& c : mixed_conflicts()) conflicts.push_back(c);
  for (const std::string text : {"l0_threshold=7:40:12", "vru_l0_threshold=5.5:40:12"}) {
    std::vector<VariationResult> r;
    sweep_one(model, conflicts, text, &r);
    const std::vector<double> l0 = sums(r[0], 0);
    for (std::size_t i = 1; i < l0.size(); ++i) EXPECT_LE(l0[i], l0[i - 1]) << text << " " << i;
    EXPECT_LT(l0.back(), l0.front()) << text;
  }
}

TEST(Sensitivity, AScopeLeavesOtherConflictsAtTheModel) {
  // Only the pedestrian conflicts' responders are passengers in group vru: a scope on
  // bicycle responders covers none of them and changes nothing.
  const BehaviourModel model = parse_behaviour_model(fixed_model(0.0), "fixed.yaml");
  std::vector<VariationResult> r;
  const SweepTotals base = sweep_one(model, mixed_conflicts(), "decel_scale@bicycle=0.5:1.5:3", &r);
  EXPECT_EQ(r[0].conflicts_in_scope, 0u);
  for (const SweepPoint& p : r[0].points) expect_same(p.totals, base, "out of scope");
  sweep_one(model, mixed_conflicts(), "decel_scale@passenger/vru=0.5:1.5:3", &r);
  EXPECT_EQ(r[0].conflicts_in_scope, 2u);
}

}  // namespace
}  // namespace fraccol::risk
