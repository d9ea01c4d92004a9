#pragma once
// The conflict corpus: a SQLite database of runs, conflicts, their outcome PMFs and the two
// agents' trajectories (schema in the README, "Corpus"). Written in one transaction per
// run, so a run is in the corpus completely or not at all.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fraccol/corpus/conflict_record.h"

struct sqlite3;

namespace fraccol::sumo_bridge {

class Corpus {
 public:
  /// kReadWrite creates the file and its schema when absent; kReadOnly never writes (for
  /// export and analysis) and fails on a missing file.
  enum class Mode { kReadWrite, kReadOnly };

  /// Opens the database; throws std::runtime_error when it cannot be opened, is not a
  /// corpus, or has another schema version.
  explicit Corpus(const std::filesystem::path& file, Mode mode = Mode::kReadWrite);
  ~Corpus();
  Corpus(const Corpus&) = delete;
  Corpus& operator=(const Corpus&) = delete;

  /// Inserts the run and all its conflicts in one transaction; a run id already present is
  /// an error (std::runtime_error), never a double count.
  void add_run(const RunInfo& run, const std::vector<ConflictRecord>& conflicts);

  /// The same in steps, for a run whose conflicts arrive one by one (memory stays flat):
  /// begin_run opens the transaction (a run id already present is an error), add_conflict
  /// inserts one conflict, end_run inserts the run row and commits. Destroying the corpus
  /// between begin_run and end_run rolls the whole run back.
  void begin_run(const std::string& run_id);
  void add_conflict(const ConflictRecord& record);
  void end_run(const RunInfo& run);

  /// How much of a conflict to read back: everything, or all but the trajectory samples
  /// (the two agents' ids and types are set, their trajectories hold no samples) — for
  /// summaries, budgets and comparisons, which never look at motion.
  enum class Detail { kFull, kWithoutSamples };

  /// Conflicts of the corpus (or of one run), ordered by run and scene id: the two
  /// trajectories, roles, PoR, type, PMF, NRM and logged levels, injury risk, t_start,
  /// t_end, min_ttc, ads_role, ads_severity, the lanes and p_unresolved (0 where a version-2
  /// corpus stored none). Rollouts, Δv and the other
  /// AgentContext fields are not stored.
  std::vector<ConflictRecord> conflicts(const std::optional<std::string>& run_id = {},
                                        Detail detail = Detail::kFull) const;
  /// Every run, ordered by run id.
  std::vector<RunInfo> runs() const;

 private:
  struct Writing;
  sqlite3* db_ = nullptr;
  std::unique_ptr<Writing> writing_;
};

/// The corpus.sqlite of a run, sweep or merge directory, opened read-only; risk::InputError
/// naming the file when the directory has none or it is not a corpus of this schema.
Corpus open_corpus_in(const std::filesystem::path& dir);

/// A run found in more than one corpus given to merge_corpora, with identical rows.
struct DuplicateRun {
  std::string run_id;
  std::filesystem::path first;   ///< the corpus it was copied from
  std::filesystem::path second;  ///< a later corpus holding the same rows
};

struct CorpusMergeResult {
  std::vector<std::string> run_ids;       ///< the runs of the merged corpus, in run_id order
  std::vector<DuplicateRun> duplicates;   ///< in run_id order, then input order
};

/// The fc of the `rank`-th conflict of the corpus in `file` by decreasing fc (rank ≥ 1), or
/// nullopt when it holds fewer or cannot be queried (whoever reads it next says why). A
/// query on the conflicts table alone, without loading the corpus. risk::InputError
/// "cannot open the corpus: <SQLite's message>" when SQLite cannot open the file.
std::optional<double> ranked_fc(const std::filesystem::path& file, int rank);

/// Writes the corpus `out` holding every run of `inputs` (corpus files, any number), copied
/// row for row with ATTACH + INSERT … SELECT, runs in run_id order and each run's rows in
/// their stored order: the same runs give the same file content (`sqlite3 .dump`) however
/// they were split among the inputs. A run in several inputs is copied once when its rows
/// (runs, conflicts, outcomes, trajectories) are identical and listed in `duplicates`; when
/// they differ it is risk::InputError naming both files. `out` is written under a temporary
/// name and renamed once complete. Throws std::runtime_error when an input is not a corpus
/// of this schema version or on I/O failure.
CorpusMergeResult merge_corpora(const std::vector<std::filesystem::path>& inputs,
                                const std::filesystem::path& out);

}  // namespace fraccol::sumo_bridge
