#include "fraccol/benchmark/benchmark_command.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "fraccol/risk/error.h"
#include "fraccol/risk/message_text.h"
#include "fraccol/common/atomic_file.h"
#include "fraccol/benchmark/benchmark_generator.h"
#include "fraccol/benchmark/benchmark_split.h"
#include "fraccol/corpus/export_command.h"

namespace fraccol::sumo_bridge {
namespace {

using risk::InputError;
using risk::Level;

// A stream that cannot fill the requested mix within this many candidates per scene is
// taken to be unable to (e.g. a share of 1 from a population that never collides).
constexpr std::uint64_t kCandidatesPerScene = 100;
constexpr std::uint64_t kMinCandidateLimit = 1000;

std::vector<Family> parse_families(const std::vector<std::string>& names) {
  if (names.empty()) return {kAllFamilies.begin(), kAllFamilies.end()};
  std::vector<Family> families;
  for (const std::string& name : names) {
    const std::optional<Family> f = parse_family(name);
    if (!f) {
      throw InputError("", 0, "--families",
                       "unknown family '" + name + "'; allowed: rear_end, cut_in, crossing, vru");
    }
    if (std::find(families.begin(), families.end(), *f) != families.end()) {
      throw InputError("", 0, "--families", "family '" + name + "' is given twice");
    }
    families.push_back(*f);
  }
  return families;
}

// Scenes and ground-truth levels, overall and per family.
struct Counts {
  std::size_t scenes = 0;
  std::array<std::size_t, 4> gt{0, 0, 0, 0};  // by Level

  void add(Level level) {
    ++scenes;
    ++gt[static_cast<int>(level)];
  }
  std::size_t collisions() const { return scenes - gt[static_cast<int>(Level::kNone)]; }
};

struct Tally {
  Counts all;
  std::map<Family, Counts> by_family;

  void add(Family family, Level level) {
    all.add(level);
    by_family[family].add(level);
  }
};

nlohmann::ordered_json counts_json(const Counts& c) {
  nlohmann::ordered_json gt;
  for (Level level : risk::kAllLevels) gt[std::string(risk::to_string(level))] = c.gt[static_cast<int>(level)];
  return {{"scenes", c.scenes}, {"collisions", c.collisions()}, {"gt", gt}};
}

nlohmann::ordered_json tally_json(const Tally& t, const std::vector<Family>& families) {
  nlohmann::ordered_json j = counts_json(t.all);
  j["collision_share"] = t.all.scenes ? double(t.all.collisions()) / double(t.all.scenes) : 0.0;
  nlohmann::ordered_json by_family;
  for (Family f : families) {
    const auto it = t.by_family.find(f);
    by_family[std::string(to_string(f))] = counts_json(it == t.by_family.end() ? Counts{} : it->second);
  }
  j["by_family"] = by_family;
  return j;
}

std::string kind_name(PopulationKind kind) {
  switch (kind) {
    case PopulationKind::kModel: return "model";
    case PopulationKind::kSumoKrauss: return "sumo:krauss";
    case PopulationKind::kSumoEidm: return "sumo:eidm";
  }
  return "";
}

nlohmann::ordered_json population_json(const Population& p) {
  nlohmann::ordered_json j = {{"spec", p.name}, {"kind", kind_name(p.kind)}};
  if (p.kind == PopulationKind::kModel) {
    j["responder"] =
        "synthetic human: holds its speed until PoR + its drawn reaction time, then brakes "
        "with the drawn jerk to the drawn steady deceleration (risk/responder_motion.h), speed "
        "commanded every step in speed mode 0";
    return j;
  }
  j["responder"] =
      "SUMO's own driver, never controlled (lane changes restricted to its route), desired "
      "speed = its start speed, parameters drawn per scene:";
  nlohmann::ordered_json ranges = nlohmann::ordered_json::array();
  for (const DriverRange& r : sumo_driver_ranges(p.kind)) {
    ranges.push_back({{"attribute", r.attribute}, {"lo", r.lo}, {"hi", r.hi}, {"step", r.step},
                      {"meaning", r.meaning}});
  }
  j["driver_ranges"] = ranges;
  return j;
}

nlohmann::ordered_json conditions_json(const std::vector<Family>& families) {
  nlohmann::ordered_json j;
  for (Family f : families) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const Condition& c : conditions(f)) {
      list.push_back({{"name", c.name}, {"lo", c.lo}, {"hi", c.hi}, {"unit", c.unit},
                      {"meaning", c.meaning}});
    }
    j[std::string(to_string(f))] = {{"conflict_type", risk::to_string(conflict_type(f))},
                                    {"conditions", list}};
  }
  return j;
}

