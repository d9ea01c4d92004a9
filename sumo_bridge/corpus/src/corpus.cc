// Corpus schema (version 4, stored in PRAGMA user_version). Rollback journal (not WAL), so
// the corpus is one file that can be copied once no run is writing to it. Doubles are REAL:
// an exact binary round trip, except that −0.0 reads back as +0.0 (SQLite stores integral
// REALs as integers) and NaN as NULL. A run is inserted in one transaction (BEGIN IMMEDIATE;
// concurrent writers wait up to 60 s for each other).
//
//   runs          one row per run
//     run_id TEXT PRIMARY KEY       "<scenario>-s<seed>" or "<scenario>-<release>-s<seed>"
//     scenario TEXT, release TEXT ('' for none), scenario_file TEXT
//     seed INTEGER                  the uint64 seed's bits as a signed 64-bit integer
//     step_length REAL [s], sim_seconds REAL [s], ads_distance_km REAL
//     complete INTEGER (0/1), teleports INTEGER, sumo_collisions INTEGER, sumo_version TEXT
//     ads_inserted INTEGER (0/1), ads_insertion_delay REAL [s], ads_teleported INTEGER (0/1),
//     ads_removed TEXT ('' or why the ADS left early)
//   conflicts     one row per conflict; PRIMARY KEY (run_id, scene_id), run_id → runs
//     run_id, scene_id TEXT
//     conflict_type TEXT, conflict_group TEXT     taxonomy.md snake_case names
//     initiator, responder TEXT                   agent ids
//     initiator_type, responder_type TEXT         passenger, truck, bus, motorcycle, ...
//     por REAL [s], t_start REAL [s], t_end REAL [s], min_ttc REAL [s] (NULL: not a number)
//     ads_role TEXT                               initiator | responder | neither
//     ads_severity TEXT                           L0 | L1 | L2 | none; NULL when not set
//     nrm_severity, logged_severity TEXT          L0 | L1 | L2 | none
//     fc REAL                                     P(L0) + P(L1) + P(L2)
//     injury_risk REAL                            expected continuous injury risk
//     initiator_lane, responder_lane TEXT         SUMO lane ids at the onset ('' for none)
//     p_unresolved REAL                           weight of unresolved rollouts (part of
//                                                 P(none)); NULL in rows of a version-2
//                                                 corpus, scored before it existed
//     initiator_link_dir, initiator_link_state TEXT, initiator_at_crossing INTEGER (0/1),
//     responder_link_dir, responder_link_state TEXT, responder_at_crossing INTEGER
//                                                 each agent's next link at the onset
//                                                 (AgentContext; risk/right_of_way.h);
//                                                 NULL in rows of a corpus before version 4
//   outcomes      the PMF, 4 rows per conflict; PRIMARY KEY (run_id, scene_id, level)
//     run_id, scene_id TEXT → conflicts, level TEXT (L0 | L1 | L2 | none), probability REAL
//   trajectories  the two windowed trajectories, one row per sample;
//                 PRIMARY KEY (run_id, scene_id, role, seq), (run_id, scene_id) → conflicts
//     run_id, scene_id TEXT, agent_id TEXT, role TEXT (initiator | responder)
//     agent_type TEXT, length REAL [m], width REAL [m], mass REAL [kg] (NULL: estimated)
//     seq INTEGER (0-based sample index), t REAL [s], x REAL [m], y REAL [m] (box centre,
//     world frame), heading REAL [rad, CCW from +x], speed REAL [m/s]
#include "fraccol/corpus/corpus.h"

#include <sqlite3.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "fraccol/risk/agent.h"
#include "fraccol/risk/error.h"
#include "sqlite.h"

