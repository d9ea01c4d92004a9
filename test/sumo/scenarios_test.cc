// Integration tests of the conflict-family scenarios (scenarios/*.yaml) through the `fraccol`
// executable and SUMO: each family scenario produces its named conflict with the expected
// roles and a plausible point of reaction; SUMO's collisions are logged collisions of
// conflicts; the outputs do not depend on the thread count; exporting a run and scoring the
// export reproduces the run's scores; bad scenarios and SIGINT give their exit codes.
// Each family scenario is run once per process and its run directory shared by the tests.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

const fs::path kScenarios = fs::path(FRACCOL_SOURCE_DIR) / "scenarios";

// ---- running the executable ---------------------------------------------------------------

fs::path root_dir() {
  static const fs::path root =
      fs::temp_directory_path() / ("fraccol_scenarios_test_" + std::to_string(::getpid()));
  return root;
}

class TempRoot : public ::testing::Environment {
 public:
  void SetUp() override { fs::create_directories(root_dir()); }
  void TearDown() override { fs::remove_all(root_dir()); }
};
const auto* const kTempRoot = ::testing::AddGlobalTestEnvironment(new TempRoot);

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Result {
  int code = -1;
  std::string out;
  std::string err;
};

// Runs `fraccol ARGS` with its streams captured in `dir`.
Result fraccol(const std::string& args, const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd =
      std::string(FRACCOL_BINARY) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

// ---- reading the outputs ------------------------------------------------------------------

// A CSV file without quoted cells (conflicts.csv, RESULTS.csv, SCENES.csv).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  const std::string& cell(std::size_t row, const std::string& name) const {
    return rows[row].at(column(name));
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

Table read_table(const fs::path& file) {
  std::ifstream in(file);
  Table t;
  std::string line;
  if (std::getline(in, line)) t.header = split(line);
  while (std::getline(in, line)) {
    if (!line.empty()) t.rows.push_back(split(line));
  }
  return t;
}

// The distinct colliding pairs (sorted ids) of a SUMO collision output: a scan of its
// <collision .../> elements for the collider and victim attributes.
std::set<std::pair<std::string, std::string>> collision_pairs(const std::string& xml) {
  static const std::regex element("<collision\\s[^>]*>");
  static const std::regex collider("\\scollider=\"([^\"]*)\"");
  static const std::regex victim("\\svictim=\"([^\"]*)\"");
  std::set<std::pair<std::string, std::string>> pairs;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), element);
       it != std::sregex_iterator(); ++it) {
    const std::string e = it->str();
    std::smatch c, v;
    EXPECT_TRUE(std::regex_search(e, c, collider) && std::regex_search(e, v, victim)) << e;
    pairs.insert(std::minmax(c[1].str(), v[1].str()));
  }
  return pairs;
}

// "initiator <id> triggered at t = <s> s", logged by the scripted actors under -v.
std::map<std::string, double> trigger_times(const std::string& log) {
  static const std::regex line("initiator (\\S+) triggered at t = ([0-9.]+) s");
  std::map<std::string, double> times;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), line);
       it != std::sregex_iterator(); ++it) {
    times.emplace((*it)[1].str(), std::stod((*it)[2].str()));
  }
  return times;
}

std::pair<std::string, std::string> sorted_pair(const std::string& a, const std::string& b) {
  return std::minmax(a, b);
}

// ---- the families -------------------------------------------------------------------------

struct Family {
  std::string name;                ///< scenarios/<name>.yaml
  std::string type;                ///< the conflict type that names the family
  std::string initiator;
  std::string responder;
  std::string ads_role;
  std::string trigger;             ///< scripted agent whose trigger sets the conflict off
                                   ///< ("" for a walker, which walks from its depart time)
  bool sumo_collision;             ///< SUMO records the pair's collision
};

