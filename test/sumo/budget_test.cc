// Budgets of the CI gate: parsing (every bad text names what is wrong), evaluation against
// a summary.json, the conflicts named for each kind of group, gate_run on a run directory,
// and `fraccol run --budget --junit` end to end.
#include "fraccol/assessment/budget.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fraccol/risk/error.h"
#include "fraccol/corpus/corpus.h"
#include "fraccol/corpus/run_outputs.h"
#include "conflict_records.h"
#include "test_dir.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using risk::ConflictType;
using risk::Level;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const risk::InputError& e) {
    EXPECT_EQ(e.field(), "--budget");
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

std::string parse_error(const std::string& text) {
  return error_of([&] { parse_budgets({text}); });
}

// ---- parsing -------------------------------------------------------------------------------

TEST(BudgetParse, ReadsPathOperatorAndLimitWithBlanksAround) {
  const std::vector<Budget> b = parse_budgets(
      {"ads_initiated.fc.L1<=0.2", " fc.total < 1e-3 ", "conflicts>=2", "teleports>0",
       "by_type.cut_in.fc.L0==0"});
  ASSERT_EQ(b.size(), 5u);
  EXPECT_EQ(b[0].path, (std::vector<std::string>{"ads_initiated", "fc", "L1"}));
  EXPECT_EQ(b[0].op, BudgetOp::kLessEqual);
  EXPECT_EQ(b[0].limit, 0.2);
  EXPECT_EQ(b[1].text, "fc.total < 1e-3");
  EXPECT_EQ(b[1].path, (std::vector<std::string>{"fc", "total"}));
  EXPECT_EQ(b[1].op, BudgetOp::kLess);
  EXPECT_EQ(b[1].limit, 1e-3);
  EXPECT_EQ(b[2].op, BudgetOp::kGreaterEqual);
  EXPECT_EQ(b[2].limit, 2.0);
  EXPECT_EQ(b[3].op, BudgetOp::kGreater);
  EXPECT_EQ(b[4].op, BudgetOp::kEqual);
  EXPECT_EQ(b[4].path, (std::vector<std::string>{"by_type", "cut_in", "fc", "L0"}));
}

TEST(BudgetParse, NoOperator) {
  EXPECT_EQ(parse_error("fc.total 1.0"),
            "<input>: field '--budget': budget 'fc.total 1.0': no operator; expected PATH OP "
            "NUMBER with OP one of <=, <, >=, >, ==, e.g. fc.total<=1.0");
}

TEST(BudgetParse, SingleEqualsIsNoOperator) {
  EXPECT_EQ(parse_error("conflicts=3"),
            "<input>: field '--budget': budget 'conflicts=3': '=' is not an operator; use one "
            "of <=, <, >=, >, ==");
}

TEST(BudgetParse, NoPath) {
  EXPECT_EQ(parse_error("<=1"),
            "<input>: field '--budget': budget '<=1': no path before the operator, e.g. "
            "fc.total<=1.0");
}

TEST(BudgetParse, EmptyPathPart) {
  EXPECT_EQ(parse_error("fc..total<=1"),
            "<input>: field '--budget': budget 'fc..total<=1': empty part in the path "
            "'fc..total'");
}

TEST(BudgetParse, UnknownPathRoot) {
  EXPECT_EQ(parse_error("fcc.total<=1"),
            "<input>: field '--budget': budget 'fcc.total<=1': unknown path root 'fcc'; the "
            "roots of summary.json are conflicts, filtered_out, fc, p_none, p_unresolved, ads_initiated, "
            "agent_initiated, by_type, by_role, ads_distance_km, sim_seconds, step_length, "
            "teleports, sumo_collisions, ads, logged_collisions, ads_logged_collisions; did you "
            "mean 'fc'?");
}

TEST(BudgetParse, UnknownConflictType) {
  EXPECT_EQ(parse_error("by_type.cutin.fc.L0<=0"),
            "<input>: field '--budget': budget 'by_type.cutin.fc.L0<=0': unknown conflict type "
            "'cutin' (the 32 snake_case types of taxonomy.md, e.g. cut_in, "
            "rear_end_lead_stopped); did you mean 'cut_in'?");
}

TEST(BudgetParse, UnknownAdsRole) {
  EXPECT_EQ(parse_error("by_role.victim.count<=0"),
            "<input>: field '--budget': budget 'by_role.victim.count<=0': unknown ADS role "
            "'victim' (initiator, responder, neither)");
}

TEST(BudgetParse, LimitThatIsNotANumber) {
  for (const std::string limit : {"abc", "1.0x", "", "nan", "inf", "0x10", "1,5"}) {
    const std::string text = "fc.total<=" + limit;
    EXPECT_EQ(parse_error(text), "<input>: field '--budget': budget '" + text +
                                     "': the limit '" + limit + "' is not a number");
  }
  EXPECT_EQ(parse_error("fc.total<=<=1"),
            "<input>: field '--budget': budget 'fc.total<=<=1': the limit '<=1' is not a number");
}

TEST(BudgetParse, GroupsFollowThePath) {
  const auto group = [](const std::string& text) { return parse_budgets({text}).front().group; };
  const auto all = group("fc.total<=1");
  ASSERT_TRUE(all);
  EXPECT_TRUE(all->conflicts.empty());
  EXPECT_FALSE(all->count);
  EXPECT_FALSE(all->level);
  const auto ads = group("ads_initiated.fc.L1<=1");
  ASSERT_TRUE(ads);
  EXPECT_EQ(ads->conflicts.roles, std::vector{AdsRole::kInitiator});
  EXPECT_EQ(ads->level, Level::kL1);
  const auto human = group("agent_initiated.fc_human.L0<=1");
  ASSERT_TRUE(human);
  EXPECT_EQ(human->conflicts.roles, std::vector{AdsRole::kResponder});
  EXPECT_EQ(human->level, Level::kL0);
  const auto type = group("by_type.cut_in.count<=1");
  ASSERT_TRUE(type);
  EXPECT_EQ(type->conflicts.types, std::vector{ConflictType::kCutIn});
  EXPECT_TRUE(type->count);
  const auto role = group("by_role.neither.fc.L2<=1");
  ASSERT_TRUE(role);
  EXPECT_EQ(role->conflicts.roles, std::vector{AdsRole::kNeither});
  EXPECT_EQ(role->level, Level::kL2);
  EXPECT_TRUE(group("conflicts<=1")->count);
  // Numbers that sum no conflicts.
  EXPECT_FALSE(group("teleports<=0"));
  EXPECT_FALSE(group("agent_initiated.human_better<=0"));
  EXPECT_FALSE(group("agent_initiated.ads_outcomes.L0<=0"));
  EXPECT_FALSE(group("ads.insertion_delay<=1"));
}

TEST(BudgetParse, PathThatIsNoNumberOfASummary) {
  for (const std::string path : {"fc.totl", "fc", "fc.none", "agent_initiated.fc.L0",
                                 "by_type.cut_in", "by_role.neither.fc", "teleports.x",
                                 "ads.inserted", "agent_initiated.ads_outcomes.L3"}) {
    const std::string text = path + "<=1";
    EXPECT_EQ(parse_error(text),
              "<input>: field '--budget': budget '" + text + "': '" + path +
                  "' is not a number of a run's summary.json; e.g. fc.total, fc.L0, "
                  "ads_initiated.fc.L1, agent_initiated.fc_human.total, by_type.cut_in.count, "
                  "by_role.responder.fc.L2, conflicts, teleports");
  }
}

TEST(BudgetParse, AQuantileOverAPriorsDrawnModelsSumsNoConflicts) {
  for (const std::string text : {"fc.total.q90<=1", "fc.L0.q05<=0", "fc.L1.q50<=1",
                                 "fc.L2.q95<1", "fc.total.q99>=0", "fc.total.q01==0"}) {
    const Budget b = parse_budgets({text}).front();
    EXPECT_TRUE(b.over_prior) << text;
    EXPECT_FALSE(b.group) << text;
  }
  EXPECT_FALSE(parse_budgets({"fc.total<=1"}).front().over_prior);
}

TEST(BudgetParse, AQuantileThatIsNotOneOfTheBlocksNamesTheNearest) {
  EXPECT_EQ(parse_error("fc.total.q090<=1"),
            "<input>: field '--budget': budget 'fc.total.q090<=1': 'q090' is not a quantile over "
            "a prior's drawn models; fc.total.QUANTILE takes one of q01, q05, q10, q25, q50, q75, "
            "q90, q95, q99; did you mean 'q90'?");
  EXPECT_NE(parse_error("fc.L0.p95<=1").find("did you mean 'q95'?"), std::string::npos);
  // A percentage that is not a block: the numerically nearest (q91 is one letter from q01
  // and from q90 alike).
  EXPECT_NE(parse_error("fc.total.q91<=1").find("did you mean 'q90'?"), std::string::npos);
  EXPECT_NE(parse_error("fc.total.q5<=1").find("did you mean 'q05'?"), std::string::npos);
  EXPECT_NE(parse_error("fc.total.q100<=1").find("did you mean 'q99'?"), std::string::npos);
}

TEST(BudgetParse, AQuantileWithoutAPriorNamesTheFlag) {
  const std::vector<Budget> budgets = parse_budgets({"fc.total<=1", "fc.total.q90<=1"});
  try {
    require_prior_for_quantiles(budgets, false);
    ADD_FAILURE() << "expected an InputError";
  } catch (const risk::InputError& e) {
    EXPECT_EQ(e.field(), "--prior");
    EXPECT_EQ(std::string(e.what()),
              "<input>: field '--prior': budget 'fc.total.q90<=1' bounds a quantile over the "
              "models a prior draws; give the prior with --prior FILE");
  }
  require_prior_for_quantiles(budgets, true);
  require_prior_for_quantiles(parse_budgets({"fc.total<=1"}), false);
}

// ---- evaluation ----------------------------------------------------------------------------

// A summary.json written by hand, in the shape of run_outputs.h.
const ordered_json kSummary = ordered_json::parse(R"({
  "run_id": "default-b-s2", "scenario": "default", "conflicts": 4, "filtered_out": 1,
  "fc": {"L0": 0.125, "L1": 0.5, "L2": 0.25, "total": 0.875}, "p_none": 3.125, "p_unresolved": 0.25,
  "ads_initiated": {"count": 1, "fc": {"L0": 0.0, "L1": 0.5, "L2": 0.0, "total": 0.5}},
  "agent_initiated": {"count": 2, "fc_human": {"L0": 0.125, "L1": 0.0, "L2": 0.25, "total": 0.375},
                      "ads_outcomes": {"L0": 0, "L1": 1, "L2": 0, "none": 1}, "human_better": 1},
  "by_type": {"cut_in": {"count": 2, "fc": {"L0": 0.125, "L1": 0.0, "L2": 0.0, "total": 0.125}}},
  "by_role": {"initiator": {"count": 1, "fc": {"L0": 0, "L1": 0.5, "L2": 0, "total": 0.5}}},
  "teleports": 3, "sim_seconds": null, "ads": {"inserted": true, "removed": ""},
  "complete": true})");

