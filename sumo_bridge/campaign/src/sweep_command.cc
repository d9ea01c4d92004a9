#include "fraccol/campaign/sweep_command.h"

#include <signal.h>

#include <fmt/format.h>

#include <cctype>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "fraccol/risk/behaviour_model.h"
#include "fraccol/risk/error.h"
#include "fraccol/risk/model_prior.h"
#include "fraccol/assessment/budget.h"
#include "fraccol/assessment/prior_summary.h"
#include "fraccol/common/atomic_file.h"
#include "fraccol/common/child_process.h"
#include "fraccol/common/exit_codes.h"
#include "fraccol/assessment/junit.h"
#include "fraccol/corpus/merge_command.h"
#include "fraccol/corpus/run_outputs.h"
#include "fraccol/campaign/sweep_plan.h"
#include "fraccol/campaign/progress.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using risk::InputError;
using Clock = SweepProgress::Clock;

constexpr std::size_t kMessageLines = 3;     // log lines kept in a failed run's message
constexpr std::size_t kMessageChars = 2000;
constexpr auto kPoll = std::chrono::milliseconds(200);
constexpr auto kRedraw = std::chrono::seconds(1);

fs::path relative_run_dir(const SweepRun& run) { return fs::path("runs") / run.run_id; }

std::optional<ordered_json> read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    return ordered_json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

// ---- plan.json -------------------------------------------------------------------------

ordered_json plan_json(const SweepPlan& plan, Shard shard, const std::vector<std::size_t>& runs) {
  ordered_json list = ordered_json::array();
  for (std::size_t i : runs) {
    const SweepRun& r = plan.runs[i];
    list.push_back({{"index", r.index},
                    {"run_id", r.run_id},
                    {"scenario", r.scenario},
                    {"release", r.release},
                    {"seed", r.seed},
                    {"network", r.network},
                    {"demand", r.demand},
                    {"mix", r.mix},
                    {"arguments", run_arguments(plan, r, relative_run_dir(r))}});
  }
  return {{"sweep", plan.name},
          {"shard", fmt::format("{}/{}", shard.index, shard.count)},
          {"runs", list}};
}

// What differs between the plan a directory was started with and this one.
std::string plan_difference(const ordered_json& was, const ordered_json& now) {
  for (const char* key : {"sweep", "shard"}) {
    if (was.value(key, ordered_json()) != now[key]) {
      return fmt::format("{} {} there, {} now", key, was.value(key, ordered_json()).dump(),
                         now[key].dump());
    }
  }
  const ordered_json& a = was.contains("runs") ? was["runs"] : ordered_json::array();
  const ordered_json& b = now["runs"];
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    if (a[k].dump() != b[k].dump()) {
      return fmt::format("run {} is {} there, {} now", k + 1, a[k].value("run_id", "?"),
                         b[k]["run_id"].get<std::string>()) +
             (a[k].value("run_id", "") == b[k]["run_id"] ? " (with other arguments)" : "");
    }
  }
  return fmt::format("{} runs there, {} now", a.size(), b.size());
}

// True when `dir` holds nothing, or only what a sweep killed while writing its plan.json
// left (AtomicFile's "plan.json.tmp-<pid>"), which is removed.
bool started_empty(const fs::path& dir) {
  std::vector<fs::path> partial;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename().string().rfind("plan.json.tmp-", 0) != 0) return false;
    partial.push_back(entry.path());
  }
  for (const fs::path& file : partial) fs::remove(file);
  return true;
}