// What each scenario's header comment promises: exactly one type (issue 18).
const std::vector<Family> kFamilies = {
    {"lead_brake", "rear_end_lead_decelerating", "lead", "ads", "responder", "lead", false},
    {"cut_in", "cut_in", "cutter", "ads", "responder", "cutter", true},
    // A merge from the acceleration lane, typed as the cut-in it looks like in trajectories:
    // the lane's end is not part of the road context yet (README, "Which types").
    {"merge", "cut_in", "merger", "ads", "responder", "merger", false},
    {"red_light", "signal_violation", "runner", "ads", "responder", "runner", true},
    {"left_turn", "left_turn_across_path_opposite", "turner", "ads", "responder", "turner", true},
    // The ADS has no trigger: the oncoming car's (it comes within 80 m) bounds the turn.
    {"ads_unprotected_turn", "left_turn_across_path_opposite", "ads", "oncoming", "initiator",
     "oncoming", false},
    // The ADS as the violator: it runs the red across a car on green, and turns right across
    // a pedestrian who has the walk signal (the crossing's state decides the initiator).
    {"ads_red_light", "signal_violation", "ads", "crosser", "initiator", "crosser", true},
    {"ads_crosswalk", "pedestrian_crosswalk_turning", "ads", "walker", "initiator", "", true},
    {"ads_crosswalk_straight", "pedestrian_crosswalk_straight", "ads", "walker", "initiator", "",
     true},
    {"pedestrian", "pedestrian_midblock", "walker", "ads", "responder", "", true},
    {"cyclist", "cyclist_crossing", "cyclist", "ads", "responder", "cyclist", true},
    // The cyclist brakes ahead of the ADS in its lane; the vehicle initiates (taxonomy #30).
    {"cyclist_ahead", "cyclist_same_direction", "ads", "cyclist", "initiator", "cyclist", false},
};

struct FamilyRun {
  fs::path dir;
  Result result;
  Table conflicts;
  std::map<std::string, double> triggers;
};

// Runs a family scenario once per process (with -v, for the trigger times).
const FamilyRun& run_of(const std::string& name) {
  static std::map<std::string, FamilyRun> runs;
  auto it = runs.find(name);
  if (it == runs.end()) {
    FamilyRun run;
    run.dir = root_dir() / name;
    run.result = fraccol("-v run " + (kScenarios / (name + ".yaml")).string() + " --out " +
                             (run.dir / "run").string(),
                         run.dir);
    run.conflicts = read_table(run.dir / "run" / "conflicts.csv");
    // spdlog's default logger writes to stdout; read both streams.
    run.triggers = trigger_times(run.result.out + run.result.err);
    it = runs.emplace(name, std::move(run)).first;
  }
  return it->second;
}

// Rows of conflicts between the two agents, in either role.
std::vector<std::size_t> rows_between(const Table& t, const std::string& a, const std::string& b) {
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (sorted_pair(t.cell(r, "initiator"), t.cell(r, "responder")) == sorted_pair(a, b)) {
      rows.push_back(r);
    }
  }
  return rows;
}

// The logged collisions of a run's conflicts.csv that SUMO did not report (issue 11's
// precision check), one description each.
std::vector<std::string> unreported_logged_collisions(
    const Table& t, const std::set<std::pair<std::string, std::string>>& sumo) {
  std::vector<std::string> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.cell(r, "logged_severity") == "none") continue;
    const auto pair = sorted_pair(t.cell(r, "initiator"), t.cell(r, "responder"));
    if (!sumo.contains(pair)) {
      out.push_back(t.cell(r, "scene_id") + " " + pair.first + " " + pair.second + " " +
                    t.cell(r, "conflict_type"));
    }
  }
  return out;
}

class FamilyScenario : public ::testing::TestWithParam<Family> {};

TEST_P(FamilyScenario, ProducesItsConflictWithTheExpectedRolesAndPointOfReaction) {
  const Family& f = GetParam();
  const FamilyRun& run = run_of(f.name);
  ASSERT_EQ(run.result.code, 0) << run.result.err;
  const auto summary = nlohmann::json::parse(slurp(run.dir / "run" / "summary.json"));
  EXPECT_TRUE(summary["complete"].get<bool>());
  // Issue 10: every rollout of every shipped scenario is resolved.
  EXPECT_EQ(summary["p_unresolved"].get<double>(), 0.0);
  EXPECT_EQ(summary["recording_bound"].get<double>(), 15.0);
  std::optional<double> trigger;
  if (!f.trigger.empty()) {
    ASSERT_TRUE(run.triggers.contains(f.trigger)) << run.result.out << run.result.err;
    trigger = run.triggers.at(f.trigger);
  }

  const Table& t = run.conflicts;
  const std::vector<std::size_t> rows = rows_between(t, f.initiator, f.responder);
  ASSERT_FALSE(rows.empty()) << "no conflict between " << f.initiator << " and " << f.responder;
  // One episode per pair is expected; the first is the family's conflict.
  const std::size_t r = rows.front();
  EXPECT_EQ(t.cell(r, "conflict_type"), f.type);
  EXPECT_EQ(t.cell(r, "initiator"), f.initiator);
  EXPECT_EQ(t.cell(r, "responder"), f.responder);
  EXPECT_EQ(t.cell(r, "ads_role"), f.ads_role);
  // The responder can react to the initiator's deviation from about its start on (the cue
  // may come up to 1 s before the scripted moment, e.g. the corridor-entry warning) and
  // before the conflict is over.
  const double por = std::stod(t.cell(r, "por"));
  if (trigger) {
    EXPECT_GE(por, *trigger - 1.0);
  }
  EXPECT_LT(por, std::stod(t.cell(r, "t_end")));
  // The ADS's own outcome is its logged level.
  EXPECT_EQ(t.cell(r, "ads_severity"), t.cell(r, "logged_severity"));
  // Probabilities of the levels and of no collision sum to one; fc is the collision part.
  double sum = 0;
  for (const char* p : {"p_L0", "p_L1", "p_L2"}) sum += std::stod(t.cell(r, p));
  EXPECT_NEAR(sum, std::stod(t.cell(r, "fc")), 1e-9);
  EXPECT_NEAR(sum + std::stod(t.cell(r, "p_none")), 1.0, 1e-9);
}

