#include "fraccol/assessment/verify_command.h"

#include <array>
#include <filesystem>
#include <functional>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "fraccol/common/atomic_file.h"
#include "fraccol/common/child_process.h"
#include "fraccol/common/file_text.h"
#include "fraccol/corpus/results_csv.h"
#include "fraccol/corpus/run_outputs.h"
#include "fraccol/assessment/verify_checks.h"
#include "fraccol/assessment/verify_table.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using risk::Level;

constexpr const char* kPython = "/usr/bin/python3";

// One named per-scene property summarised over all scenes in verify.json.
struct Criterion {
  const char* key;
  const char* description;
  bool SceneChecks::*passed;
};

constexpr std::array<Criterion, 6> kCriteria = {{
    {"check1", "logged trajectories reproduce the GT level", &SceneChecks::logged_is_gt},
    {"check2", "fractional collision gives the GT level non-zero probability",
     &SceneChecks::gt_level_possible},
    {"check3", "no-reaction level at least as severe as GT", &SceneChecks::nrm_at_least_gt},
    {"most_probable_is_gt", "most probable level equals GT", &SceneChecks::most_probable_is_gt},
    {"most_severe_is_gt", "most severe level of non-zero probability equals GT",
     &SceneChecks::most_severe_is_gt},
    {"all_checks", "checks 1, 2 and 3 all pass", nullptr},
}};

// The labelled corpus as scored, with each scene's checks (same indexing).
struct Verified {
  std::vector<VerifiedScene> scenes;
  std::vector<SceneChecks> checks;

  std::size_t passing(const Criterion& c) const;
};

bool passes(const Criterion& c, const SceneChecks& checks) {
  return c.passed ? checks.*(c.passed) : checks.all_three();
}

std::size_t Verified::passing(const Criterion& c) const {
  std::size_t k = 0;
  for (const SceneChecks& s : checks) k += passes(c, s);
  return k;
}

Verified score_labelled(const VerifyArgs& args) {
  ScoreInputs inputs = args;
  inputs.require_gt = true;
  Verified v;
  score_scenes(inputs, [&](const risk::ConflictCase& conflict, const risk::ConflictScore& score,
                           const risk::SceneMeta* meta) {
    // score_scenes has checked that every scene has a meta row with gt_severity.
    v.scenes.push_back({conflict.scene_id, conflict.type, *meta->gt_severity,
                        score.logged.level, score.nrm.level, score.pmf});
    v.checks.push_back(check_scene(v.scenes.back()));
  });
  return v;
}

void write_checks_csv(const fs::path& file, const Verified& v) {
  AtomicFile out(file);
  out.stream() << checks_csv_header() << '\n';
  for (std::size_t i = 0; i < v.scenes.size(); ++i) {
    const VerifiedScene& s = v.scenes[i];
    const SceneChecks& c = v.checks[i];
    out.stream() << csv_cell(s.id) << ',' << risk::to_string(s.gt) << ',' << risk::to_string(s.logged)
                 << ',' << risk::to_string(s.nrm) << ',' << risk::to_string(s.pmf.most_probable())
                 << ',' << risk::to_string(s.pmf.most_severe()) << ','
                 << format_number(s.pmf.fc());
    for (Level level : risk::kAllLevels) out.stream() << ',' << format_number(s.pmf[level]);
    for (bool b : {c.logged_is_gt, c.gt_level_possible, c.nrm_at_least_gt, c.most_probable_is_gt,
                   c.most_severe_is_gt}) {
      out.stream() << ',' << (b ? 1 : 0);
    }
    out.stream() << ',' << risk::to_string(s.type) << '\n';
  }
  out.commit();
}

// Per-scene columns for the bootstrap, in the order of kIntervalNames.
constexpr std::array<const char*, 5> kIntervalNames = {
    "fractional", "ground_truth", "no_reaction", "fractional_minus_ground_truth",
    "no_reaction_minus_ground_truth"};

std::vector<Interval> total_intervals(const std::vector<VerifiedScene>& scenes,
                                      const BootstrapOptions& options) {
  std::vector<std::vector<double>> columns(kIntervalNames.size());
  for (const VerifiedScene& s : scenes) {
    const double fc = s.pmf.fc();
    const double gt = is_collision(s.gt) ? 1.0 : 0.0;
    const double nrm = is_collision(s.nrm) ? 1.0 : 0.0;
    for (std::size_t j = 0; const double v : {fc, gt, nrm, fc - gt, nrm - gt}) columns[j++].push_back(v);
  }
  return bootstrap_sums(columns, options);
}

std::string intervals_text(const std::vector<Interval>& intervals, const BootstrapOptions& o) {
  std::string text = fmt::format(
      "Total collisions, {:g} % bootstrap interval ({} resamples of the scenes, seed {}):\n",
      100 * o.level, o.resamples, o.seed);
  for (std::size_t j = 0; j < intervals.size(); ++j) {
    text += fmt::format("  {:<32}{:>9.2f}  [{:.2f}, {:.2f}]\n", kIntervalNames[j],
                        intervals[j].point, intervals[j].lo, intervals[j].hi);
  }
  return text;
}

std::string checks_text(const Verified& v) {
  std::string text = fmt::format("{} scenes\n", v.scenes.size());
  for (const Criterion& c : kCriteria) {
    const std::size_t passed = v.passing(c);
    text += fmt::format("  {:<21}{:>7} passed, {} failed  ({})\n", c.key, passed,
                        v.scenes.size() - passed, c.description);
  }
  return text;
}

