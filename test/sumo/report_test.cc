// `fraccol score --rollouts` and `fraccol report`: the rollouts add up to the scene's PMF, and
// a real run's report.html shows every one of its figures in headless Chromium.
#include <gtest/gtest.h>

#include "report_page_checks.h"
#include "test_dir.h"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fraccol/offline/score_command.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;

constexpr const char* kChromium = "/usr/bin/chromium";
constexpr const char* kPython = "/usr/bin/python3";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Result {
  int code;
  std::string out;
  std::string err;
};

// Runs a shell command with stdout and stderr captured in `dir`.
Result shell(const std::string& command, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const int status =
      std::system((command + " >" + out.string() + " 2>" + err.string()).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

Result fraccol(const std::string& args, const fs::path& dir) {
  return shell(std::string(FRACCOL_BINARY) + " " + args, dir);
}

// Rows of a CSV without quoted cells, as header → cell maps.
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    if (line.back() == ',') cells.emplace_back();
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size(); ++i) {
      row[header[i]] = i < cells.size() ? cells[i] : "";
    }
    rows.push_back(row);
  }
  return rows;
}

// Why the report test cannot run here, or "" when it can.
std::string missing_tools(const fs::path& dir) {
  if (!fs::exists(kChromium)) return std::string(kChromium) + " is not installed";
  if (shell(std::string(kPython) + " -c 'import matplotlib, pandas'", dir).code != 0) {
    return std::string(kPython) + " has no matplotlib or pandas";
  }
  return "";
}

std::string chromium(const std::string& flags, const fs::path& page, const fs::path& dir) {
  const fs::path profile = dir / "chromium-profile";
  fs::remove_all(profile);
  fs::create_directories(profile);
  const Result r = shell(std::string(kChromium) +
                             " --headless --no-sandbox --disable-gpu "
                             "--disable-background-networking --disable-component-update "
                             "--disable-sync --no-first-run --user-data-dir=" +
                             profile.string() + " " + flags + " file://" + page.string(),
                         dir);
  EXPECT_EQ(r.code, 0) << r.err;
  return r.out;
}

TEST(ScoreRollouts, WeightsAddUpToOneAndToTheSceneProbabilities) {
  const fs::path dir = test::fresh_test_dir("fraccol_report");
  const fs::path examples = fs::path(FRACCOL_SOURCE_DIR) / "scenarios" / "examples";
  ScoreArgs args;
  args.scenes = examples / "scenes.csv";
  args.meta = examples / "meta.csv";
  args.out = dir / "results.csv";
  args.rollouts = dir / "rollouts.csv";
  run_score(args);

  const std::string rollouts = slurp(dir / "rollouts.csv");
  ASSERT_EQ(rollouts.substr(0, rollouts.find('\n')),
            "scene_id,hrt,jerk,decel,weight,level,t_contact,delta_v");
  std::map<std::string, std::map<std::string, double>> sums;  // scene → level → Σ weight
  std::map<std::string, double> totals;
  int never_reacts = 0;
  for (const auto& r : read_csv(dir / "rollouts.csv")) {
    const double weight = std::stod(r.at("weight"));
    sums[r.at("scene_id")][r.at("level")] += weight;
    totals[r.at("scene_id")] += weight;
    never_reacts += r.at("hrt") == "inf";
    // A contact time exactly when the rollout collides.
    EXPECT_EQ(r.at("t_contact").empty(), r.at("level") == "none") << r.at("scene_id");
    if (r.at("level") == "none") {
      EXPECT_EQ(std::stod(r.at("delta_v")), 0.0);
    }
  }
  // The rear-end example uses Markkula timing, whose α ≥ 1 bins never react.
  EXPECT_GT(never_reacts, 0);
  const auto results = read_csv(dir / "results.csv");
  ASSERT_EQ(results.size(), 6u);
  ASSERT_EQ(sums.size(), results.size());
  for (const auto& row : results) {
    const std::string& id = row.at("scene_id");
    EXPECT_NEAR(totals[id], 1.0, 1e-9) << id;
    for (const char* level : {"L0", "L1", "L2", "none"}) {
      EXPECT_NEAR(sums[id][level], std::stod(row.at(std::string("p_") + level)), 1e-9)
          << id << " " << level;
    }
  }
}