nlohmann::ordered_json notes() {
  return {
      "Ground truth: the level of the first contact of the logged trajectories by the "
      "population's severity settings (fraccol score's logged_severity), none without contact.",
      "Selection on outcome (--collision-share): scenes are kept for their outcome, as SHRP2 "
      "keeps crashes and near-crashes. Sum(fc) estimates the number of GT collisions only over "
      "scenes drawn independently of their outcome: E[fc | GT collision] < 1 and "
      "E[fc | no collision] > 0, so a mix richer in collisions than the stream makes Sum(fc) "
      "fall short of GT and a poorer one makes it exceed GT, however good the model.",
      "An unbiased check compares Sum(fc) with GT on the unselected stream (no "
      "--collision-share), or weights each kept scene by the candidates' share of its outcome "
      "over the kept share (the candidate totals here give both).",
      "The scorer replays the responder's log until each rollout's own reaction time, so in a "
      "scene where the synthetic human reacted early the later-reacting rollouts inherit its "
      "braking: even with population = model, Sum(fc) over a stream of reacted logs can fall "
      "short of GT; --responder-log unreacted gives the scorer logs without the reaction.",
  };
}

// Which candidates are kept: the first N, or, selecting on outcome, each until its quota of
// round(N·P) colliding and N − round(N·P) non-colliding scenes is full.
struct Selection {
  bool on_outcome = false;
  std::size_t scenes = 0, colliding = 0, clear = 0;

  Selection(std::size_t n, std::optional<double> share) : on_outcome(share.has_value()), scenes(n) {
    colliding = share ? static_cast<std::size_t>(std::llround(double(n) * *share)) : 0;
    clear = n - colliding;
  }
  bool keeps(bool collides, const Counts& kept) const {
    if (!on_outcome) return true;
    return collides ? kept.collisions() < colliding : kept.scenes - kept.collisions() < clear;
  }
  bool done(const Counts& kept) const {
    if (!on_outcome) return kept.scenes == scenes;
    return kept.collisions() == colliding && kept.scenes - kept.collisions() == clear;
  }
};

// SUMO's scratch directory (per-episode routes, error log, collision output), removed when
// the benchmark ends however it ends. Under the system's temporary directory: SUMO misreads
// some paths (one with a ':' is taken for host:port).
struct ScratchDir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / fmt::format("fraccol-benchmark-{}", ::getpid());
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

}  // namespace

