#include "fraccol/corpus/corpus.h"

#include <gtest/gtest.h>

#include "test_dir.h"

#include "same_bits.h"
#include <sqlite3.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;
using risk::Level;

// A corpus file in a directory private to the running test, removed first.
fs::path corpus_file() {
  const fs::path dir = test::fresh_test_dir("fraccol_corpus");
  return dir / "corpus.sqlite";
}

// Values whose decimal forms are long, so that only a binary round trip preserves them.
double awkward(int k) { return std::sqrt(2.0) * k + 1.0 / 3.0; }

risk::Trajectory trajectory(const std::string& id, risk::AgentType type, int salt,
                            std::optional<double> mass) {
  risk::Trajectory t;
  t.id = id;
  t.type = type;
  t.length = 4.0 + 1.0 / 7.0;
  t.width = 1.7 + 1e-13 * salt;
  t.mass = mass;
  for (int k = 0; k < 5; ++k) {
    t.samples.push_back({0.1 * k + 1.0 / 3.0, awkward(k + salt), -awkward(2 * k + salt),
                         std::atan2(1.0, 3.0 + k), 13.9 + std::exp(-k - salt)});
  }
  return t;
}

ConflictRecord record(const std::string& id, AdsRole role, std::array<double, 4> pmf) {
  ConflictRecord r;
  r.scene_id = id;
  r.conflict.scene_id = id;
  r.conflict.initiator = trajectory(id + "_veh", risk::AgentType::kTruck, 1, 12000.0 / 7.0);
  r.conflict.responder = trajectory("ads", risk::AgentType::kPassenger, 2, std::nullopt);
  r.conflict.por = 0.1 + 0.2;
  r.conflict.type = risk::ConflictType::kCutIn;
  r.score.pmf.p = pmf;
  r.score.nrm.level = Level::kL0;
  r.score.logged.level = Level::kL1;
  r.score.expected_injury_risk = 1.0 / 11.0;
  r.t_start = 10.0 / 3.0;
  r.t_end = 11.0 / 3.0;
  r.min_ttc = std::numeric_limits<double>::infinity();
  r.ads_role = role;
  if (role != AdsRole::kNeither) r.ads_severity = Level::kL1;
  r.initiator_context.lane = "E0_1";
  r.responder_context.lane = ":J1_2_0";
  return r;
}

RunInfo run_info(const std::string& id) {
  RunInfo run;
  run.run_id = id;
  run.scenario = "cut_in";
  run.release = "idm_v2";
  run.scenario_file = "scenarios/cut_in.yaml";
  run.seed = (std::uint64_t{1} << 63) + 5;  // beyond int64: stored by its bits
  run.step_length = 0.1;
  run.sim_seconds = 120.0 + 1.0 / 3.0;
  run.ads_distance_km = std::sqrt(3.0);
  run.complete = true;
  run.teleports = 3;
  run.sumo_collisions = 1;
  run.ads_insertion_delay = 0.7;
  run.ads_inserted = true;
  run.ads_teleported = true;
  run.ads_removed = "teleport";
  run.sumo_version = "1.18.0";
  return run;
}

using test::expect_same_bits;

using test::expect_same_trajectory;

void expect_same_record(const ConflictRecord& a, const ConflictRecord& b) {
  EXPECT_EQ(a.scene_id, b.scene_id);
  EXPECT_EQ(b.conflict.scene_id, b.scene_id);
  expect_same_trajectory(a.conflict.initiator, b.conflict.initiator);
  expect_same_trajectory(a.conflict.responder, b.conflict.responder);
  expect_same_bits(a.conflict.por, b.conflict.por, "por");
  EXPECT_EQ(a.conflict.type, b.conflict.type);
  for (Level level : risk::kAllLevels)
    expect_same_bits(a.score.pmf[level], b.score.pmf[level], "p");
  EXPECT_EQ(a.score.nrm.level, b.score.nrm.level);
  EXPECT_EQ(a.score.logged.level, b.score.logged.level);
  expect_same_bits(a.score.expected_injury_risk, b.score.expected_injury_risk, "injury_risk");
  expect_same_bits(a.t_start, b.t_start, "t_start");
  expect_same_bits(a.t_end, b.t_end, "t_end");
  expect_same_bits(a.min_ttc, b.min_ttc, "min_ttc");
  EXPECT_EQ(a.ads_role, b.ads_role);
  EXPECT_EQ(a.ads_severity, b.ads_severity);
  EXPECT_EQ(a.initiator_context.lane, b.initiator_context.lane);
  EXPECT_EQ(a.responder_context.lane, b.responder_context.lane);
}

