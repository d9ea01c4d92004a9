#pragma once
// What a run produces per conflict and per run: the values that the sinks (conflicts.csv,
// summary.json, corpus.sqlite) and `fraccol export` share.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fraccol/risk/conflict.h"
#include "fraccol/risk/right_of_way.h"
#include "fraccol/risk/scorer.h"
#include "fraccol/risk/severity.h"

namespace fraccol::sumo_bridge {

/// The ADS's part in a conflict.
enum class AdsRole { kInitiator, kResponder, kNeither };
std::string_view to_string(AdsRole role);  ///< "initiator", "responder", "neither"
/// The inverse of to_string; nullopt for any other text.
std::optional<AdsRole> parse_ads_role(std::string_view name);

/// SUMO context of one agent at the conflict onset, for classification and the corpus.
struct AgentContext {
  std::string lane;         ///< SUMO lane id ("" for none); internal lanes start with ':'
  std::string link_dir;     ///< next link's direction s, t, l, r, L, R ("" unknown)
  std::string link_state;   ///< next link's state G g y r o O M m = (traffic-light or priority);
                            ///< for a person at a crossing, the crossing's
  bool at_crossing = false; ///< a person on a crossing, or on a walking area with one next
  std::string vtype;        ///< SUMO vType id
};

/// What the engine's right of way reads of it (risk/right_of_way.h).
inline risk::RoadContext road_context(const AgentContext& c) {
  return risk::RoadContext{c.link_dir, c.link_state, c.at_crossing};
}

struct ConflictRecord {
  std::string scene_id;          ///< unique within a run, e.g. "c000017"; also the export key
  risk::ConflictCase conflict;   ///< windowed trajectories, PoR, type
  risk::ConflictScore score;
  double t_start = 0;            ///< episode's first step with TTC < threshold or contact [s]
  double t_end = 0;              ///< episode's last such step [s]
  double min_ttc = 0;            ///< [s]
  AdsRole ads_role = AdsRole::kNeither;
  /// The ADS's own simulated outcome when it is one of the two agents: the logged level.
  std::optional<risk::Level> ads_severity;
  AgentContext initiator_context;
  AgentContext responder_context;
};

/// Run-level facts for summary.json and the corpus's runs table.
struct RunInfo {
  std::string run_id;            ///< "<scenario>-s<seed>", or "<scenario>-<release>-s<seed>"
  std::string scenario;          ///< scenario name
  std::string release;           ///< ADS release under test ("" for none)
  std::string scenario_file;     ///< path as given ("<embedded default>" for the default)
  std::uint64_t seed = 0;
  double step_length = 0.1;      ///< [s]
  double sim_seconds = 0;        ///< simulated time actually stepped [s]
  /// Longest recording of a conflict's agents after its episode closed [s] (RunOptions);
  /// in summary.json, not in the corpus.
  double recording_bound = 15.0;
  double ads_distance_km = 0;
  bool complete = false;         ///< false when stopped early (SIGINT) or the ADS never ran
  int teleports = 0;
  int sumo_collisions = 0;       ///< distinct colliding pairs in SUMO's collision output
  double ads_insertion_delay = 0;  ///< [s] between requested and actual departure
  bool ads_inserted = false;
  bool ads_teleported = false;
  std::string ads_removed;       ///< "" or why the ADS left early (teleport, collision, …)
  std::string sumo_version;
};

}  // namespace fraccol::sumo_bridge
