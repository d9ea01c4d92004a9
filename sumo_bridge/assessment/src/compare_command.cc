#include "fraccol/assessment/compare_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <string_view>
#include <tuple>
#include <utility>

#include "fraccol/risk/error.h"
#include "fraccol/risk/nearest_names.h"
#include "fraccol/common/atomic_file.h"
#include "fraccol/corpus/corpus.h"
#include "fraccol/corpus/run_outputs.h"
#include "fraccol/assessment/prior_comparison.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using risk::InputError;

constexpr std::array<std::string_view, 4> kLevelNames = {"L0", "L1", "L2", "total"};
constexpr std::size_t kConflictsShown = 10;

using PairKey = std::pair<std::string, std::uint64_t>;  // (scenario, seed)

std::string key_text(const PairKey& key) {
  return fmt::format("{} seed {}", key.first, key.second);
}

std::string release_names(const std::vector<RunFc>& runs) {
  std::set<std::string> names;
  for (const RunFc& r : runs) names.insert(r.release);
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + (n.empty() ? "(none)" : n);
  return out;
}

std::map<PairKey, const RunFc*> by_key(const std::vector<RunFc>& runs, const std::string& side) {
  std::map<PairKey, const RunFc*> out;
  for (const RunFc& run : runs) {
    const auto [it, fresh] = out.emplace(PairKey{run.scenario, run.seed}, &run);
    if (!fresh) {
      throw InputError(side, 0, "",
                       fmt::format("runs '{}' and '{}' are both {}: compare needs one release "
                                   "per side; name them with --release-a and --release-b "
                                   "(releases here: {})",
                                   it->second->run_id, run.run_id, key_text(it->first),
                                   release_names(runs)));
    }
  }
  return out;
}

std::string run_list(const std::vector<const RunFc*>& runs) {
  std::string out;
  for (const RunFc* r : runs) out += (out.empty() ? "" : ", ") + r->run_id;
  return out.empty() ? "none" : out;
}

std::array<double, 4> levels_of(const risk::LevelSums& fc) {
  return {fc[risk::Level::kL0], fc[risk::Level::kL1], fc[risk::Level::kL2], fc.total()};
}

bool is_worse(const RunPair& p) {
  return std::any_of(p.difference.begin(), p.difference.end(), [](double d) { return d > 0; });
}

fs::path corpus_in(const fs::path& dir) {
  const fs::path file = dir / "corpus.sqlite";
  if (!fs::is_regular_file(file)) {
    throw InputError(dir.string(), 0, "",
                     "no corpus.sqlite here (give a run, sweep or merge directory)");
  }
  return file;
}

std::vector<std::string> releases(const std::vector<const RunFc*>& runs) {
  std::set<std::string> names;
  for (const RunFc* r : runs) names.insert(r->release.empty() ? "(none)" : r->release);
  return {names.begin(), names.end()};
}

// The runs of one side: paired ones and those left out.
std::vector<const RunFc*> side_runs(const Comparison& c, bool a) {
  std::vector<const RunFc*> runs = a ? c.only_a : c.only_b;
  for (const RunPair& p : c.pairs) runs.push_back(a ? p.a : p.b);
  return runs;
}

ordered_json side_json(const Comparison& c, bool a, const fs::path& dir) {
  const std::vector<const RunFc*> runs = side_runs(c, a);
  return {{"dir", dir.string()}, {"runs", runs.size()}, {"releases", releases(runs)}};
}

ordered_json differences_json(const std::array<double, 4>& d) {
  ordered_json out = ordered_json::object();
  for (std::size_t k = 0; k < 4; ++k) out[std::string(kLevelNames[k])] = d[k];
  return out;
}

ordered_json culprits_json(const std::vector<Culprit>& culprits) {
  ordered_json out = ordered_json::array();
  for (const Culprit& c : culprits) {
    out.push_back({{"scene_id", c.scene_id},
                   {"type", risk::to_string(c.type)},
                   {"ads_role", to_string(c.ads_role)},
                   {"fc", c.contribution}});
  }
  return out;
}

ordered_json run_ids_json(const std::vector<const RunFc*>& runs) {
  ordered_json out = ordered_json::array();
  for (const RunFc* r : runs) out.push_back(r->run_id);
  return out;
}

void print_side(std::ostream& out, const char* side, const Comparison& c, bool a,
                const fs::path& dir) {
  const std::vector<const RunFc*> runs = side_runs(c, a);
  std::string names;
  for (const std::string& r : releases(runs)) names += (names.empty() ? "" : ", ") + r;
  out << fmt::format("{}: {} ({} runs; release {})\n", side, dir.string(), runs.size(), names);
}