// A raw connection for checks the Corpus API does not offer.
class Raw {
 public:
  explicit Raw(const fs::path& file) { EXPECT_EQ(sqlite3_open(file.c_str(), &db_), SQLITE_OK); }
  ~Raw() { sqlite3_close(db_); }
  // The first column of the first row as text ("" when there is none).
  std::string scalar(const std::string& sql) {
    sqlite3_stmt* s = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr), SQLITE_OK) << sql;
    std::string out;
    if (sqlite3_step(s) == SQLITE_ROW && sqlite3_column_text(s, 0)) {
      out = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
    }
    sqlite3_finalize(s);
    return out;
  }
  void exec(const std::string& sql) {
    EXPECT_EQ(sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sql;
  }

 private:
  sqlite3* db_ = nullptr;
};

// Row counts of every table for one run, e.g. "1 2 8 20" (runs conflicts outcomes samples).
std::string row_counts(const fs::path& file, const std::string& run_id) {
  Raw raw(file);
  std::string out;
  for (const char* table : {"runs", "conflicts", "outcomes", "trajectories"}) {
    if (!out.empty()) out += ' ';
    out += raw.scalar(std::string("SELECT count(*) FROM ") + table + " WHERE run_id = '" + run_id +
                      "'");
  }
  return out;
}

std::string runtime_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a std::runtime_error";
  return "";
}

TEST(Corpus, RoundTripsRecordsBitExactAcrossReopening) {
  const fs::path file = corpus_file();
  const std::vector<ConflictRecord> written = {
      record("c2", AdsRole::kResponder, {0.1, 0.2, 0.3, 0.4}),
      record("c1", AdsRole::kNeither, {1.0 / 3.0, 0.0, 1.0 / 6.0, 0.5}),
  };
  Corpus(file).add_run(run_info("cut_in-s5"), written);

  const Corpus corpus(file, Corpus::Mode::kReadOnly);
  const std::vector<ConflictRecord> read = corpus.conflicts();
  ASSERT_EQ(read.size(), 2u);
  expect_same_record(written[1], read[0]);  // ordered by scene id
  expect_same_record(written[0], read[1]);
  EXPECT_FALSE(read[0].ads_severity);
}

TEST(Corpus, StoresNanAsNullAndReadsItBackAsNan) {
  const fs::path file = corpus_file();
  ConflictRecord r = record("c1", AdsRole::kInitiator, {0, 0, 0, 1});
  r.min_ttc = std::numeric_limits<double>::quiet_NaN();
  Corpus corpus(file);
  corpus.add_run(run_info("r"), {r});
  EXPECT_TRUE(std::isnan(corpus.conflicts().at(0).min_ttc));
  EXPECT_EQ(Raw(file).scalar("SELECT typeof(min_ttc) FROM conflicts"), "null");
}

