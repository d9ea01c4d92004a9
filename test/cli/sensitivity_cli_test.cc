// `fraccol sensitivity` end to end: on the example scenes and on a corpus (real SQLite,
// written from the same scenes), the model's own values reproduce `fraccol score`'s sums;
// --no-reweight gives the same numbers; every bad --vary exits 2 naming the flag and the
// value, leaving nothing behind.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fraccol/corpus/conflict_record.h"
#include "fraccol/corpus/corpus.h"
#include "fraccol/offline/score_command.h"
#include "fraccol_process.h"

namespace {

namespace fs = std::filesystem;
using fraccol::test::run_fraccol;
using fraccol::test::slurp;
using nlohmann::json;

const std::string kExamples = std::string(FRACCOL_SOURCE_DIR) + "/scenarios/examples/";
const std::string kScenes = "--scenes " + kExamples + "scenes.csv --meta " + kExamples + "meta.csv";

class SensitivityCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fraccol_sensitivity_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  int run(const std::string& args) { return run_fraccol(args, dir_); }
  std::string err() const { return slurp(dir_ / "stderr.txt"); }
  json out_json(const std::string& name) const {
    return json::parse(slurp(dir_ / name / "sensitivity.json"));
  }

  // `--vary TEXT` is refused with exit 2, naming --vary, the text and `why`; no output.
  void expect_bad_vary(const std::string& text, const std::string& why) {
    EXPECT_EQ(run("sensitivity " + kScenes + " --vary hrt_scale=0.9:1.1:3 --vary '" + text +
                  "' --out " + (dir_ / "out").string()),
              2)
        << text;
    EXPECT_NE(err().find("field '--vary'"), std::string::npos) << err();
    EXPECT_NE(err().find("'" + text + "'"), std::string::npos) << err();
    EXPECT_NE(err().find(why), std::string::npos) << err();
    EXPECT_FALSE(fs::exists(dir_ / "out")) << text;
  }

  // A run directory whose corpus holds the example scenes as scored by the default model
  // (all but the first `skip`), as one run of scenario "examples", seed 1, of `release`.
  fs::path corpus_dir(const std::string& name = "run", std::size_t skip = 0,
                      const std::string& release = "") {
    const fs::path run = dir_ / name;
    fs::create_directories(run);
    namespace sb = fraccol::sumo_bridge;
    sb::ScoreInputs inputs;
    inputs.scenes = kExamples + "scenes.csv";
    inputs.meta = kExamples + "meta.csv";
    std::vector<sb::ConflictRecord> records;
    sb::score_scenes(
        inputs, [&](const fraccol::risk::ConflictCase& c, const fraccol::risk::ConflictScore& s,
                    const fraccol::risk::SceneMeta*) {
          if (skip > 0) {
            --skip;
            return;
          }
          sb::ConflictRecord r;
          r.scene_id = c.scene_id;
          r.conflict = c;
          r.score = s;
          records.push_back(r);
        });
    sb::RunInfo info;
    info.run_id = release.empty() ? "examples-s1" : "examples-" + release + "-s1";
    info.scenario = "examples";
    info.release = release;
    info.seed = 1;
    info.complete = true;
    sb::Corpus(run / "corpus.sqlite").add_run(info, records);
    return run;
  }

  fs::path dir_;
};

const std::string kVaries =
    " --vary hrt_scale=0.8:1.2:5 --vary decel_scale=0.9:1.1:3 --vary inattentive_share=0:0.2:3"
    " --vary l0_threshold=15:25:3 --vary vru_l1_threshold=4:6:3 --vary restitution=0:0.2:3"
    " --vary 'jerk_scale@passenger/rear_end=0.5:1.5:3' --vary hrt_tilt=-1:1:3";

// Every variation's point at the model's value holds `fc`, and so does the top level.
void expect_model_points(const json& doc, const json& fc) {
  EXPECT_EQ(doc["fc"], fc);
  for (const json& v : doc["variations"]) {
    int at_model = 0;
    for (const json& p : v["values"]) {
      if (!p["model_value"].get<bool>()) continue;
      ++at_model;
      EXPECT_EQ(p["fc"], fc) << v["vary"];
    }
    EXPECT_EQ(at_model, 1) << v["vary"];
  }
}