namespace fraccol::sumo_bridge {
namespace {

using sqlite::exec;
using sqlite::fail;
using sqlite::file_of;
using sqlite::Statement;
using sqlite::Transaction;

constexpr int kSchemaVersion = 4;  // 2: runs.release; 3: conflicts.p_unresolved; 4: link context
// A version-2 or -3 corpus opened for writing is upgraded in place (the columns added, NULL).
constexpr int kOldestUpgradableVersion = 2;
// The columns each version added to conflicts, in the order a fresh schema has them last.
constexpr std::string_view kAddedInVersion3 = "p_unresolved REAL";
constexpr std::array<std::string_view, 6> kAddedInVersion4 = {
    "initiator_link_dir TEXT",  "initiator_link_state TEXT", "initiator_at_crossing INTEGER",
    "responder_link_dir TEXT",  "responder_link_state TEXT", "responder_at_crossing INTEGER"};
constexpr int kBusyTimeoutMs = 60000;

constexpr std::string_view kSchema = R"sql(
CREATE TABLE runs (
  run_id TEXT PRIMARY KEY,
  scenario TEXT NOT NULL,
  release TEXT NOT NULL,
  scenario_file TEXT NOT NULL,
  seed INTEGER NOT NULL,
  step_length REAL NOT NULL,
  sim_seconds REAL NOT NULL,
  ads_distance_km REAL NOT NULL,
  complete INTEGER NOT NULL,
  teleports INTEGER NOT NULL,
  sumo_collisions INTEGER NOT NULL,
  sumo_version TEXT NOT NULL,
  ads_inserted INTEGER NOT NULL,
  ads_insertion_delay REAL NOT NULL,
  ads_teleported INTEGER NOT NULL,
  ads_removed TEXT NOT NULL
);
CREATE TABLE conflicts (
  run_id TEXT NOT NULL REFERENCES runs(run_id),
  scene_id TEXT NOT NULL,
  conflict_type TEXT NOT NULL,
  conflict_group TEXT NOT NULL,
  initiator TEXT NOT NULL,
  responder TEXT NOT NULL,
  initiator_type TEXT NOT NULL,
  responder_type TEXT NOT NULL,
  por REAL NOT NULL,
  t_start REAL,
  t_end REAL,
  min_ttc REAL,
  ads_role TEXT NOT NULL,
  ads_severity TEXT,
  nrm_severity TEXT NOT NULL,
  logged_severity TEXT NOT NULL,
  fc REAL NOT NULL,
  injury_risk REAL NOT NULL,
  initiator_lane TEXT NOT NULL,
  responder_lane TEXT NOT NULL,
  p_unresolved REAL,
  initiator_link_dir TEXT,
  initiator_link_state TEXT,
  initiator_at_crossing INTEGER,
  responder_link_dir TEXT,
  responder_link_state TEXT,
  responder_at_crossing INTEGER,
  PRIMARY KEY (run_id, scene_id)
);
CREATE TABLE outcomes (
  run_id TEXT NOT NULL,
  scene_id TEXT NOT NULL,
  level TEXT NOT NULL,
  probability REAL NOT NULL,
  PRIMARY KEY (run_id, scene_id, level),
  FOREIGN KEY (run_id, scene_id) REFERENCES conflicts(run_id, scene_id)
);
CREATE TABLE trajectories (
  run_id TEXT NOT NULL,
  scene_id TEXT NOT NULL,
  agent_id TEXT NOT NULL,
  role TEXT NOT NULL CHECK (role IN ('initiator', 'responder')),
  agent_type TEXT NOT NULL,
  length REAL NOT NULL,
  width REAL NOT NULL,
  mass REAL,
  seq INTEGER NOT NULL,
  t REAL NOT NULL,
  x REAL NOT NULL,
  y REAL NOT NULL,
  heading REAL NOT NULL,
  speed REAL NOT NULL,
  PRIMARY KEY (run_id, scene_id, role, seq),
  FOREIGN KEY (run_id, scene_id) REFERENCES conflicts(run_id, scene_id)
);
)sql";

int user_version(sqlite3* db) {
  Statement s(db, "PRAGMA user_version");
  s.step("read user_version");
  return static_cast<int>(s.integer(0));
}

bool has_tables(sqlite3* db) {
  Statement s(db, "SELECT count(*) FROM sqlite_master");
  s.step("read the schema");
  return s.integer(0) > 0;
}

// Creates the schema in an empty database; checks the version of an existing one.
void ensure_schema(sqlite3* db, Corpus::Mode mode) {
  std::optional<Transaction> transaction;
  if (mode == Corpus::Mode::kReadWrite) transaction.emplace(db);  // no racing creator
  const int version = user_version(db);
  if (version == kSchemaVersion) return;
  if (version >= kOldestUpgradableVersion && version < kSchemaVersion &&
      mode == Corpus::Mode::kReadWrite) {
    // The columns go last, where a fresh schema has them (merges copy rows with *).
    if (version < 3) exec(db, "ALTER TABLE conflicts ADD COLUMN " + std::string(kAddedInVersion3));
    for (std::string_view column : kAddedInVersion4) {
      exec(db, "ALTER TABLE conflicts ADD COLUMN " + std::string(column));
    }
    exec(db, "PRAGMA user_version = " + std::to_string(kSchemaVersion));
    transaction->commit();
    return;
  }
  if (version != 0) {
    throw std::runtime_error("corpus " + file_of(db) + ": schema version " +
                             std::to_string(version) + ", this fraccol reads version " +
                             std::to_string(kSchemaVersion));
  }
  if (has_tables(db) || mode == Corpus::Mode::kReadOnly) {
    throw std::runtime_error("corpus " + file_of(db) + ": not a fraccol corpus (no schema)");
  }
  exec(db, std::string(kSchema));
  exec(db, "PRAGMA user_version = " + std::to_string(kSchemaVersion));
  transaction->commit();
}

std::string scene_context(const std::string& run_id, const std::string& scene_id) {
  return " (run '" + run_id + "', scene '" + scene_id + "')";
}

// The value named `text` in a stored column, or std::runtime_error naming the column.
template <typename Parse>
auto parse_stored(Parse parse, const std::string& text, std::string_view column,
                  const std::string& context) {
  const auto value = parse(text);
  if (!value) {
    throw std::runtime_error("corpus: unknown " + std::string(column) + " '" + text + "'" +
                             context);
  }
  return *value;
}

// The inserts of add_run, prepared once per run.
struct Inserts {
  explicit Inserts(sqlite3* db)
      : run(db,
            "INSERT INTO runs (run_id, scenario, release, scenario_file, seed, step_length,"
            " sim_seconds, ads_distance_km, complete, teleports, sumo_collisions, sumo_version,"
            " ads_inserted, ads_insertion_delay, ads_teleported, ads_removed)"
            " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
        conflict(db,
                 "INSERT INTO conflicts (run_id, scene_id, conflict_type, conflict_group,"
                 " initiator, responder, initiator_type, responder_type, por, t_start, t_end,"
                 " min_ttc, ads_role, ads_severity, nrm_severity, logged_severity, fc,"
                 " injury_risk, initiator_lane, responder_lane, p_unresolved,"
                 " initiator_link_dir, initiator_link_state, initiator_at_crossing,"
                 " responder_link_dir, responder_link_state, responder_at_crossing)"
                 " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?,"
                 " ?, ?, ?, ?, ?, ?)"),
        outcome(db,
                "INSERT INTO outcomes (run_id, scene_id, level, probability) VALUES (?, ?, ?, ?)"),
        sample(db,
               "INSERT INTO trajectories (run_id, scene_id, agent_id, role, agent_type, length,"
               " width, mass, seq, t, x, y, heading, speed)"
               " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)") {}

  Statement run, conflict, outcome, sample;
};

std::optional<std::string> level_text(std::optional<risk::Level> level) {
  if (!level) return std::nullopt;
  return std::string(risk::to_string(*level));
}

void insert_trajectory(Statement& sample, const std::string& run_id, const std::string& scene_id,
                       std::string_view role, const risk::Trajectory& t) {
  const std::string what =
      "insert " + std::string(role) + " trajectory" + scene_context(run_id, scene_id);
  for (std::size_t k = 0; k < t.samples.size(); ++k) {
    const risk::AgentState& s = t.samples[k];
    sample
        .bind(run_id, scene_id, t.id, role, risk::to_string(t.type), t.length, t.width, t.mass,
              static_cast<std::int64_t>(k), s.t, s.x, s.y, s.heading, s.speed)
        .run(what);
  }
}

void insert_conflict(Inserts& in, const std::string& run_id, const ConflictRecord& r) {
  const risk::ConflictCase& c = r.conflict;
  const std::string context = scene_context(run_id, r.scene_id);
  in.conflict
      .bind(run_id, r.scene_id, risk::to_string(c.type), risk::to_string(risk::group_of(c.type)),
            c.initiator.id, c.responder.id, risk::to_string(c.initiator.type),
            risk::to_string(c.responder.type), c.por, r.t_start, r.t_end, r.min_ttc,
            to_string(r.ads_role), level_text(r.ads_severity), risk::to_string(r.score.nrm.level),
            risk::to_string(r.score.logged.level), r.score.pmf.fc(), r.score.expected_injury_risk,
            r.initiator_context.lane, r.responder_context.lane, r.score.p_unresolved,
            r.initiator_context.link_dir, r.initiator_context.link_state,
            static_cast<std::int64_t>(r.initiator_context.at_crossing),
            r.responder_context.link_dir, r.responder_context.link_state,
            static_cast<std::int64_t>(r.responder_context.at_crossing))
      .run("insert conflict" + context);
  for (risk::Level level : risk::kAllLevels) {
    in.outcome.bind(run_id, r.scene_id, risk::to_string(level), r.score.pmf[level])
        .run("insert outcome" + context);
  }
  insert_trajectory(in.sample, run_id, r.scene_id, "initiator", c.initiator);
  insert_trajectory(in.sample, run_id, r.scene_id, "responder", c.responder);
}

// The two trajectories of one conflict.
void read_trajectories(Statement& q, const std::string& run_id, ConflictRecord& r) {
  const std::string context = scene_context(run_id, r.scene_id);
  q.bind(run_id, r.scene_id);
  while (q.step("read trajectories" + context)) {
    const std::string role = q.text(0);
    risk::Trajectory& t = role == "initiator" ? r.conflict.initiator : r.conflict.responder;
    if (t.samples.empty()) {
      t.id = q.text(1);
      t.type = parse_stored(risk::parse_agent_type, q.text(2), "agent_type", context);
      t.length = q.real(3);
      t.width = q.real(4);
      if (!q.is_null(5)) t.mass = q.real(5);
    }
    t.samples.push_back({q.real(6), q.real(7), q.real(8), q.real(9), q.real(10)});
  }
  if (r.conflict.initiator.samples.empty() || r.conflict.responder.samples.empty()) {
    throw std::runtime_error("corpus: a trajectory is missing" + context);
  }
}

void read_outcomes(Statement& q, const std::string& run_id, ConflictRecord& r) {
  const std::string context = scene_context(run_id, r.scene_id);
  q.bind(run_id, r.scene_id);
  while (q.step("read outcomes" + context)) {
    r.score.pmf[parse_stored(risk::parse_level, q.text(0), "level", context)] = q.real(1);
  }
}

risk::RolloutOutcome outcome_of_level(risk::Level level) {
  risk::RolloutOutcome o;
  o.level = level;
  o.collision = level != risk::Level::kNone;
  return o;
}

}  // namespace

Corpus::Corpus(const std::filesystem::path& file, Mode mode) {
  const int flags =
      mode == Mode::kReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  db_ = sqlite::open(file, flags, kBusyTimeoutMs);
  try {
    exec(db_, "PRAGMA foreign_keys = ON");
    ensure_schema(db_, mode);
  } catch (...) {
    sqlite3_close(db_);
    throw;
  }
}

Corpus::~Corpus() {
  writing_.reset();  // an unfinished run rolls back before the connection closes
  sqlite3_close(db_);
}

// The open transaction of a run being written, and its prepared inserts. The run row goes
// in last, so its foreign keys are checked at commit.
struct Corpus::Writing {
  explicit Writing(sqlite3* db, std::string id) : transaction(db), inserts(db), run_id(std::move(id)) {}
  Transaction transaction;
  Inserts inserts;
  std::string run_id;
};

void Corpus::begin_run(const std::string& run_id) {
  if (writing_) throw std::logic_error("begin_run while run '" + writing_->run_id + "' is open");
  auto writing = std::make_unique<Writing>(db_, run_id);
  exec(db_, "PRAGMA defer_foreign_keys = ON");
  Statement existing(db_, "SELECT 1 FROM runs WHERE run_id = ?");
  if (existing.bind(run_id).step("look up run '" + run_id + "'")) {
    throw std::runtime_error("run '" + run_id + "' already in corpus " + file_of(db_));
  }
  writing_ = std::move(writing);
}

void Corpus::add_conflict(const ConflictRecord& record) {
  if (!writing_) throw std::logic_error("add_conflict outside begin_run/end_run");
  insert_conflict(writing_->inserts, writing_->run_id, record);
}

void Corpus::end_run(const RunInfo& run) {
  if (!writing_ || writing_->run_id != run.run_id) {
    throw std::logic_error("end_run for run '" + run.run_id + "' that is not open");
  }
  std::unique_ptr<Writing> writing = std::move(writing_);
  writing->inserts.run
      .bind(run.run_id, run.scenario, run.release, run.scenario_file,
            static_cast<std::int64_t>(run.seed),
            run.step_length, run.sim_seconds, run.ads_distance_km, run.complete, run.teleports,
            run.sumo_collisions, run.sumo_version, run.ads_inserted, run.ads_insertion_delay,
            run.ads_teleported, run.ads_removed)
      .run("insert run '" + run.run_id + "'");
  writing->transaction.commit();
}

void Corpus::add_run(const RunInfo& run, const std::vector<ConflictRecord>& conflicts) {
  begin_run(run.run_id);
  try {
    for (const ConflictRecord& r : conflicts) add_conflict(r);
    end_run(run);
  } catch (...) {
    writing_.reset();  // rolls the run back
    throw;
  }
}

std::vector<ConflictRecord> Corpus::conflicts(const std::optional<std::string>& run_id,
                                              Detail detail) const {
  Statement q(db_,
              "SELECT run_id, scene_id, conflict_type, por, t_start, t_end, min_ttc, ads_role,"
              " ads_severity, nrm_severity, logged_severity, injury_risk, initiator_lane,"
              " responder_lane, initiator, responder, initiator_type, responder_type,"
              " p_unresolved, initiator_link_dir, initiator_link_state, initiator_at_crossing,"
              " responder_link_dir, responder_link_state, responder_at_crossing"
              " FROM conflicts WHERE ?1 IS NULL OR run_id = ?1 ORDER BY run_id, scene_id");
  Statement trajectories(db_,
                         "SELECT role, agent_id, agent_type, length, width, mass, t, x, y,"
                         " heading, speed FROM trajectories WHERE run_id = ? AND scene_id = ?"
                         " ORDER BY role, seq");
  Statement outcomes(db_,
                     "SELECT level, probability FROM outcomes"
                     " WHERE run_id = ? AND scene_id = ?");
  std::vector<ConflictRecord> out;
  q.bind(run_id);
  while (q.step("read conflicts")) {
    const std::string run = q.text(0);
    ConflictRecord r;
    r.scene_id = q.text(1);
    const std::string context = scene_context(run, r.scene_id);
    r.conflict.scene_id = r.scene_id;
    r.conflict.type = parse_stored(risk::parse_conflict_type, q.text(2), "conflict_type", context);
    r.conflict.por = q.real(3);
    r.t_start = q.real_or_nan(4);
    r.t_end = q.real_or_nan(5);
    r.min_ttc = q.real_or_nan(6);
    r.ads_role = parse_stored(parse_ads_role, q.text(7), "ads_role", context);
    if (const auto level = q.optional_text(8)) {
      r.ads_severity = parse_stored(risk::parse_level, *level, "ads_severity", context);
    }
    r.score.nrm =
        outcome_of_level(parse_stored(risk::parse_level, q.text(9), "nrm_severity", context));
    r.score.logged =
        outcome_of_level(parse_stored(risk::parse_level, q.text(10), "logged_severity", context));
    r.score.expected_injury_risk = q.real(11);
    r.initiator_context.lane = q.text(12);
    r.responder_context.lane = q.text(13);
    r.conflict.initiator.id = q.text(14);
    r.conflict.responder.id = q.text(15);
    r.conflict.initiator.type =
        parse_stored(risk::parse_agent_type, q.text(16), "initiator_type", context);
    r.conflict.responder.type =
        parse_stored(risk::parse_agent_type, q.text(17), "responder_type", context);
    if (!q.is_null(18)) r.score.p_unresolved = q.real(18);  // NULL: scored before version 3
    // NULL before version 4: the context is unknown, as in a run that read none.
    for (auto [context_of, first] : {std::pair{&r.initiator_context, 19}, {&r.responder_context, 22}}) {
      context_of->link_dir = q.optional_text(first).value_or("");
      context_of->link_state = q.optional_text(first + 1).value_or("");
      context_of->at_crossing = !q.is_null(first + 2) && q.integer(first + 2) != 0;
    }
    if (detail == Detail::kFull) read_trajectories(trajectories, run, r);
    read_outcomes(outcomes, run, r);
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<RunInfo> Corpus::runs() const {
  Statement q(db_,
              "SELECT run_id, scenario, release, scenario_file, seed, step_length, sim_seconds,"
              " ads_distance_km, complete, teleports, sumo_collisions, sumo_version, ads_inserted,"
              " ads_insertion_delay, ads_teleported, ads_removed FROM runs ORDER BY run_id");
  std::vector<RunInfo> out;
  q.bind();
  while (q.step("read runs")) {
    RunInfo r;
    r.run_id = q.text(0);
    r.scenario = q.text(1);
    r.release = q.text(2);
    r.scenario_file = q.text(3);
    r.seed = static_cast<std::uint64_t>(q.integer(4));
    r.step_length = q.real(5);
    r.sim_seconds = q.real(6);
    r.ads_distance_km = q.real(7);
    r.complete = q.integer(8) != 0;
    r.teleports = static_cast<int>(q.integer(9));
    r.sumo_collisions = static_cast<int>(q.integer(10));
    r.sumo_version = q.text(11);
    r.ads_inserted = q.integer(12) != 0;
    r.ads_insertion_delay = q.real(13);
    r.ads_teleported = q.integer(14) != 0;
    r.ads_removed = q.text(15);
    out.push_back(std::move(r));
  }
  return out;
}

std::optional<double> ranked_fc(const std::filesystem::path& file, int rank) {
  sqlite3* db = nullptr;
  try {
    db = sqlite::open(file, SQLITE_OPEN_READONLY, 0);
  } catch (const sqlite::OpenError& e) {
    throw risk::InputError(file.string(), 0, "", "cannot open the corpus: " + e.reason);
  }
  const sqlite::Connection connection(db);
  try {
    Statement q(db, "SELECT fc FROM conflicts ORDER BY fc DESC LIMIT 1 OFFSET ?");
    if (q.bind(rank - 1).step("read the ranked fc")) return q.real(0);
  } catch (const std::runtime_error&) {
    // not a corpus: export, which reads it next, says so
  }
  return std::nullopt;
}

Corpus open_corpus_in(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "corpus.sqlite";
  if (!std::filesystem::is_regular_file(file)) {
    throw risk::InputError(file.string(), 0, "",
                           "no corpus: DIR must be a run directory with a corpus.sqlite");
  }
  try {
    return Corpus(file, Corpus::Mode::kReadOnly);
  } catch (const std::runtime_error& e) {
    throw risk::InputError(file.string(), 0, "", e.what());
  }
}

}  // namespace fraccol::sumo_bridge