// Creates DIR and its plan.json, or checks an existing DIR may be resumed with this plan.
void prepare_directory(const SweepArgs& args, const ordered_json& plan) {
  const fs::path plan_file = args.out / "plan.json";
  const bool exists = fs::exists(args.out);
  if (exists && !fs::is_directory(args.out)) {
    throw InputError(args.out.string(), 0, "--out", "exists and is not a directory");
  }
  const bool empty = !exists || started_empty(args.out);
  if (!empty && !args.resume) {
    throw InputError(args.out.string(), 0, "--out",
                     "exists: use --resume to continue the sweep in it, or another --out");
  }
  if (!empty) {
    const std::optional<ordered_json> was = read_json(plan_file);
    if (!was) {
      throw InputError(args.out.string(), 0, "--out",
                       "is not a sweep directory (no readable plan.json): use another --out");
    }
    if (was->dump() != plan.dump()) {
      throw InputError(plan_file.string(), 0, "",
                       "the directory holds another sweep plan (" + plan_difference(*was, plan) +
                           "): use another --out");
    }
    return;
  }
  fs::create_directories(args.out);
  write_summary_json(plan_file, plan);
}

// ---- one run ---------------------------------------------------------------------------

struct RunState {
  bool done = false;  ///< done.json exists (ok or failed)
  bool ok = false;
  std::string message;
  double wall_seconds = 0;
  std::size_t conflicts = 0;
  double fc = 0;
};

// Conflicts and fc.total of a complete run's outputs; false when summary.json or
// corpus.sqlite is missing or unreadable.
bool read_totals(const fs::path& run_dir, RunState& s) {
  const std::optional<ordered_json> summary = read_json(run_dir / "summary.json");
  if (!summary || !summary->is_object() || !fs::exists(run_dir / "corpus.sqlite")) return false;
  s.conflicts = summary->value("conflicts", std::size_t{0});
  if (summary->contains("fc")) s.fc = (*summary)["fc"].value("total", 0.0);
  return true;
}

// A finished run's state from its done.json (and outputs when ok); not done when done.json
// is missing or unreadable, or says ok but the outputs are not there.
RunState read_state(const fs::path& run_dir) {
  RunState s;
  const std::optional<ordered_json> done = read_json(run_dir / "done.json");
  if (!done || !done->is_object()) return s;
  s.ok = done->value("status", "") == "ok";
  s.message = done->value("message", "");
  s.wall_seconds = done->value("wall_seconds", 0.0);
  s.done = !s.ok || read_totals(run_dir, s);
  return s;
}

// `text` with every `from` replaced by `to`.
std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
    text.replace(at, from.size(), to);
    at += to.size();
  }
  return text;
}

// The last lines of a failed child's log, up to its last "fraccol: …" line (how `fraccol
// run` reports an error; SUMO's own "Error: …" lines come just before it), joined by " / ".
// spdlog lines ("[2024-…] …") are left out: their time stamps would make the message, and
// so the sweep's summary, differ from one attempt to the next.
std::string log_tail(const fs::path& log) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  std::size_t end = 0;  // one past the last "fraccol: " line, or all lines
  for (std::string line; std::getline(in, line);) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    line = line.substr(first, line.find_last_not_of(" \t\r") + 1 - first);
    if (line.size() > 1 && line[0] == '[' && std::isdigit(static_cast<unsigned char>(line[1]))) {
      continue;
    }
    lines.push_back(line);
    if (line.rfind("fraccol: ", 0) == 0) end = lines.size();
  }
  if (end == 0) end = lines.size();
  std::string tail;
  for (std::size_t k = end > kMessageLines ? end - kMessageLines : 0; k < end; ++k) {
    tail += (tail.empty() ? "" : " / ") + lines[k];
  }
  return tail;
}

class Sweep {
 public:
  Sweep(const SweepArgs& args, const SweepPlan& plan, const std::atomic<bool>& stop)
      : args_(args), plan_(plan), stop_(stop), out_(fs::absolute(args.out).lexically_normal()) {}

