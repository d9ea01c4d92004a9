#include "fraccol/report/report_command.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "fraccol/risk/error.h"
#include "fraccol/common/child_process.h"
#include "fraccol/common/file_text.h"
#include "fraccol/corpus/corpus.h"
#include "fraccol/corpus/export_command.h"
#include "fraccol/offline/score_command.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kLogTail = 4000;  // characters of report.py's output in an error

// The fc of the top-th conflict by fc (the smallest fc the report keeps), or nullopt to keep
// every conflict: the corpus holds no more than `top`, or the top-th has fc 0. A query on
// the conflicts table alone: loading the corpus (trajectories and all) is what export does.
std::optional<double> top_fc(const fs::path& corpus, int top) {
  const std::optional<double> fc = ranked_fc(corpus, top);
  // A PMF's rounding can put fc a few ulps above 1, which export's --min-fc refuses.
  return fc && *fc > 0 ? std::optional<double>(std::min(*fc, 1.0)) : std::nullopt;
}

std::string tail_of(const fs::path& file) {
  const std::string all = file_text(file);
  return all.size() <= kLogTail ? all : "…" + all.substr(all.size() - kLogTail);
}

// DIR/report/{scenes,meta,results,rollouts}.csv for the conflicts of largest fc.
void export_and_score(const ReportArgs& args, const fs::path& corpus, const fs::path& out) {
  ExportArgs exp;
  exp.dir = args.dir;
  exp.scenes = out / "scenes.csv";
  exp.meta = out / "meta.csv";
  exp.min_fc = top_fc(corpus, args.top);
  ScoreArgs score;
  score.out = out / "results.csv";
  score.rollouts = out / "rollouts.csv";
  if (run_export(exp) == 0) {  // nothing to score; no per-conflict figures
    fs::remove(score.out);
    fs::remove(*score.rollouts);
    return;
  }

  score.scenes = exp.scenes;
  score.meta = exp.meta;
  score.model = args.model;
  run_score(score);
}

}  // namespace

fs::path run_report(const ReportArgs& args) {
  const fs::path corpus = args.dir / "corpus.sqlite";
  const bool has_corpus = fs::is_regular_file(corpus);
  if (!has_corpus && !fs::is_regular_file(args.dir / "table.csv") &&
      !fs::is_regular_file(args.dir / "calibration.json") &&
      !fs::is_regular_file(args.dir / "sensitivity.json")) {
    throw risk::InputError(args.dir.string(), 0, "",
                           "nothing to report: DIR must be a run or sweep directory (with a "
                           "corpus.sqlite) or a `fraccol verify` output (with a table.csv) "
                           "or a `fraccol calibrate` output (with a calibration.json) or a "
                           "`fraccol sensitivity` output (with a sensitivity.json)");
  }
  if (args.top < 1) {
    throw risk::InputError("", 0, "--top", "must be at least 1, got " + std::to_string(args.top));
  }
  const fs::path out = args.dir / "report";
  fs::create_directories(out);
  if (has_corpus) export_and_score(args, corpus, out);

  const fs::path log = out / "report.log";
  const fs::path html = args.dir / "report.html";
  fs::remove(log);
  fs::remove(html);
  const fs::path script = args.source_dir / "scripts" / "report" / "report.py";
  const ChildExit exit = run_child(
      {args.python.string(), script.string(), args.dir.string(), "--top", std::to_string(args.top)},
      log);
  if (!exit.ok()) {
    throw std::runtime_error(script.string() + " failed (" + exit.describe() + "):\n" +
                             tail_of(log));
  }
  if (!fs::is_regular_file(html)) {
    throw std::runtime_error(script.string() + " wrote no " + html.string());
  }
  return html;
}

}  // namespace fraccol::sumo_bridge
