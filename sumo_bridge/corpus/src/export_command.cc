#include "fraccol/corpus/export_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "fraccol/risk/error.h"
#include "fraccol/common/atomic_file.h"
#include "fraccol/corpus/corpus.h"
#include "fraccol/corpus/results_csv.h"

namespace fraccol::sumo_bridge {
namespace {

using risk::InputError;

constexpr std::string_view kCorpusFile = "corpus.sqlite";
constexpr std::string_view kScenesHeader =
    "scene_id,agent_id,agent_type,t,x,y,heading,speed,length,width,mass";
constexpr std::string_view kMetaHeader =
    "scene_id,initiator,responder,por,conflict_type,gt_severity,"
    "link_dir_1,link_state_1,crossing_1,link_dir_2,link_state_2,crossing_2";

// 17 significant digits: the shortest precision that reads back as the same double.
std::string exact(double value) { return fmt::format("{:.17g}", value); }


}  // namespace

std::string_view scenes_csv_header() { return kScenesHeader; }
std::string_view meta_csv_header() { return kMetaHeader; }

void write_scene_rows(std::ostream& out, const std::string& scene_id, const risk::Trajectory& t) {
  const std::string fixed = ',' + csv_cell(t.id) + ',' + std::string(risk::to_string(t.type));
  const std::string body = ',' + exact(t.length) + ',' + exact(t.width) + ',' +
                           (t.mass ? exact(*t.mass) : std::string());
  for (const risk::AgentState& s : t.samples) {
    out << csv_cell(scene_id) << fixed << ',' << exact(s.t) << ',' << exact(s.x) << ',' << exact(s.y) << ','
        << exact(s.heading) << ',' << exact(s.speed) << body << '\n';
  }
}

void write_meta_row(std::ostream& out, const std::string& scene_id, const risk::ConflictCase& c,
                    std::optional<risk::Level> gt_severity, const risk::SceneContext& context) {
  out << csv_cell(scene_id) << ',' << csv_cell(c.initiator.id) << ',' << csv_cell(c.responder.id) << ','
      << exact(c.por) << ',' << risk::to_string(c.type) << ','
      << (gt_severity ? risk::to_string(*gt_severity) : "");
  for (const std::optional<risk::RoadContext>& agent : context) {
    if (!agent) {
      out << ",,,";
      continue;
    }
    out << ',' << csv_cell(agent->link_dir) << ',' << csv_cell(agent->link_state) << ','
        << (agent->at_crossing ? "1" : "0");
  }
  out << '\n';
}

namespace {

std::vector<std::string> run_ids(const Corpus& corpus) {
  std::vector<std::string> ids;
  for (const RunInfo& run : corpus.runs()) ids.push_back(run.run_id);
  return ids;
}

// The runs to export: all, or the one named by --run (which must exist).
std::vector<std::string> selected_runs(const std::vector<std::string>& all,
                                       const std::optional<std::string>& run_id,
                                       const std::string& corpus_file) {
  if (!run_id) return all;
  if (std::find(all.begin(), all.end(), *run_id) != all.end()) return {*run_id};
  constexpr std::size_t kListed = 10;
  std::string listed;
  for (std::size_t i = 0; i < std::min(all.size(), kListed); ++i) {
    listed += (i ? ", " : "") + all[i];
  }
  if (all.size() > kListed) listed += ", …";
  throw InputError("", 0, "--run",
                   "run '" + *run_id + "' is not in " + corpus_file +
                       " (runs: " + (listed.empty() ? "none" : listed) + ")");
}

}  // namespace

ConflictFilter parse_export_filter(const ExportArgs& args) {
  ConflictFilterText text;
  if (args.type) text.types = {*args.type};
  if (args.role) text.roles = {*args.role};
  text.min_fc = args.min_fc;
  text.level = args.level;
  return parse_conflict_filter(text);
}

std::size_t run_export(const ExportArgs& args) {
  const ConflictFilter filter = parse_export_filter(args);
  const std::filesystem::path file = args.dir / kCorpusFile;
  require_not_an_input(args.scenes, "--scenes", {&file});
  require_not_an_input(args.meta, "--meta", {&file, &args.scenes});
  const Corpus corpus = open_corpus_in(args.dir);
  const std::vector<std::string> all = run_ids(corpus);
  const std::vector<std::string> runs = selected_runs(all, args.run_id, file.string());
  const bool prefixed = !args.run_id && all.size() > 1;

  AtomicFile scenes(args.scenes);
  AtomicFile meta(args.meta);
  scenes.stream() << kScenesHeader << '\n';
  meta.stream() << kMetaHeader << '\n';
  std::size_t exported = 0;
  for (const std::string& run : runs) {
    for (const ConflictRecord& r : corpus.conflicts(run)) {
      if (!filter.keeps(r)) continue;
      const std::string scene_id = prefixed ? run + '/' + r.scene_id : r.scene_id;
      write_scene_rows(scenes.stream(), scene_id, r.conflict.initiator);
      write_scene_rows(scenes.stream(), scene_id, r.conflict.responder);
      write_meta_row(meta.stream(), scene_id, r.conflict, std::nullopt,
                     {road_context(r.initiator_context), road_context(r.responder_context)});
      ++exported;
    }
  }
  scenes.commit();
  meta.commit();
  return exported;
}

}  // namespace fraccol::sumo_bridge