  /// Runs `pending` (plan indices) on `jobs` workers, reporting to `progress`. Returns false
  /// when stopped.
  bool run(const std::vector<std::size_t>& pending, SweepProgress& progress) {
    const std::size_t workers = std::min(args_.jobs, pending.size());
    active_ = workers;
    std::vector<std::thread> threads;
    for (std::size_t w = 0; w < workers; ++w) threads.emplace_back([&] { work(pending); });
    Clock::time_point last_draw = Clock::now();
    progress.tick(last_draw);
    for (;;) {
      std::unique_lock lock(mutex_);
      changed_.wait_for(lock, kPoll, [&] { return !events_.empty() || active_ == 0; });
      std::vector<RunProgress> events = std::move(events_);
      events_.clear();
      const bool finished = active_ == 0;
      if (halted()) signal_children();
      lock.unlock();
      const Clock::time_point now = Clock::now();
      for (const RunProgress& e : events) progress.finished(e, now);
      if (finished) break;
      if (now - last_draw >= kRedraw) {
        progress.tick(now);
        last_draw = now;
      }
    }
    for (std::thread& t : threads) t.join();
    progress.close();
    if (error_) std::rethrow_exception(error_);
    return !stop_;
  }

 private:
  bool halted() const { return stop_ || abort_; }

  void work(const std::vector<std::size_t>& pending) {
    for (;;) {
      std::size_t k;
      {
        std::lock_guard lock(mutex_);
        if (halted() || next_ >= pending.size()) break;
        k = next_++;
      }
      try {
        std::optional<RunProgress> done = run_one(plan_.runs[pending[k]]);
        std::lock_guard lock(mutex_);
        if (done) events_.push_back(std::move(*done));
      } catch (...) {  // the sweep's own I/O failed (done.json): stop everything
        std::lock_guard lock(mutex_);
        if (!error_) error_ = std::current_exception();
        abort_ = true;
      }
      changed_.notify_all();
    }
    std::lock_guard lock(mutex_);
    --active_;
    changed_.notify_all();
  }

  // SIGTERM to every running child not signalled yet (called with mutex_ held).
  void signal_children() {
    for (auto& [pid, signalled] : running_) {
      if (!signalled) ::kill(pid, SIGTERM);
      signalled = true;
    }
  }

  // Runs one cell to its done.json; nullopt when the sweep was stopped meanwhile (the run
  // stays unfinished, to be rerun by --resume).
  std::optional<RunProgress> run_one(const SweepRun& run) {
    const fs::path rel = relative_run_dir(run);
    const fs::path dir = out_ / rel;
    fs::remove_all(dir);
    fs::create_directories(dir);
    const Clock::time_point began = Clock::now();
    std::optional<ChildExit> exit;
    std::string failure;
    try {
      const fs::path scenario = materialise(run, dir);
      if (halted()) return std::nullopt;
      std::vector<std::string> argv = {"/usr/bin/env", "-C", out_.string(), args_.binary.string(),
                                       "run", scenario.lexically_relative(out_).string()};
      for (std::string& a : run_arguments(plan_, run, rel)) argv.push_back(std::move(a));
      const ChildProcess child = ChildProcess::start(argv, dir / "log.txt");
      {
        std::lock_guard lock(mutex_);
        running_[child.pid()] = false;
      }
      exit = wait_for(child);
      {
        std::lock_guard lock(mutex_);
        running_.erase(child.pid());
      }
      if (halted() && !exit->ok()) return std::nullopt;  // stopped by us, or by the same SIGINT
      failure = check_outputs(run, dir, *exit);
    } catch (const std::exception& e) {
      if (halted()) return std::nullopt;
      failure = e.what();
    }
    RunProgress p;
    p.run_id = run.run_id;
    p.ok = failure.empty();
    p.message = replace_all(failure, out_.string() + "/", "");
    p.wall_seconds = std::chrono::duration<double>(Clock::now() - began).count();
    RunState totals;
    if (p.ok && read_totals(dir, totals)) {
      p.conflicts = totals.conflicts;
      p.fc = totals.fc;
    }
    write_done(dir, run, p, exit);
    return p;
  }