TEST(Corpus, RoundTripsRunsOrderedById) {
  const fs::path file = corpus_file();
  Corpus corpus(file);
  RunInfo b = run_info("b-s2");
  b.complete = false;
  b.ads_removed = "";
  corpus.add_run(b, {});
  corpus.add_run(run_info("a-s1"), {});
  const std::vector<RunInfo> runs = corpus.runs();
  ASSERT_EQ(runs.size(), 2u);
  const RunInfo expected = run_info("a-s1");
  const RunInfo& a = runs[0];
  EXPECT_EQ(a.run_id, "a-s1");
  EXPECT_EQ(a.scenario, expected.scenario);
  EXPECT_EQ(a.release, "idm_v2");
  EXPECT_EQ(a.scenario_file, expected.scenario_file);
  EXPECT_EQ(a.seed, expected.seed);
  expect_same_bits(a.step_length, expected.step_length, "step_length");
  expect_same_bits(a.sim_seconds, expected.sim_seconds, "sim_seconds");
  expect_same_bits(a.ads_distance_km, expected.ads_distance_km, "ads_distance_km");
  EXPECT_TRUE(a.complete);
  EXPECT_EQ(a.teleports, 3);
  EXPECT_EQ(a.sumo_collisions, 1);
  expect_same_bits(a.ads_insertion_delay, expected.ads_insertion_delay, "insertion_delay");
  EXPECT_TRUE(a.ads_inserted);
  EXPECT_TRUE(a.ads_teleported);
  EXPECT_EQ(a.ads_removed, "teleport");
  EXPECT_EQ(a.sumo_version, "1.18.0");
  EXPECT_EQ(runs[1].run_id, "b-s2");
  EXPECT_FALSE(runs[1].complete);
}

TEST(Corpus, SelectsTheConflictsOfOneRun) {
  const fs::path file = corpus_file();
  Corpus corpus(file);
  corpus.add_run(run_info("r2"), {record("c1", AdsRole::kNeither, {0, 0, 0, 1})});
  corpus.add_run(run_info("r1"), {record("c1", AdsRole::kInitiator, {0, 0, 1, 0}),
                                  record("c3", AdsRole::kInitiator, {0, 1, 0, 0})});
  EXPECT_EQ(corpus.conflicts("r1").size(), 2u);
  EXPECT_EQ(corpus.conflicts("r2").size(), 1u);
  EXPECT_EQ(corpus.conflicts("r3").size(), 0u);
  const std::vector<ConflictRecord> all = corpus.conflicts();
  ASSERT_EQ(all.size(), 3u);
  // (run, scene) order: r1/c1, r1/c3, r2/c1.
  EXPECT_EQ(all[0].score.pmf[Level::kL2], 1.0);
  EXPECT_EQ(all[1].score.pmf[Level::kL1], 1.0);
  EXPECT_EQ(all[2].score.pmf[Level::kNone], 1.0);
}

TEST(Corpus, ReadWithoutSamplesIsTheFullReadLessTheTrajectorySamples) {
  const fs::path file = corpus_file();
  Corpus corpus(file);
  corpus.add_run(run_info("r"), {record("c1", AdsRole::kResponder, {0.1, 0.2, 0.3, 0.4}),
                                 record("c2", AdsRole::kInitiator, {0, 0, 0, 1})});
  const std::vector<ConflictRecord> full = corpus.conflicts("r");
  const std::vector<ConflictRecord> lean = corpus.conflicts("r", Corpus::Detail::kWithoutSamples);
  ASSERT_EQ(full.size(), 2u);
  ASSERT_EQ(lean.size(), 2u);
  for (std::size_t k = 0; k < full.size(); ++k) {
    const ConflictRecord &f = full[k], &l = lean[k];
    EXPECT_EQ(l.scene_id, f.scene_id);
    EXPECT_EQ(l.conflict.type, f.conflict.type);
    EXPECT_EQ(l.conflict.por, f.conflict.por);
    EXPECT_EQ(l.score.pmf.p, f.score.pmf.p);
    EXPECT_EQ(l.ads_role, f.ads_role);
    EXPECT_EQ(l.ads_severity, f.ads_severity);
    EXPECT_EQ(l.responder_context.lane, f.responder_context.lane);
    EXPECT_EQ(l.conflict.initiator.id, f.conflict.initiator.id);
    EXPECT_EQ(l.conflict.responder.id, f.conflict.responder.id);
    EXPECT_EQ(l.conflict.initiator.type, f.conflict.initiator.type);
    EXPECT_EQ(l.conflict.responder.type, f.conflict.responder.type);
    EXPECT_FALSE(f.conflict.initiator.samples.empty());
    EXPECT_TRUE(l.conflict.initiator.samples.empty());
    EXPECT_TRUE(l.conflict.responder.samples.empty());
  }
  EXPECT_NE(full[0].conflict.initiator.type, full[0].conflict.responder.type);  // a truck, a car
}