TEST_P(FamilyScenario, ExportThenScoreReproducesEveryConflictsProbabilities) {
  const Family& f = GetParam();
  const FamilyRun& run = run_of(f.name);
  ASSERT_EQ(run.result.code, 0) << run.result.err;
  const fs::path dir = run.dir / "rescore";
  const std::string scenes = (dir / "scenes.csv").string(), meta = (dir / "meta.csv").string();
  const Result e = fraccol("export " + (run.dir / "run").string() + " --scenes " + scenes +
                               " --meta " + meta,
                           dir);
  ASSERT_EQ(e.code, 0) << e.err;
  const Result s =
      fraccol("score --scenes " + scenes + " --meta " + meta + " --out " +
                  (dir / "results.csv").string(),
              dir);
  ASSERT_EQ(s.code, 0) << s.err;

  const Table rescored = read_table(dir / "results.csv");
  std::map<std::string, std::size_t> by_id;
  for (std::size_t r = 0; r < rescored.rows.size(); ++r) by_id[rescored.cell(r, "scene_id")] = r;
  const Table& t = run.conflicts;
  ASSERT_FALSE(t.rows.empty());
  EXPECT_EQ(by_id.size(), t.rows.size());
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& id = t.cell(r, "scene_id");
    ASSERT_TRUE(by_id.contains(id)) << id;
    for (const char* p : {"p_L0", "p_L1", "p_L2", "p_none"}) {
      EXPECT_NEAR(std::stod(rescored.cell(by_id[id], p)), std::stod(t.cell(r, p)), 1e-9)
          << id << " " << p;
    }
  }
}

// Issue 18: the right of way is the engine's, so a conflict exported with its agents' road
// context and none of its labels (initiator, responder, PoR, type blanked in META.csv) is
// classified offline with the run's type and roles.
TEST_P(FamilyScenario, ExportedContextAloneReproducesEveryConflictsTypeAndRoles) {
  const Family& f = GetParam();
  const FamilyRun& run = run_of(f.name);
  ASSERT_EQ(run.result.code, 0) << run.result.err;
  const fs::path dir = run.dir / "reclassify";
  const std::string scenes = (dir / "scenes.csv").string(), meta = (dir / "meta.csv").string();
  const Result e = fraccol("export " + (run.dir / "run").string() + " --scenes " + scenes +
                               " --meta " + meta,
                           dir);
  ASSERT_EQ(e.code, 0) << e.err;
  // Blank initiator, responder, por and conflict_type (cells 1-4; no cell holds a comma).
  const std::string unlabelled = (dir / "unlabelled.csv").string();
  {
    std::ifstream in(meta);
    std::ofstream out(unlabelled);
    std::string line;
    for (bool header = true; std::getline(in, line); header = false) {
      std::vector<std::string> cells;
      std::stringstream cell_stream(line);
      for (std::string cell; std::getline(cell_stream, cell, ',');) cells.push_back(cell);
      if (line.back() == ',') cells.emplace_back();
      ASSERT_GE(cells.size(), 12u) << line;
      if (!header) {
        for (std::size_t i = 1; i <= 4; ++i) cells[i].clear();
      }
      for (std::size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << cells[i];
      out << '\n';
    }
  }
  const Result s = fraccol("score --scenes " + scenes + " --meta " + unlabelled + " --out " +
                               (dir / "results.csv").string(),
                           dir);
  ASSERT_EQ(s.code, 0) << s.err;
  const Table rescored = read_table(dir / "results.csv");
  std::map<std::string, std::size_t> by_id;
  for (std::size_t r = 0; r < rescored.rows.size(); ++r) by_id[rescored.cell(r, "scene_id")] = r;
  const Table& t = run.conflicts;
  ASSERT_FALSE(t.rows.empty());
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& id = t.cell(r, "scene_id");
    ASSERT_TRUE(by_id.contains(id)) << id;
    for (const char* column : {"conflict_type", "initiator", "responder"}) {
      EXPECT_EQ(rescored.cell(by_id[id], column), t.cell(r, column)) << id << " " << column;
    }
  }
}