void print_levels(std::ostream& out, const Comparison& c, const BootstrapOptions& options) {
  out << fmt::format("fractional collisions B − A over {} pairs ({:g} % percentile bootstrap, "
                     "{} resamples, seed {}):\n",
                     c.pairs.size(), 100 * options.level, options.resamples, options.seed);
  out << fmt::format("{:<6} {:>10} {:>22} {:>10} {:>22}\n", "level", "Σ B − A", "interval",
                     "per pair", "interval");
  for (std::size_t k = 0; k < 4; ++k) {
    const LevelDifference& d = c.levels[k];
    out << fmt::format("{:<6} {:>+10.4f} [{:>+9.4f}, {:>+9.4f}] {:>+10.4f} [{:>+9.4f}, {:>+9.4f}]\n",
                       kLevelNames[k], d.sum.point, d.sum.lo, d.sum.hi, d.mean.point, d.mean.lo,
                       d.mean.hi);
  }
}

void print_worse(std::ostream& out, const Comparison& c) {
  if (c.worse.empty()) {
    out << "B is not worse than A in any pair\n";
    return;
  }
  std::size_t width = 8;
  for (std::size_t i : c.worse) width = std::max(width, c.pairs[i].b->scenario.size());
  out << fmt::format("B worse than A in {} of {} pairs, largest total difference first:\n",
                     c.worse.size(), c.pairs.size());
  out << fmt::format("{:<{}} {:>6} {:>9} {:>9} {:>9} {:>9}  {}\n", "scenario", width, "seed",
                     "ΔL0", "ΔL1", "ΔL2", "Δtotal", "run B: its conflicts (type, ADS role, fc)");
  for (std::size_t i : c.worse) {
    const RunPair* p = &c.pairs[i];
    const auto& d = p->difference;
    out << fmt::format("{:<{}} {:>6} {:>+9.4f} {:>+9.4f} {:>+9.4f} {:>+9.4f}  {}\n",
                       p->b->scenario, width, p->b->seed, d[0], d[1], d[2], d[3], p->b->run_id);
    if (!p->b->conflicts.empty()) {
      out << "    " << culprit_list(p->b->conflicts, kConflictsShown, "\n    ") << '\n';
    }
  }
}

}  // namespace

std::vector<RunFc> read_run_fcs(const fs::path& corpus_file) {
  const Corpus corpus(corpus_file, Corpus::Mode::kReadOnly);
  const BudgetGroup every_conflict;  // all conflicts, contribution fc, zeros left out
  std::vector<RunFc> out;
  for (const RunInfo& info : corpus.runs()) {
    RunFc run{info.run_id, info.scenario, info.release, info.seed, {}, {}};
    const std::vector<ConflictRecord> conflicts =
        corpus.conflicts(info.run_id, Corpus::Detail::kWithoutSamples);
    for (const ConflictRecord& r : conflicts) run.fc.add(r.score.pmf);
    run.conflicts = group_culprits(every_conflict, conflicts);
    out.push_back(std::move(run));
  }
  return out;
}

Comparison compare_runs(const std::vector<RunFc>& a, const std::vector<RunFc>& b,
                        const BootstrapOptions& options, const std::string& a_name,
                        const std::string& b_name) {
  const auto runs_a = by_key(a, a_name);
  const auto runs_b = by_key(b, b_name);
  Comparison c;
  for (const auto& [key, run] : runs_a) {
    const auto partner = runs_b.find(key);
    if (partner == runs_b.end()) {
      c.only_a.push_back(run);
      continue;
    }
    RunPair p{run, partner->second, {}};
    const auto fa = levels_of(run->fc), fb = levels_of(partner->second->fc);
    for (std::size_t k = 0; k < 4; ++k) p.difference[k] = fb[k] - fa[k];
    c.pairs.push_back(p);
  }
  for (const auto& [key, run] : runs_b) {
    if (!runs_a.count(key)) c.only_b.push_back(run);
  }
  if (c.pairs.empty()) {
    throw InputError("", 0, "",
                     fmt::format("no run of {} has a run of {} with the same scenario and seed "
                                 "(runs of {}: {}; of {}: {})",
                                 a_name, b_name, a_name, run_list(c.only_a), b_name,
                                 run_list(c.only_b)));
  }
  std::vector<std::vector<double>> columns(4);
  for (const RunPair& p : c.pairs) {
    for (std::size_t k = 0; k < 4; ++k) columns[k].push_back(p.difference[k]);
  }
  const std::vector<Interval> sums = bootstrap_sums(columns, options);
  const double n = static_cast<double>(c.pairs.size());
  for (std::size_t k = 0; k < 4; ++k) {
    c.levels[k].sum = sums[k];
    c.levels[k].mean = {sums[k].point / n, sums[k].lo / n, sums[k].hi / n};
  }
  for (std::size_t i = 0; i < c.pairs.size(); ++i) {
    if (is_worse(c.pairs[i])) c.worse.push_back(i);
  }
  std::stable_sort(c.worse.begin(), c.worse.end(), [&](std::size_t x, std::size_t y) {
    return c.pairs[x].difference[3] > c.pairs[y].difference[3];
  });
  return c;
}