TEST_F(SensitivityCli, TheModelsValuesReproduceFraccolScoreOnScenes) {
  ASSERT_EQ(run("score " + kScenes + " --json --out " + (dir_ / "r.csv").string()), 0) << err();
  const json score = json::parse(slurp(dir_ / "stdout.txt"));
  ASSERT_EQ(run("sensitivity " + kScenes + kVaries + " --out " + (dir_ / "s").string()), 0)
      << err();
  const json doc = out_json("s");
  EXPECT_EQ(doc["conflicts"], score["scenes"]);
  expect_model_points(doc, score["fc"]);
  EXPECT_EQ(doc["variations"].size(), 8u);
  EXPECT_EQ(doc["tornado"].size(), 8u);
  // The CSV: a header and one row per value.
  const std::string csv = slurp(dir_ / "s" / "sensitivity.csv");
  EXPECT_EQ(csv.rfind("vary,parameter,scope,value,model_value,method,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 5 + 3 * 7);
  EXPECT_NE(csv.find("\njerk_scale@passenger/rear_end=0.5:1.5:3,jerk_scale,passenger/rear_end,"),
            std::string::npos);
}

TEST_F(SensitivityCli, TheModelsValuesReproduceTheCorpusAndItsExport) {
  const fs::path run_dir = corpus_dir();
  const std::string exported =
      " --scenes " + (dir_ / "e.csv").string() + " --meta " + (dir_ / "em.csv").string();
  ASSERT_EQ(run("export " + run_dir.string() + exported), 0) << err();
  ASSERT_EQ(run("score" + exported + " --json --out " + (dir_ / "r.csv").string()), 0) << err();
  const json score = json::parse(slurp(dir_ / "stdout.txt"));
  ASSERT_EQ(run("sensitivity " + run_dir.string() + kVaries + " --out " + (dir_ / "s").string()), 0)
      << err();
  const json doc = out_json("s");
  EXPECT_EQ(doc["source"]["corpus"], (run_dir / "corpus.sqlite").string());
  expect_model_points(doc, score["fc"]);
}

TEST_F(SensitivityCli, NoReweightGivesTheSameNumbers) {
  ASSERT_EQ(run("sensitivity " + kScenes + kVaries + " --out " + (dir_ / "a").string()), 0);
  ASSERT_EQ(
      run("sensitivity " + kScenes + kVaries + " --no-reweight --out " + (dir_ / "b").string()), 0);
  json a = out_json("a"), b = out_json("b");
  int reweighted = 0;
  for (std::size_t i = 0; i < a["variations"].size(); ++i) {
    json& va = a["variations"][i];
    json& vb = b["variations"][i];
    reweighted += va["method"] == "reweight" || va["method"] == "severity";
    EXPECT_EQ(vb["method"], "rescore");
    va.erase("method");
    vb.erase("method");
  }
  // inattentive_share, l0_threshold, vru_l1_threshold, restitution, hrt_tilt
  EXPECT_EQ(reweighted, 5);
  EXPECT_EQ(a, b);
}

TEST_F(SensitivityCli, AnUnknownParameterIsRefused) {
  expect_bad_vary("hrt_scal=0.8:1.2:5", "unknown parameter 'hrt_scal'");
  EXPECT_NE(err().find("did you mean 'hrt_scale'?"), std::string::npos) << err();
}

TEST_F(SensitivityCli, LoAboveHiIsRefused) {
  expect_bad_vary("hrt_scale=1.2:0.8:5", "LO 1.2 must be below HI 0.8");
}

TEST_F(SensitivityCli, FewerThanTwoValuesAreRefused) {
  expect_bad_vary("decel_scale=0.8:1.2:1", "N 1 must be at least 2");
}

TEST_F(SensitivityCli, AnUnknownScopeTypeIsRefused) {
  expect_bad_vary("decel_scale@pasenger=0.8:1.2:3", "unknown agent type 'pasenger'");
}

TEST_F(SensitivityCli, AnUnknownScopeGroupIsRefused) {
  expect_bad_vary("decel_scale@passenger/rearend=0.8:1.2:3", "unknown conflict group 'rearend'");
}

TEST_F(SensitivityCli, AMalformedRangeIsRefused) {
  expect_bad_vary("hrt_scale=0.8-1.2", "expected LO:HI:N");
  expect_bad_vary("hrt_scale", "expected PARAM=LO:HI:N");
  expect_bad_vary("hrt_scale=a:1.2:3", "LO 'a' is not a number");
  expect_bad_vary("hrt_scale=0.8:1.2:3.5", "N '3.5' is not a whole number");
}

TEST_F(SensitivityCli, AValueTheModelCannotTakeIsRefused) {
  expect_bad_vary("hrt_shift=-2:0:3", "makes the model's smallest HRT");
  expect_bad_vary("l1_threshold=4:25:3", "must stay below the model's vehicle_l0_mph 20");
  expect_bad_vary("restitution=0:1.5:3", "must lie in [0, 1]");
  expect_bad_vary("hrt_tilt=-1:12:3", "must lie in [-10, 10] per second");
}

TEST_F(SensitivityCli, APriorGivesTheDrawnModelsMedianAndIntervalReproducibly) {
  std::ofstream(dir_ / "prior.yaml") << "draws: 40\nseed: 2\nparameters:\n"
                                        "  hrt_scale: {lognormal: [0.0, 0.15]}\n"
                                        "  l0_threshold: {uniform: [16, 24]}\n";
  const std::string args = "sensitivity " + kScenes + " --prior " + (dir_ / "prior.yaml").string();
  ASSERT_EQ(run(args + " --out " + (dir_ / "a").string()), 0) << err();
  ASSERT_EQ(run(args + " --out " + (dir_ / "b").string()), 0) << err();
  EXPECT_EQ(slurp(dir_ / "a" / "sensitivity.json"), slurp(dir_ / "b" / "sensitivity.json"));
  const json prior = out_json("a")["prior"];
  EXPECT_EQ(prior["draws"], 40);
  EXPECT_EQ(prior["method"], "rescore");
  EXPECT_EQ(prior["each_draw"].size(), 40u);
  for (const char* level : {"L0", "L1", "L2", "total"}) {
    const json& q = prior["fc"][level];
    EXPECT_LE(q["q05"].get<double>(), q["median"].get<double>()) << level;
    EXPECT_LE(q["median"].get<double>(), q["q95"].get<double>()) << level;
  }
  EXPECT_NE(slurp(dir_ / "stdout.txt").find("drawn models"), std::string::npos);
}

TEST_F(SensitivityCli, ABadPriorNamesItsFileLineAndKey) {
  const fs::path prior = dir_ / "prior.yaml";
  std::ofstream(prior) << "draws: 10\nparameters:\n  decel_scale: {normal: [1.0, -0.1]}\n";
  EXPECT_EQ(run("sensitivity " + kScenes + " --prior " + prior.string() + " --out " +
                (dir_ / "o").string()),
            2);
  EXPECT_NE(err().find(prior.string() + ":3: field 'parameters.decel_scale.normal': sigma must "
                                        "be > 0"),
            std::string::npos)
      << err();
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

TEST_F(SensitivityCli, CompareUnderAPriorCountsTheModelsUnderWhichBIsWorse) {
  // B holds every example conflict, A all but the first: under each drawn model B − A is the
  // first conflict's Σ, which a sensitivity run on that conflict alone gives per draw.
  const fs::path a = corpus_dir("a", 1, "a"), b = corpus_dir("b", 0, "b");
  const fs::path prior = dir_ / "prior.yaml";
  std::ofstream(prior) << "draws: 30\nseed: 5\nparameters:\n"
                          "  l0_threshold: {uniform: [10, 30]}\n"
                          "  inattentive_share: {uniform: [0, 0.4]}\n";
  ASSERT_EQ(run("compare " + a.string() + " " + b.string() + " --prior " + prior.string() +
                " --json " + (dir_ / "c.json").string()),
            0)
      << err();
  const json p = json::parse(slurp(dir_ / "c.json"))["prior"];
  EXPECT_EQ(p["draws"], 30);
  EXPECT_EQ(p["method"], "reweight");
  EXPECT_NE(slurp(dir_ / "stdout.txt").find("B worse under"), std::string::npos);
  // The first conflict alone, as its own scene file.
  std::ifstream scenes(kExamples + "scenes.csv"), meta(kExamples + "meta.csv");
  std::string line, header;
  std::getline(scenes, header);
  std::ofstream one(dir_ / "s1.csv");
  one << header << '\n';
  std::getline(scenes, line);
  const std::string id = line.substr(0, line.find(','));
  do {
    if (line.rfind(id + ",", 0) == 0) one << line << '\n';
  } while (std::getline(scenes, line));
  one.close();
  std::getline(meta, header);
  std::ofstream m1(dir_ / "m1.csv");
  m1 << header << '\n';
  while (std::getline(meta, line)) {
    if (line.rfind(id + ",", 0) == 0) m1 << line << '\n';
  }
  m1.close();
  ASSERT_EQ(run("sensitivity --scenes " + (dir_ / "s1.csv").string() + " --meta " +
                (dir_ / "m1.csv").string() + " --prior " + prior.string() + " --out " +
                (dir_ / "s").string()),
            0)
      << err();
  const json alone = out_json("s")["prior"]["fc"];
  for (const char* level : {"L0", "L1", "L2", "total"}) {
    for (const char* q : {"median", "q05", "q95"}) {
      EXPECT_NEAR(p["difference"][level][q].get<double>(), alone[level][q].get<double>(), 1e-9)
          << level << " " << q;
    }
  }
  ASSERT_GT(alone["total"]["q05"].get<double>(), 0);  // so B is worse under every model
  EXPECT_EQ(p["b_worse_share"]["total"], 1.0);
  EXPECT_EQ(run("compare " + a.string() + " " + b.string() + " --model x.yaml"), 2);
  EXPECT_NE(err().find("field '--model'"), std::string::npos) << err();
}

TEST_F(SensitivityCli, EitherADirectoryOrScenes) {
  EXPECT_EQ(run("sensitivity --vary hrt_scale=0.9:1.1:3 --out " + (dir_ / "o").string()), 2);
  EXPECT_NE(err().find("field '--scenes'"), std::string::npos) << err();
  EXPECT_EQ(run("sensitivity " + dir_.string() + " " + kScenes +
                " --vary hrt_scale=0.9:1.1:3 --out " + (dir_ / "o").string()),
            2);
  EXPECT_EQ(run("sensitivity " + dir_.string() + " --vary hrt_scale=0.9:1.1:3 --out " +
                (dir_ / "o").string()),
            2);
  EXPECT_NE(err().find("no corpus"), std::string::npos) << err();
  EXPECT_EQ(run("sensitivity " + kScenes + " --out " + (dir_ / "o").string()), 2);
  EXPECT_NE(err().find("field '--vary': give at least one --vary"), std::string::npos) << err();
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

}  // namespace