std::string run_benchmark(const BenchmarkArgs& args) {
  if (args.scenes < 1) throw InputError("", 0, "--scenes", "must be at least 1");
  if (args.collision_share && !(*args.collision_share >= 0 && *args.collision_share <= 1)) {
    throw InputError("", 0, "--collision-share",
                     "must be in [0, 1], got " + risk::number_text(*args.collision_share));
  }
  const std::vector<Family> families = parse_families(args.families);
  std::vector<risk::ConflictGroup> groups;
  for (Family f : families) groups.push_back(risk::group_of(conflict_type(f)));
  const std::string spec = args.population.empty()
                               ? (args.source_dir / "scenarios/populations/nieon.yaml").string()
                               : args.population;
  const std::filesystem::path population_file = spec;
  require_not_an_input(args.out, {"scenes.csv", "meta.csv", "benchmark.json"}, "--out",
                       {&population_file});
  const Population population = load_population(spec, groups);
  if (args.responder_log != "reacted" && args.responder_log != "unreacted") {
    throw InputError("", 0, "--responder-log",
                     "unknown value '" + args.responder_log + "'; allowed: reacted, unreacted");
  }
  const bool unreacted = args.responder_log == "unreacted";
  if (unreacted && !population.model) {
    throw InputError("", 0, "--responder-log",
                     "'unreacted' needs a population model file; SUMO drivers have no "
                     "no-reaction episode");
  }
  if (args.calibrate_scenes && !args.calibrate_on) {
    throw InputError("", 0, "--calibrate-scenes", "needs --calibrate-on SEED (the fit sample)");
  }
  if (args.calibrate_scenes && *args.calibrate_scenes < 1) {
    throw InputError("", 0, "--calibrate-scenes", "must be at least 1");
  }
  if (args.calibrate_on && *args.calibrate_on == args.seed) {
    throw InputError("", 0, "--calibrate-on",
                     fmt::format("must differ from --seed {}: the fit and test samples would be "
                                 "the same scenes",
                                 args.seed));
  }
  std::optional<nlohmann::ordered_json> calibration;
  if (args.calibrate_on) {
    require_not_an_input(args.out,
                         {"fit", "fit/scenes.csv", "fit/meta.csv", "fit/benchmark.json",
                          "fit/model.yaml", "fit/calibration.json", "fit/model_timing.yaml",
                          "fit/calibration_timing.json", "verify-literature",
                          "verify-calibrated", "verify-calibrated-timing"},
                         "--out", {&population_file});
    // The fit sample and its calibration first: a sample that cannot be fitted (exit 2)
    // leaves the test sample unwritten.
    const std::string fit = run_benchmark(fit_sample_args(args));
    spdlog::info("benchmark: fit sample: {}", fit);
    calibration = calibrate_fit_sample(args);
  }

  const Selection selection(args.scenes, args.collision_share);
  const std::uint64_t limit = std::max<std::uint64_t>(kMinCandidateLimit,
                                                      kCandidatesPerScene * args.scenes);

  std::filesystem::create_directories(args.out);
  AtomicFile scenes(args.out / "scenes.csv");
  AtomicFile meta(args.out / "meta.csv");
  scenes.stream() << scenes_csv_header() << '\n';
  meta.stream() << meta_csv_header() << '\n';
  const ScratchDir scratch;
  Tally kept, candidates;
  {
    CandidateStream stream(population, families, args.seed, args.source_dir, scratch.path);
    while (!selection.done(kept.all)) {
      if (stream.generated() >= limit) {
        throw std::runtime_error(fmt::format(
            "benchmark: {} candidates gave {} of {} colliding and {} of {} non-colliding "
            "scenes; the population and families cannot fill --collision-share {}",
            stream.generated(), kept.all.collisions(), selection.colliding,
            kept.all.scenes - kept.all.collisions(), selection.clear, *args.collision_share));
      }
      const Candidate c = stream.next();
      const Level gt = c.logged.level;
      candidates.add(c.scene.family, gt);
      if (!selection.keeps(gt != Level::kNone, kept.all)) continue;
      kept.add(c.scene.family, gt);
      const risk::ConflictCase& log = unreacted ? *c.unreacted : c.conflict;
      write_scene_rows(scenes.stream(), log.scene_id, log.initiator);
      write_scene_rows(scenes.stream(), log.scene_id, log.responder);
      write_meta_row(meta.stream(), log.scene_id, log, gt);
      spdlog::debug("benchmark: kept {} ({})", c.conflict.scene_id, risk::to_string(gt));
    }
  }

  nlohmann::ordered_json family_names = nlohmann::ordered_json::array();
  for (Family f : families) family_names.push_back(to_string(f));
  nlohmann::ordered_json share = {
      {"requested", args.collision_share ? nlohmann::ordered_json(*args.collision_share) : nullptr},
      {"realised", double(kept.all.collisions()) / double(kept.all.scenes)}};
  nlohmann::ordered_json summary = {
      {"population", population_json(population)},
      {"seed", args.seed},
      {"families", family_names},
      {"scenes", args.scenes},
      {"collision_share", share},
      {"responder_log", unreacted ? "unreacted: the scene's no-reaction episode, labelled with "
                                    "the reacting responder's outcome"
                                  : "reacted: the episode as it happened"},
      {"selection", args.collision_share ? "on outcome: candidates in stream order until the "
                                           "colliding and non-colliding quotas are filled"
                                         : "none: the first N candidates"},
      {"kept", tally_json(kept, families)},
      {"candidates", tally_json(candidates, families)},
      {"episode",
       {{"step_length", kStepLength},
        {"por", kPrePor},
        {"end", kPrePor + kPostPor},
        {"family_of_candidate", "families[i mod F], in the order given"}}},
      {"initial_conditions", conditions_json(families)},
      {"notes", notes()},
  };
  scenes.commit();
  meta.commit();
  std::optional<OutOfSample> split;
  if (calibration) {
    split = score_out_of_sample(args, *calibration);
    summary["out_of_sample"] = split->json;
  }
  AtomicFile json(args.out / "benchmark.json");
  json.stream() << summary.dump(2) << '\n';
  json.commit();
  return fmt::format(
      "benchmark: {} scenes ({} colliding: L0 {}, L1 {}, L2 {}) kept of {} candidates ({} "
      "colliding) -> {}",
      kept.all.scenes, kept.all.collisions(), kept.all.gt[0], kept.all.gt[1], kept.all.gt[2],
      candidates.all.scenes, candidates.all.collisions(), args.out.string()) +
         (split ? "\n" + split->text : std::string());
}

}  // namespace fraccol::sumo_bridge