TEST(Report, RunReportShowsEveryFigureInChromium) {
  const fs::path dir = test::fresh_test_dir("fraccol_report");
  if (const std::string why = missing_tools(dir); !why.empty()) GTEST_SKIP() << why;
  const fs::path run = dir / "run";
  const Result ran = fraccol("run --out " + run.string(), dir);
  ASSERT_EQ(ran.code, 0) << ran.err;
  const int conflicts = nlohmann::json::parse(slurp(run / "summary.json"))["conflicts"];
  ASSERT_GE(conflicts, 1);

  const Result reported = fraccol("report " + run.string(), dir);
  ASSERT_EQ(reported.code, 0) << reported.err;
  EXPECT_EQ(reported.out, (run / "report.html").string() + "\n");
  for (const char* file : {"scenes.csv", "meta.csv", "results.csv", "rollouts.csv"}) {
    EXPECT_TRUE(fs::is_regular_file(run / "report" / file)) << file;
  }

  // One figure by type and role, and an HRT build-up and a bird's-eye view per conflict.
  const int expected = 1 + 2 * std::min(conflicts, 12);
  const std::string dom =
      chromium("--dump-dom --window-size=1280,2000", run / "report.html", dir);
  test::expect_readable_figures(dom);  // natural widths, one meaning per colour
  std::smatch images;
  ASSERT_TRUE(std::regex_search(dom, images, std::regex(R"re(data-images-ok="(\d+)/(\d+)")re")))
      << dom.substr(0, 2000);
  EXPECT_EQ(std::stoi(images[1]), std::stoi(images[2]));
  EXPECT_EQ(std::stoi(images[2]), expected);

  // The artefact: a screenshot beside the run.
  chromium("--screenshot=" + (dir / "report.png").string() + " --window-size=1280,2000",
           run / "report.html", dir);
  EXPECT_GT(fs::file_size(dir / "report.png"), 10000u);
  std::cout << "screenshot: " << (dir / "report.png").string() << '\n';

  // --top 1: only the conflict of largest fc is re-scored and drawn.
  const Result top1 = fraccol("report --top 1 " + run.string(), dir);
  ASSERT_EQ(top1.code, 0) << top1.err;
  const auto results = read_csv(run / "report" / "results.csv");
  ASSERT_EQ(results.size(), 1u);
  double fc_max = 0;
  for (const auto& row : read_csv(run / "conflicts.csv")) {
    fc_max = std::max(fc_max, std::stod(row.at("fc")));
  }
  EXPECT_NEAR(std::stod(results[0].at("fc")), fc_max, 1e-9);
  const std::string page = slurp(run / "report.html");
  std::size_t imgs = 0;
  for (std::size_t at = page.find("<img "); at != std::string::npos;
       at = page.find("<img ", at + 1)) {
    ++imgs;
  }
  EXPECT_EQ(imgs, 3u);
}

TEST(Report, RunWithoutConflictsStillReports) {
  const fs::path dir = test::fresh_test_dir("fraccol_report");
  if (const std::string why = missing_tools(dir); !why.empty()) GTEST_SKIP() << why;
  const fs::path run = dir / "run";
  const Result ran = fraccol("run --end 2 --out " + run.string(), dir);
  ASSERT_EQ(ran.code, 0) << ran.err;
  ASSERT_EQ(nlohmann::json::parse(slurp(run / "summary.json"))["conflicts"], 0);
  const Result r = fraccol("report " + run.string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(run / "report.html").find("<p>No conflicts.</p>"), std::string::npos);
  EXPECT_FALSE(fs::exists(run / "report" / "results.csv"));
}

