#pragma once
// `fraccol export DIR --scenes S.csv --meta M.csv [filters]`: a run directory's corpus back
// into the offline scoring inputs (README "Formats"), so that `fraccol score` can re-score
// the conflicts of a run under another behaviour model. Numbers are printed with 17
// significant digits, so scoring an export with the run's model reproduces the run's
// probabilities exactly.
//
// Scene ids are the run's (those of its conflicts.csv) when the export is limited to one
// run (--run) or the corpus holds only one; otherwise they become "<run_id>/<scene_id>".
// META.csv fixes initiator, responder, PoR and conflict type; gt_severity is left empty.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "fraccol/risk/conflict.h"
#include "fraccol/risk/right_of_way.h"
#include "fraccol/risk/severity.h"

#include "fraccol/corpus/conflict_filter.h"

namespace fraccol::sumo_bridge {

/// The command line, as given (filters are validated by run_export).
struct ExportArgs {
  std::filesystem::path dir;          ///< run directory holding corpus.sqlite
  std::filesystem::path scenes;       ///< SCENES.csv to write
  std::filesystem::path meta;         ///< META.csv to write
  std::optional<std::string> run_id;  ///< --run: only this run
  std::optional<std::string> type;    ///< --type: only this conflict type (taxonomy name)
  std::optional<std::string> role;    ///< --role: only this ADS role
  std::optional<double> min_fc;       ///< --min-fc: only conflicts with fc ≥ this
  std::optional<std::string> level;   ///< --level: only conflicts with P(level) > 0
};

/// The filter of the flags; risk::InputError naming the flag (field "--type", …) and the
/// allowed values on an unknown name or a min-fc outside [0, 1].
ConflictFilter parse_export_filter(const ExportArgs& args);

/// The SCENES.csv and META.csv headers this command writes (README "Formats").
std::string_view scenes_csv_header();
std::string_view meta_csv_header();
/// One agent's SCENES.csv rows, 17 significant digits (also used by `fraccol benchmark`).
void write_scene_rows(std::ostream& out, const std::string& scene_id, const risk::Trajectory& agent);
/// One META.csv row fixing initiator, responder, PoR and conflict type, then each agent's
/// road context (the initiator's first, as the scene rows are written); gt_severity and
/// unknown contexts are left empty.
void write_meta_row(std::ostream& out, const std::string& scene_id,
                    const risk::ConflictCase& conflict,
                    std::optional<risk::Level> gt_severity = std::nullopt,
                    const risk::SceneContext& context = {});

/// Writes args.scenes and args.meta atomically and returns the number of conflicts
/// exported. risk::InputError when DIR holds no readable corpus, a flag is bad or the --run
/// id is not in the corpus.
std::size_t run_export(const ExportArgs& args);

}  // namespace fraccol::sumo_bridge