ordered_json table_json(const VerifyTable& table) {
  ordered_json j = ordered_json::object();
  for (TableModel model : kTableModels) {
    ordered_json& row = j[std::string(to_string(model))];
    for (GtCollision split : kGtCollisions) {
      const risk::LevelSums& s = table.at(model, split);
      row[std::string(to_string(split))] = {{"L0", s[Level::kL0]}, {"L1", s[Level::kL1]},
                                            {"L2", s[Level::kL2]}, {"NC", s[Level::kNone]},
                                            {"Total", s.total()}};
    }
  }
  return j;
}

ordered_json verify_json(const VerifyArgs& args, const Verified& v, const VerifyTable& table,
                         const std::vector<Interval>& intervals) {
  const std::size_t n = v.scenes.size();
  const auto share = [n](std::size_t k) -> ordered_json {
    return n == 0 ? ordered_json(nullptr) : ordered_json(static_cast<double>(k) / n);
  };
  std::size_t collisions = 0;
  for (const VerifiedScene& s : v.scenes) collisions += is_collision(s.gt);

  ordered_json checks = ordered_json::object();
  for (const Criterion& c : kCriteria) {
    std::vector<std::string> failing;
    for (std::size_t i = 0; i < n; ++i) {
      if (!passes(c, v.checks[i])) failing.push_back(v.scenes[i].id);
    }
    checks[c.key] = {{"description", c.description},
                     {"passed", n - failing.size()},
                     {"failed", failing.size()},
                     {"share_passed", share(n - failing.size())},
                     {"failing", failing}};
  }
  ordered_json totals = ordered_json::object();
  for (std::size_t j = 0; j < intervals.size(); ++j) {
    totals[kIntervalNames[j]] = {
        {"point", intervals[j].point}, {"lo", intervals[j].lo}, {"hi", intervals[j].hi}};
  }
  return {
      {"scenes", n},
      {"gt_collision", {{"yes", collisions}, {"no", n - collisions}}},
      {"checks", checks},
      {"table", table_json(table)},
      {"bootstrap",
       {{"method", "percentile"},
        {"level", args.bootstrap.level},
        {"resamples", args.bootstrap.resamples},
        {"seed", args.bootstrap.seed},
        {"statistic", "Total collisions (L0 + L1 + L2) over all scenes"},
        {"intervals", totals}}},
      {"kernel", args.options.kernel == risk::Kernel::kFast ? "fast" : "reference"},
      {"model", args.model ? args.model->string() : std::string("<default model>")},
  };
}

void write_text(const fs::path& file, const std::string& text) {
  AtomicFile out(file);
  out.stream() << text;
  out.commit();
}

// DIR/table.png by scripts/plot_table.py; a missing interpreter or script skips it, a
// failing one is a warning.
void plot_table(const VerifyArgs& args) {
  if (!args.plot_script || !fs::exists(kPython) || !fs::exists(*args.plot_script)) {
    spdlog::debug("verify: no {} or plot script, table.png not drawn", kPython);
    return;
  }
  const fs::path log = args.out / ".plot_table.log";
  try {
    const ChildExit exit =
        run_child({kPython, args.plot_script->string(), args.out.string()}, log);
    if (!exit.ok()) {
      spdlog::warn("verify: {} failed ({}), no table.png:\n{}", args.plot_script->string(),
                   exit.describe(), file_text(log));
    }
  } catch (const std::exception& e) {
    spdlog::warn("verify: cannot run {}: {}", args.plot_script->string(), e.what());
  }
  std::error_code ignored;
  fs::remove(log, ignored);
}

}  // namespace

const std::string& checks_csv_header() {
  static const std::string header =
      "scene_id,gt_severity,logged_severity,nrm_severity,most_probable,most_severe,fc,"
      "p_L0,p_L1,p_L2,p_none,check1,check2,check3,most_probable_is_gt,most_severe_is_gt,"
      "conflict_type";
  return header;
}

std::string run_verify(const VerifyArgs& args) { return verify_and_write(args).text; }

VerifyOutcome verify_and_write(const VerifyArgs& args) {
  const fs::path* model = args.model ? &*args.model : nullptr;
  const fs::path* meta = args.meta ? &*args.meta : nullptr;
  require_not_an_input(args.out,
                       {"checks.csv", "table.csv", "table.txt", "verify.json", "table.png",
                        ".plot_table.log"},
                       "--out", {&args.scenes, meta, model});
  const Verified v = score_labelled(args);
  const VerifyTable table = build_table(v.scenes);
  const std::vector<Interval> intervals = total_intervals(v.scenes, args.bootstrap);

  std::error_code error;
  fs::create_directories(args.out, error);
  if (error) {
    throw std::runtime_error("cannot create output directory " + args.out.string() + ": " +
                             error.message());
  }
  write_checks_csv(args.out / "checks.csv", v);
  {
    AtomicFile csv(args.out / "table.csv");
    write_table_csv(csv.stream(), table);
    csv.commit();
  }
  const std::string table_and_intervals =
      table_text(table) + '\n' + intervals_text(intervals, args.bootstrap);
  write_text(args.out / "table.txt", table_and_intervals);
  VerifyOutcome outcome{checks_text(v) + '\n' + table_and_intervals,
                        verify_json(args, v, table, intervals)};
  write_summary_json(args.out / "verify.json", outcome.summary);
  plot_table(args);
  return outcome;
}

}  // namespace fraccol::sumo_bridge