TEST(Corpus, WritesFourOutcomesPerConflictAndOneRowPerSample) {
  const fs::path file = corpus_file();
  Corpus(file).add_run(run_info("r"), {record("c1", AdsRole::kResponder, {0.1, 0.2, 0.3, 0.4}),
                                       record("c2", AdsRole::kResponder, {0, 0, 0, 1})});
  EXPECT_EQ(row_counts(file, "r"), "1 2 8 20");  // 2 conflicts × (5 + 5) samples
  Raw raw(file);
  EXPECT_EQ(raw.scalar("SELECT probability FROM outcomes WHERE scene_id = 'c1' AND level = 'L1'"),
            "0.2");
  EXPECT_EQ(raw.scalar("SELECT fc FROM conflicts WHERE scene_id = 'c2'"), "0.0");
  EXPECT_EQ(raw.scalar("SELECT conflict_group || ' ' || initiator_type || ' ' || responder_type"
                       " FROM conflicts WHERE scene_id = 'c1'"),
            "cut_in truck passenger");
  EXPECT_EQ(raw.scalar("SELECT count(*) FROM trajectories WHERE mass IS NULL"), "10");
}

TEST(Corpus, PassesIntegrityAndForeignKeyChecks) {
  const fs::path file = corpus_file();
  Corpus(file).add_run(run_info("r"), {record("c1", AdsRole::kResponder, {0.1, 0.2, 0.3, 0.4})});
  Raw raw(file);
  EXPECT_EQ(raw.scalar("PRAGMA integrity_check"), "ok");
  EXPECT_EQ(raw.scalar("PRAGMA foreign_key_check"), "");  // no violating row
  EXPECT_EQ(raw.scalar("PRAGMA user_version"), "4");
  EXPECT_EQ(raw.scalar("PRAGMA journal_mode"), "delete");
}

TEST(Corpus, RejectsADuplicateRunAndLeavesTheCorpusUnchanged) {
  const fs::path file = corpus_file();
  Corpus corpus(file);
  corpus.add_run(run_info("r"), {record("c1", AdsRole::kResponder, {0.1, 0.2, 0.3, 0.4})});
  const std::string message = runtime_error_of([&] {
    corpus.add_run(run_info("r"), {record("c7", AdsRole::kNeither, {0, 0, 0, 1}),
                                   record("c8", AdsRole::kNeither, {0, 0, 0, 1})});
  });
  EXPECT_NE(message.find("run 'r' already in corpus"), std::string::npos) << message;
  EXPECT_EQ(row_counts(file, "r"), "1 1 4 10");
  ASSERT_EQ(corpus.conflicts().size(), 1u);
  EXPECT_EQ(corpus.conflicts()[0].scene_id, "c1");
}

TEST(Corpus, AFailureMidTransactionLeavesNothingOfTheRun) {
  const fs::path file = corpus_file();
  Corpus corpus(file);
  corpus.add_run(run_info("other"), {record("c1", AdsRole::kNeither, {0, 0, 0, 1})});
  // The second conflict repeats a scene id: its insert fails after the run, one conflict,
  // its outcomes and samples were written.
  const std::vector<ConflictRecord> bad = {record("c1", AdsRole::kResponder, {0.5, 0, 0, 0.5}),
                                           record("c1", AdsRole::kResponder, {0, 0, 0, 1})};
  const std::string message = runtime_error_of([&] { corpus.add_run(run_info("r"), bad); });
  EXPECT_NE(message.find("scene 'c1'"), std::string::npos) << message;
  EXPECT_NE(message.find("UNIQUE"), std::string::npos) << message;
  EXPECT_EQ(row_counts(file, "r"), "0 0 0 0");
  EXPECT_EQ(row_counts(file, "other"), "1 1 4 10");
  // The connection is usable again and the run can be added once fixed.
  corpus.add_run(run_info("r"), {bad[0]});
  EXPECT_EQ(row_counts(file, "r"), "1 1 4 10");
  EXPECT_EQ(Raw(file).scalar("PRAGMA integrity_check"), "ok");
}