double value_of(const std::string& text) {
  return budget_value(parse_budgets({text}).front(), kSummary);
}

TEST(BudgetValue, ReadsTheNumberAtThePath) {
  EXPECT_EQ(value_of("fc.total<=1"), 0.875);
  EXPECT_EQ(value_of("fc.L0<=1"), 0.125);
  EXPECT_EQ(value_of("ads_initiated.fc.L1<=1"), 0.5);
  EXPECT_EQ(value_of("agent_initiated.fc_human.total<=1"), 0.375);
  EXPECT_EQ(value_of("agent_initiated.ads_outcomes.L1<=1"), 1.0);
  EXPECT_EQ(value_of("by_type.cut_in.count<=1"), 2.0);
  EXPECT_EQ(value_of("conflicts<=1"), 4.0);
  EXPECT_EQ(value_of("teleports<=1"), 3.0);
  EXPECT_EQ(value_of("p_unresolved<=0"), 0.25);
}

TEST(BudgetValue, ATypeTheRunNeverSawIsZero) {
  EXPECT_EQ(value_of("by_type.head_on.fc.L0<=0"), 0.0);
  EXPECT_EQ(value_of("by_type.head_on.count<=0"), 0.0);
}

TEST(BudgetValue, AQuantileIsReadFromThePriorBlock) {
  ordered_json summary = kSummary;
  summary["prior"] = {{"draws", 20},
                      {"fc", {{"total", {{"median", 0.875}, {"q90", 1.25}}},
                              {"L0", {{"q05", 0.0625}}}}}};
  const auto value = [&](const std::string& text) {
    return budget_value(parse_budgets({text}).front(), summary);
  };
  EXPECT_EQ(value("fc.total.q90<=1"), 1.25);
  EXPECT_EQ(value("fc.L0.q05<=1"), 0.0625);
  EXPECT_EQ(value("fc.total<=1"), 0.875);  // the plain sum is where it was
  EXPECT_EQ(error_of([&] { value_of("fc.total.q90<=1"); }),
            "summary.json: field '--budget': budget 'fc.total.q90<=1': fc.total.q90 is not in "
            "the summary (it has no prior block: run with --prior FILE)");
}