ordered_json comparison_json(const Comparison& c, const CompareArgs& args) {
  ordered_json levels = ordered_json::object();
  for (std::size_t k = 0; k < 4; ++k) {
    const LevelDifference& d = c.levels[k];
    levels[std::string(kLevelNames[k])] = {{"sum", d.sum.point},     {"lo", d.sum.lo},
                                           {"hi", d.sum.hi},         {"mean", d.mean.point},
                                           {"mean_lo", d.mean.lo},   {"mean_hi", d.mean.hi}};
  }
  ordered_json worse = ordered_json::array();
  for (std::size_t i : c.worse) {
    const RunPair* p = &c.pairs[i];
    worse.push_back({{"scenario", p->b->scenario},
                     {"seed", p->b->seed},
                     {"run_a", p->a->run_id},
                     {"run_b", p->b->run_id},
                     {"fc_a", levels_json(p->a->fc)},
                     {"fc_b", levels_json(p->b->fc)},
                     {"difference", differences_json(p->difference)},
                     {"conflicts_b", culprits_json(p->b->conflicts)}});
  }
  return {{"a", side_json(c, true, args.a)},
          {"b", side_json(c, false, args.b.empty() ? args.a : args.b)},
          {"bootstrap",
           {{"resamples", args.bootstrap.resamples},
            {"seed", args.bootstrap.seed},
            {"level", args.bootstrap.level}}},
          {"pairs", c.pairs.size()},
          {"difference", levels},
          {"only_in_a", run_ids_json(c.only_a)},
          {"only_in_b", run_ids_json(c.only_b)},
          {"worse", worse}};
}

std::vector<RunFc> runs_of_release(std::vector<RunFc> runs, const std::optional<std::string>& release,
                                   const std::string& side, std::string_view option) {
  if (!release) return runs;
  std::vector<RunFc> kept;
  std::vector<std::string> names;
  for (RunFc& r : runs) {
    if (std::find(names.begin(), names.end(), r.release) == names.end()) names.push_back(r.release);
    if (r.release == *release) kept.push_back(std::move(r));
  }
  if (kept.empty()) {
    throw InputError(side, 0, std::string(option),
                     fmt::format("no run of release '{}' here (releases: {}){}", *release,
                                 release_names(runs), risk::did_you_mean(*release, names)));
  }
  return kept;
}

int run_compare(const CompareArgs& args, std::ostream& out) {
  if (args.b.empty() && (!args.release_a || !args.release_b)) {
    throw InputError("<command line>", 0, "DIR_B",
                     "give a second directory, or name the two releases of " + args.a.string() +
                         " to compare with --release-a and --release-b");
  }
  const fs::path& dir_b = args.b.empty() ? args.a : args.b;
  const std::vector<RunFc> a =
      runs_of_release(read_run_fcs(corpus_in(args.a)), args.release_a, args.a.string(),
                      "--release-a");
  const std::vector<RunFc> b =
      runs_of_release(read_run_fcs(corpus_in(dir_b)), args.release_b, dir_b.string(),
                      "--release-b");
  if (args.model && !args.prior) {
    throw InputError("<command line>", 0, "--model",
                     "--model names the model a --prior varies; give --prior too");
  }
  const Comparison c = compare_runs(a, b, args.bootstrap, args.a.string(), dir_b.string());
  std::optional<PriorComparison> prior;
  if (args.prior) {
    prior = compare_under_prior(c, corpus_in(args.a), corpus_in(dir_b), *args.prior, args.model);
  }
  print_side(out, "A", c, true, args.a);
  print_side(out, "B", c, false, dir_b);
  if (!c.only_a.empty()) out << "only in A (left out): " << run_list(c.only_a) << '\n';
  if (!c.only_b.empty()) out << "only in B (left out): " << run_list(c.only_b) << '\n';
  print_levels(out, c, args.bootstrap);
  print_worse(out, c);
  if (prior) out << prior_comparison_text(*prior);
  if (args.json) {
    nlohmann::ordered_json doc = comparison_json(c, args);
    if (prior) doc["prior"] = prior_comparison_json(*prior);
    write_summary_json(*args.json, doc);
  }
  return 0;
}

}  // namespace fraccol::sumo_bridge
