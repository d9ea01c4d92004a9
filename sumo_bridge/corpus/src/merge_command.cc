#include "fraccol/corpus/merge_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <fstream>
#include <set>
#include <string_view>

#include <nlohmann/json.hpp>

#include "fraccol/risk/csv.h"
#include "fraccol/risk/error.h"
#include "fraccol/common/atomic_file.h"
#include "fraccol/corpus/results_csv.h"
#include "fraccol/corpus/run_outputs.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using risk::InputError;
using risk::Level;
namespace csv = risk::csv;

std::string runs_csv_row(const std::string& run_id, const RunLabels& labels,
                         const RunSummary* summary) {
  std::string row = fmt::format("{},{},{},{},{},{},{},", csv_cell(run_id), csv_cell(labels.scenario),
                                csv_cell(labels.release),
                                labels.seed ? std::to_string(*labels.seed) : std::string(),
                                csv_cell(labels.network), csv_cell(labels.demand),
                                csv_cell(labels.mix));
  if (!summary) return row + "failed,,,,,";
  const risk::LevelSums& fc = summary->fc();
  return row + fmt::format("ok,{},{},{},{},{}", summary->conflicts(), format_number(fc[Level::kL0]),
                           format_number(fc[Level::kL1]), format_number(fc[Level::kL2]),
                           format_number(fc.total()));
}

// The labels of a runs.csv (RFC 4180, as every CSV of the project is read), added to
// `labels` where a run has none yet.
void read_runs_csv(const fs::path& file, std::map<std::string, RunLabels>& labels) {
  enum : std::size_t { kRunId, kScenario, kRelease, kSeed, kNetwork, kDemand, kMix };
  static constexpr std::array<csv::Column, 13> kColumns = {{
      {"run_id"}, {"scenario"}, {"release"}, {"seed"}, {"network"}, {"demand"}, {"mix"},
      {"status"}, {"conflicts"}, {"fc_L0"}, {"fc_L1"}, {"fc_L2"}, {"fc_total"}}};
  std::ifstream in = csv::open_input(file, file.string());
  csv::Reader reader(in, file.string());
  const csv::Header header = csv::read_header(
      reader, kColumns, "not a runs.csv: the header must be '" + runs_csv_header() + "'");
  csv::Record record;
  while (reader.next(record)) {
    const csv::Row row(header, record);
    auto text = [&](std::size_t column) { return std::string(row.text(column)); };
    RunLabels l{text(kScenario), text(kRelease), std::nullopt, text(kNetwork), text(kDemand),
                text(kMix)};
    if (const std::optional<std::string_view> seed = row.optional_text(kSeed)) {
      std::uint64_t value = 0;
      const auto [end, ec] = std::from_chars(seed->data(), seed->data() + seed->size(), value);
      if (ec != std::errc() || end != seed->data() + seed->size()) {
        row.fail(kSeed, fmt::format("'{}' is not a seed", *seed));
      }
      l.seed = value;
    }
    labels.emplace(text(kRunId), std::move(l));
  }
}

// What an input directory's summary.json says beyond its corpus: the sweep's name and the
// runs that failed (a run directory's summary has neither).
struct InputSummary {
  std::optional<std::string> name;
  std::vector<FailedRun> failed;
};

InputSummary read_input_summary(const fs::path& file) {
  InputSummary s;
  if (!fs::exists(file)) return s;
  std::ifstream in(file);
  ordered_json doc;
  try {
    doc = ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), 0, "", std::string("not JSON: ") + e.what());
  }
  if (!doc.is_object()) throw InputError(file.string(), 0, "", "not a JSON object");
  if (doc.contains("name") && doc["name"].is_string() && doc.contains("failed_runs")) {
    s.name = doc["name"].get<std::string>();
  }
  if (!doc.contains("failed_runs")) return s;
  const ordered_json& failed = doc["failed_runs"];
  if (!failed.is_array()) throw InputError(file.string(), 0, "failed_runs", "must be an array");
  for (const ordered_json& f : failed) {
    if (!f.is_object() || !f.contains("run_id") || !f["run_id"].is_string() ||
        !f.contains("message") || !f["message"].is_string()) {
      throw InputError(file.string(), 0, "failed_runs",
                       "each entry must be {\"run_id\": text, \"message\": text}");
    }
    s.failed.push_back({f["run_id"].get<std::string>(), f["message"].get<std::string>()});
  }
  return s;
}

}  // namespace

const std::string& runs_csv_header() {
  static const std::string header =
      "run_id,scenario,release,seed,network,demand,mix,status,conflicts,fc_L0,fc_L1,fc_L2,"
      "fc_total";
  return header;
}