// Precision (issue 11): every logged collision is one SUMO reports too. The ADS's unyielding
// left turn in ads_unprotected_turn grazes the oncoming car's logged box at one step (22.9 s)
// while SUMO's footprints, along the chord and with their corners cut, do not touch: it is
// no logged collision (footprint_contact.h; README, "Footprints").
TEST_P(FamilyScenario, EveryLoggedCollisionIsSumos) {
  const Family& f = GetParam();
  const FamilyRun& run = run_of(f.name);
  ASSERT_EQ(run.result.code, 0) << run.result.err;
  const auto sumo = collision_pairs(slurp(run.dir / "run" / "sumo-collisions.xml"));
  EXPECT_EQ(unreported_logged_collisions(run.conflicts, sumo), std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(Scenarios, FamilyScenario, ::testing::ValuesIn(kFamilies),
                         [](const auto& info) { return info.param.name; });

std::vector<Family> colliding_families() {
  std::vector<Family> out;
  for (const Family& f : kFamilies) {
    if (f.sumo_collision) out.push_back(f);
  }
  return out;
}

class CollidingScenario : public ::testing::TestWithParam<Family> {};

TEST_P(CollidingScenario, EverySumoCollisionIsALoggedCollisionOfAConflict) {
  const Family& f = GetParam();
  const FamilyRun& run = run_of(f.name);
  ASSERT_EQ(run.result.code, 0) << run.result.err;
  const auto pairs = collision_pairs(slurp(run.dir / "run" / "sumo-collisions.xml"));
  EXPECT_TRUE(pairs.contains(sorted_pair(f.initiator, f.responder)));
  const auto summary = nlohmann::json::parse(slurp(run.dir / "run" / "summary.json"));
  EXPECT_EQ(summary["sumo_collisions"].get<std::size_t>(), pairs.size());
  for (const auto& [a, b] : pairs) {
    bool logged = false;
    for (std::size_t r : rows_between(run.conflicts, a, b)) {
      logged = logged || run.conflicts.cell(r, "logged_severity") != "none";
    }
    EXPECT_TRUE(logged) << "SUMO's collision of " << a << " and " << b
                        << " is no conflict with a logged collision";
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, CollidingScenario, ::testing::ValuesIn(colliding_families()),
                         [](const auto& info) { return info.param.name; });

// ---- whole runs ---------------------------------------------------------------------------

TEST(ScenarioRun, ThreadCountDoesNotChangeTheOutputs) {
  // The first two minutes of the dense grid: dozens of conflicts scored while SUMO steps.
  const fs::path dir = root_dir() / "threads";
  const std::string dense = (kScenarios / "dense.yaml").string();
  const Result one = fraccol("run " + dense + " --end 120 --threads 1 --out " +
                                 (dir / "t1").string(), dir / "t1");
  const Result two = fraccol("run " + dense + " --end 120 --threads 2 --out " +
                                 (dir / "t2").string(), dir / "t2");
  ASSERT_EQ(one.code, 0) << one.err;
  ASSERT_EQ(two.code, 0) << two.err;
  const std::string csv = slurp(dir / "t1" / "conflicts.csv");
  EXPECT_GT(read_table(dir / "t1" / "conflicts.csv").rows.size(), 30u);
  // Same corpus content too (the files differ only in SQLite's page layout, if at all).
  EXPECT_EQ(slurp(dir / "t1" / "corpus.sqlite"), slurp(dir / "t2" / "corpus.sqlite"));
  EXPECT_EQ(csv, slurp(dir / "t2" / "conflicts.csv"));
  EXPECT_EQ(slurp(dir / "t1" / "summary.json"), slurp(dir / "t2" / "summary.json"));
}

TEST(ScenarioRun, RunsAUsersSumocfgUnchangedWithTheAdsOnTop) {
  // Debian's A10KW OpenStreetMap scenario, read-only under SUMO_HOME: the run works, the
  // ADS is inserted and drives, and nothing is written next to the configuration. Its
  // additional file input_additional.add.xml declares edge data (netstate.xml) and TLS
  // states (tlsstate.xml), which SUMO would write beside it: they land in DIR/sumo/.
  const fs::path cfg_dir = "/usr/share/sumo/tools/game";
  // Copies an earlier (unredirected) run may have left would hide a write: remove them
  // where we may, so that the listing below tells on any machine.
  for (const char* stale : {"netstate.xml", "tlsstate.xml"}) {
    std::error_code ignored;
    fs::remove(cfg_dir / stale, ignored);
  }
  const auto listing = [&] {
    std::vector<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(cfg_dir)) names.push_back(e.path());
    std::sort(names.begin(), names.end());
    return names;
  };
  const std::vector<std::string> before = listing();
  const fs::path dir = root_dir() / "sumocfg";
  // `--out` relative to the working directory, as a user types it: the rewritten additional
  // file's outputs must not resolve against the copy's own folder (DIR/sumo/additional/).
  fs::create_directories(dir);
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  const Result r = fraccol("run " + (kScenarios / "sumocfg_a10kw.yaml").string() +
                               " --end 60 --out run", dir);
  fs::current_path(cwd);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto summary = nlohmann::json::parse(slurp(dir / "run" / "summary.json"));
  EXPECT_TRUE(summary["complete"].get<bool>());
  EXPECT_TRUE(summary["ads"]["inserted"].get<bool>());
  EXPECT_GT(summary["ads_distance_km"].get<double>(), 0.1);
  EXPECT_GT(summary["conflicts"].get<int>(), 0);
  EXPECT_EQ(listing(), before);
  for (const char* output : {"netstate.xml", "tlsstate.xml"}) {
    EXPECT_FALSE(fs::exists(cfg_dir / output)) << output;
    EXPECT_GT(fs::file_size(dir / "run" / "sumo" / output), 0u) << output;
  }
}

// Precision on a configuration of other origin (issue 11): on Debian's A10KW motorway
// junction every logged collision is one SUMO reports. The one that was not, truck8 entering
// the sharp left merge :2620251424_0_1 beside rampEast.7 at 93.5 s (its boxes meet only
// between SUMO's 0.5 s steps, interpolated), is none: at SUMO's steps its footprints never
// touch (README, "Footprints").
TEST(ScenarioRun, OnAUsersSumocfgEveryLoggedCollisionIsSumos) {
  const fs::path dir = root_dir() / "sumocfg_precision";
  const Result r = fraccol("run " + (kScenarios / "sumocfg_a10kw.yaml").string() + " --end 120 --out " +
                               (dir / "run").string(),
                           dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto sumo = collision_pairs(slurp(dir / "run" / "sumo-collisions.xml"));
  const Table t = read_table(dir / "run" / "conflicts.csv");
  EXPECT_EQ(unreported_logged_collisions(t, sumo), std::vector<std::string>{});
  const std::vector<std::size_t> truck8 = rows_between(t, "truck8", "rampEast.7");
  ASSERT_FALSE(truck8.empty()) << "the conflict of truck8 and rampEast.7 is gone";
  for (std::size_t row : truck8) EXPECT_EQ(t.cell(row, "logged_severity"), "none");
}

TEST(ScenarioRun, OutputsASumocfgDeclaresLandInTheRunDirectory) {
  // A user's configuration of the highway network in a folder of its own, declaring a
  // tripinfo output and an additional file with edge data: both land under DIR/sumo/.
  const fs::path dir = root_dir() / "sumocfg_outputs", user = dir / "user";
  fs::create_directories(user);
  const fs::path highway = kScenarios.parent_path() / "networks" / "highway";
  std::ofstream(user / "edges.add.xml") << "<additional><edgeData id=\"e\" period=\"5\" "
                                           "file=\"edges.xml\"/></additional>\n";
  std::ofstream(user / "hw.sumocfg")
      << "<configuration><input>"
      << "<net-file value=\"" << (highway / "highway.net.xml").string() << "\"/>"
      << "<route-files value=\"" << (kScenarios / "demand" / "highway_light.rou.xml").string()
      << "\"/><additional-files value=\"edges.add.xml\"/></input>"
      << "<output><tripinfo-output value=\"trips/tripinfos.xml\"/></output></configuration>\n";
  std::ofstream(user / "scenario.yaml")
      << "name: user_cfg\nsumocfg: hw.sumocfg\nend: 20\nseed: 1\n"
      << "ads: {id: ads, route: [hw_in, hw_merge, hw_out], depart: 0.0, policy: idm}\n";
  const Result r = fraccol("run " + (user / "scenario.yaml").string() + " --out " +
                               (dir / "run").string(),
                           dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(fs::file_size(dir / "run" / "sumo" / "trips" / "tripinfos.xml"), 0u);
  EXPECT_GT(fs::file_size(dir / "run" / "sumo" / "edges.xml"), 0u);
  std::vector<std::string> left;
  for (const auto& e : fs::recursive_directory_iterator(user)) left.push_back(e.path().filename());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"edges.add.xml", "hw.sumocfg", "scenario.yaml"}));
}

TEST(ScenarioRun, DefaultFindsAgentAndAdsInitiatedConflicts) {
  // The embedded default (scenarios/default.yaml) is mixed at every seed it was tuned for:
  // the ADS initiates a conflict (its unyielding left turn) and responds to one (a cut-in).
  for (const int seed : {1, 2, 3}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const fs::path dir = root_dir() / ("default_seed" + std::to_string(seed));
    const Result r = fraccol("run --seed " + std::to_string(seed) + " --out " +
                                 (dir / "run").string(),
                             dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const Table t = read_table(dir / "run" / "conflicts.csv");
    std::size_t ads_initiated = 0, agent_initiated = 0;
    for (std::size_t row = 0; row < t.rows.size(); ++row) {
      const std::string& role = t.cell(row, "ads_role");
      if (role == "initiator") {
        ++ads_initiated;
        EXPECT_EQ(t.cell(row, "initiator"), "ads") << t.cell(row, "scene_id");
      } else if (role == "responder") {
        ++agent_initiated;
        EXPECT_EQ(t.cell(row, "responder"), "ads") << t.cell(row, "scene_id");
      }
    }
    EXPECT_GE(ads_initiated, 1u);
    EXPECT_GE(agent_initiated, 1u);
    // The summary counts the same conflicts per role, for the seed asked for.
    const auto summary = nlohmann::json::parse(slurp(dir / "run" / "summary.json"));
    EXPECT_TRUE(summary["complete"].get<bool>());
    EXPECT_EQ(summary["seed"].get<int>(), seed);
    EXPECT_EQ(summary["ads_initiated"]["count"].get<std::size_t>(), ads_initiated);
    EXPECT_EQ(summary["agent_initiated"]["count"].get<std::size_t>(), agent_initiated);
    EXPECT_EQ(summary["p_unresolved"].get<double>(), 0.0);  // issue 10
  }
}

TEST(ScenarioRun, ReleaseNamesTheRunAndKeepFlagsDropConflictsBeforeEveryOutput) {
  // Seed 2 of the default has one ADS-initiated conflict (its left turn into the oncoming
  // car) and one agent-initiated cut-in.
  const fs::path dir = root_dir() / "default_keep";
  const Result r = fraccol(
      "run --seed 2 --release r7 --keep-role responder --keep-type cut_in --out " +
          (dir / "run").string(),
      dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto summary = nlohmann::json::parse(slurp(dir / "run" / "summary.json"));
  EXPECT_EQ(summary["run_id"], "default-r7-s2");
  EXPECT_EQ(summary["release"], "r7");
  EXPECT_EQ(summary["conflicts"], 1);
  EXPECT_EQ(summary["filtered_out"], 1);
  EXPECT_EQ(summary["ads_initiated"]["count"], 0);
  EXPECT_EQ(summary["agent_initiated"]["count"], 1);
  const Table t = read_table(dir / "run" / "conflicts.csv");
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.cell(0, "conflict_type"), "cut_in");
  EXPECT_EQ(t.cell(0, "ads_role"), "responder");
  // timing.json counts the pool's work on every scored conflict, the dropped one too.
  const auto timing = nlohmann::json::parse(slurp(dir / "run" / "timing.json"));
  EXPECT_EQ(timing["scored_conflicts"], 2);
  EXPECT_GT(timing["pool_cpu_s"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(timing["pool_cpu_ms_per_conflict"].get<double>(),
                   1e3 * timing["pool_cpu_s"].get<double>() / 2);
}

TEST(ScenarioRun, UnknownKeepRoleExitsTwoNamingTheFlag) {
  const fs::path dir = root_dir() / "default_bad_keep";
  const Result r = fraccol("run --keep-role driver --out " + (dir / "run").string(), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--keep-role"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("unknown value 'driver'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "run" / "summary.json"));
}

fs::path write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

const std::string kTjunction = (fs::path(FRACCOL_SOURCE_DIR) / "networks" / "tjunction" /
                                "tjunction.net.xml").string();

TEST(ScenarioRun, UnknownKeyExitsTwoNamingFileAndLine) {
  const fs::path dir = root_dir() / "unknown_key";
  const fs::path yaml = write(dir / "bad.yaml", "network: " + kTjunction +
                                                    "\nend: 5\n"
                                                    "ads: {route: [w_in, e_out]}\n"
                                                    "seeed: 3\n");
  const Result r = fraccol("run " + yaml.string() + " --out " + (dir / "run").string(), dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.yaml:4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("seeed"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "run" / "summary.json"));
}

TEST(ScenarioRun, RouteFileSumoRefusesExitsThreeWithSumosMessage) {
  const fs::path dir = root_dir() / "bad_route";
  write(dir / "ghost.rou.xml",
        "<routes>\n    <vehicle id=\"ghost\" depart=\"1\"><route edges=\"no_such_edge\"/>"
        "</vehicle>\n</routes>\n");
  const fs::path yaml = write(dir / "ghost.yaml", "network: " + kTjunction +
                                                      "\nroutes: [ghost.rou.xml]\nend: 5\n"
                                                      "ads: {route: [w_in, e_out]}\n");
  const Result r = fraccol("run " + yaml.string() + " --out " + (dir / "run").string(), dir);
  EXPECT_EQ(r.code, 3);
  // fraccol's own message carries SUMO's.
  const std::size_t ours = r.err.find("fraccol: runtime failure");
  ASSERT_NE(ours, std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no_such_edge", ours), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "run" / "summary.json"));
}

TEST(ScenarioRun, NetworkSumoCannotLoadExitsThreeWithSumosMessage) {
  // Has an <edge>, so it passes the loader's edge check; SUMO refuses it.
  const fs::path dir = root_dir() / "bad_net";
  write(dir / "broken.net.xml", "<net>\n    <edge id=\"w_in\" from=\"nowhere\" to=\"C\"/>\n</net>\n");
  const fs::path yaml =
      write(dir / "broken.yaml", "network: broken.net.xml\nend: 5\nads: {route: [w_in]}\n");
  const Result r = fraccol("run " + yaml.string() + " --out " + (dir / "run").string(), dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("fraccol: runtime failure"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Unknown from-node 'nowhere'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "run" / "summary.json"));
  // Exit 3 leaves nothing partial: no collision output SUMO had begun.
  EXPECT_FALSE(fs::exists(dir / "run" / "sumo-collisions.xml.part"));
  EXPECT_FALSE(fs::exists(dir / "run" / "corpus.sqlite.tmp"));
}

// Starts the dense scenario, sends `signal` a second into stepping, and checks the outputs
// are complete, marked incomplete, with no temporary file left beside them.
// With `second_run`, a second run into the same directory is tried while the first steps.
void expect_graceful_stop(int signal, const std::string& name, bool second_run = false) {
  const fs::path dir = root_dir() / name;
  const fs::path out = dir / "run";
  fs::create_directories(dir);
  const std::string cmd = "exec " + std::string(FRACCOL_BINARY) + " run " +
                          (kScenarios / "dense.yaml").string() + " --out " + out.string() +
                          " >" + (dir / "stdout.txt").string() + " 2>" +
                          (dir / "stderr.txt").string();
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // SUMO opens its collision output once it has loaded the network: from then on the run
  // steps; interrupt it a second later, well before its 300 s end.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(out / "sumo-collisions.xml.part") &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::seconds(1));
  if (second_run) {
    // A run directory belongs to one run: the second is refused and touches nothing.
    const Result r = fraccol("run " + (kScenarios / "lead_brake.yaml").string() + " --out " +
                                 out.string(),
                             dir / "second");
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_NE(r.err.find("another fraccol run is writing to " + out.string()), std::string::npos)
        << r.err;
    EXPECT_TRUE(fs::exists(out / "sumo-collisions.xml.part"));
  }
  ASSERT_EQ(::kill(pid, signal), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130) << slurp(dir / "stderr.txt");

  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_FALSE(summary["complete"].get<bool>());
  EXPECT_LT(summary["sim_seconds"].get<double>(), 300.0);
  const Table conflicts = read_table(out / "conflicts.csv");
  EXPECT_EQ(conflicts.header.size(), 21u);  // 20, then p_unresolved (issue 10)
  EXPECT_EQ(conflicts.header.front(), "scene_id");
  for (const auto& row : conflicts.rows) EXPECT_EQ(row.size(), conflicts.header.size());
  EXPECT_EQ(summary["conflicts"].get<std::size_t>(), conflicts.rows.size());
  const std::string collisions = slurp(out / "sumo-collisions.xml");
  EXPECT_NE(collisions.find("</collisions>"), std::string::npos);
  EXPECT_EQ(summary["sumo_collisions"].get<std::size_t>(), collision_pairs(collisions).size());
  // The corpus opens and holds the same conflicts.
  const Result e = fraccol("export " + out.string() + " --scenes " +
                               (dir / "scenes.csv").string() + " --meta " +
                               (dir / "meta.csv").string(),
                           dir / "export");
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_EQ(read_table(dir / "meta.csv").rows.size(), conflicts.rows.size());
  for (const auto& entry : fs::directory_iterator(out)) {
    const std::string file = entry.path().filename().string();
    EXPECT_EQ(file.find(".tmp"), std::string::npos) << "left behind: " << file;
    EXPECT_EQ(file.find(".part"), std::string::npos) << "left behind: " << file;
  }
}

TEST(ScenarioRun, SigintStopsTheRunWithCompleteOutputsMarkedIncomplete) {
  expect_graceful_stop(SIGINT, "sigint");
}

// Sweeps stop their children and Slurm preempts jobs with SIGTERM: the same graceful stop.
TEST(ScenarioRun, SigtermStopsTheRunLikeSigint) { expect_graceful_stop(SIGTERM, "sigterm"); }

TEST(ScenarioRun, ASecondRunIntoABusyDirectoryIsRefused) {
  expect_graceful_stop(SIGINT, "busy", true);
}

TEST(ScenarioRun, AFullDiskIsARuntimeFailureThatLeavesNothingPartial) {
  // A 96 KiB tmpfs: SUMO starts, the corpus's commit finds the disk full. Root only (mount).
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a small tmpfs";
  const fs::path disk = root_dir() / "full_disk";
  fs::create_directories(disk);
  if (std::system(("mount -t tmpfs -o size=96k tmpfs " + disk.string() + " 2>/dev/null").c_str()) != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs here";
  }
  const Result r = fraccol("run " + (kScenarios / "lead_brake.yaml").string() + " --out " +
                               (disk / "run").string(),
                           root_dir() / "full_disk_streams");
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(disk / "run")) left.push_back(e.path().filename());
  std::system(("umount " + disk.string()).c_str());
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("full"), std::string::npos) << r.err;
  for (const std::string& file : left) {
    EXPECT_EQ(file.find(".tmp"), std::string::npos) << "left behind: " << file;
    EXPECT_EQ(file.find(".part"), std::string::npos) << "left behind: " << file;
    EXPECT_NE(file, "summary.json") << "a summary of a run whose corpus was not written";
  }
}

TEST(ScenarioRun, RerunningClearsWhatAnEarlierRunLeft) {
  // Temporary files of a killed run and a report of the old outputs are gone before the new
  // run writes; nothing stale stands beside fresh outputs.
  const fs::path dir = root_dir() / "rerun", out = dir / "run";
  fs::create_directories(out / "report");
  for (const char* stale : {"conflicts.csv.tmp-99999", "corpus.sqlite.tmp",
                            "corpus.sqlite.tmp-journal", "sumo-collisions.xml.part",
                            "report.html", "report/fc.png"}) {
    write(out / stale, "stale");
  }
  const Result r = fraccol("run " + (kScenarios / "lead_brake.yaml").string() + " --end 3 --out " +
                               out.string(),
                           dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(out)) left.push_back(e.path().filename());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{".fraccol.lock", "conflicts.csv", "corpus.sqlite",
                                            "summary.json", "sumo-collisions.xml",
                                            "sumo-errors.log", "timing.json"}));
}

}  // namespace
