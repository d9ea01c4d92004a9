// What `fraccol score` spends per conflict, stage by stage, on the whole-command speed
// scene set (README "Speed", scripts/make_speed_scenes.py): reading the scenes, the conflict
// analysis, score_conflict's rollout setup, kernels and severity (ScoreTimings), and the
// conflict's RESULTS row (formatted as `fraccol score` writes it, into memory), for the fast
// and the reference kernel in the same run. Process start, the model and the file itself are
// what scripts/speed_score.sh finds left of the command's time.
//
// Run: scripts/speed_score.sh, or FRACCOL_SPEED_SCENES=DIR/scenes.csv
// FRACCOL_SPEED_MODEL=DIR/model.yaml score_speed.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "fraccol/corpus/results_csv.h"
#include "fraccol/risk/behaviour_model.h"
#include "fraccol/risk/conflict_analysis.h"
#include "fraccol/risk/scene_reader.h"
#include "fraccol/risk/scorer.h"
#include "fraccol/risk/thread_cpu_time.h"

namespace {

using namespace fraccol;
// Thread CPU time: the stages' figures stay meaningful on a loaded machine.
struct Clock {
  static std::chrono::nanoseconds now() { return risk::thread_cpu_time(); }
};

std::string env(const char* name) {
  const char* value = std::getenv(name);
  if (!value) throw std::runtime_error(std::string("set ") + name + " (see scripts/speed_score.sh)");
  return value;
}

const risk::BehaviourModel& model() {
  static const risk::BehaviourModel m = risk::load_behaviour_model(env("FRACCOL_SPEED_MODEL"));
  return m;
}

double micros(std::chrono::nanoseconds d) { return std::chrono::duration<double, std::micro>(d).count(); }

void whole_score(benchmark::State& state, risk::Kernel kernel) {
  const std::string scenes = env("FRACCOL_SPEED_SCENES");
  risk::ScoreTimings timings;
  risk::ScoreOptions options;
  options.kernel = kernel;
  options.timings = &timings;
  std::chrono::nanoseconds parse{0}, analysis{0}, output{0};
  std::ostringstream rows;
  double conflicts = 0;
  double fc = 0;
  for (auto _ : state) {
    risk::SceneReader reader(scenes);
    for (;;) {
      auto t0 = Clock::now();
      std::optional<risk::Scene> scene = reader.next();
      auto t1 = Clock::now();
      parse += t1 - t0;
      if (!scene) break;
      const risk::ConflictAnalysis a = risk::analyse_conflict(scene->agents[0], scene->agents[1]);
      analysis += Clock::now() - t1;
      risk::ConflictCase c;
      c.initiator = std::move(scene->agents[a.initiator]);
      c.responder = std::move(scene->agents[1 - a.initiator]);
      c.por = a.por;
      c.type = a.type;
      const risk::ConflictScore sc = risk::score_conflict(c, model(), options);
      const auto t2 = Clock::now();
      rows.str({});
      sumo_bridge::write_result_row(rows, c, sc, std::nullopt);
      output += Clock::now() - t2;
      fc += sc.pmf.fc();
      conflicts += 1;
    }
  }
  const auto per_conflict = [&](std::chrono::nanoseconds d) {
    return benchmark::Counter(micros(d) / conflicts);
  };
  state.counters["conflicts"] = conflicts / static_cast<double>(state.iterations());
  state.counters["parse_us"] = per_conflict(parse);
  state.counters["analysis_us"] = per_conflict(analysis);
  state.counters["setup_us"] = per_conflict(timings.setup);
  state.counters["kernel_us"] = per_conflict(timings.kernel);
  state.counters["severity_us"] = per_conflict(timings.severity);
  state.counters["output_us"] = per_conflict(output);
  state.counters["fc_sum"] = fc / static_cast<double>(state.iterations());  // keeps the work
  state.SetLabel(kernel == risk::Kernel::kFast ? "fast" : "reference");
}

void BM_WholeScoreFast(benchmark::State& state) { whole_score(state, risk::Kernel::kFast); }
void BM_WholeScoreReference(benchmark::State& state) {
  whole_score(state, risk::Kernel::kReference);
}

BENCHMARK(BM_WholeScoreFast)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_WholeScoreReference)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
