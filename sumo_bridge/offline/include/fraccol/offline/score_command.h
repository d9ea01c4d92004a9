#pragma once
// `fraccol score`: offline scoring of a scene file into RESULTS.csv (README "Formats"), and
// the scene loop it shares with `fraccol verify` (read a scene, apply its meta row, score it).
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "fraccol/risk/conflict.h"
#include "fraccol/risk/rollout_kernel.h"
#include "fraccol/risk/scene_reader.h"
#include "fraccol/risk/scorer.h"

namespace fraccol::sumo_bridge {

/// What the scene loop reads and how it scores.
struct ScoreInputs {
  std::filesystem::path scenes;
  std::optional<std::filesystem::path> meta;
  std::optional<std::filesystem::path> model;  ///< nullopt: the embedded default model
  risk::ScoreOptions options;
  /// Every scene needs a meta row with gt_severity (`fraccol verify`); checked before the
  /// scene is scored.
  bool require_gt = false;
  bool keep_rollouts = false;  ///< fill ConflictScore::rollouts (every grid point's outcome)
  /// Scenes scored at once (in_order_pool.h); the visitor still sees them in file order, so
  /// outputs are the same for any number.
  int threads = 1;
};

struct ScoreArgs : ScoreInputs {
  std::filesystem::path out;
  /// Also write every rollout to this CSV: scene_id,hrt,jerk,decel,weight,level,t_contact,
  /// delta_v, one row per grid point of each scene.
  std::optional<std::filesystem::path> rollouts;
  bool json = false;  ///< print the JSON summary on stdout
};

/// The model file, or the embedded default model when nullopt; InputError on a bad file.
risk::BehaviourModel load_model(const std::optional<std::filesystem::path>& file);

/// Called once per scene, in file order, on the calling thread: the conflict as scored, its score and its meta row
/// (nullptr when the meta file has none for it).
using ScoredSceneVisitor = std::function<void(
    const risk::ConflictCase& conflict, const risk::ConflictScore& score, const risk::SceneMeta* meta)>;

/// Reads the scenes one at a time, applies their meta rows (roles, PoR, type), scores each
/// with the model (on `inputs.threads` threads) and hands it to `visit`. Throws
/// risk::InputError on bad input — the first bad scene in file order, after the scenes before
/// it were visited — including a meta row for a scene the scene file does not have (after the
/// last scene).
void score_scenes(const ScoreInputs& inputs, const ScoredSceneVisitor& visit);

/// Scores every scene; writes `out` atomically. Throws risk::InputError on bad input (no
/// output file is left behind). Returns the JSON summary.
std::string run_score(const ScoreArgs& args);

}  // namespace fraccol::sumo_bridge
