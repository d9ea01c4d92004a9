// `fraccol merge` on the two shards of test/data/sweeps/tiny.yaml and the unsharded sweep:
// sharded + merged equals unsharded byte for byte, merging is idempotent (a run given twice
// counts once), a run that differs between inputs is an error, failed runs carry through.
// merge_corpora itself is tested on the same corpora.
#include "fraccol/corpus/merge_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <memory>

#include "fraccol/risk/error.h"
#include "fraccol/corpus/corpus.h"
#include "sweep_support.h"
#include "test_dir.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::corpus_content;
using test::fraccol;
using test::kTinySweep;
using test::read_text;

struct Sweeps {
  fs::path whole, shard0, shard1;
};
const Sweeps* g_sweeps = nullptr;

class MergeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const fs::path base = fs::temp_directory_path() / "fraccol_merge_test_sweeps";
    auto s = std::make_unique<Sweeps>(Sweeps{base / "whole", base / "shard0", base / "shard1"});
    try {
      test::shared_dir(base, test::tiny_sweep_stamp(), [&](const fs::path& dir) {
        fs::create_directories(dir);
        const std::vector<std::pair<fs::path, std::vector<std::string>>> sweeps = {
            {s->whole, {}}, {s->shard0, {"--shard", "0/2"}}, {s->shard1, {"--shard", "1/2"}}};
        for (const auto& [out, shard] : sweeps) {
          std::vector<std::string> args = {"sweep", kTinySweep.string(), "--out", out.string(),
                                           "--jobs", "2"};
          args.insert(args.end(), shard.begin(), shard.end());
          const test::Fraccol run = fraccol(args, out.string() + ".log");
          if (run.code != 0) throw std::runtime_error("sweep " + out.string() + " failed:\n" + run.output);
        }
        return std::string();
      });
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
      return;
    }
    g_sweeps = s.release();
  }
  static void TearDownTestSuite() {
    delete g_sweeps;
    g_sweeps = nullptr;
  }
  void SetUp() override { ASSERT_NE(g_sweeps, nullptr) << "the sweeps failed"; }
  const Sweeps& sweeps() const { return *g_sweeps; }

  test::Fraccol merge(const std::vector<fs::path>& dirs, const fs::path& out) const {
    std::vector<std::string> args = {"merge"};
    for (const fs::path& d : dirs) args.push_back(d.string());
    args.push_back("--out");
    args.push_back(out.string());
    return fraccol(args, out.string() + ".log");
  }
};

// The summary without its name: the totals that must add up.
json totals(const fs::path& dir) {
  json s = json::parse(read_text(dir / "summary.json"));
  s.erase("name");
  return s;
}

std::vector<std::string> run_ids(const fs::path& dir) {
  std::vector<std::string> ids;
  for (const RunInfo& r : Corpus(dir / "corpus.sqlite", Corpus::Mode::kReadOnly).runs()) {
    ids.push_back(r.run_id);
  }
  return ids;
}