  // The inputs of a run, on the worker's thread so that generating them overlaps the other
  // workers' runs. Two materialisations that could write the same generated file (the cache
  // of smoke.yaml's format: <network>.net.xml, <network>-<demand>-s<seed>.rou.xml) run one
  // after the other, the later finding the file made: the first of each network (it may
  // generate the network), and those of one network, demand level and seed. The rest run
  // at the same time.
  fs::path materialise(const SweepRun& run, const fs::path& dir) {
    bool network_made;
    {
      std::lock_guard lock(mutex_);
      network_made = networks_made_.contains(run.network);
    }
    std::unique_lock<std::mutex> network;
    if (!network_made) network = std::unique_lock(input_lock("network " + run.network));
    const std::lock_guard demand(input_lock(
        fmt::format("demand {}-{}-s{}", run.network, run.demand, run.seed)));
    fs::path scenario = materialise_run(plan_, run, out_ / "inputs", dir);
    std::lock_guard lock(mutex_);
    networks_made_.insert(run.network);
    return fs::absolute(scenario).lexically_normal();
  }

  std::mutex& input_lock(const std::string& key) {
    std::lock_guard lock(mutex_);
    std::unique_ptr<std::mutex>& m = input_locks_[key];
    if (!m) m = std::make_unique<std::mutex>();
    return *m;
  }

  // "" when the child left complete outputs of the right run, else why not.
  static std::string check_outputs(const SweepRun& run, const fs::path& dir, const ChildExit& e) {
    if (!e.ok()) {
      std::string message = e.describe();
      const std::string tail = log_tail(dir / "log.txt");
      if (!tail.empty()) message += ": " + tail;
      return message.size() > kMessageChars ? message.substr(0, kMessageChars) + "…" : message;
    }
    for (const char* file : {"summary.json", "corpus.sqlite"}) {
      if (!fs::exists(dir / file)) return fmt::format("exit code 0 but no {}", file);
    }
    const std::vector<RunInfo> runs = Corpus(dir / "corpus.sqlite", Corpus::Mode::kReadOnly).runs();
    if (runs.size() != 1 || runs.front().run_id != run.run_id) {
      return fmt::format("its corpus does not hold exactly run '{}'", run.run_id);
    }
    return "";
  }

  static void write_done(const fs::path& dir, const SweepRun& run, const RunProgress& p,
                         const std::optional<ChildExit>& exit) {
    const ordered_json done = {{"run_id", run.run_id},
                               {"status", p.ok ? "ok" : "failed"},
                               {"message", p.message},
                               {"exit_code", exit ? ordered_json(exit->code) : ordered_json()},
                               {"wall_seconds", p.wall_seconds}};
    write_summary_json(dir / "done.json", done);
  }

  const SweepArgs& args_;
  const SweepPlan& plan_;
  const std::atomic<bool>& stop_;
  const fs::path out_;  ///< absolute

  std::mutex mutex_;  // guards what follows
  std::condition_variable changed_;
  std::size_t next_ = 0;
  std::size_t active_ = 0;
  std::vector<RunProgress> events_;
  std::map<pid_t, bool> running_;  ///< running children → SIGTERM sent
  std::exception_ptr error_;
  std::atomic<bool> abort_{false};
  std::set<std::string> networks_made_;
  std::map<std::string, std::unique_ptr<std::mutex>> input_locks_;
};

}  // namespace