TEST(BudgetValue, OperatorsAtTheBoundary) {
  const auto holds = [](const std::string& text) {
    const Budget b = parse_budgets({text}).front();
    return budget_holds(b, budget_value(b, kSummary));
  };
  EXPECT_TRUE(holds("fc.total<=0.875"));
  EXPECT_FALSE(holds("fc.total<0.875"));
  EXPECT_TRUE(holds("fc.total>=0.875"));
  EXPECT_FALSE(holds("fc.total>0.875"));
  EXPECT_TRUE(holds("fc.total==0.875"));
  EXPECT_FALSE(holds("fc.total==0.87"));
  EXPECT_FALSE(holds("fc.total<=0.87"));
  EXPECT_TRUE(holds("fc.total>0.87"));
}

TEST(BudgetValue, APathNotInTheSummaryNamesTheBudget) {
  const auto error = [](const std::string& text) {
    return error_of([&] { value_of(text); });
  };
  EXPECT_EQ(error("by_role.responder.fc.L0<=0"),
            "summary.json: field '--budget': budget 'by_role.responder.fc.L0<=0': "
            "by_role.responder.fc.L0 is not in the summary (no 'responder' in 'by_role'; "
            "there: initiator)");
  EXPECT_EQ(error("sumo_collisions<=0"),
            "summary.json: field '--budget': budget 'sumo_collisions<=0': sumo_collisions is "
            "not in the summary (no 'sumo_collisions' in 'the summary'; there: run_id, "
            "scenario, conflicts, filtered_out, fc, p_none, p_unresolved, ads_initiated, agent_initiated, "
            "by_type, by_role, teleports, sim_seconds, ads, complete)");
  EXPECT_EQ(error("sim_seconds<=1"),
            "summary.json: field '--budget': budget 'sim_seconds<=1': sim_seconds is not a "
            "number in the summary (it is null)");
  EXPECT_EQ(error("ads.insertion_delay<=1"),
            "summary.json: field '--budget': budget 'ads.insertion_delay<=1': "
            "ads.insertion_delay is not in the summary (no 'insertion_delay' in 'ads'; there: "
            "inserted, removed)");
}

