// What the first `fraccol run` tells its user (issue 17): the printout says what was found,
// where the outputs are and what to do next; summary.json counts the collisions of the logged
// trajectories beside SUMO's own count, and the CI gate can bound them; sums of probabilities
// are written rounded to 12 significant digits.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fraccol_process.h"

namespace fraccol {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using test::slurp;

int fraccol(const std::string& args, const fs::path& dir) { return test::run_fraccol(args, dir); }

// conflicts.csv as rows of {column: cell} (no quoted cells in these runs).
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& file) {
  std::istringstream in(slurp(file));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream cells(line); std::getline(cells, line, ',');) header.push_back(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::stringstream cells(line);
    for (const std::string& column : header) std::getline(cells, row[column], ',');
    rows.push_back(row);
  }
  return rows;
}

class FirstRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One default run for the suite (no test is running yet, so no fresh_test_dir).
    // CTest runs each test in a process of its own, two at once: a directory per process.
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("fraccol_first_run_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_);
    code_ = fraccol("run --out " + (*dir_ / "run").string(), *dir_);
    printout_ = new std::string(slurp(*dir_ / "stdout.txt"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete printout_;
    delete dir_;
  }
  static fs::path run() { return *dir_ / "run"; }

  static fs::path* dir_;
  static int code_;
  static std::string* printout_;
};

fs::path* FirstRun::dir_ = nullptr;
int FirstRun::code_ = -1;
std::string* FirstRun::printout_ = nullptr;

TEST_F(FirstRun, LoggedCollisionsAreCountedBesideSumos) {
  ASSERT_EQ(code_, 0) << slurp(*dir_ / "stderr.txt");
  const json summary = json::parse(slurp(run() / "summary.json"));
  // Counted again from conflicts.csv: rows whose logged trajectories collide, and of those
  // the ones the ADS is one of the two agents of.
  std::size_t logged = 0, ads_logged = 0;
  for (const auto& row : read_csv(run() / "conflicts.csv")) {
    if (row.at("logged_severity") == "none") continue;
    ++logged;
    ads_logged += row.at("ads_role") != "neither";
  }
  EXPECT_EQ(summary["logged_collisions"], logged);
  EXPECT_EQ(summary["ads_logged_collisions"], ads_logged);
  // The default run: the ADS's unyielding left turn grazes an oncoming car's logged box, but
  // not its footprint as SUMO places it at the junction; SUMO reports nothing either (README,
  // "Footprints"). Its fractional collision stays (L1, certain).
  EXPECT_EQ(summary["ads_logged_collisions"], 0);
  EXPECT_EQ(summary["sumo_collisions"], 0);
}

TEST_F(FirstRun, TheGateOnLoggedCollisionsAgreesWithSumosAndTheFcGateFails) {
  ASSERT_EQ(code_, 0);
  const fs::path dir = *dir_;
  EXPECT_EQ(fraccol("run --out " + (dir / "gated").string() +
                        " --budget 'sumo_collisions<=0' --budget 'ads_logged_collisions<=0'",
                    dir),
            0)
      << slurp(dir / "stdout.txt");
  EXPECT_EQ(fraccol("run --out " + (dir / "gated").string() +
                        " --budget 'ads_logged_collisions<=0' --budget 'ads_initiated.fc.total<=0.5'",
                    dir),
            1);
  const std::string out = slurp(dir / "stdout.txt");
  EXPECT_NE(out.find("budget ads_initiated.fc.total<=0.5 broken: ads_initiated.fc.total = 1"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("budgets: 1 of 2 held"), std::string::npos) << out;
  // A misspelt path: the nearest one is suggested.
  EXPECT_EQ(fraccol("run --out " + (dir / "gated").string() + " --budget 'loged_collisions<=0'", dir), 2);
  EXPECT_NE(slurp(dir / "stderr.txt").find("did you mean 'logged_collisions'?"), std::string::npos)
      << slurp(dir / "stderr.txt");
}

TEST_F(FirstRun, SumsOfProbabilitiesAreRoundedTo12Digits) {
  ASSERT_EQ(code_, 0);
  const json summary = json::parse(slurp(run() / "summary.json"));
  // 1.0000000000000007 and 0.009980375868535644 before: 17 digits of which the last are noise.
  std::size_t sums = 0;
  const std::function<void(const json&, const std::string&)> walk = [&](const json& j,
                                                                         const std::string& key) {
    if (j.is_object()) {
      for (const auto& [k, v] : j.items()) walk(v, k);
    } else if (j.is_number_float() &&
               (key == "L0" || key == "L1" || key == "L2" || key == "total" || key == "p_none")) {
      ++sums;
      char text[64];
      std::snprintf(text, sizeof text, "%.12g", j.get<double>());
      EXPECT_EQ(std::stod(text), j.get<double>()) << key << " = " << j.dump();
    }
  };
  walk(summary, "");
  EXPECT_GT(sums, 20u);
  EXPECT_EQ(summary["ads_initiated"]["fc"]["L1"].get<double>(), 1.0);  // one certain L1
  const double sum = summary["fc"]["total"].get<double>() + summary["p_none"].get<double>();
  EXPECT_NEAR(sum, summary["conflicts"].get<double>(), 1e-11);  // each conflict's PMF sums to 1
}

TEST_F(FirstRun, ThePrintoutSaysWhatWasFoundWhereAndWhatNext) {
  ASSERT_EQ(code_, 0);
  const std::string& out = *printout_;
  const std::string d = run().string();
  for (const std::string& line : {
           std::string("run default-s2 (scenario default, release none, seed 2): 40 s simulated"),
           std::string("2 conflicts; fractional collisions: L0 0.000  L1 1.000  L2 0.000  total "
                       "1.000\n"),
           std::string("collisions in the logged trajectories: 0, the ADS in 0 (logged_collisions, "
                       "ads_logged_collisions); SUMO reported 0 (sumo_collisions)\n"),
           std::string("agent-initiated (1 conflict): modelled humans in the ADS's place fc "
                       "0.000; the ADS itself collided L0 0 L1 0 L2 0, worse than the humans' "
                       "most probable outcome in 0 conflicts\n"),
           std::string("ADS-initiated (1 conflict): fc 1.000\n"),
           "outputs in " + d + "/: summary.json, conflicts.csv, corpus.sqlite",
           "next: fraccol report " + d, "sqlite3 " + d + "/corpus.sqlite"}) {
    EXPECT_NE(out.find(line), std::string::npos) << "missing: " << line << "\nin:\n" << out;
  }
  EXPECT_EQ(out.find("1 conflicts"), std::string::npos) << out;
  EXPECT_EQ(out.find("humans better"), std::string::npos) << out;
}

TEST_F(FirstRun, AReleaseOfTheScenarioIsInTheRunIdAndThePrintout) {
  ASSERT_EQ(code_, 0);
  const fs::path dir = *dir_;
  std::string yaml = slurp(std::string(FRACCOL_SOURCE_DIR) + "/scenarios/default.yaml");
  const std::string src = std::string(FRACCOL_SOURCE_DIR) + "/scenarios/";
  yaml = std::regex_replace(yaml, std::regex("\nname: default\n"), "\nname: default\nrelease: r7\n");
  yaml = std::regex_replace(yaml, std::regex("network: \\.\\./"), "network: " + src + "../");
  yaml = std::regex_replace(yaml, std::regex("routes: \\[demand/"), "routes: [" + src + "demand/");
  yaml = std::regex_replace(yaml, std::regex("additional: \\[vtypes"), "additional: [" + src + "vtypes");
  std::ofstream(dir / "released.yaml") << yaml;
  ASSERT_EQ(fraccol("run " + (dir / "released.yaml").string() + " --end 5 --out " +
                        (dir / "released").string(),
                    dir),
            0)
      << slurp(dir / "stderr.txt");
  EXPECT_EQ(json::parse(slurp(dir / "released" / "summary.json"))["run_id"], "default-r7-s2");
  EXPECT_NE(slurp(dir / "stdout.txt").find("run default-r7-s2 (scenario default, release r7, seed 2)"),
            std::string::npos)
      << slurp(dir / "stdout.txt");
}

}  // namespace
}  // namespace fraccol