SweepTotals write_sweep_outputs(const SweepParts& parts, const fs::path& dir) {
  SweepTotals totals;
  const fs::path corpus_file = dir / "corpus.sqlite";
  totals.duplicates = merge_corpora(parts.corpora, corpus_file).duplicates;

  // Every conflict in (run_id, scene_id) order, into the sweep's aggregate and its run's.
  std::map<std::string, std::string> rows;  // run_id → runs.csv row
  RunSummary all;
  double sim_seconds = 0, ads_distance_km = 0;
  const Corpus corpus(corpus_file, Corpus::Mode::kReadOnly);
  for (const RunInfo& run : corpus.runs()) {
    RunSummary one;
    for (const ConflictRecord& r : corpus.conflicts(run.run_id, Corpus::Detail::kWithoutSamples)) {
      one.add(r);
      all.add(r);
    }
    sim_seconds += run.sim_seconds;
    ads_distance_km += run.ads_distance_km;
    const auto labelled = parts.labels.find(run.run_id);
    RunLabels labels = labelled == parts.labels.end() ? RunLabels{} : labelled->second;
    labels.scenario = run.scenario;
    labels.release = run.release;
    labels.seed = run.seed;
    rows[run.run_id] = runs_csv_row(run.run_id, labels, &one);
    ++totals.done;
  }
  std::vector<FailedRun> failed = parts.failed;
  std::sort(failed.begin(), failed.end(),
            [](const FailedRun& a, const FailedRun& b) { return a.run_id < b.run_id; });
  ordered_json failed_json = ordered_json::array();
  for (const FailedRun& f : failed) {
    failed_json.push_back({{"run_id", f.run_id}, {"message", f.message}});
    const auto labelled = parts.labels.find(f.run_id);
    rows[f.run_id] =
        runs_csv_row(f.run_id, labelled == parts.labels.end() ? RunLabels{} : labelled->second,
                     nullptr);
  }
  totals.failed = failed.size();
  totals.conflicts = all.conflicts();
  totals.fc = all.fc();

  ordered_json summary = {{"name", parts.name},
                          {"runs", totals.done + totals.failed},
                          {"done", totals.done},
                          {"failed", totals.failed},
                          {"failed_runs", failed_json}};
  summary.update(all.conflicts_json());
  summary["sim_seconds"] = sim_seconds;
  summary["ads_distance_km"] = ads_distance_km;
  write_summary_json(dir / "summary.json", summary);

  AtomicFile csv(dir / "runs.csv");
  csv.stream() << runs_csv_header() << '\n';
  for (const auto& [run_id, row] : rows) csv.stream() << row << '\n';
  csv.commit();
  return totals;
}

void print_sweep_totals(std::ostream& out, const std::string& name, const SweepTotals& t) {
  out << fmt::format("{}: {} runs ({} done, {} failed), {} conflicts\n", name, t.done + t.failed,
                     t.done, t.failed, t.conflicts);
  out << fmt::format("fractional collisions: L0 {:.3f}  L1 {:.3f}  L2 {:.3f}  total {:.3f}\n",
                     t.fc[Level::kL0], t.fc[Level::kL1], t.fc[Level::kL2], t.fc.total());
}

void run_merge(const MergeArgs& args, std::ostream& out) {
  SweepParts parts;
  std::set<std::string> names;
  std::map<std::string, fs::path> complete;                 // run_id → first dir holding it
  std::map<std::string, std::pair<FailedRun, fs::path>> failed;  // run_id → first failure
  std::vector<std::string> notes;
  for (const fs::path& dir : args.dirs) {
    const fs::path corpus = dir / "corpus.sqlite";
    if (!fs::is_regular_file(corpus)) {
      throw InputError(dir.string(), 0, "",
                       "no corpus.sqlite: not a run, sweep or merge directory (an unfinished "
                       "sweep? complete it with `fraccol sweep --resume`)");
    }
    if (fs::exists(args.out) && fs::equivalent(dir, args.out)) {
      throw InputError(args.out.string(), 0, "--out", "is also one of the inputs");
    }
    parts.corpora.push_back(corpus);
    for (const RunInfo& run : Corpus(corpus, Corpus::Mode::kReadOnly).runs()) {
      complete.emplace(run.run_id, dir);
    }
    InputSummary summary = read_input_summary(dir / "summary.json");
    if (summary.name) names.insert(*summary.name);
    for (FailedRun& f : summary.failed) {
      const auto [at, inserted] = failed.try_emplace(f.run_id, std::move(f), dir);
      if (!inserted) {
        notes.push_back(fmt::format("failed run {} given twice ({} and {}); counted once",
                                    at->first, at->second.second.string(), dir.string()));
      }
    }
    if (fs::exists(dir / "runs.csv")) read_runs_csv(dir / "runs.csv", parts.labels);
  }
  for (auto& [run_id, f] : failed) {
    const auto ok = complete.find(run_id);
    if (ok != complete.end()) {
      notes.push_back(fmt::format("run {} failed in {} but is complete in {}; counted as done",
                                  run_id, f.second.string(), ok->second.string()));
      continue;
    }
    parts.failed.push_back(std::move(f.first));
  }
  for (const std::string& name : names) parts.name += (parts.name.empty() ? "" : "+") + name;

  fs::create_directories(args.out);
  const SweepTotals totals = write_sweep_outputs(parts, args.out);
  for (const DuplicateRun& d : totals.duplicates) {
    out << fmt::format("run {} given twice ({} and {}); counted once\n", d.run_id,
                       d.first.parent_path().string(), d.second.parent_path().string());
  }
  for (const std::string& note : notes) out << note << '\n';
  if (totals.failed > 0) {
    out << fmt::format("{} of {} runs failed (listed in {})\n", totals.failed,
                       totals.done + totals.failed, (args.out / "summary.json").string());
  }
  print_sweep_totals(out, parts.name.empty() ? args.out.string() : parts.name, totals);
}

}  // namespace fraccol::sumo_bridge