TEST_F(MergeTest, ShardsMergedEqualTheUnshardedSweepByteForByte) {
  const fs::path out = test::fresh_test_dir("fraccol_merge") / "merged";
  const test::Fraccol run = merge({sweeps().shard0, sweeps().shard1}, out);
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_EQ(run_ids(sweeps().shard0).size(), 2u);
  EXPECT_EQ(run_ids(sweeps().shard1).size(), 2u);
  EXPECT_EQ(read_text(out / "summary.json"), read_text(sweeps().whole / "summary.json"));
  EXPECT_EQ(read_text(out / "runs.csv"), read_text(sweeps().whole / "runs.csv"));
  EXPECT_EQ(corpus_content(out / "corpus.sqlite"), corpus_content(sweeps().whole / "corpus.sqlite"));
  EXPECT_EQ(test::query_value(out / "corpus.sqlite", "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(run.output.find("given twice"), std::string::npos) << run.output;

  // In the other order: the same bytes.
  const fs::path reversed = out.parent_path() / "reversed";
  ASSERT_EQ(merge({sweeps().shard1, sweeps().shard0}, reversed).code, 0);
  EXPECT_EQ(read_text(reversed / "summary.json"), read_text(out / "summary.json"));
  EXPECT_EQ(corpus_content(reversed / "corpus.sqlite"), corpus_content(out / "corpus.sqlite"));
}

TEST_F(MergeTest, MergingASweepWithItselfCountsEachRunOnce) {
  const fs::path out = test::fresh_test_dir("fraccol_merge") / "twice";
  const fs::path& a = sweeps().shard0;
  const test::Fraccol run = merge({a, a}, out);
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_EQ(totals(out), totals(a));
  EXPECT_EQ(read_text(out / "summary.json"), read_text(a / "summary.json"));
  EXPECT_EQ(corpus_content(out / "corpus.sqlite"), corpus_content(a / "corpus.sqlite"));
  for (const std::string& id : run_ids(a)) {
    EXPECT_NE(run.output.find("run " + id + " given twice (" + a.string() + " and " + a.string() +
                              "); counted once"),
              std::string::npos)
        << run.output;
  }
}

TEST_F(MergeTest, MergingWithAMergeThatHoldsItIsIdempotent) {
  const fs::path dir = test::fresh_test_dir("fraccol_merge");
  const fs::path& a = sweeps().shard0;
  ASSERT_EQ(merge({a, sweeps().shard1}, dir / "ab").code, 0);
  const test::Fraccol run = merge({a, dir / "ab"}, dir / "a_ab");
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_EQ(totals(dir / "a_ab"), totals(dir / "ab"));
  EXPECT_EQ(read_text(dir / "a_ab" / "summary.json"), read_text(dir / "ab" / "summary.json"));
  EXPECT_EQ(corpus_content(dir / "a_ab" / "corpus.sqlite"), corpus_content(dir / "ab" / "corpus.sqlite"));
  EXPECT_NE(run.output.find("counted once"), std::string::npos) << run.output;
}

TEST_F(MergeTest, RunDirectoriesMergeLikeTheirSweep) {
  const fs::path out = test::fresh_test_dir("fraccol_merge") / "runs";
  std::vector<fs::path> runs;
  for (const std::string& id : run_ids(sweeps().whole)) runs.push_back(sweeps().whole / "runs" / id);
  const test::Fraccol run = merge(runs, out);
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_EQ(totals(out), totals(sweeps().whole));
  EXPECT_EQ(json::parse(read_text(out / "summary.json"))["name"], "");
  EXPECT_EQ(corpus_content(out / "corpus.sqlite"), corpus_content(sweeps().whole / "corpus.sqlite"));
  // No sweep labelled them: network, demand and mix are empty.
  const std::string csv = read_text(out / "runs.csv");
  const std::string id = run_ids(sweeps().whole).front();
  EXPECT_NE(csv.find("\n" + id + ","), std::string::npos) << csv;
  EXPECT_NE(csv.find(",,,,ok,"), std::string::npos) << csv;
}

TEST(MergeRunsCsv, ALabelWithACommaOrAQuoteKeepsItsRowAndReadsBack) {
  // A run's release is any text `--release` is given; runs.csv quotes it (RFC 4180), so the
  // row keeps its 13 cells, and a merge of that merge reads the labels back as they were.
  const fs::path dir = test::fresh_test_dir("fraccol_merge_quoted");
  const std::string release = "rc,\"2\"";
  const test::Fraccol run =
      fraccol({"run", (fs::path(FRACCOL_SOURCE_DIR) / "scenarios/cut_in.yaml").string(),
               "--release", release, "--out", (dir / "run").string()},
              (dir / "run.log").string());
  ASSERT_EQ(run.code, 0) << run.output;
  const auto merge = [&](const fs::path& in, const fs::path& out) {
    return fraccol({"merge", in.string(), "--out", out.string()}, out.string() + ".log");
  };
  ASSERT_EQ(merge(dir / "run", dir / "once").code, 0);
  const std::string csv = read_text(dir / "once" / "runs.csv");
  EXPECT_NE(csv.find("\"cut_in-rc,\"\"2\"\"-s7\",cut_in,\"rc,\"\"2\"\"\",7,,,,ok,"),
            std::string::npos)
      << csv;
  const test::Fraccol again = merge(dir / "once", dir / "twice");
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(read_text(dir / "twice" / "runs.csv"), csv);
}

TEST_F(MergeTest, ARunWithDifferentRowsInTwoInputsIsAnError) {
  const fs::path dir = test::fresh_test_dir("fraccol_merge");
  const fs::path copy = dir / "altered";
  fs::copy(sweeps().shard0, copy, fs::copy_options::recursive);
  const std::string id = run_ids(copy).front();
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((copy / "corpus.sqlite").c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db,
                           ("UPDATE runs SET sim_seconds = sim_seconds + 1 WHERE run_id = '" + id + "'")
                               .c_str(),
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
  }
  const test::Fraccol run = merge({sweeps().shard0, copy}, dir / "merged");
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_NE(run.output.find((copy / "corpus.sqlite").string() + ": run '" + id + "' is also in " +
                            (sweeps().shard0 / "corpus.sqlite").string() +
                            " with different rows (table runs)"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(dir / "merged" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "merged" / "corpus.sqlite"));
}

TEST_F(MergeTest, ADirectoryWithoutCorpusIsAnError) {
  const fs::path dir = test::fresh_test_dir("fraccol_merge");
  fs::create_directories(dir / "empty");
  const test::Fraccol run = merge({sweeps().shard0, dir / "empty"}, dir / "merged");
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.output.find((dir / "empty").string() + ": no corpus.sqlite"), std::string::npos)
      << run.output;
  EXPECT_EQ(merge({sweeps().shard0}, sweeps().shard0).code, 2);  // --out is an input
}

TEST_F(MergeTest, FailedRunsCarryThroughUnlessCompleteElsewhere) {
  const fs::path dir = test::fresh_test_dir("fraccol_merge");
  // shard0 as if one more run had failed in it, and one run of shard1 had failed there too.
  const fs::path a = dir / "a";
  fs::copy(sweeps().shard0, a, fs::copy_options::recursive);
  json summary = json::parse(read_text(a / "summary.json"));
  const std::string rerun = run_ids(sweeps().shard1).front();
  summary["failed_runs"] = json::array({{{"run_id", "ghost-s9"}, {"message", "exit code 3: boom"}},
                                        {{"run_id", rerun}, {"message", "exit code 3: once"}}});
  test::write_text(a / "summary.json", summary.dump(2));
  const test::Fraccol run = merge({a, sweeps().shard1}, dir / "merged");
  ASSERT_EQ(run.code, 0) << run.output;
  EXPECT_NE(run.output.find("run " + rerun + " failed in " + a.string() + " but is complete in " +
                            sweeps().shard1.string() + "; counted as done"),
            std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("1 of 5 runs failed"), std::string::npos) << run.output;
  const json merged = json::parse(read_text(dir / "merged" / "summary.json"));
  EXPECT_EQ(merged["runs"], 5);
  EXPECT_EQ(merged["done"], 4);
  EXPECT_EQ(merged["failed"], 1);
  EXPECT_EQ(merged["failed_runs"], json::parse(R"([{"run_id": "ghost-s9", "message": "exit code 3: boom"}])"));
  EXPECT_EQ(merged["conflicts"], json::parse(read_text(sweeps().whole / "summary.json"))["conflicts"]);
  EXPECT_NE(read_text(dir / "merged" / "runs.csv").find("\nghost-s9,,,,,,,failed,,,,,\n"),
            std::string::npos);
}

TEST(MergeCorpora, EmptyInputsGiveAnEmptyCorpus) {
  const fs::path dir = test::fresh_test_dir("fraccol_merge");
  const CorpusMergeResult result = merge_corpora({}, dir / "corpus.sqlite");
  EXPECT_TRUE(result.run_ids.empty());
  EXPECT_EQ(test::query_value(dir / "corpus.sqlite", "SELECT count(*) FROM runs"), "0");
  EXPECT_EQ(test::query_value(dir / "corpus.sqlite", "PRAGMA integrity_check"), "ok");
  EXPECT_FALSE(fs::exists(dir / "corpus.sqlite.tmp"));
}

TEST(MergeCorpora, AFileThatIsNotACorpusIsAnErrorAndLeavesNoOutput) {
  const fs::path dir = test::fresh_test_dir("fraccol_merge");
  test::write_text(dir / "notes.sqlite", "not a database");
  EXPECT_THROW(merge_corpora({dir / "notes.sqlite"}, dir / "corpus.sqlite"), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "corpus.sqlite"));
  EXPECT_FALSE(fs::exists(dir / "corpus.sqlite.tmp"));
}

}  // namespace
}  // namespace fraccol::sumo_bridge
