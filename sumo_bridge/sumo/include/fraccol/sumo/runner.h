#pragma once
// One SUMO run (DESIGN.md §2): step SUMO, read every agent, keep a bounded trajectory store,
// detect conflicts each step, and when a conflict's episode has closed and enough future
// samples exist, build its ConflictCase (with SUMO's right-of-way context for the roles)
// and post it to a thread pool for scoring. Results are kept in conflict order, so outputs
// never depend on the thread count.
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "fraccol/risk/behaviour_model.h"
#include "fraccol/risk/scorer.h"
#include "fraccol/sumo/ads_step.h"
#include "fraccol/corpus/conflict_record.h"
#include "fraccol/scenario/scenario.h"

namespace fraccol::sumo_bridge {

struct RunOptions {
  std::filesystem::path out_dir;  ///< receives sumo-collisions.xml and SUMO's error log
  double end = 0;                 ///< simulation end [s] (the scenario's unless overridden)
  int threads = 1;                ///< scoring threads
  bool detect = true;             ///< false: step and read agents only (speed baseline)
  risk::ScoreOptions score;
  /// A pair becomes a conflict when its TTC drops below this [s]. SUMO's SSM default, 3 s,
  /// flags every routine approach to a queue in dense traffic; 1.5 s is the usual bound for
  /// serious conflicts in traffic-conflict technique studies (Hydén 1987; van der Horst 1990).
  double ttc_threshold = 1.5;
  /// Called on the stepping thread with each scored conflict, in conflict order, as soon as
  /// it and all before it are scored; the runner keeps nothing of it, so memory does not
  /// grow with the length of the run.
  std::function<void(ConflictRecord&&)> on_conflict;
  /// Called every step after detection when set (the external ADS; ads_step.h); false stops
  /// the run with `complete` false.
  AdsStepHook ads_step;
  /// Trajectory window of a conflict case around its episode [s].
  double window_before = 8.0;
  double window_after = 3.0;
  /// A conflict's agents are recorded on after the window until the rollouts' horizon
  /// (PoR + ScoreOptions::rollout.horizon) is logged, so that its rollouts are resolved on
  /// logged motion rather than on the constant-velocity extension — but for at most this
  /// long after the episode closes [s] (summary.json "recording_bound").
  double recording_bound = 15.0;
};

/// Where the stepping thread's wall time went (timing.json; not part of the deterministic
/// outputs). Scoring runs on the pool: its CPU time is pool_cpu_s, not in the wall times.
struct RunTiming {
  long steps = 0;
  double sumo_s = 0;    ///< in libsumo's step
  double read_s = 0;    ///< reading every agent, ADS and scripted actors
  double detect_s = 0;  ///< trajectory store and conflict detector
  double case_s = 0;    ///< SUMO context of open conflicts, windows of closed ones
  double sink_s = 0;    ///< handing scored conflicts on (RunOptions::on_conflict)
  double ads_s = 0;     ///< the ADS step hook (external ADS: observe, round trip, apply)
  double step_cpu_s = 0;  ///< CPU time of the stepping thread in libsumo's step and reading
  double detect_cpu_s = 0;  ///< CPU time of the stepping thread in detection (as detect_s)
  double wait_s = 0;    ///< waiting for the pool at the end of the run
  long scored = 0;          ///< conflicts scored on the pool (windows long enough)
  double pool_cpu_s = 0;    ///< the pool's CPU time on them: analysis and scoring
};

struct RunResult {
  RunInfo info;
  RunTiming timing;
};

/// "<scenario>-s<seed>", or "<scenario>-<release>-s<seed>" when the scenario names a
/// release: the run's id in the corpus and in merged outputs.
std::string run_id(const Scenario& scenario);

/// Runs the scenario until its end or until `stop` becomes true (then `info.complete` is
/// false and what is complete is scored). Throws SumoError (exit 3) when SUMO fails.
RunResult run_scenario(const Scenario& scenario, const risk::BehaviourModel& model,
                       const RunOptions& options, const std::atomic<bool>& stop);

}  // namespace fraccol::sumo_bridge