int run_sweep(const SweepArgs& args, const std::atomic<bool>& stop, std::ostream& out,
              std::ostream& err) {
  const fs::path* prior_file = args.prior ? &*args.prior : nullptr;
  require_not_an_input(args.out, {"corpus.sqlite", "summary.json", "runs.csv"}, "--out",
                       {&args.sweep, prior_file});
  const SweepPlan plan = load_sweep(args.sweep, args.source_dir);
  const Shard shard = args.shard ? parse_shard(*args.shard) : Shard{};
  const std::vector<std::size_t> runs = shard_runs(plan.runs.size(), shard);
  std::vector<Budget> budgets = parse_budgets(args.budgets);
  require_prior_for_quantiles(budgets, args.prior.has_value());
  // Quantile budgets bound the sweep's own summary (its merged corpus); the others each run's.
  std::vector<Budget> sweep_budgets;
  std::erase_if(budgets, [&](const Budget& b) {
    if (b.over_prior) sweep_budgets.push_back(b);
    return b.over_prior;
  });
  // The runs score with the embedded default model; the prior is drawn against it.
  const risk::BehaviourModel model =
      risk::parse_behaviour_model(risk::default_model_yaml(), "<default model>");
  std::optional<risk::ModelPrior> prior;
  if (args.prior) prior = risk::load_model_prior(*args.prior, model);
  prepare_directory(args, plan_json(plan, shard, runs));

  // Runs complete from an earlier attempt are kept; every other run directory is redone.
  SweepProgress progress(err, args.terminal, runs.size(), Clock::now());
  std::vector<std::size_t> pending;
  for (std::size_t i : runs) {
    const RunState s = read_state(args.out / relative_run_dir(plan.runs[i]));
    if (s.done && s.ok) {
      progress.skipped(s.conflicts, s.fc);
    } else {
      pending.push_back(i);
    }
  }
  if (!pending.empty()) {  // the final outputs of an earlier attempt no longer hold
    for (const char* file : {"corpus.sqlite", "summary.json", "runs.csv"}) {
      fs::remove(args.out / file);
    }
  }
  if (pending.size() < runs.size()) {
    err << fmt::format("resuming: {} of {} runs already complete\n", runs.size() - pending.size(),
                       runs.size());
  }
  Sweep sweep(args, plan, stop);
  if (!sweep.run(pending, progress)) {
    std::size_t complete = 0;
    for (std::size_t i : runs) {
      const RunState s = read_state(args.out / relative_run_dir(plan.runs[i]));
      complete += s.done && s.ok;
    }
    err << fmt::format("interrupted: {} of {} runs complete; rerun with --resume to continue\n",
                       complete, runs.size());
    return exit_code::kInterrupted;
  }

  SweepParts parts;
  parts.name = plan.name;
  std::vector<JunitCase> cases;
  bool over_budget = false;
  for (std::size_t i : runs) {
    const SweepRun& r = plan.runs[i];
    const fs::path dir = args.out / relative_run_dir(r);
    const RunState s = read_state(dir);
    parts.labels[r.run_id] = {r.scenario, r.release, r.seed, r.network, r.demand, r.mix};
    const bool ok = s.done && s.ok;
    const std::string message = s.message.empty() ? "no complete outputs" : s.message;
    if (ok) {
      parts.corpora.push_back(dir / "corpus.sqlite");
    } else {
      parts.failed.push_back({r.run_id, message});
    }
    if (!args.junit && budgets.empty() && sweep_budgets.empty()) continue;
    JunitCase c = ok ? gate_run(dir, budgets) : failed_run_case(r.run_id, r.scenario, message);
    c.seconds = s.wall_seconds;
    over_budget = over_budget || !c.failures.empty();
    cases.push_back(std::move(c));
  }
  const SweepTotals totals = write_sweep_outputs(parts, args.out);
  ordered_json prior_summary;
  if (prior) {  // --prior: the merged corpus re-scored under each drawn model
    ordered_json summary = read_json(args.out / "summary.json").value();
    prior_summary = corpus_prior_block(args.out, model, std::move(*prior));
    summary["prior"] = prior_summary;
    write_summary_json(args.out / "summary.json", summary);
  }
  if (!sweep_budgets.empty()) {
    JunitCase c = gate_run(args.out, sweep_budgets);
    c.name = plan.name;
    c.classname = "sweep";
    over_budget = over_budget || !c.failures.empty();
    cases.push_back(std::move(c));
  }
  if (args.junit) write_junit(*args.junit, plan.name, cases);
  print_sweep_totals(out, plan.name, totals);
  if (args.prior) out << prior_line(prior_summary);
  if (totals.failed > 0) {
    err << fmt::format("{} of {} runs failed (see {})\n", totals.failed, runs.size(),
                       (args.out / "summary.json").string());
    return exit_code::kRuntime;
  }
  if (over_budget) {
    err << "budget exceeded" << (args.junit ? " (see " + args.junit->string() + ")" : "") << '\n';
    return exit_code::kBudgetBroken;
  }
  return 0;
}

}  // namespace fraccol::sumo_bridge
