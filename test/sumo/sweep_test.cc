// `fraccol sweep` end to end on test/data/sweeps/tiny.yaml (4 short runs): determinism across
// --jobs, nothing lost when killed with SIGKILL and resumed, failed runs, the directory rules
// and the CI gate. One uninterrupted --jobs 2 sweep is the reference every test compares to.
#include "fraccol/campaign/sweep_command.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <memory>
#include <random>
#include <set>
#include <thread>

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

// The reference: an uninterrupted sweep with --jobs 2, shared by every test (and every test
// process: test::shared_dir).
struct Reference {
  fs::path dir;
  std::string summary, runs_csv, corpus;
  double wall_seconds = 0;
};
const Reference* g_reference = nullptr;

class SweepTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto r = std::make_unique<Reference>();
    r->dir = fs::temp_directory_path() / "fraccol_sweep_test_reference";
    try {
      const std::string wall = test::shared_dir(r->dir, test::tiny_sweep_stamp(), [](const fs::path& dir) {
        const auto began = std::chrono::steady_clock::now();
        const test::Fraccol run = fraccol(
            {"sweep", kTinySweep.string(), "--out", dir.string(), "--jobs", "2"}, dir.string() + ".log");
        if (run.code != 0) throw std::runtime_error("the reference sweep failed:\n" + run.output);
        return std::to_string(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count());
      });
      r->wall_seconds = std::stod(wall);
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
      return;
    }
    r->summary = read_text(r->dir / "summary.json");
    r->runs_csv = read_text(r->dir / "runs.csv");
    r->corpus = corpus_content(r->dir / "corpus.sqlite");
    g_reference = r.release();
  }
  static void TearDownTestSuite() {
    delete g_reference;
    g_reference = nullptr;
  }
  void SetUp() override { ASSERT_NE(g_reference, nullptr) << "the reference sweep failed"; }
  const Reference& reference() const { return *g_reference; }

  // The sweep directory's outputs equal the reference's, byte for byte.
  void expect_reference_outputs(const fs::path& dir) const {
    EXPECT_EQ(read_text(dir / "summary.json"), reference().summary);
    EXPECT_EQ(read_text(dir / "runs.csv"), reference().runs_csv);
    EXPECT_EQ(corpus_content(dir / "corpus.sqlite"), reference().corpus);
    EXPECT_EQ(test::query_value(dir / "corpus.sqlite", "PRAGMA integrity_check"), "ok");
  }
};

std::vector<std::string> sweep_args(const fs::path& out, std::vector<std::string> more = {}) {
  std::vector<std::string> args = {"sweep", kTinySweep.string(), "--out", out.string(),
                                   "--jobs", "2"};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

ChildProcess start_sweep(const fs::path& out, const fs::path& log) {
  std::vector<std::string> argv = {FRACCOL_BINARY};
  for (std::string& a : sweep_args(out)) argv.push_back(std::move(a));
  return ChildProcess::start(argv, log);
}

// Runs of a sweep directory with a done.json, and runs started (a log.txt: the child has
// been started) without one.
std::pair<int, int> done_and_running(const fs::path& out) {
  std::pair<int, int> n{0, 0};
  std::error_code error;
  for (const fs::directory_entry& run : fs::directory_iterator(out / "runs", error)) {
    if (fs::exists(run.path() / "done.json")) {
      ++n.first;
    } else if (fs::exists(run.path() / "log.txt")) {
      ++n.second;
    }
  }
  return n;
}

// A process's state letter and parent from /proc/PID/stat; state '?' when it is gone.
std::pair<char, pid_t> process_state(const fs::path& proc) {
  const std::string stat = read_text(proc / "stat");
  const std::size_t close = stat.rfind(')');
  if (close == std::string::npos || close + 2 >= stat.size()) return {'?', 0};
  std::istringstream fields(stat.substr(close + 2));
  char state = '?';
  pid_t ppid = 0;
  fields >> state >> ppid;
  return {state, ppid};
}

bool alive(const fs::path& proc) {
  const char state = process_state(proc).first;
  return state != '?' && state != 'Z' && state != 'X';
}

// The live processes that are children of `parent` or work in `cwd`: a sweep starts its
// runs in its directory (`env -C DIR`) and its tools as its own children.
std::set<pid_t> processes_of(pid_t parent, const fs::path& cwd) {
  std::set<pid_t> found;
  const fs::path target = fs::weakly_canonical(cwd);
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator("/proc", error)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos || !alive(entry.path())) {
      continue;
    }
    std::error_code link_error;
    const fs::path dir = fs::read_symlink(entry.path() / "cwd", link_error);
    if (process_state(entry.path()).second == parent || (!link_error && dir == target)) {
      found.insert(std::stoi(name));
    }
  }
  return found;
}