// ---- culprits ------------------------------------------------------------------------------

ConflictRecord record(const std::string& id, ConflictType type, AdsRole role,
                      std::array<double, 4> pmf) {
  return test::conflict_record(id, type, role, pmf);
}

// fc: c1 0.6, c2 0.25, c3 0, c4 0.6 (ties with c1: given order kept), c5 0.9.
std::vector<ConflictRecord> five_conflicts() {
  return {
      record("c1", ConflictType::kRearEndLeadStopped, AdsRole::kResponder, {0.1, 0.2, 0.3, 0.4}),
      record("c2", ConflictType::kCutIn, AdsRole::kInitiator, {0.0, 0.0, 0.25, 0.75}),
      record("c3", ConflictType::kCutIn, AdsRole::kNeither, {0.0, 0.0, 0.0, 1.0}),
      record("c4", ConflictType::kCutIn, AdsRole::kResponder, {0.5, 0.1, 0.0, 0.4}),
      record("c5", ConflictType::kLeftTurnAcrossPathOpposite, AdsRole::kInitiator,
             {0.0, 0.7, 0.2, 0.1})};
}

struct Named {
  std::string id;
  double contribution;
  // The same conflict, its contribution to rounding (0.1 + 0.2 + 0.3 is not 0.6).
  bool operator==(const Named& o) const {
    return id == o.id && std::abs(contribution - o.contribution) < 1e-12;
  }
};
std::ostream& operator<<(std::ostream& os, const Named& n) {
  return os << n.id << ":" << n.contribution;
}

