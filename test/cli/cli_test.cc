// End-to-end tests of the `fraccol` executable: exit codes, messages, output files.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fraccol_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

  Result run(const std::string& args) {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd = std::string(FRACCOL_BINARY) + " " + args + " >" + out.string() +
                            " 2>" + err.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }

  // `fraccol score` of `text` written as DIR/scenes.csv into DIR/results.csv.
  Result score_scene_text(const std::string& text) {
    const fs::path scenes = write("scenes.csv", text);
    return run("score --scenes " + scenes.string() + " --out " + (dir_ / "results.csv").string());
  }

  // The directory holds nothing but the inputs and the captured streams.
  void expect_no_output_left(const std::string& results_name) {
    for (const auto& e : fs::directory_iterator(dir_)) {
      EXPECT_EQ(e.path().filename().string().find(results_name), std::string::npos)
          << "left behind: " << e.path();
    }
  }

  // Scoring `scenes` with `meta` is bad input at meta.csv row 2, field por, saying `why`.
  void expect_bad_por(const std::string& scenes, const fs::path& meta, const std::string& why) {
    const Result r = run("score --scenes " + scenes + " --meta " + meta.string() + " --out " +
                         (dir_ / "results.csv").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("meta.csv:2: field 'por'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
    expect_no_output_left("results.csv");
  }

  fs::path dir_;
};

const std::string kExamples = std::string(FRACCOL_SOURCE_DIR) + "/scenarios/examples/";

TEST_F(Cli, ScoresTheExampleScenes) {
  const Result r = run("score --scenes " + kExamples + "scenes.csv --meta " + kExamples +
                       "meta.csv --out " + (dir_ / "results.csv").string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = slurp(dir_ / "results.csv");
  EXPECT_EQ(csv.rfind("scene_id,conflict_type,initiator,responder,por,p_L0,p_L1,p_L2,p_none,fc,"
                      "nrm_severity,logged_severity", 0),
            0u);
  std::istringstream lines(csv);
  std::string line;
  int rows = -1;
  while (std::getline(lines, line)) ++rows;
  EXPECT_EQ(rows, 6);
  const auto summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["scenes"], 6);
  const double fc = summary["fc"]["total"];
  // Each sum is written to 12 significant digits (each of these is below 10: off by at most
  // 5e-12), so the three parts and the total agree within four such roundings.
  EXPECT_NEAR(fc, summary["fc"]["L0"].get<double>() + summary["fc"]["L1"].get<double>() +
                      summary["fc"]["L2"].get<double>(), 2e-11);
  EXPECT_NEAR(fc + summary["p_none"].get<double>(), 6.0, 1e-9);
  EXPECT_EQ(summary["p_unresolved"].get<double>(), 0.0);  // issue 10: every rollout resolved
}

TEST_F(Cli, KernelsGiveTheSameResults) {
  const std::string common = "score --scenes " + kExamples + "scenes.csv --out ";
  ASSERT_EQ(run(common + (dir_ / "fast.csv").string() + " --kernel fast").code, 0);
  ASSERT_EQ(run(common + (dir_ / "ref.csv").string() + " --kernel reference").code, 0);
  EXPECT_EQ(slurp(dir_ / "fast.csv"), slurp(dir_ / "ref.csv"));
}

TEST_F(Cli, BadSceneFileExitsTwoAndWritesNothing) {
  const fs::path scenes = write("scenes.csv",
                                "scene_id,agent_id,agent_type,t,x,y,heading,speed,length\n"
                                "s,a,passenger,0,0,0,0,1,4\n");
  const Result r = run("score --scenes " + scenes.string() + " --out " +
                       (dir_ / "results.csv").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("scenes.csv:1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("width"), std::string::npos) << r.err;
  expect_no_output_left("results.csv");
}

TEST_F(Cli, MetaRowForAnUnknownSceneExitsTwoAndWritesNothing) {
  const fs::path meta = write("meta.csv",
                              "scene_id,initiator,responder,por,conflict_type,gt_severity\n"
                              "crossing,,,,,\nno_such_scene,,,,,L1\n");
  const Result r = run("score --scenes " + kExamples + "scenes.csv --meta " + meta.string() +
                       " --out " + (dir_ / "results.csv").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("meta.csv:3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no_such_scene"), std::string::npos) << r.err;
  expect_no_output_left("results.csv");
}

TEST_F(Cli, MetaNamingAnAgentNotInTheSceneExitsTwo) {
  const fs::path meta = write("meta.csv",
                              "scene_id,initiator,responder,por,conflict_type,gt_severity\n"
                              "crossing,ghost,,,,\n");
  const Result r = run("score --scenes " + kExamples + "scenes.csv --meta " + meta.string() +
                       " --out " + (dir_ / "results.csv").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("meta.csv:2: field 'initiator'"), std::string::npos) << r.err;
  expect_no_output_left("results.csv");
}

// Issue 10: a rollout starts from the responder's logged state at the PoR; a given PoR
// after the responder's log ends is bad input, not clamped to the log's end.
TEST_F(Cli, MetaPorOutsideTheRespondersLogExitsTwo) {
  const fs::path meta = write("meta.csv",
                              "scene_id,initiator,responder,por,conflict_type,gt_severity\n"
                              "crossing,runner,,8.5,,\n");
  expect_bad_por(kExamples + "scenes.csv", meta, "outside the responder 'through''s log (0 to 8 s)");
}

// The initiator is replayed from the PoR on: one whose log starts later is bad input (it
// used to stand still at its first sample until it was logged).
TEST_F(Cli, InitiatorNotLoggedFromThePorOnExitsTwo) {
  const fs::path scenes = write("scenes.csv",
                                "scene_id,agent_id,agent_type,t,x,y,heading,speed,length,width\n"
                                "s,follower,passenger,0,0,0,0,10,4.5,1.8\n"
                                "s,follower,passenger,4,40,0,0,10,4.5,1.8\n"
                                "s,lead,passenger,2,50,0,0,5,4.5,1.8\n"
                                "s,lead,passenger,4,60,0,0,5,4.5,1.8\n");
  const fs::path meta = write("meta.csv",
                              "scene_id,initiator,responder,por,conflict_type,gt_severity\n"
                              "s,lead,follower,1,,\n");
  expect_bad_por(scenes.string(), meta, "before the initiator 'lead' is logged (from 2 s)");
}

// A follower driving along x at `velocity` m/s for 4 s (rows every 0.1 s), its heading and
// speed columns written as given, and a car standing 40 m ahead.
std::string scene_with_follower(double velocity, const std::string& heading, double speed) {
  std::ostringstream s;
  s << "scene_id,agent_id,agent_type,t,x,y,heading,speed,length,width\n";
  for (int k = 0; k <= 40; ++k) {
    s << "s,follower,passenger," << 0.1 * k << ',' << 0.1 * k * velocity << ",0," << heading
      << ',' << speed << ",4.5,1.8\n";
  }
  for (int k = 0; k <= 40; ++k) s << "s,lead,passenger," << 0.1 * k << ",40,0,0,0,4.5,1.8\n";
  return s.str();
}

// The heading is the direction of travel in radians: a car driving west written with 180
// (degrees) is read as 180 rad ≡ −2.2124 rad, 53° from west — bad input naming the file,
// the scene's first line, the field, the agent and the angle.
TEST_F(Cli, AHeadingInDegreesIsBadInputNamingTheField) {
  const Result r = score_scene_text(scene_with_follower(-15, "180", 15));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("scenes.csv:2: field 'heading'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("agent 'follower'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("median 53°"), std::string::npos) << r.err;
  expect_no_output_left("results.csv");
  // Written in radians (π), the same log scores.
  EXPECT_EQ(score_scene_text(scene_with_follower(-15, "3.14159265358979", 15)).code, 0);
}

// The speed is signed along the heading: a car reversing along −x at 5 m/s with heading 0
// and an unsigned speed moves at 180° to what its columns say; signed, it scores.
TEST_F(Cli, AnUnsignedSpeedWhileReversingIsBadInput) {
  const Result r = score_scene_text(scene_with_follower(-5, "0", 5));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("scenes.csv:2: field 'heading'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("median 180°"), std::string::npos) << r.err;
  expect_no_output_left("results.csv");
  EXPECT_EQ(score_scene_text(scene_with_follower(-5, "0", -5)).code, 0);
}

// Scenes are scored on several threads and written in file order: any --threads gives the
// same bytes, rollouts included.
TEST_F(Cli, ThreadsGiveTheSameResultsAndRollouts) {
  const std::string common = "score --scenes " + kExamples + "scenes.csv --meta " + kExamples +
                             "meta.csv";
  std::vector<std::pair<std::string, std::string>> outputs;
  for (const int threads : {1, 2, 3}) {
    const fs::path out = dir_ / ("r" + std::to_string(threads) + ".csv");
    const fs::path rollouts = dir_ / ("ro" + std::to_string(threads) + ".csv");
    ASSERT_EQ(run(common + " --threads " + std::to_string(threads) + " --out " + out.string() +
                  " --rollouts " + rollouts.string()).code, 0);
    outputs.emplace_back(slurp(out), slurp(rollouts));
  }
  EXPECT_GT(outputs[0].second.size(), outputs[0].first.size());
  EXPECT_EQ(outputs[1], outputs[0]);
  EXPECT_EQ(outputs[2], outputs[0]);
}

// Of two bad scenes, the one earlier in the file is reported, however many threads score
// them (the later one may be met first).
TEST_F(Cli, TheFirstBadSceneInFileOrderIsReportedWhateverTheThreads) {
  std::string text = slurp(kExamples + "scenes.csv");
  for (const std::string id : {"bad1", "bad2"}) {
    std::istringstream rows(scene_with_follower(-15, id == "bad1" ? "180" : "90", 15));
    std::string row;
    std::getline(rows, row);  // the header
    while (std::getline(rows, row)) text += id + row.substr(1) + "\n";
  }
  const fs::path scenes = write("scenes.csv", text);
  const std::size_t first_line = 6 * 162 + 2;  // the header, then six example scenes
  for (const int threads : {1, 2}) {
    const Result r = run("score --scenes " + scenes.string() + " --threads " +
                         std::to_string(threads) + " --out " + (dir_ / "results.csv").string());
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("scenes.csv:" + std::to_string(first_line) + ": field 'heading'"),
              std::string::npos) << r.err;
    EXPECT_NE(r.err.find("scene 'bad1'"), std::string::npos) << r.err;
    expect_no_output_left("results.csv");
  }
}

TEST_F(Cli, UnknownModelKeyExitsTwo) {
  const fs::path model = write("model.yaml",
                               "responders:\n  passenger:\n    default:\n"
                               "      hrt: {values: [1.0], probs: [1.0]}\n"
                               "      jerk: {values: [10.0], probs: [1.0]}\n"
                               "      decel: {values: [6.0], probs: [1.0]}\n"
                               "      deccel: {values: [6.0], probs: [1.0]}\n");
  const Result r = run("score --scenes " + kExamples + "scenes.csv --model " + model.string() +
                       " --out " + (dir_ / "results.csv").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("model.yaml:7"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("deccel"), std::string::npos) << r.err;
  expect_no_output_left("results.csv");
}

TEST_F(Cli, UnwritableOutputIsARuntimeFailure) {
  const Result r = run("score --scenes " + kExamples + "scenes.csv --out " +
                       (dir_ / "missing_dir" / "results.csv").string());
  EXPECT_EQ(r.code, 3) << r.err;
}

TEST_F(Cli, UsageErrorExitsTwo) {
  EXPECT_EQ(run("score --out x.csv").code, 2);
  EXPECT_EQ(run("no-such-command").code, 2);
  EXPECT_EQ(run("score --scenes a.csv --out b.csv --kernel quantum").code, 2);
}

TEST_F(Cli, ImpactReproducesCaseD1) {
  // 1500 kg at 10 m/s into a stationary 1500 kg body, central, e = 0.2 → Δv 6.0 m/s each.
  const fs::path in = write("impact.json", R"({
    "bodies": [
      {"mass": 1500, "yaw_inertia": 2500, "velocity": [10, 0], "yaw_rate": 0, "r": [2.25, 0]},
      {"mass": 1500, "yaw_inertia": 2500, "velocity": [0, 0], "yaw_rate": 0, "r": [-2.25, 0]}],
    "normal": [1, 0], "restitution": 0.2, "mu": null})");
  const Result r = run("impact --json " + in.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["bodies"][0]["delta_v"].get<double>(), 6.0, 1e-9);
  EXPECT_NEAR(j["bodies"][1]["delta_v"].get<double>(), 6.0, 1e-9);
  EXPECT_NEAR(j["bodies"][0]["delta_v_mph"].get<double>(), 6.0 / 0.44704, 1e-9);
  EXPECT_EQ(j["level"], "L1");
  EXPECT_TRUE(j.contains("mu"));
}

TEST_F(Cli, ImpactWithANonPositiveMassExitsTwo) {
  const fs::path in = write("impact.json", R"({
    "bodies": [
      {"mass": 1500, "yaw_inertia": 2500, "velocity": [10, 0], "yaw_rate": 0, "r": [2.25, 0]},
      {"mass": -3, "yaw_inertia": 2500, "velocity": [0, 0], "yaw_rate": 0, "r": [-2.25, 0]}],
    "normal": [1, 0], "restitution": 0.2, "mu": null})");
  const Result r = run("impact --json " + in.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bodies[1].mass"), std::string::npos) << r.err;
}

// Numbers at the edges (issue 12): a number no double holds is bad input naming its field,
// not a runtime failure; finite extremes no road user has are refused, not turned into a
// null Δv and an L2.
TEST_F(Cli, ImpactNumberOverflowIsBadInputNamingTheField) {
  const Result r = run("impact --json " + write("impact.json", R"({
    "bodies": [
      {"mass": 1500, "yaw_inertia": 2500, "velocity": [10, 0], "yaw_rate": 0, "r": [2.25, 0]},
      {"mass": 1500, "yaw_inertia": 2500, "velocity": [0, 0], "yaw_rate": 0, "r": [-2.25, 0]}],
    "normal": [1, 0], "restitution": 1e400, "mu": null})").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("field 'restitution'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("number overflow"), std::string::npos) << r.err;
}

TEST_F(Cli, ImpactOverflowInsideAnArrayNamesTheElement) {
  const Result r = run("impact --json " + write("impact.json", R"({
    "bodies": [
      {"mass": 1500, "yaw_inertia": 2500, "velocity": [10, 0], "yaw_rate": 0, "r": [2.25, 0]},
      {"mass": 1500, "yaw_inertia": 2500, "velocity": [0, -1e999], "yaw_rate": 0, "r": [0, 0]}]})")
                           .string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("field 'bodies[1].velocity[1]'"), std::string::npos) << r.err;
}

TEST_F(Cli, ImpactFiniteExtremesAreBadInput) {
  const std::string good =
      R"({"mass": 1500, "yaw_inertia": 2500, "velocity": [10, 0], "yaw_rate": 0, "r": [2.25, 0]})";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"mass": 1e300, "yaw_inertia": 2500, "velocity": [0, 0], "yaw_rate": 0, "r": [0, 0]})",
       "bodies[1].mass"},
      {R"({"mass": 1e-300, "yaw_inertia": 2500, "velocity": [0, 0], "yaw_rate": 0, "r": [0, 0]})",
       "bodies[1].mass"},
      {R"({"mass": 1500, "yaw_inertia": 1e-320, "velocity": [0, 0], "yaw_rate": 0, "r": [0, 0]})",
       "bodies[1].yaw_inertia"},
      {R"({"mass": 1500, "yaw_inertia": 2500, "velocity": [1e200, 0], "yaw_rate": 0, "r": [0, 0]})",
       "bodies[1].velocity[0]"},
      {R"({"mass": 1500, "yaw_inertia": 2500, "velocity": [0, 0], "yaw_rate": 0, "r": [1e308, 0]})",
       "bodies[1].r[0]"},
      {R"({"mass": 1500, "yaw_inertia": 2500, "velocity": [0, 0], "yaw_rate": 1e9, "r": [0, 0]})",
       "bodies[1].yaw_rate"}};
  for (const auto& [body, field] : cases) {
    const Result r = run("impact --json " +
                         write("impact.json", R"({"bodies": [)" + good + ", " + body +
                                                  R"(], "normal": [1, 0], "restitution": 0.1})")
                             .string());
    EXPECT_EQ(r.code, 2) << body << "\n" << r.out;
    EXPECT_NE(r.err.find("field '" + field + "'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("must be in ["), std::string::npos) << r.err;
  }
}

// Outputs that round-trip (issue 12): a scene id holding a comma, a quote and a line break
// keeps its row in RESULTS.csv, quoted as RFC 4180 says, and reads back as the same id.
TEST_F(Cli, ResultsQuoteSceneIdsAsRfc4180Says) {
  std::istringstream examples(slurp(kExamples + "scenes.csv"));
  std::string header, line, scenes;
  std::getline(examples, header);
  scenes = header + "\n";
  while (std::getline(examples, line)) {
    if (line.rfind("rear_end_brake,", 0) == 0) {
      scenes += "\"rear, \"\"end\"\"\nbrake\"" + line.substr(line.find(',')) + "\n";
    }
  }
  const fs::path results = dir_ / "results.csv";
  const Result r = run("score --scenes " + write("scenes.csv", scenes).string() + " --out " +
                       results.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = slurp(results);
  const std::string row = csv.substr(csv.find('\n') + 1);
  EXPECT_EQ(row.rfind("\"rear, \"\"end\"\"\nbrake\",rear_end_", 0), 0u) << csv;
  // The quoted row is one record: exporting it as scenes and scoring again would see it whole.
  EXPECT_EQ(std::count(row.begin(), row.end(), '\n'), 2) << csv;
}

TEST_F(Cli, OutputThatIsAnInputIsBadInput) {
  const fs::path scenes = write("scenes.csv", slurp(kExamples + "scenes.csv"));
  const std::string before = slurp(scenes);
  const Result r = run("score --scenes " + scenes.string() + " --out " +
                       (dir_ / "." / "scenes.csv").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is also an input"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(scenes), before);
}

// Commands that write into a directory refuse one that is an input, or that holds an input
// under the name of one of their outputs (issue 12, item 9); the input is left as it was.
class OutputDirectoryInput : public Cli {
 protected:
  void expect_refused(const std::string& args, const fs::path& input) {
    const std::string before = slurp(input);
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("is also an input"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(input), before);
  }
  const std::string model_ = slurp(std::string(FRACCOL_SOURCE_DIR) + "/scenarios/models/default.yaml");
};

TEST_F(OutputDirectoryInput, VerifyIntoItsScenesFile) {
  const fs::path scenes = write("scenes.csv", slurp(kExamples + "scenes.csv"));
  expect_refused("verify --scenes " + scenes.string() + " --meta " + kExamples + "meta.csv --out " +
                     scenes.string(),
                 scenes);
}

TEST_F(OutputDirectoryInput, VerifyIntoTheFolderOfAModelNamedLikeAnOutput) {
  fs::create_directories(dir_ / "verify");
  const fs::path model = write("verify/table.txt", model_);
  expect_refused("verify --scenes " + kExamples + "scenes.csv --meta " + kExamples +
                     "meta.csv --model " + model.string() + " --out " + (dir_ / "verify").string(),
                 model);
}

TEST_F(OutputDirectoryInput, BenchmarkIntoTheFolderOfItsPopulationNamedLikeAnOutput) {
  fs::create_directories(dir_ / "bench");
  const fs::path population = write("bench/meta.csv", model_);
  expect_refused("benchmark --scenes 1 --population " + population.string() + " --out " +
                     (dir_ / "bench").string(),
                 population);
}

TEST_F(OutputDirectoryInput, RunIntoItsScenarioFile) {
  const fs::path scenario =
      write("scenario.yaml", slurp(std::string(FRACCOL_SOURCE_DIR) + "/scenarios/lead_brake.yaml"));
  expect_refused("run " + scenario.string() + " --out " + scenario.string(), scenario);
}

TEST_F(OutputDirectoryInput, SweepIntoItsSweepFile) {
  const fs::path sweep =
      write("sweep.yaml", slurp(std::string(FRACCOL_SOURCE_DIR) + "/test/data/sweeps/tiny.yaml"));
  expect_refused("sweep " + sweep.string() + " --out " + sweep.string(), sweep);
}

// Durable renames (issue 12): the finished file is fsynced before the rename makes it
// final, and its directory after, so that a crash cannot leave the new name on an empty file.
TEST_F(Cli, ResultsAreSyncedBeforeAndAfterTheRenameThatMakesThemFinal) {
  if (std::system("command -v strace >/dev/null 2>&1") != 0) GTEST_SKIP() << "no strace";
  const fs::path trace = dir_ / "trace.txt", results = dir_ / "results.csv";
  const Result r = run("score --scenes " + kExamples + "scenes.csv --out " + results.string());
  ASSERT_EQ(r.code, 0) << r.err;
  // LeakSanitizer cannot run under ptrace: the sanitizer build's leak check is off here only.
  const std::string cmd = "ASAN_OPTIONS=detect_leaks=0 strace -f -qq "
                          "-e trace=fsync,fdatasync,rename,renameat,renameat2 -o " +
                          trace.string() + " " + FRACCOL_BINARY + " score --scenes " + kExamples +
                          "scenes.csv --out " + results.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::istringstream lines(slurp(trace));
  std::vector<std::string> calls;
  for (std::string line; std::getline(lines, line);) calls.push_back(line);
  const auto rename = std::find_if(calls.begin(), calls.end(), [&](const std::string& l) {
    return l.find("rename") != std::string::npos && l.find("results.csv\"") != std::string::npos;
  });
  ASSERT_NE(rename, calls.end()) << slurp(trace);
  const auto is_sync = [](const std::string& l) { return l.find("sync(") != std::string::npos; };
  EXPECT_TRUE(std::any_of(calls.begin(), rename, is_sync)) << slurp(trace);
  EXPECT_TRUE(std::any_of(rename + 1, calls.end(), is_sync)) << slurp(trace);
}

// Errors writing standard output are errors (issue 12): exit 3, not 0.
TEST_F(Cli, ImpactIntoAFullStandardOutputIsARuntimeFailure) {
  const fs::path in = write("impact.json", R"({
    "bodies": [
      {"mass": 1500, "yaw_inertia": 2500, "velocity": [10, 0], "yaw_rate": 0, "r": [2.25, 0]},
      {"mass": 1500, "yaw_inertia": 2500, "velocity": [0, 0], "yaw_rate": 0, "r": [-2.25, 0]}],
    "normal": [1, 0], "restitution": 0.2, "mu": null})");
  const std::string cmd = std::string(FRACCOL_BINARY) + " impact --json " + in.string() +
                          " >/dev/full 2>" + (dir_ / "stderr.txt").string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_NE(slurp(dir_ / "stderr.txt").find("cannot write standard output"), std::string::npos);
}

TEST_F(Cli, ScoreJsonIntoAFullStandardOutputIsARuntimeFailure) {
  const std::string cmd = std::string(FRACCOL_BINARY) + " score --scenes " + kExamples +
                          "scenes.csv --out " + (dir_ / "results.csv").string() +
                          " --json >/dev/full 2>/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
}

// A signal leaves no temporary file (issue 12): `score` stopped by SIGTERM or SIGINT while
// its RESULTS.csv is still being written removes the temporary file and dies of the signal.
TEST_F(Cli, ScoreStoppedBySignalLeavesNoTemporaryFile) {
  // Many copies of the example scenes: long enough that the run is still writing when the
  // temporary file appears and the signal is sent (the test waits for the file, not a time).
  std::istringstream examples(slurp(kExamples + "scenes.csv"));
  std::string header, line;
  std::getline(examples, header);
  std::vector<std::string> rows;
  while (std::getline(examples, line)) rows.push_back(line);
  std::ostringstream many;
  many << header << '\n';
  for (int copy = 0; copy < 400; ++copy) {
    for (const std::string& row : rows) many << 'c' << copy << '_' << row << '\n';
  }
  const fs::path scenes = write("scenes.csv", many.str());
  for (const int signal : {SIGTERM, SIGINT}) {
    SCOPED_TRACE(signal == SIGTERM ? "SIGTERM" : "SIGINT");
    const fs::path out = dir_ / ("results_" + std::to_string(signal) + ".csv");
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::execl(FRACCOL_BINARY, FRACCOL_BINARY, "score", "--scenes", scenes.c_str(), "--out",
              out.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    const fs::path temp = out.string() + ".tmp-" + std::to_string(pid);
    while (!fs::exists(temp)) {
      int status = 0;
      ASSERT_EQ(::waitpid(pid, &status, WNOHANG), 0) << "score ended before writing";
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_EQ(::kill(pid, signal), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    if (WIFSIGNALED(status)) {
      EXPECT_EQ(WTERMSIG(status), signal);
      EXPECT_FALSE(fs::exists(temp));
      EXPECT_FALSE(fs::exists(out));
    } else {
      ADD_FAILURE() << "score finished before the signal; make the input longer";
    }
  }
}

TEST_F(Cli, ExportOverItsOwnCorpusOrWithOneFileForBothIsBadInput) {
  // No corpus is needed to refuse: the outputs are checked against the inputs first.
  fs::create_directories(dir_ / "run");
  const Result a = run("export " + (dir_ / "run").string() + " --scenes " +
                       (dir_ / "run" / "corpus.sqlite").string() + " --meta " +
                       (dir_ / "meta.csv").string());
  EXPECT_EQ(a.code, 2) << a.err;
  EXPECT_NE(a.err.find("--scenes"), std::string::npos) << a.err;
  const Result b = run("export " + (dir_ / "run").string() + " --scenes " +
                       (dir_ / "x.csv").string() + " --meta " + (dir_ / "x.csv").string());
  EXPECT_EQ(b.code, 2) << b.err;
  EXPECT_NE(b.err.find("--meta"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("is also an input"), std::string::npos) << b.err;
}

TEST_F(Cli, ImpactWithInvalidJsonExitsTwo) {
  const Result r = run("impact --json " + write("impact.json", "{\"bodies\": [").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("invalid JSON"), std::string::npos) << r.err;
}

}  // namespace
