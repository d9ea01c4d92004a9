#include "fraccol/sumo/runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>
#include <libsumo/libsumo.h>
#include <spdlog/spdlog.h>

#include "fraccol/risk/conflict_analysis.h"
#include "fraccol/risk/conflict_detector.h"
#include "fraccol/risk/trajectory_store.h"
#include "fraccol/sumo/cpu_clock.h"
#include "fraccol/sumo/footprint_contact.h"
#include "fraccol/sumo/sumo_actors.h"
#include "fraccol/sumo/sumo_agents.h"
#include "fraccol/sumo/sumo_boundary.h"
#include "fraccol/sumo/sumo_session.h"
#include "fraccol/sumo/lane_topology.h"
#include "fraccol/sumo/road_context.h"

namespace fraccol::sumo_bridge {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Samples kept per agent [s]: the longest conflict window plus the detector's grace.
constexpr double kRetention = 30.0;

risk::DetectorConfig detector_config(const RunOptions& options) {
  risk::DetectorConfig config;
  config.ttc_threshold = options.ttc_threshold;
  return config;
}

AgentContext to_context(const LinkContext& link, const std::string& vtype) {
  return AgentContext{link.lane, link.link_dir, link.link_state, link.at_crossing, vtype};
}

// One conflict on its way through the pool: built on the stepping thread, scored on a worker.
// Two passes when the window is short of the rollouts' horizon: the worker analyses the case
// (roles, PoR, type) and asks for more samples (`more_until`); the stepping thread appends
// them once recorded and posts the scoring. The analysis is of the first window either way.
struct Slot {
  risk::Trajectory a, b;          ///< the episode's two windows, in handle order
  int handle_a = 0, handle_b = 0;
  double window_end = 0;          ///< last time the windows were cut to [s]
  double t_last = 0;              ///< the episode's last conflicting step [s]
  AgentContext context_a, context_b;
  ConflictRecord record;
  bool a_initiates = true;
  bool logged_contact_stands = true;  ///< SUMO's geometry shows it (footprint_contact.h)
  double more_until = 0;          ///< > window_end: record until then, then score
  std::exception_ptr error;       ///< a scoring failure, rethrown on the stepping thread
  std::chrono::nanoseconds cpu{0};  ///< the workers' CPU time on it, both passes (timing.json)
  std::atomic<bool> done{false};  ///< set by the worker when its pass is over
};

// Scored (or failed): its last pass is over and it asks for no more samples.
bool finished(const Slot& slot) {
  return slot.done.load(std::memory_order_acquire) &&
         (slot.error || slot.more_until <= slot.window_end);
}

class Run {
 public:
  Run(const Scenario& scenario, const risk::BehaviourModel& model, const RunOptions& options)
      : scenario_(scenario),
        model_(model),
        options_(options),
        session_(sumo_command(scenario, options.end, options.out_dir),
                 options.out_dir / "sumo-errors.log"),
        ads_(scenario.ads, make_policy(scenario.ads.policy, scenario.ads.params),
             scenario.step_length),
        actors_(scenario.initiators, scenario.ads.id, scenario.step_length),
        store_(kRetention),
        detector_(detector_config(options)),
        detector_horizon_(detector_.config().horizon),
        topology_(LaneTopology::from_simulation()),
        road_(topology_, detector_.prediction_span()),
        pool_(static_cast<std::size_t>(std::max(1, options.threads))) {
    info_.run_id = run_id(scenario);
    info_.scenario = scenario.name;
    info_.release = scenario.release;
    info_.scenario_file = scenario.file.empty() ? "<embedded default>" : scenario.file.string();
    info_.seed = scenario.seed;
    info_.step_length = scenario.step_length;
    info_.recording_bound = options.recording_bound;
    info_.sumo_version = session_.version();
    ads_.insert();
    actors_.insert();
  }