std::vector<Named> culprits_of(const std::string& text) {
  const Budget b = parse_budgets({text}).front();
  EXPECT_TRUE(b.group) << text;
  std::vector<Named> out;
  for (const Culprit& c : group_culprits(*b.group, five_conflicts())) {
    out.push_back({c.scene_id, c.contribution});
  }
  return out;
}

TEST(BudgetCulprits, EveryConflictForFcLargestContributionFirst) {
  using N = std::vector<Named>;
  EXPECT_EQ(culprits_of("fc.total<=0"), (N{{"c5", 0.9}, {"c1", 0.6}, {"c4", 0.6}, {"c2", 0.25}}));
  EXPECT_EQ(culprits_of("fc.L0<=0"), (N{{"c4", 0.5}, {"c1", 0.1}}));
  EXPECT_EQ(culprits_of("fc.L2<=0"), (N{{"c1", 0.3}, {"c2", 0.25}, {"c5", 0.2}}));
}

TEST(BudgetCulprits, AdsInitiatedAreTheAdsInitiators) {
  using N = std::vector<Named>;
  EXPECT_EQ(culprits_of("ads_initiated.fc.L1<=0"), (N{{"c5", 0.7}}));  // c2 has no L1
  EXPECT_EQ(culprits_of("ads_initiated.fc.total<=0"), (N{{"c5", 0.9}, {"c2", 0.25}}));
}

TEST(BudgetCulprits, AgentInitiatedAreTheAdsResponders) {
  using N = std::vector<Named>;
  EXPECT_EQ(culprits_of("agent_initiated.fc_human.total<=0"), (N{{"c1", 0.6}, {"c4", 0.6}}));
  EXPECT_EQ(culprits_of("agent_initiated.fc_human.L1<=0"), (N{{"c1", 0.2}, {"c4", 0.1}}));
}

TEST(BudgetCulprits, ByTypeAndByRole) {
  using N = std::vector<Named>;
  EXPECT_EQ(culprits_of("by_type.cut_in.fc.total<=0"), (N{{"c4", 0.6}, {"c2", 0.25}}));
  EXPECT_EQ(culprits_of("by_type.cut_in.fc.L0<=0"), (N{{"c4", 0.5}}));
  EXPECT_EQ(culprits_of("by_role.initiator.fc.L2<=0"), (N{{"c2", 0.25}, {"c5", 0.2}}));
  EXPECT_TRUE(culprits_of("by_role.neither.fc.total<=0").empty());
}

TEST(BudgetCulprits, CountsNameEveryConflictCountedZerosIncluded) {
  using N = std::vector<Named>;
  EXPECT_EQ(culprits_of("conflicts<=0"),
            (N{{"c5", 0.9}, {"c1", 0.6}, {"c4", 0.6}, {"c2", 0.25}, {"c3", 0.0}}));
  EXPECT_EQ(culprits_of("by_type.cut_in.count<=0"), (N{{"c4", 0.6}, {"c2", 0.25}, {"c3", 0.0}}));
  EXPECT_EQ(culprits_of("by_role.neither.count<=0"), (N{{"c3", 0.0}}));
  EXPECT_EQ(culprits_of("agent_initiated.count<=0"), (N{{"c1", 0.6}, {"c4", 0.6}}));
}

TEST(BudgetCulprits, TheListIsCappedWithTheNumberLeftOut) {
  std::vector<Culprit> many;
  for (int i = 0; i < 12; ++i) {
    many.push_back({fmt::format("c{}", i), ConflictType::kCutIn, AdsRole::kResponder, 0.5});
  }
  EXPECT_EQ(culprit_list(many, 2), "c0 cut_in (responder) 0.5, c1 cut_in (responder) 0.5, and 10 more");
  EXPECT_EQ(culprit_list(std::vector<Culprit>(many.begin(), many.begin() + 2), 2, "; "),
            "c0 cut_in (responder) 0.5; c1 cut_in (responder) 0.5");
  EXPECT_EQ(culprit_list({}), "none");
}

