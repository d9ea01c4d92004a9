#include "fraccol/offline/score_command.h"

#include <algorithm>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "fraccol/risk/aggregate.h"
#include "fraccol/risk/behaviour_model.h"
#include "fraccol/risk/conflict_analysis.h"
#include "fraccol/risk/error.h"
#include "fraccol/risk/measurement_noise.h"
#include "fraccol/risk/scene_reader.h"
#include "fraccol/common/atomic_file.h"
#include "fraccol/corpus/results_csv.h"
#include "fraccol/corpus/run_outputs.h"
#include "fraccol/offline/in_order_pool.h"

namespace fraccol::sumo_bridge {
namespace {

using risk::InputError;

// Index of the agent called `id` in the scene; InputError at the meta row otherwise.
int agent_index(const risk::Scene& scene, const std::string& id, const std::string& meta_file,
                std::size_t line, const char* field) {
  for (int i = 0; i < 2; ++i) {
    if (scene.agents[i].id == id) return i;
  }
  throw InputError(meta_file, line, field,
                   "agent '" + id + "' is not in scene '" + scene.id + "' (agents '" +
                       scene.agents[0].id + "', '" + scene.agents[1].id + "')");
}

risk::AnalysisOverrides overrides_of(const risk::Scene& scene, const risk::SceneMeta* meta,
                                     const std::string& meta_file) {
  risk::AnalysisOverrides o;
  if (!meta) return o;
  o.initiator = meta->initiator;
  o.responder = meta->responder;
  o.por = meta->por;
  o.type = meta->conflict_type;
  if (o.initiator) agent_index(scene, *o.initiator, meta_file, meta->line, "initiator");
  if (o.responder) agent_index(scene, *o.responder, meta_file, meta->line, "responder");
  if (o.initiator && o.responder && *o.initiator == *o.responder) {
    throw InputError(meta_file, meta->line, "responder",
                     "initiator and responder are the same agent '" + *o.initiator + "'");
  }
  return o;
}

risk::ConflictCase make_case(risk::Scene&& scene, const risk::ConflictAnalysis& analysis) {
  risk::ConflictCase c;
  c.scene_id = std::move(scene.id);
  c.initiator = std::move(scene.agents[analysis.initiator]);
  c.responder = std::move(scene.agents[1 - analysis.initiator]);
  c.por = analysis.por;
  c.type = analysis.type;
  return c;
}

// Beyond this median angle between a log's motion and its heading (measurement_noise.h) the
// heading column does not describe the motion: noise of a few centimetres gives a few
// degrees, a heading in degrees tens.
constexpr double kHeadingDisagreement = 30 * std::numbers::pi / 180;

constexpr const char* kRolloutsHeader = "scene_id,hrt,jerk,decel,weight,level,t_contact,delta_v";

// One --rollouts row per grid point of the scene (ScoreArgs::rollouts); format_number
// prints an infinite HRT (never reacts) as `inf`.
void write_rollout_rows(std::ostream& out, const std::string& scene_id,
                        const risk::ConflictScore& score) {
  for (const risk::ScoredRollout& r : score.rollouts) {
    const risk::RolloutOutcome& o = r.outcome;
    out << csv_cell(scene_id) << ',' << format_number(r.hrt) << ','
        << format_number(r.reaction.jerk) << ',' << format_number(r.reaction.decel) << ','
        << format_number(r.reaction.weight) << ',' << risk::to_string(o.level) << ','
        << (o.collision ? format_number(o.t_contact) : "") << ','
        << format_number(std::max(o.delta_v[0], o.delta_v[1])) << '\n';
  }
}

// The scene's meta row, which `fraccol verify` needs with a gt_severity.
void require_gt(const risk::Scene& scene, const risk::SceneMeta* meta, const std::string& meta_file) {
  if (!meta) {
    throw InputError(meta_file, 0, "gt_severity",
                     "no meta row for scene '" + scene.id + "'; verification needs its gt_severity");
  }
  if (!meta->gt_severity) {
    throw InputError(meta_file, meta->line, "gt_severity",
                     "scene '" + scene.id + "' has no gt_severity (one of L0, L1, L2, none)");
  }
}

}  // namespace

risk::BehaviourModel load_model(const std::optional<std::filesystem::path>& file) {
  return file ? risk::load_behaviour_model(*file)
              : risk::parse_behaviour_model(risk::default_model_yaml(), "<default model>");
}

namespace {

// One scene as scored, with what its scoring noticed (logged in file order when delivered).
struct ScoredScene {
  risk::ConflictCase conflict;
  risk::ConflictScore score;
  const risk::SceneMeta* meta = nullptr;
  std::size_t smoothed = 0;         ///< agents whose logs were smoothed
  std::vector<std::string> debug;   ///< --verbose lines
};

// What a scene needs after it is read: the noise checks, the analysis (with its meta row)
// and the score. Runs on a pool thread: touches nothing but its scene and const inputs.
ScoredScene score_scene(risk::Scene&& scene, const risk::SceneMeta* m, const risk::BehaviourModel& model,
                        const ScoreInputs& inputs, const std::string& scenes_file,
                        const std::string& meta_file) {
  ScoredScene out;
  out.meta = m;
  const bool debug = spdlog::should_log(spdlog::level::debug);
  const std::size_t first_line = scene.first_line;
  // A log with measurement noise is analysed and scored smoothed (README "Noisy logs");
  // one whose heading is not its direction of travel is bad input.
  for (risk::Trajectory& agent : scene.agents) {
    if (const std::optional<double> off = risk::heading_disagreement(agent, kHeadingDisagreement)) {
      throw InputError(scenes_file, first_line, "heading",
                       fmt::format("scene '{}', agent '{}': its positions move at a median "
                                   "{:.0f}° to the direction its heading and speed give; the "
                                   "heading is the direction of travel in radians, "
                                   "counter-clockwise from +x, and the speed is negative when "
                                   "reversing (a heading in degrees or as a compass bearing, "
                                   "or an unsigned speed, can give this)",
                                   scene.id, agent.id, *off * 180 / std::numbers::pi));
    }
    if (std::optional<risk::Trajectory> smooth = risk::denoised_for_analysis(agent)) {
      if (debug) {  // the estimate again, for --verbose only
        const risk::NoiseEstimate noise = risk::estimate_noise(agent);
        out.debug.push_back(fmt::format("scene {}: agent {} smoothed (noise: sideways {:.3g} m, "
                                        "heading {:.3g} rad, speed {:.3g} m/s)", scene.id, agent.id,
                                        noise.kinematic, noise.heading, noise.speed));
      }
      agent = std::move(*smooth);
      ++out.smoothed;
    }
  }
  const risk::ConflictAnalysis analysis =
      risk::analyse_conflict(scene.agents[0], scene.agents[1], overrides_of(scene, m, meta_file),
                             m ? m->context : risk::SceneContext{});
  out.conflict = make_case(std::move(scene), analysis);
  if (const std::string why = risk::por_outside_logs(out.conflict); !why.empty()) {
    // Only a given PoR can be outside the logs (an inferred one never is) — or an
    // initiator whose log starts after the PoR.
    if (m && m->por) throw InputError(meta_file, m->line, "por", "scene '" + out.conflict.scene_id + "': " + why);
    throw InputError(scenes_file, first_line, "t", "scene '" + out.conflict.scene_id + "': " + why);
  }
  out.score = risk::score_conflict(out.conflict, model, inputs.options, inputs.keep_rollouts);
  if (debug) out.debug.push_back(fmt::format("scene {}: fc {:.4f}", out.conflict.scene_id, out.score.pmf.fc()));
  return out;
}

}  // namespace

void score_scenes(const ScoreInputs& inputs, const ScoredSceneVisitor& visit) {
  const risk::BehaviourModel model = load_model(inputs.model);
  const std::string meta_file = inputs.meta ? inputs.meta->string() : std::string();
  const std::map<std::string, risk::SceneMeta> meta =
      inputs.meta ? risk::read_meta(*inputs.meta) : std::map<std::string, risk::SceneMeta>{};
  std::size_t meta_used = 0, scenes = 0, smoothed = 0;
  risk::SceneReader reader(inputs.scenes);
  const std::string& scenes_file = reader.file_name();
  InOrderPool<ScoredScene> pool(inputs.threads, [&](ScoredScene&& s) {
    for (const std::string& line : s.debug) spdlog::debug("{}", line);
    ++scenes;
    smoothed += s.smoothed;
    visit(s.conflict, s.score, s.meta);
  });
  while (true) {
    // Read and checked here, in file order; an error is reported after the scenes before it.
    std::optional<std::pair<risk::Scene, const risk::SceneMeta*>> next = pool.in_order([&] {
      std::optional<std::pair<risk::Scene, const risk::SceneMeta*>> read;
      std::optional<risk::Scene> scene = reader.next();
      if (!scene) return read;
      const auto it = meta.find(scene->id);
      const risk::SceneMeta* m = it == meta.end() ? nullptr : &it->second;
      if (inputs.require_gt) require_gt(*scene, m, meta_file);
      read.emplace(std::move(*scene), m);
      return read;
    });
    if (!next) break;
    meta_used += next->second != nullptr;
    pool.submit([&, job = std::move(*next)]() mutable {
      return score_scene(std::move(job.first), job.second, model, inputs, scenes_file, meta_file);
    });
  }
  pool.finish();
  if (meta_used < meta.size()) {
    // Scene ids are unique (the reader rejects a repeated one), so some row went unused.
    for (const auto& [id, row] : meta) {
      if (!reader.has_seen(id)) {
        throw InputError(meta_file, row.line, "scene_id",
                         "meta row for scene '" + id + "', which is not in " + reader.file_name());
      }
    }
  }
  if (smoothed > 0) {
    spdlog::warn("{} of {} agents' logs have measurement noise (their positions move more than "
                 "{} m sideways of their own heading); they were analysed and scored smoothed "
                 "(README \"Noisy logs\"; --verbose lists them)",
                 smoothed, 2 * scenes, risk::kNoisyPosition);  // two agents a scene (the reader's rule)
  }
}

std::string run_score(const ScoreArgs& args) {
  const std::filesystem::path* model = args.model ? &*args.model : nullptr;
  const std::filesystem::path* meta = args.meta ? &*args.meta : nullptr;
  require_not_an_input(args.out, "--out", {&args.scenes, meta, model});
  if (args.rollouts) require_not_an_input(*args.rollouts, "--rollouts", {&args.scenes, meta, model, &args.out});
  AtomicFile out(args.out);
  out.stream() << results_header() << '\n';
  std::optional<AtomicFile> rollouts;
  if (args.rollouts) {
    rollouts.emplace(*args.rollouts);
    rollouts->stream() << kRolloutsHeader << '\n';
  }
  ScoreInputs inputs = args;
  inputs.keep_rollouts = rollouts.has_value();
  risk::ScoreTotals totals;
  score_scenes(inputs, [&](const risk::ConflictCase& conflict, const risk::ConflictScore& score,
                           const risk::SceneMeta* meta) {
    const std::optional<risk::Level> gt = meta ? meta->gt_severity : std::nullopt;
    write_result_row(out.stream(), conflict, score, gt);
    if (rollouts) write_rollout_rows(rollouts->stream(), conflict.scene_id, score);
    totals.add(score, gt);
  });
  out.commit();
  if (rollouts) rollouts->commit();

  nlohmann::ordered_json summary = {
      {"scenes", totals.conflicts},
      {"fc", levels_json(totals.fractional)},
      {"p_none", totals.fractional[risk::Level::kNone]},
      {"p_unresolved", totals.unresolved},
      {"nrm", levels_json(totals.no_reaction)},
      {"logged", levels_json(totals.logged)},
      {"kernel", args.options.kernel == risk::Kernel::kFast ? "fast" : "reference"},
      {"results", args.out.string()},
  };
  if (args.rollouts) summary["rollouts"] = args.rollouts->string();
  if (totals.labelled > 0) summary["gt"] = levels_json(totals.ground_truth);
  return summary.dump(2);
}

}  // namespace fraccol::sumo_bridge