  RunResult run(const std::atomic<bool>& stop) {
    double t = session_.time();
    while (t + 0.5 * scenario_.step_length < options_.end && !stop.load() && !ads_stopped_) {
      const Clock::time_point start = Clock::now();
      cpu_began_ = thread_cpu_seconds();
      session_.step();
      timing_.sumo_s += seconds_since(start);
      t = session_.time();
      step(t);
      ++timing_.steps;
    }
    info_.sim_seconds = t;
    info_.complete = !stop.load() && !ads_stopped_;
    for (const risk::Episode& e : detector_.flush()) close(e);
    for (const risk::Episode& e : pending_) post(e, t);
    pending_.clear();
    const Clock::time_point start = Clock::now();
    // Every first pass over, the cases still waiting for samples get what was recorded.
    for (long n = passes_done_.load(); n != passes_posted_; n = passes_done_.load()) {
      passes_done_.wait(n);  // asleep, not spinning
    }
    extend_ready(t, true);
    pool_.join();
    timing_.wait_s = seconds_since(start);
    emit_ready();
    return finish();
  }

 private:
  void step(double t) {
    Clock::time_point start = Clock::now();
    const std::vector<SumoAgent>& agents = reader_.read(t);
    ads_.after_step(t, agents);
    actors_.after_step(t, agents);
    info_.teleports += libsumo::Simulation::getStartingTeleportNumber();
    for (const libsumo::TraCICollision& c : libsumo::Simulation::getCollisions()) {
      collided_.insert(std::minmax(c.collider, c.victim));
    }
    timing_.read_s += seconds_since(start);
    timing_.step_cpu_s += thread_cpu_seconds() - cpu_began_;
    if (options_.detect) {
      start = Clock::now();
      const double cpu = thread_cpu_seconds();
      detect(t, agents);
      timing_.detect_s += seconds_since(start);
      timing_.detect_cpu_s += thread_cpu_seconds() - cpu;
      start = Clock::now();
      note_contexts();
      note_footprints(agents);
      post_ready(t);
      extend_ready(t, false);
      timing_.case_s += seconds_since(start);
      start = Clock::now();
      emit_ready();
      timing_.sink_s += seconds_since(start);
    }
    if (options_.ads_step) {
      start = Clock::now();
      ads_stopped_ = !options_.ads_step(AdsStep{timing_.steps, t, agents, ego_conflicts()});
      timing_.ads_s += seconds_since(start);
    }
  }

  // The ADS's open conflict episodes, for the external ADS's observation.
  std::vector<EgoConflict> ego_conflicts() const {
    std::vector<EgoConflict> out;
    if (!options_.detect) return out;
    for (const risk::Episode& e : detector_.open_episode_list()) {
      const std::string& a = store_.id(e.a);
      const std::string& b = store_.id(e.b);
      if (a == scenario_.ads.id) out.push_back({b, e.t_first, e.min_ttc});
      if (b == scenario_.ads.id) out.push_back({a, e.t_first, e.min_ttc});
    }
    return out;
  }