// ---- gate_run ------------------------------------------------------------------------------

fs::path run_dir_with(const std::vector<ConflictRecord>& conflicts) {
  const fs::path dir = test::fresh_test_dir("fraccol_budget");
  RunInfo run;
  run.run_id = "mixed-b-s7";
  run.scenario = "mixed";
  run.release = "b";
  run.seed = 7;
  run.teleports = 3;
  run.complete = true;
  Corpus(dir / "corpus.sqlite").add_run(run, conflicts);
  write_summary_json(dir / "summary.json", run_summary(run, conflicts));
  return dir;
}

TEST(GateRun, OneFailurePerBrokenBudgetNamingValueAndConflicts) {
  const fs::path dir = run_dir_with(five_conflicts());
  const JunitCase c = gate_run(
      dir, parse_budgets({"fc.total<=1", "conflicts<=10", "teleports<=0", "conflicts>=10",
                          "ads_initiated.fc.L1<0.5"}));
  EXPECT_EQ(c.name, "mixed-b-s7");
  EXPECT_EQ(c.classname, "mixed");
  EXPECT_FALSE(c.error);
  ASSERT_EQ(c.failures.size(), 4u);
  // Σ fc = 0.6 + 0.25 + 0 + 0.6 + 0.9.
  EXPECT_EQ(c.failures[0].message,
            "fc.total<=1 broken: fc.total = 2.35; conflicts: c5 left_turn_across_path_opposite "
            "(initiator) 0.9, c1 rear_end_lead_stopped (responder) 0.6, c4 cut_in (responder) "
            "0.6, c2 cut_in (initiator) 0.25");
  EXPECT_NE(c.failures[0].text.find("budget fc.total<=1: fc.total = 2.35"), std::string::npos)
      << c.failures[0].text;
  EXPECT_NE(c.failures[0].text.find("4 conflicts (scene id, type, ADS role, contribution), "
                                    "largest first:\n  c5 left_turn_across_path_opposite "
                                    "(initiator) 0.9\n  c1 "),
            std::string::npos)
      << c.failures[0].text;
  EXPECT_EQ(c.failures[1].message, "teleports<=0 broken: teleports = 3");  // names no conflicts
  EXPECT_EQ(c.failures[2].message, "conflicts>=10 broken: conflicts = 5");  // too few: none
  EXPECT_EQ(c.failures[3].message,
            "ads_initiated.fc.L1<0.5 broken: ads_initiated.fc.L1 = 0.7; conflicts: c5 "
            "left_turn_across_path_opposite (initiator) 0.7");
}

TEST(GateRun, ManyConflictsAreCappedAtTen) {
  std::vector<ConflictRecord> conflicts;
  for (int i = 0; i < 13; ++i) {
    conflicts.push_back(record(fmt::format("c{:02}", i), ConflictType::kCutIn,
                               AdsRole::kResponder, {0.0, 0.0, 0.01 * (i + 1), 1 - 0.01 * (i + 1)}));
  }
  const JunitCase c = gate_run(run_dir_with(conflicts), parse_budgets({"fc.L2<=0"}));
  ASSERT_EQ(c.failures.size(), 1u);
  const std::string& m = c.failures[0].message;
  EXPECT_EQ(m.rfind("fc.L2<=0 broken: fc.L2 = 0.91; conflicts: c12 cut_in (responder) 0.13, ", 0),
            0u)
      << m;
  EXPECT_NE(m.find("c03 cut_in (responder) 0.04, and 3 more"), std::string::npos) << m;
  EXPECT_EQ(m.find("c02 "), std::string::npos) << m;
}

TEST(GateRun, APassingRunHasNoFailures) {
  const JunitCase c = gate_run(run_dir_with(five_conflicts()),
                               parse_budgets({"fc.total<=2.35", "by_type.head_on.fc.L0<=0"}));
  EXPECT_TRUE(c.failures.empty());
}

