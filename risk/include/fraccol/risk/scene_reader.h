#pragma once
// Streaming readers of the offline scoring inputs (README "Formats"):
//   SCENES.csv  scene_id,agent_id,agent_type,t,x,y,heading,speed,length,width[,mass]
//   META.csv    scene_id,initiator,responder,por,conflict_type,gt_severity[,link_dir_1,
//               link_state_1,crossing_1,link_dir_2,link_state_2,crossing_2]
// A scene's rows form one contiguous block (rows inside it in any order), so only one
// scene is held in memory at a time.
#include <cstddef>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fraccol/risk/conflict.h"
#include "fraccol/risk/right_of_way.h"
#include "fraccol/risk/severity.h"
#include "fraccol/risk/trajectory.h"

namespace fraccol::risk {

struct Scene {
  std::string id;
  std::vector<Trajectory> agents;  ///< exactly two, in order of first appearance
  std::size_t first_line = 0;      ///< line of the scene's first row, for messages
};

class SceneReader {
 public:
  /// Opens the file and validates the header; throws InputError.
  explicit SceneReader(const std::filesystem::path& file);
  ~SceneReader();
  SceneReader(SceneReader&&) noexcept;
  SceneReader& operator=(SceneReader&&) noexcept;
  /// The next scene, or nullopt at end of file; throws InputError on any bad row or scene.
  std::optional<Scene> next();
  const std::string& file_name() const { return name_; }
  /// True when a scene with this id has been returned by next().
  bool has_seen(const std::string& scene_id) const;

 private:
  // The open stream, the header mapping, the pending first row of the next scene and the
  // ids of finished scenes (to reject a scene that reappears) live in scene_reader.cc.
  struct Impl;
  std::string name_;
  std::unique_ptr<Impl> impl_;
};

/// One META.csv row; empty cells are nullopt (inferred later).
struct SceneMeta {
  std::optional<std::string> initiator;
  std::optional<std::string> responder;
  std::optional<double> por;
  std::optional<ConflictType> conflict_type;
  std::optional<Level> gt_severity;
  /// Road context of the scene's first and second agent (in SCENES.csv order), for the right
  /// of way and the turn and crosswalk types (right_of_way.h); nullopt where not given.
  SceneContext context;
  std::size_t line = 0;
};

/// Reads the whole meta file (one row per scene; small next to the scenes).
std::map<std::string, SceneMeta> read_meta(const std::filesystem::path& file);

}  // namespace fraccol::risk