TEST(Report, VerifyDirectoryGetsTheTable) {
  const fs::path dir = test::fresh_test_dir("fraccol_report");
  if (const std::string why = missing_tools(dir); !why.empty()) GTEST_SKIP() << why;
  const fs::path verify = dir / "verify";
  fs::create_directories(verify);
  std::ofstream(verify / "table.csv") << "model,gt_collision,L0,L1,L2,NC,Total\n"
                                         "fractional,yes,0.25,1.5,0.125,2.125,4\n";
  const Result r = fraccol("report " + verify.string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string page = slurp(verify / "report.html");
  EXPECT_NE(page.find("<h2>Aggregate table</h2>"), std::string::npos);
  EXPECT_NE(page.find("<td>2.125</td>"), std::string::npos) << page;
}

TEST(Report, VerifyFigureShareNoColourWithTheLevelsInChromium) {
  const fs::path dir = test::fresh_test_dir("fraccol_report");
  if (const std::string why = missing_tools(dir); !why.empty()) GTEST_SKIP() << why;
  const fs::path verify = dir / "verify";
  const std::string examples = std::string(FRACCOL_SOURCE_DIR) + "/scenarios/examples/";
  // The shipped example scenes, each labelled (the labels' truth does not matter here).
  std::ofstream(dir / "meta.csv") << "scene_id,initiator,responder,por,conflict_type,gt_severity\n"
                                     "rear_end_brake,,,,,L1\ncut_in,,,,,none\n"
                                     "crossing,runner,,,,L0\npedestrian,,,,,L0\n"
                                     "left_turn,,,,,L2\nhead_on,,,,,L0\n";
  const Result v = fraccol("verify --scenes " + examples + "scenes.csv --meta " +
                               (dir / "meta.csv").string() + " --resamples 200 --out " +
                               verify.string(),
                           dir);
  ASSERT_EQ(v.code, 0) << v.err;
  ASSERT_TRUE(fs::is_regular_file(verify / "table.png"));
  ASSERT_EQ(fraccol("report " + verify.string(), dir).code, 0);
  const std::string dom =
      chromium("--dump-dom --window-size=1280,2000", verify / "report.html", dir);
  test::expect_readable_figures(dom);
  const auto colours = test::page_colours(dom);
  const auto meaning = [&](const std::string& m) {
    return std::count_if(colours.begin(), colours.end(), [&](const auto& c) { return c.first == m; });
  };
  EXPECT_EQ(meaning("no-reaction model"), 1);  // the figure's colours are declared
  EXPECT_EQ(meaning("L0 severe"), 1);          // and the page legend's
}

TEST(Report, CalibrationFiguresInChromium) {
  // 120 benchmark scenes (synthetic NIEON humans), calibrated with groups of 10, reported:
  // one figure per fitted key, measured reactions and fitted distribution declared.
  const fs::path dir = test::fresh_test_dir("fraccol_report");
  if (const std::string why = missing_tools(dir); !why.empty()) GTEST_SKIP() << why;
  ASSERT_EQ(fraccol("benchmark --scenes 120 --out " + (dir / "b").string(), dir).code, 0);
  const fs::path cal = dir / "cal";
  fs::create_directories(cal);
  const Result c = fraccol("calibrate --scenes " + (dir / "b/scenes.csv").string() + " --meta " +
                               (dir / "b/meta.csv").string() + " --min-conflicts 10 --out " +
                               (cal / "model.yaml").string(),
                           dir);
  ASSERT_EQ(c.code, 0) << c.err;
  ASSERT_EQ(fraccol("report " + cal.string(), dir).code, 0);
  const std::string page = slurp(cal / "report.html");
  EXPECT_NE(page.find("<h2>Calibration</h2>"), std::string::npos);
  const std::string dom = chromium("--dump-dom --window-size=1280,2000", cal / "report.html", dir);
  test::expect_readable_figures(dom);
  const auto colours = test::page_colours(dom);
  EXPECT_GE(std::count_if(colours.begin(), colours.end(),
                          [](const auto& m) { return m.first == "fitted distribution"; }),
            5);  // default and the four groups
}

TEST(Report, SensitivityFiguresInChromium) {
  // A run re-scored under two one-at-a-time sweeps and a prior into its own directory: its
  // report shows the tornado and the sweeps next to the run's bird's-eye views (responder
  // grey), every colour declared and none clashing.
  const fs::path dir = test::fresh_test_dir("fraccol_report");
  if (const std::string why = missing_tools(dir); !why.empty()) GTEST_SKIP() << why;
  const fs::path run = dir / "run";
  ASSERT_EQ(fraccol("run --out " + run.string(), dir).code, 0);
  std::ofstream(dir / "prior.yaml") << "draws: 20\nparameters:\n  l0_threshold: {uniform: [18, 22]}\n"
                                       "  inattentive_share: {uniform: [0, 0.5]}\n";
  const Result s = fraccol("sensitivity " + run.string() +
                               " --vary hrt_scale=0.8:1.2:3 --vary l1_threshold=2:4:3 --prior " +
                               (dir / "prior.yaml").string() + " --out " + run.string(),
                           dir);
  ASSERT_EQ(s.code, 0) << s.err;
  ASSERT_EQ(fraccol("report " + run.string(), dir).code, 0);
  const std::string page = slurp(run / "report.html");
  EXPECT_NE(page.find("<h2>Sensitivity to the model</h2>"), std::string::npos);
  EXPECT_NE(page.find("over 20 models drawn from"), std::string::npos);
  EXPECT_TRUE(fs::exists(run / "report" / "sensitivity_tornado.png"));
  EXPECT_TRUE(fs::exists(run / "report" / "sensitivity_sweeps.png"));
  const std::string dom = chromium("--dump-dom --window-size=1280,2000", run / "report.html", dir);
  test::expect_readable_figures(dom);
  const auto colours = test::page_colours(dom);
  const auto declared = [&](const std::string& meaning) {
    return std::count_if(colours.begin(), colours.end(),
                         [&](const auto& m) { return m.first == meaning; });
  };
  EXPECT_EQ(declared("Σ fc over a parameter's values"), 1);
  EXPECT_EQ(declared("a prior's median and 90 % interval"), 1);
  EXPECT_EQ(declared("the model's own value"), 2);  // the tornado's line, the sweeps' marks
  EXPECT_GE(declared("responder"), 1);              // the bird's-eye views are on the page
}

TEST(Report, ASensitivityOutputAloneIsReported) {
  // `fraccol sensitivity --scenes` writes a directory with nothing but its result.
  const fs::path dir = test::fresh_test_dir("fraccol_report");
  if (const std::string why = missing_tools(dir); !why.empty()) GTEST_SKIP() << why;
  const fs::path examples = fs::path(FRACCOL_SOURCE_DIR) / "scenarios" / "examples";
  const fs::path out = dir / "s";
  ASSERT_EQ(fraccol("sensitivity --scenes " + (examples / "scenes.csv").string() + " --meta " +
                        (examples / "meta.csv").string() + " --vary decel_scale=0.8:1.2:3 --out " +
                        out.string(),
                    dir)
                .code,
            0);
  const Result r = fraccol("report " + out.string(), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string page = slurp(out / "report.html");
  EXPECT_NE(page.find("<h2>Sensitivity to the model</h2>"), std::string::npos);
  EXPECT_NE(page.find("varied one at a time"), std::string::npos);
}

TEST(ReportPageChecks, TheOldVerifyColoursClashWithTheLevelLegend) {
  // Before issue 17 the verify figure drew the no-reaction model red and ground truth green
  // under a legend where red is L0 and green no collision: the check must see that.
  const std::vector<std::pair<std::string, std::string>> before = {
      {"L0 severe", "#d62728"},         {"L1 injury", "#ff7f0e"},
      {"L2 property damage", "#f2c200"}, {"no collision", "#2ca02c"},
      {"fractional collisions", "#4878cf"}, {"ground truth", "#6acc65"},
      {"no-reaction model", "#d65f5f"}};
  const std::vector<std::string> clashes = test::colour_clashes(before);
  EXPECT_EQ(clashes.size(), 2u);
  EXPECT_TRUE(test::look_alike("#d62728", "#d65f5f"));
  EXPECT_TRUE(test::look_alike("#2ca02c", "#6acc65"));
  EXPECT_FALSE(test::look_alike("#ff7f0e", "#f2c200"));  // L1 orange and L2 yellow differ
  EXPECT_TRUE(test::look_alike("#444444", "#555555"));
  EXPECT_FALSE(test::look_alike("#444444", "#1f4e9c"));
  // One meaning in two shades is no clash.
  EXPECT_TRUE(test::colour_clashes({{"initiator", "#1f4e9c"}, {"initiator", "#9db7e0"}}).empty());
  std::size_t n = 0;
  EXPECT_EQ(test::shrunk_figures(R"(<body data-image-widths="560/1320 935/935 1200/1320" )"
                                 R"(data-page-width="1200">)",
                                 n),
            (std::vector<std::string>{"560/1320 (page 1200)"}));
  EXPECT_EQ(n, 3u);
}

TEST(Report, SweepOfTwoReleasesHasAPerReleaseView) {
  const fs::path dir = test::fresh_test_dir("fraccol_report");
  if (const std::string why = missing_tools(dir); !why.empty()) GTEST_SKIP() << why;
  for (const char* release : {"a", "b"}) {
    const Result r = fraccol(std::string("run --release ") + release + " --out " +
                                 (dir / release).string(),
                             dir);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const fs::path merged = dir / "merged";
  ASSERT_EQ(fraccol("merge " + (dir / "a").string() + " " + (dir / "b").string() + " --out " +
                        merged.string(),
                    dir)
                .code,
            0);
  ASSERT_EQ(fraccol("report --top 2 " + merged.string(), dir).code, 0);
  const std::string page = slurp(merged / "report.html");
  EXPECT_NE(page.find("<h2>By release</h2>"), std::string::npos);
  // The two runs are the same default run under two names: equal rows, 2 conflicts each.
  for (const char* release : {"a", "b"}) {
    EXPECT_NE(page.find(std::string("<tr><td style=\"text-align:left\">") + release +
                        "</td><td>1</td><td>2</td><td>0.000</td><td>1.000</td><td>0.000</td>"
                        "<td>1.000</td>"),
              std::string::npos)
        << release << "\n" << page.substr(0, 3000);
  }
  EXPECT_NE(page.find("fraccol compare " + merged.string() + " --release-a a --release-b b"),
            std::string::npos);
  test::expect_readable_figures(
      chromium("--dump-dom --window-size=1280,2000", merged / "report.html", dir));
}

TEST(Report, DirectoryWithoutCorpusOrTableIsBadInput) {
  const fs::path dir = test::fresh_test_dir("fraccol_report");
  fs::create_directories(dir / "empty");
  const Result r = fraccol("report " + (dir / "empty").string(), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find((dir / "empty").string() + ": nothing to report: DIR must be a run or "
                       "sweep directory (with a corpus.sqlite) or a `fraccol verify` output "
                       "(with a table.csv)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "empty" / "report.html"));
}

TEST(Report, FailingScriptIsARuntimeFailureWithItsOutput) {
  const fs::path dir = test::fresh_test_dir("fraccol_report");
  const fs::path verify = dir / "verify";
  fs::create_directories(verify);
  std::ofstream(verify / "table.csv") << "model,gt_collision,L0,L1,L2,NC,Total\n";
  // FRACCOL_HOME points the command at a source tree whose report.py fails.
  const fs::path home = dir / "home";
  fs::create_directories(home / "scripts" / "report");
  std::ofstream(home / "scripts" / "report" / "report.py")
      << "import sys\nsys.stderr.write('no figures today\\n')\nsys.exit(4)\n";
  const Result r = shell("FRACCOL_HOME=" + home.string() + " " + FRACCOL_BINARY + " report " +
                             verify.string(),
                         dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("report.py failed (exit code 4):\nno figures today"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(verify / "report.html"));
}

}  // namespace
}  // namespace fraccol::sumo_bridge