TEST(GateRun, ADirectoryWithoutSummaryIsAnInputError) {
  const fs::path dir = test::fresh_test_dir("fraccol_budget");
  try {
    gate_run(dir, parse_budgets({"fc.total<=1"}));
    ADD_FAILURE() << "expected an InputError";
  } catch (const risk::InputError& e) {
    EXPECT_EQ(e.file(), (dir / "summary.json").string());
    EXPECT_NE(std::string(e.what()).find("cannot open the run's summary.json"), std::string::npos);
  }
}

// ---- fraccol run --budget --junit ----------------------------------------------------------

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int fraccol(const std::string& args, const fs::path& dir) {
  const std::string cmd = std::string(FRACCOL_BINARY) + " " + args + " >" +
                          (dir / "stdout.txt").string() + " 2>" + (dir / "stderr.txt").string();
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(RunGate, ABrokenBudgetExitsOneAndTheReportNamesTheConflicts) {
  const fs::path dir = test::fresh_test_dir("fraccol_budget");
  const fs::path run = dir / "run", report = dir / "report.xml";
  ASSERT_EQ(fraccol("run --out " + run.string() + " --budget 'fc.total<=0' --budget "
                    "'conflicts<=1000' --junit " + report.string(),
                    dir),
            1)
      << slurp(dir / "stderr.txt");
  const std::string xml = slurp(report);
  // The embedded default's ADS-initiated left turn collides with some probability.
  EXPECT_NE(xml.find("<testcase name=\"default-s2\" classname=\"default\""), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("tests=\"1\" failures=\"1\" errors=\"0\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure type=\"budget\" message=\"fc.total&lt;=0 broken: fc.total = "),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("left_turn_across_path_opposite (initiator)"), std::string::npos) << xml;
  EXPECT_NE(slurp(dir / "stdout.txt").find("budgets: 1 of 2 held"), std::string::npos);
  EXPECT_TRUE(fs::exists(run / "summary.json"));  // the outputs are written all the same

  ASSERT_EQ(fraccol("run --out " + run.string() + " --budget 'fc.total<=100' --junit " +
                        report.string(),
                    dir),
            0)
      << slurp(dir / "stderr.txt");
  EXPECT_NE(slurp(report).find("tests=\"1\" failures=\"0\" errors=\"0\""), std::string::npos);
}

TEST(RunGate, ABadBudgetExitsTwoBeforeAnythingRuns) {
  const fs::path dir = test::fresh_test_dir("fraccol_budget");
  const fs::path run = dir / "run";
  EXPECT_EQ(fraccol("run --out " + run.string() + " --budget 'fc.total<=1' --budget 'fc.totl<=1'",
                    dir),
            2);
  EXPECT_EQ(slurp(dir / "stderr.txt"),
            "fraccol: error: <input>: field '--budget': budget 'fc.totl<=1': 'fc.totl' is not a "
            "number of a run's summary.json; e.g. fc.total, fc.L0, ads_initiated.fc.L1, "
            "agent_initiated.fc_human.total, by_type.cut_in.count, by_role.responder.fc.L2, "
            "conflicts, teleports\n");
  EXPECT_FALSE(fs::exists(run));
}

// A prior that moves the default run's numbers: a slower or faster reaction, other
// thresholds (re-scored in full, the kernel moves).
fs::path write_prior(const fs::path& dir) {
  const fs::path file = dir / "prior.yaml";
  std::ofstream(file) << "draws: 20\nseed: 3\nparameters:\n  hrt_scale: {lognormal: [0, 0.2]}\n"
                         "  l0_threshold: {uniform: [18, 22]}\n";
  return file;
}

ordered_json read_json(const fs::path& file) { return ordered_json::parse(slurp(file)); }

TEST(RunGate, AQuantileBudgetOnARunWithAPriorGatesTheDrawnModels) {
  const fs::path dir = test::fresh_test_dir("fraccol_budget");
  const fs::path run = dir / "run", report = dir / "report.xml", prior = write_prior(dir);
  // Two conflicts: Σ fc is at most 2 under any model, so the first holds and the second breaks.
  ASSERT_EQ(fraccol("run --out " + run.string() + " --prior " + prior.string() +
                        " --budget 'fc.total.q90<=2' --budget 'fc.L1.q05>=5' --junit " +
                        report.string(),
                    dir),
            1)
      << slurp(dir / "stderr.txt");
  const ordered_json summary = read_json(run / "summary.json");
  ASSERT_EQ(summary["conflicts"], 2);
  const ordered_json& block = summary["prior"];
  EXPECT_EQ(block["draws"], 20);
  EXPECT_EQ(block["each_draw"].size(), 20u);
  const double q05 = block["fc"]["L1"]["q05"].get<double>();
  const std::string xml = slurp(report);
  EXPECT_NE(xml.find("tests=\"1\" failures=\"1\" errors=\"0\""), std::string::npos) << xml;
  EXPECT_NE(xml.find(fmt::format("message=\"fc.L1.q05&gt;=5 broken: fc.L1.q05 = {:.6g} (over the "
                                 "20 models drawn from {})\"",
                                 q05, prior.string())),
            std::string::npos)
      << xml;
  EXPECT_EQ(xml.find("fc.total.q90"), std::string::npos) << xml;  // it held
  EXPECT_NE(slurp(dir / "stdout.txt").find("budgets: 1 of 2 held"), std::string::npos);

  // The block is the one `fraccol sensitivity RUN --prior` writes for the same directory.
  ASSERT_EQ(fraccol("sensitivity " + run.string() + " --prior " + prior.string() + " --out " +
                        (dir / "s").string(),
                    dir),
            0)
      << slurp(dir / "stderr.txt");
  EXPECT_EQ(block, read_json(dir / "s" / "sensitivity.json")["prior"]);
  // The prior moved the numbers (otherwise the comparison shows little).
  EXPECT_LT(block["fc"]["total"]["q05"].get<double>(), block["fc"]["total"]["q95"].get<double>());
}

TEST(RunGate, AQuantileBudgetWithoutAPriorExitsTwoBeforeAnythingRuns) {
  const fs::path dir = test::fresh_test_dir("fraccol_budget");
  const fs::path run = dir / "run";
  EXPECT_EQ(fraccol("run --out " + run.string() + " --budget 'fc.total.q90<=1'", dir), 2);
  EXPECT_EQ(slurp(dir / "stderr.txt"),
            "fraccol: error: <input>: field '--prior': budget 'fc.total.q90<=1' bounds a "
            "quantile over the models a prior draws; give the prior with --prior FILE\n");
  EXPECT_FALSE(fs::exists(run));
}

TEST(RunGate, AnUnknownQuantileExitsTwoWithTheNearest) {
  const fs::path dir = test::fresh_test_dir("fraccol_budget");
  const fs::path run = dir / "run";
  EXPECT_EQ(fraccol("run --out " + run.string() + " --prior " + write_prior(dir).string() +
                        " --budget 'fc.total.q9<=1'",
                    dir),
            2);
  EXPECT_NE(slurp(dir / "stderr.txt").find("field '--budget': budget 'fc.total.q9<=1': 'q9' is "
                                           "not a quantile"),
            std::string::npos)
      << slurp(dir / "stderr.txt");
  // q9 is the 9 % quantile: the nearest block is q10.
  EXPECT_NE(slurp(dir / "stderr.txt").find("did you mean 'q10'?"), std::string::npos);
  EXPECT_FALSE(fs::exists(run));
}

TEST(RunGate, ABadPriorExitsTwoNamingItsFileBeforeAnythingRuns) {
  const fs::path dir = test::fresh_test_dir("fraccol_budget");
  const fs::path run = dir / "run", prior = dir / "bad.yaml";
  std::ofstream(prior) << "draws: 10\nparameters:\n  hrt_scale: {uniform: [1.2, 0.8]}\n";
  EXPECT_EQ(fraccol("run --out " + run.string() + " --prior " + prior.string(), dir), 2);
  EXPECT_NE(slurp(dir / "stderr.txt").find(prior.string() + ":3: field 'parameters.hrt_scale"),
            std::string::npos)
      << slurp(dir / "stderr.txt");
  EXPECT_FALSE(fs::exists(run));
}

}  // namespace
}  // namespace fraccol::sumo_bridge