TEST(Corpus, ReadOnlyOpenOfAMissingFileFailsWithoutCreatingIt) {
  const fs::path file = corpus_file();
  const std::string message =
      runtime_error_of([&] { Corpus corpus(file, Corpus::Mode::kReadOnly); });
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(file));
}

TEST(Corpus, RejectsFilesThatAreNotACorpus) {
  const fs::path file = corpus_file();
  std::ofstream(file) << "scene_id,agent_id\n";
  EXPECT_NE(runtime_error_of([&] { Corpus corpus(file); }).find("not a database"),
            std::string::npos);

  fs::remove(file);
  Raw(file).exec("CREATE TABLE other (x)");
  EXPECT_NE(runtime_error_of([&] { Corpus corpus(file); }).find("not a fraccol corpus"),
            std::string::npos);

  fs::remove(file);
  { Corpus corpus(file); }
  Raw(file).exec("PRAGMA user_version = 1");  // a corpus of an older fraccol (no runs.release)
  EXPECT_NE(runtime_error_of([&] { Corpus corpus(file); }).find("schema version 1"),
            std::string::npos);
}

// Issue 10 added conflicts.p_unresolved (version 3): a version-2 corpus opened for writing
// gains the column (NULL in its old rows, read as 0) and keeps every row; read-only it is
// refused with its version.
TEST(Corpus, UpgradesAVersionTwoCorpusInPlace) {
  const fs::path file = corpus_file();
  Corpus(file).add_run(run_info("old"), {record("c1", AdsRole::kResponder, {0.1, 0.2, 0.3, 0.4})});
  {
    Raw raw(file);
    // as version 2 wrote it
    for (const char* column : {"initiator_link_dir", "initiator_link_state", "initiator_at_crossing",
                               "responder_link_dir", "responder_link_state", "responder_at_crossing",
                               "p_unresolved"}) {
      raw.exec(std::string("ALTER TABLE conflicts DROP COLUMN ") + column);
    }
    raw.exec("PRAGMA user_version = 2");
  }
  EXPECT_NE(runtime_error_of([&] { Corpus corpus(file, Corpus::Mode::kReadOnly); })
                .find("schema version 2"),
            std::string::npos);
  ConflictRecord fresh = record("c1", AdsRole::kResponder, {0.1, 0.2, 0.3, 0.4});
  fresh.score.p_unresolved = 0.25;
  Corpus(file).add_run(run_info("new"), {fresh});
  Raw raw(file);
  EXPECT_EQ(raw.scalar("PRAGMA user_version"), "4");
  EXPECT_EQ(raw.scalar("SELECT count(*) FROM conflicts WHERE p_unresolved IS NULL"), "1");
  EXPECT_EQ(raw.scalar("SELECT count(*) FROM conflicts WHERE initiator_link_state IS NULL"), "1");
  const std::vector<ConflictRecord> read = Corpus(file, Corpus::Mode::kReadOnly).conflicts();
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].score.p_unresolved, 0.25);  // run "new" sorts first
  EXPECT_EQ(read[1].score.p_unresolved, 0.0);
}

// Issue 18: each agent's link context is kept, so that `fraccol export` can write it.
TEST(Corpus, KeepsEachAgentsLinkContext) {
  const fs::path file = corpus_file();
  ConflictRecord r = record("c1", AdsRole::kResponder, {0.1, 0.2, 0.3, 0.4});
  r.initiator_context = {"-E0_0", "l", "r", false, "car"};
  r.responder_context = {":J_c0_0", "", "G", true, "ped"};
  Corpus(file).add_run(run_info("r"), {r});
  const std::vector<ConflictRecord> read = Corpus(file, Corpus::Mode::kReadOnly).conflicts();
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].initiator_context.link_dir, "l");
  EXPECT_EQ(read[0].initiator_context.link_state, "r");
  EXPECT_FALSE(read[0].initiator_context.at_crossing);
  EXPECT_EQ(read[0].responder_context.link_state, "G");
  EXPECT_TRUE(read[0].responder_context.at_crossing);
  EXPECT_EQ(read[0].responder_context.lane, ":J_c0_0");
}

}  // namespace
}  // namespace fraccol::sumo_bridge