// Waits (at most 20 s) until none of `before` is alive and no process works in `cwd`;
// returns those left.
std::set<pid_t> wait_gone(const std::set<pid_t>& before, const fs::path& cwd) {
  std::set<pid_t> left;
  for (int k = 0; k < 2000; ++k) {
    left = processes_of(-1, cwd);
    for (pid_t p : before) {
      if (alive(fs::path("/proc") / std::to_string(p))) left.insert(p);
    }
    if (left.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return left;
}

// SIGKILLs a running sweep and checks that its children die with it: those alive now and
// `seen`, children found earlier (a short run may end between finding it and the kill).
void kill_sweep(const ChildProcess& sweep, const fs::path& out, std::set<pid_t> seen = {}) {
  std::set<pid_t> children = processes_of(sweep.pid(), out);
  children.insert(seen.begin(), seen.end());
  ASSERT_EQ(::kill(sweep.pid(), SIGKILL), 0);
  wait_for(sweep);  // killed, or just ended on its own (a random instant near the end)
  const std::set<pid_t> left = wait_gone(children, out);
  EXPECT_TRUE(left.empty()) << left.size() << " process(es) of the killed sweep still alive, e.g. "
                            << *left.begin();
}

TEST_F(SweepTest, ReferenceIsCompleteAndConsistentWithItsRuns) {
  const fs::path corpus = reference().dir / "corpus.sqlite";
  EXPECT_EQ(test::query_value(corpus, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(test::query_value(corpus, "SELECT count(*) FROM runs"), "4");
  const json summary = json::parse(reference().summary);
  EXPECT_EQ(summary["runs"], 4);
  EXPECT_EQ(summary["done"], 4);
  EXPECT_EQ(summary["failed"], 0);
  EXPECT_TRUE(summary["failed_runs"].empty());
  // The sweep's totals are the sums of its runs' own summaries; each run's rows are in the
  // merged corpus unchanged.
  std::size_t conflicts = 0;
  double fc = 0, sim_seconds = 0;
  for (const fs::directory_entry& run : fs::directory_iterator(reference().dir / "runs")) {
    const json s = json::parse(read_text(run.path() / "summary.json"));
    conflicts += s["conflicts"].get<std::size_t>();
    fc += s["fc"]["total"].get<double>();
    sim_seconds += s["sim_seconds"].get<double>();
    const json done = json::parse(read_text(run.path() / "done.json"));
    EXPECT_EQ(done["status"], "ok");
    EXPECT_EQ(done["run_id"], run.path().filename().string());
    EXPECT_EQ(done["exit_code"], 0);
    const std::string id = run.path().filename().string();
    EXPECT_EQ(test::query_value(corpus, "SELECT count(*) FROM conflicts WHERE run_id = '" + id + "'"),
              std::to_string(s["conflicts"].get<std::size_t>()));
  }
  EXPECT_EQ(summary["conflicts"].get<std::size_t>(), conflicts);
  // Every summary writes its sums to 12 significant digits: the runs' add up to the sweep's
  // within a few units of the 12th digit.
  EXPECT_NEAR(summary["fc"]["total"].get<double>(), fc, 1e-11 * std::max(1.0, fc));
  EXPECT_NEAR(summary["sim_seconds"].get<double>(), sim_seconds, 1e-9);
  EXPECT_GT(conflicts, 0u) << "the tiny sweep should produce conflicts to compare";
  // runs.csv: a header and one row per run, all ok.
  std::istringstream csv(reference().runs_csv);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "run_id,scenario,release,seed,network,demand,mix,status,conflicts,fc_L0,fc_L1,"
                  "fc_L2,fc_total");
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_NE(line.find(",ok,"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, 4);
}

TEST_F(SweepTest, OneJobGivesTheSameBytesAsTwo) {
  const fs::path out = test::fresh_test_dir("fraccol_sweep") / "sweep";
  const test::Fraccol run =
      fraccol({"sweep", kTinySweep.string(), "--out", out.string(), "--jobs", "1"},
              out.string() + ".log");
  ASSERT_EQ(run.code, 0) << run.output;
  expect_reference_outputs(out);
}

TEST_F(SweepTest, KilledMidwayAndResumedEqualsUninterrupted) {
  const fs::path dir = test::fresh_test_dir("fraccol_sweep");
  const fs::path out = dir / "sweep";
  const ChildProcess sweep = start_sweep(out, dir / "first.log");
  // Until one run is done and another is running, with its process seen.
  bool ready = false;
  std::set<pid_t> children;
  for (int k = 0; k < 60000 && !ready; ++k) {
    const auto [done, running] = done_and_running(out);
    if (done >= 1 && running >= 1) children = processes_of(sweep.pid(), out);
    ready = !children.empty();
    int status = 0;
    ASSERT_EQ(::waitpid(sweep.pid(), &status, WNOHANG), 0) << "the sweep ended before it was killed";
    if (!ready) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(ready) << "no child of the sweep found to check";
  kill_sweep(sweep, out, children);
  EXPECT_FALSE(fs::exists(out / "summary.json"));

  const test::Fraccol resumed = fraccol(sweep_args(out, {"--resume"}), dir / "resume.log");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming: "), std::string::npos) << resumed.output;
  EXPECT_EQ(resumed.output.find("resuming: 4 of 4"), std::string::npos) << resumed.output;
  expect_reference_outputs(out);
}

TEST_F(SweepTest, KilledAtRandomInstantsAndResumedEqualsUninterrupted) {
  const fs::path dir = test::fresh_test_dir("fraccol_sweep");
  std::mt19937 random(20241213);  // fixed: the same kill points every time
  std::uniform_real_distribution<double> instant(0.0, reference().wall_seconds);
  for (int attempt = 0; attempt < 3; ++attempt) {
    SCOPED_TRACE("attempt " + std::to_string(attempt));
    const fs::path out = dir / ("sweep" + std::to_string(attempt));
    const double after = instant(random);
    const ChildProcess sweep = start_sweep(out, dir / "first.log");
    std::this_thread::sleep_for(std::chrono::duration<double>(after));
    int status = 0;
    if (::waitpid(sweep.pid(), &status, WNOHANG) == 0) {
      kill_sweep(sweep, out);
    }
    const test::Fraccol resumed = fraccol(sweep_args(out, {"--resume"}), dir / "resume.log");
    ASSERT_EQ(resumed.code, 0) << "killed after " << after << " s\n" << resumed.output;
    expect_reference_outputs(out);
  }
}

// A sweep with one run that SUMO refuses (an unknown option) and one that works.
fs::path failing_sweep(const fs::path& dir) {
  const fs::path source = FRACCOL_SOURCE_DIR;
  test::write_text(dir / "bad.yaml", fmt::format(R"(name: bad
network: {0}/networks/highway/highway.net.xml
routes: [{0}/scenarios/demand/highway_light.rou.xml]
additional: [{0}/scenarios/vtypes.add.xml]
end: 20
ads:
  id: ads
  vtype: ads_car
  route: [hw_in, hw_merge, hw_out]
  depart_lane: "1"
  depart_pos: "150"
  depart_speed: "25"
  policy: idm
sumo_args: [--no-such-option]
)",
                                                 source.string()));
  test::write_text(dir / "failing.yaml", fmt::format(R"(name: failing
end: 20
seeds: [1]
demand: [{{name: scenario}}]
initiators: [{{name: scenario}}]
releases: [{{name: idm, policy: idm}}]
networks:
  - {{name: bad, scenario: bad.yaml, demand: [scenario], initiators: [scenario]}}
  - {{name: good, scenario: {0}/scenarios/lead_brake.yaml, demand: [scenario], initiators: [scenario]}}
)",
                                                     source.string()));
  return dir / "failing.yaml";
}

TEST_F(SweepTest, FailedRunIsRecordedCountedAndRetriedOnResume) {
  const fs::path dir = test::fresh_test_dir("fraccol_sweep");
  const fs::path sweep = failing_sweep(dir);
  const fs::path out = dir / "sweep";
  // A budget that the good run breaks: exit 3 (a failed run) wins over 1 (a budget).
  const std::vector<std::string> args = {"sweep", sweep.string(), "--out", out.string(), "--jobs",
                                         "2", "--budget", "conflicts<=0",
                                         "--junit", (dir / "report.xml").string()};
  const test::Fraccol run = fraccol(args, dir / "sweep.log");
  ASSERT_EQ(run.code, 3) << run.output;
  EXPECT_NE(run.output.find("1 of 2 runs failed"), std::string::npos) << run.output;

  const std::string bad = "bad-scenario-scenario-idm-s1", good = "good-scenario-scenario-idm-s1";
  // JUnit: one case per run in run order, an error for the failed one.
  const std::string report = read_text(dir / "report.xml");
  const std::size_t bad_case = report.find("<testcase name=\"" + bad + "\"");
  const std::size_t good_case = report.find("<testcase name=\"" + good + "\"");
  ASSERT_NE(bad_case, std::string::npos) << report;
  ASSERT_NE(good_case, std::string::npos) << report;
  EXPECT_LT(bad_case, good_case);
  EXPECT_NE(report.find("<error ", bad_case), std::string::npos) << report;
  EXPECT_LT(report.find("<error ", bad_case), good_case) << report;
  const json done = json::parse(read_text(out / "runs" / bad / "done.json"));
  EXPECT_EQ(done["status"], "failed");
  EXPECT_EQ(done["exit_code"], 3);
  const std::string message = done["message"];
  EXPECT_EQ(message.rfind("exit code 3: ", 0), 0u) << message;
  EXPECT_NE(message.find("no-such-option"), std::string::npos) << message;  // SUMO's words
  EXPECT_NE(message.find("fraccol: runtime failure: SUMO failed to start"), std::string::npos)
      << message;

  const std::string summary_text = read_text(out / "summary.json");
  const json summary = json::parse(summary_text);
  EXPECT_EQ(summary["runs"], 2);
  EXPECT_EQ(summary["done"], 1);
  EXPECT_EQ(summary["failed"], 1);
  ASSERT_EQ(summary["failed_runs"].size(), 1u);
  EXPECT_EQ(summary["failed_runs"][0]["run_id"], bad);
  EXPECT_EQ(summary["failed_runs"][0]["message"], message);
  // The totals are the good run's alone.
  const json good_summary = json::parse(read_text(out / "runs" / good / "summary.json"));
  EXPECT_EQ(summary["conflicts"], good_summary["conflicts"]);
  EXPECT_EQ(summary["fc"], good_summary["fc"]);
  EXPECT_EQ(summary["by_type"], good_summary["by_type"]);
  EXPECT_NE(read_text(out / "runs.csv").find(bad + ",bad-scenario-scenario,idm,1,bad,scenario,"
                                                   "scenario,failed,,,,,\n"),
            std::string::npos)
      << read_text(out / "runs.csv");

  // --resume keeps the good run and retries the failed one, which fails again.
  const test::Fraccol again = fraccol([&] {
    auto a = args;
    a.push_back("--resume");
    return a;
  }(), dir / "resume.log");
  EXPECT_EQ(again.code, 3) << again.output;
  EXPECT_NE(again.output.find("resuming: 1 of 2 runs already complete"), std::string::npos)
      << again.output;
  const std::string log = read_text(out / "runs" / bad / "log.txt");
  EXPECT_EQ(log.find("fraccol: runtime failure"), log.rfind("fraccol: runtime failure"))
      << "the retried run's directory was not started afresh:\n" << log;
  EXPECT_EQ(read_text(out / "summary.json"), summary_text);
}

TEST_F(SweepTest, ExistingDirectoryWithoutResumeIsAnError) {
  const fs::path out = test::fresh_test_dir("fraccol_sweep");
  test::write_text(out / "notes.txt", "mine\n");
  const test::Fraccol run = fraccol(sweep_args(out), out.string() + ".log");
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.output.find(out.string() + ": field '--out': exists: use --resume"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(out / "plan.json"));
  EXPECT_FALSE(fs::exists(out / "runs"));
}

TEST_F(SweepTest, ResumeWithAnotherPlanIsAnError) {
  const fs::path out = test::fresh_test_dir("fraccol_sweep");
  fs::copy_file(reference().dir / "plan.json", out / "plan.json");
  const test::Fraccol run = fraccol(sweep_args(out, {"--resume", "--shard", "0/2"}),
                                    out.string() + ".log");
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.output.find((out / "plan.json").string() +
                            ": the directory holds another sweep plan (shard \"0/1\" there, "
                            "\"0/2\" now): use another --out"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(out / "runs"));
}

TEST_F(SweepTest, ResumingACompleteSweepGatesEveryRunIntoJunit) {
  const fs::path dir = test::fresh_test_dir("fraccol_sweep");
  const fs::path out = dir / "sweep";
  fs::copy(reference().dir, out, fs::copy_options::recursive);
  // Every run is complete: nothing reruns, the outputs stay the same, each run is gated.
  const test::Fraccol pass = fraccol(
      sweep_args(out, {"--resume", "--budget", "fc.total<=1000", "--junit", (dir / "pass.xml").string()}),
      dir / "pass.log");
  EXPECT_EQ(pass.code, 0) << pass.output;
  EXPECT_NE(pass.output.find("resuming: 4 of 4 runs already complete"), std::string::npos);
  expect_reference_outputs(out);
  const std::string report = read_text(dir / "pass.xml");
  std::size_t cases = 0;
  for (std::size_t at = report.find("<testcase "); at != std::string::npos;
       at = report.find("<testcase ", at + 1)) {
    ++cases;
  }
  EXPECT_EQ(cases, 4u) << report;
  EXPECT_EQ(report.find("<failure"), std::string::npos) << report;

  // conflicts<=0 breaks on every run that has a conflict: exit 1, one failure per such run.
  const test::Fraccol over = fraccol(
      sweep_args(out, {"--resume", "--budget", "conflicts<=0", "--junit", (dir / "over.xml").string()}),
      dir / "over.log");
  EXPECT_EQ(over.code, 1) << over.output;
  std::size_t with_conflicts = 0;
  for (const fs::directory_entry& run : fs::directory_iterator(out / "runs")) {
    with_conflicts += json::parse(read_text(run.path() / "summary.json"))["conflicts"] > 0;
  }
  const std::string failing = read_text(dir / "over.xml");
  std::size_t failures = 0;
  for (std::size_t at = failing.find("<failure "); at != std::string::npos;
       at = failing.find("<failure ", at + 1)) {
    ++failures;
  }
  EXPECT_EQ(failures, with_conflicts) << failing;
}

TEST_F(SweepTest, APriorsQuantilesAreGatedOnTheMergedCorpus) {
  const fs::path dir = test::fresh_test_dir("fraccol_sweep");
  const fs::path out = dir / "sweep", prior = dir / "prior.yaml";
  fs::copy(reference().dir, out, fs::copy_options::recursive);
  // The tiny sweep's rear-ends are Markkula-timed: α moves them.
  std::ofstream(prior) << "draws: 12\nseed: 4\nparameters:\n"
                          "  markkula_alpha: {lognormal: [0, 0.3]}\n";
  const test::Fraccol gated = fraccol(
      sweep_args(out, {"--resume", "--prior", prior.string(), "--budget", "conflicts<=1000",
                       "--budget", "fc.total.q95<=1000", "--budget", "fc.total.q05>=1000",
                       "--junit", (dir / "gate.xml").string()}),
      dir / "gate.log");
  EXPECT_EQ(gated.code, 1) << gated.output;
  const json block = json::parse(read_text(out / "summary.json"))["prior"];
  EXPECT_EQ(block["draws"], 12);
  // Four run cases (their budgets held) and the sweep's, which broke the q05 bound.
  const std::string report = read_text(dir / "gate.xml");
  EXPECT_NE(report.find("tests=\"5\" failures=\"1\" errors=\"0\""), std::string::npos) << report;
  EXPECT_NE(report.find("<testcase name=\"tiny\" classname=\"sweep\""), std::string::npos)
      << report;
  EXPECT_NE(report.find("fc.total.q05&gt;=1000 broken: fc.total.q05 = "), std::string::npos)
      << report;
  EXPECT_EQ(report.find("q95&lt;=1000 broken"), std::string::npos) << report;

  // The same block as `fraccol sensitivity SWEEP --prior` over the merged corpus.
  const test::Fraccol sensitivity =
      fraccol({"sensitivity", out.string(), "--prior", prior.string(), "--out",
               (dir / "s").string()},
              dir / "s.log");
  ASSERT_EQ(sensitivity.code, 0) << sensitivity.output;
  EXPECT_EQ(block, json::parse(read_text(dir / "s" / "sensitivity.json"))["prior"]);
  EXPECT_LT(block["fc"]["total"]["q05"].get<double>(), block["fc"]["total"]["q95"].get<double>());
}

TEST_F(SweepTest, AQuantileBudgetWithoutAPriorIsRefusedBeforeAnyRun) {
  const fs::path dir = test::fresh_test_dir("fraccol_sweep");
  const fs::path out = dir / "sweep";
  const test::Fraccol refused =
      fraccol(sweep_args(out, {"--budget", "fc.L0.q90<=0"}), dir / "refused.log");
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("field '--prior': budget 'fc.L0.q90<=0' bounds a quantile"),
            std::string::npos)
      << refused.output;
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

}  // namespace
}  // namespace fraccol::sumo_bridge