  void detect(double t, const std::vector<SumoAgent>& agents) {
    keep_samples_of_late_cases(t);
    observations_.resize(agents.size());  // a row per agent, written in place
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const SumoAgent& a = agents[i];
      observations_[i] = {a.id, a.type, a.length, a.width, a.state.x, a.state.y,
                          a.state.heading, a.state.speed, a.u};
    }
    const std::span<const risk::AgentSnapshot> snapshots = store_.record(t, observations_);
    road_.update(t, agents, snapshots);
    std::fill(index_.begin(), index_.end(), kAbsent);
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const auto h = static_cast<std::size_t>(snapshots[i].handle);
      if (h >= person_.size()) person_.resize(h + 1, false);
      person_[h] = agents[i].person;
      if (h >= index_.size()) index_.resize(h + 1, kAbsent);
      index_[h] = i;
    }
    // Only agents whose lanes can meet, each predicted along its road.
    for (const risk::Episode& e : detector_.step(t, snapshots, &road_, &road_)) close(e);
  }

  // A closed episode waits for its after-window, with what SUMO's geometry showed of it.
  void close(const risk::Episode& e) {
    pending_.push_back(e);
    const auto it = footprints_.find({e.a, e.b});
    if (it == footprints_.end()) return;
    closed_footprints_[{e.a, e.b, e.t_first}] = it->second;
    footprints_.erase(it);
  }

  // Each open pair at this step as SUMO's geometry has it: where either vehicle is on a
  // junction lane, their footprints as SUMO tests them there (footprint_contact.h).
  void note_footprints(const std::vector<SumoAgent>& agents) {
    for (const auto& [a, b] : detector_.open_pairs()) {
      const std::size_t i = index_[static_cast<std::size_t>(a)];
      const std::size_t j = index_[static_cast<std::size_t>(b)];
      if (i == kAbsent || j == kAbsent) continue;  // one of them has left
      const SumoAgent& x = agents[i];
      const SumoAgent& y = agents[j];
      const bool junction =
          road_.on_junction_lane(a, x.length) || road_.on_junction_lane(b, y.length);
      // SUMO tests a vehicle against a person with the box along its chord, corners uncut.
      const bool vehicles = !x.person && !y.person;
      footprints_[{a, b}].note(junction,
                               convex_polygons_overlap(footprint(a, x, junction, vehicles),
                                                       footprint(b, y, junction, vehicles)));
    }
  }

  // The agent's logged box, or at a junction step a vehicle's footprint as SUMO places it
  // (with its shape's cut corners against another vehicle).
  std::vector<risk::Vec2> footprint(int handle, const SumoAgent& a, bool junction,
                                    bool against_vehicle) const {
    if (!junction || a.person) return agent_footprint(a, std::nullopt, false);
    const bool cut =
        against_vehicle && sumo_shape_cuts_corners(libsumo::Vehicle::getShapeClass(a.id));
    return agent_footprint(a, road_.back_position(handle, a.length), cut);
  }

  // Posts the closed episodes whose after-window has elapsed.
  void post_ready(double t) {
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (t >= it->t_last + options_.window_after) {
        post(*it, t);
        it = pending_.erase(it);
      } else {
        ++it;
      }
    }
  }

  // SUMO context at the onset of each open conflict, read once per agent and pair.
  void note_contexts() {
    for (const auto& [a, b] : detector_.open_pairs()) {
      for (int h : {a, b}) {
        if (contexts_.count({a, b, h})) continue;
        const std::string& id = store_.id(h);
        const bool person = person_[static_cast<std::size_t>(h)];
        const std::string vtype =
            person ? libsumo::Person::getTypeID(id) : libsumo::Vehicle::getTypeID(id);
        contexts_[{a, b, h}] = to_context(read_link_context(id, person), vtype);
      }
    }
  }

  // On the stepping thread: cut the two windows out of the store (the store changes every
  // step). Classification and scoring run on the pool.
  void post(const risk::Episode& e, double now) {
    const double t0 = e.t_first - options_.window_before;
    const double t1 = std::min(now, e.t_last + options_.window_after);
    auto slot = std::make_unique<Slot>();
    slot->a = store_.window(e.a, t0, t1);
    slot->b = store_.window(e.b, t0, t1);
    slot->context_a = take_context(e.a, e.b, e.a);
    slot->context_b = take_context(e.a, e.b, e.b);
    if (const auto it = closed_footprints_.find({e.a, e.b, e.t_first});
        it != closed_footprints_.end()) {
      slot->logged_contact_stands = it->second.logged_contact_stands();
      closed_footprints_.erase(it);
    }
    if (slot->a.samples.size() < 2 || slot->b.samples.size() < 2) return;  // too short
    slot->handle_a = e.a;
    slot->handle_b = e.b;
    slot->window_end = t1;
    slot->t_last = e.t_last;
    ConflictRecord& r = slot->record;
    char id[16];
    std::snprintf(id, sizeof id, "c%06zu", slots_.size() + 1);  // slots_ only grows
    r.scene_id = id;
    r.t_start = e.t_first;
    r.t_end = e.t_last;
    r.min_ttc = e.min_ttc;
    Slot* target = slot.get();
    slots_.push_back(std::move(slot));
    post_pass(target, true);
  }

  // A pass of `target` on the pool: the analysis (first pass only), then the scoring unless
  // the analysis asked for more samples.
  void post_pass(Slot* target, bool analyse) {
    ++passes_posted_;
    boost::asio::post(pool_, [this, target, analyse] {
      const std::chrono::nanoseconds began = risk::thread_cpu_time();
      try {
        if (analyse) analyse_slot(*target);
        if (target->more_until <= target->window_end) score_slot(*target);
      } catch (...) {
        target->error = std::current_exception();
      }
      target->cpu += risk::thread_cpu_time() - began;
      target->done.store(true, std::memory_order_release);
      // The slot may be freed from here on; the count belongs to the run, which outlives the pool.
      passes_done_.fetch_add(1);
      passes_done_.notify_all();
    });
  }

  // The cases whose analysis asked for more samples, once they are recorded (or, at the end
  // of the run, with what there is): their windows extended, their scoring posted.
  void extend_ready(double now, bool final) {
    for (std::size_t i = next_emit_; i < slots_.size(); ++i) {
      Slot& slot = *slots_[i];
      if (!slot.done.load(std::memory_order_acquire) || slot.error ||
          slot.more_until <= slot.window_end || (!final && now < slot.more_until)) {
        continue;
      }
      const double until = std::min(now, slot.more_until);
      ConflictRecord& r = slot.record;
      extend(slot.a_initiates ? r.conflict.initiator : r.conflict.responder, slot.handle_a, until);
      extend(slot.a_initiates ? r.conflict.responder : r.conflict.initiator, slot.handle_b, until);
      slot.window_end = slot.more_until;  // asks for nothing more
      slot.done.store(false, std::memory_order_relaxed);
      post_pass(&slot, false);
    }
  }

  // A case whose pass is still running when the store is about to drop the samples after
  // its window (they are kept kRetention) would be extended with fewer of them than a case
  // analysed in time: what a run records would depend on how fast the workers were. Before
  // recording the step at `t` (which drops them), such a case's pass is waited for and the
  // case extended. Rare: the pool must be ~kRetention of simulated time behind.
  void keep_samples_of_late_cases(double t) {
    constexpr double kMargin = 1.0;  // [s], more than any step length
    bool waited = false;
    for (std::size_t i = next_emit_; i < slots_.size(); ++i) {
      const Slot& slot = *slots_[i];
      if (slot.window_end >= t - kRetention + kMargin || finished(slot)) continue;
      for (long n = passes_done_.load(); !slot.done.load(std::memory_order_acquire);
           n = passes_done_.load()) {
        passes_done_.wait(n);
      }
      waited = true;
    }
    // Their rollouts' horizons end at most recording_bound after the window, long before t.
    if (waited) extend_ready(t, false);
  }

  // Appends the agent's samples after its trajectory's last one, up to `until`.
  void extend(risk::Trajectory& t, int handle, double until) const {
    const double last = t.samples.back().t;
    if (!store_.known(handle) || store_.id(handle) != t.id || until <= last) return;
    risk::Trajectory more;
    try {
      more = store_.window(handle, last, until);
    } catch (const std::out_of_range&) {
      return;  // the agent left: nothing after its last sample
    }
    for (const risk::AgentState& s : more.samples) {
      if (s.t > last) t.samples.push_back(s);
    }
  }

  // Roles, PoR and type (with SUMO's right of way), and how long the case should be logged.
  void analyse_slot(Slot& slot) const {
    ConflictRecord& r = slot.record;
    const AgentContext& ca = slot.context_a;
    const AgentContext& cb = slot.context_b;
    // Right of way (taxonomy.md rule 1) decides crossing conflicts, and VRU ones at a
    // crossing, from both agents' SUMO context (risk/right_of_way.h).
    const risk::ConflictAnalysis analysis =
        risk::analyse_conflict(slot.a, slot.b, {}, {road_context(ca), road_context(cb)});
    const bool a_initiates = analysis.initiator == 0;
    r.conflict.scene_id = r.scene_id;
    r.conflict.initiator = std::move(a_initiates ? slot.a : slot.b);
    r.conflict.responder = std::move(a_initiates ? slot.b : slot.a);
    // Nobody reacts to a conflict before it could be predicted: the detector's horizon
    // bounds how early the PoR can be. The analysis keeps it where both are logged.
    r.conflict.por = std::min(std::max(analysis.por, r.t_start - detector_horizon_),
                              r.conflict.responder.t_end());
    r.conflict.type = analysis.type;
    r.initiator_context = a_initiates ? ca : cb;
    r.responder_context = a_initiates ? cb : ca;
    const std::string& ads = scenario_.ads.id;
    r.ads_role = r.conflict.initiator.id == ads   ? AdsRole::kInitiator
                 : r.conflict.responder.id == ads ? AdsRole::kResponder
                                                  : AdsRole::kNeither;
    slot.a_initiates = a_initiates;
    slot.more_until = std::min(r.conflict.por + options_.score.rollout.horizon,
                               slot.t_last + options_.recording_bound);
  }

  // The fractional collision of an analysed case.
  void score_slot(Slot& slot) const {
    ConflictRecord& r = slot.record;
    r.score = risk::score_conflict(r.conflict, model_, options_.score);
    // A contact of the logged boxes that SUMO's footprints never show is no logged collision.
    if (!slot.logged_contact_stands) r.score.logged = risk::RolloutOutcome{};
    if (r.ads_role != AdsRole::kNeither) r.ads_severity = r.score.logged.level;
  }

  // Hands the scored conflicts, in order, to the sink and frees them.
  void emit_ready() {
    while (next_emit_ < slots_.size() && finished(*slots_[next_emit_])) {
      const std::unique_ptr<Slot> slot = std::move(slots_[next_emit_++]);
      if (slot->error) std::rethrow_exception(slot->error);
      timing_.pool_cpu_s += std::chrono::duration<double>(slot->cpu).count();
      ++timing_.scored;
      if (options_.on_conflict) options_.on_conflict(std::move(slot->record));
    }
  }

  AgentContext take_context(int a, int b, int h) {
    const auto it = contexts_.find({a, b, h});
    if (it == contexts_.end()) return {};
    AgentContext c = std::move(it->second);
    contexts_.erase(it);
    return c;
  }

  RunResult finish() {
    info_.ads_inserted = ads_.inserted();
    info_.ads_insertion_delay = ads_.insertion_delay();
    info_.ads_teleported = ads_.teleported();
    info_.ads_removed = ads_.removed();
    info_.ads_distance_km = ads_.distance_km();
    info_.sumo_collisions = static_cast<int>(collided_.size());
    if (!ads_.inserted()) {
      spdlog::warn("the ADS '{}' was never inserted", ads_.id());
    }
    RunResult result{info_, timing_};
    return result;
  }

  const Scenario& scenario_;
  const risk::BehaviourModel& model_;
  const RunOptions& options_;
  SumoSession session_;
  AdsDriver ads_;
  ScriptedActors actors_;
  AgentReader reader_;
  risk::TrajectoryStore store_;
  risk::ConflictDetector detector_;
  double detector_horizon_;
  LaneTopology topology_;  // the network's lane relations, read once
  RoadContext road_;
  RunInfo info_;
  RunTiming timing_;
  double cpu_began_ = 0;  ///< the stepping thread's CPU time when this step began [s]
  long passes_posted_ = 0;             ///< pool passes posted (stepping thread)
  std::atomic<long> passes_done_{0};   ///< pool passes over (workers)
  std::vector<risk::AgentObservation> observations_;
  std::vector<bool> person_;  ///< by handle
  static constexpr std::size_t kAbsent = static_cast<std::size_t>(-1);
  std::vector<std::size_t> index_;  ///< by handle: its index in this step's agents, or kAbsent
  std::map<std::pair<int, int>, EpisodeFootprints> footprints_;  ///< open pairs
  std::map<std::tuple<int, int, double>, EpisodeFootprints> closed_footprints_;  ///< by episode
  std::vector<risk::Episode> pending_;
  std::map<std::tuple<int, int, int>, AgentContext> contexts_;
  std::vector<std::unique_ptr<Slot>> slots_;
  std::size_t next_emit_ = 0;  ///< slots_ before it are emitted (and null)
  bool ads_stopped_ = false;   ///< the ADS step hook asked to stop
  std::set<std::pair<std::string, std::string>> collided_;
  // Last member: destroyed (joined) first, before anything its tasks touch.
  boost::asio::thread_pool pool_;
};

}  // namespace

std::string run_id(const Scenario& scenario) {
  const std::string release = scenario.release.empty() ? "" : "-" + scenario.release;
  return scenario.name + release + "-s" + std::to_string(scenario.seed);
}

RunResult run_scenario(const Scenario& scenario, const risk::BehaviourModel& model,
                       const RunOptions& options, const std::atomic<bool>& stop) {
  Run run(scenario, model, options);
  return run.run(stop);
}

}  // namespace fraccol::sumo_bridge
