// Scripted initiators in real SUMO do what their scenario says: a lane change takes its
// `duration` as a lateral motion (not a jump), and a person's `speed` action, started by its
// trigger, sets its walking speed.
#include "fraccol/sumo/sumo_actors.h"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "fraccol/scenario/scenario.h"
#include "fraccol/sumo/sumo_agents.h"
#include "fraccol/sumo/sumo_session.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = FRACCOL_SOURCE_DIR;

struct RunDir {
  fs::path path = fs::temp_directory_path() / ("scripted_actors_" + std::to_string(getpid()));
  RunDir() { fs::create_directories(path); }
  ~RunDir() { fs::remove_all(path); }
};

Scenario scenario_from(const std::string& yaml) {
  return parse_scenario(yaml, "scripted", kSource / "scenarios");
}

// Steps SUMO with the scenario's initiators for `seconds`, calling `observe(t)` after each step.
template <class Observe>
void run(const Scenario& scenario, double seconds, Observe observe) {
  const RunDir dir;
  const SumoSession session(sumo_command(scenario, seconds, dir.path), dir.path / "sumo-errors.log");
  ScriptedActors actors(scenario.initiators, scenario.ads.id, scenario.step_length);
  actors.insert();
  AgentReader reader;
  for (double t = 0; t < seconds - 1e-9;) {
    libsumo::Simulation::step();
    t = libsumo::Simulation::getTime();
    actors.after_step(t, reader.read(t));
    observe(t);
  }
}

// The highway: hw_in's lanes are straight along +x, 3.2 m apart (y = -8, -4.8, -1.6).
std::string lane_change_scenario(double duration, bool global_option) {
  std::string yaml =
      "network: ../networks/highway/highway.net.xml\n"
      "step_length: 0.1\n"
      "ads: {route: [hw_in], depart: 30}\n"
      "initiators:\n"
      "  - id: changer\n"
      "    route: [hw_in]\n"
      "    depart_lane: \"2\"\n"
      "    depart_pos: \"20\"\n"
      "    depart_speed: \"20\"\n"
      "    trigger: {time: 1.0}\n"
      "    action: {lane_change: -1, duration: " + std::to_string(duration) + "}\n";
  // A global lane-change duration other than the scripted one does not set it.
  if (global_option) yaml += "sumo_args: [--lanechange.duration, \"5\"]\n";
  return yaml;
}

struct LateralMotion {
  std::optional<double> first_moved;  ///< first step at which y has left lane 2's centre [s]
  std::optional<double> arrived;      ///< first step at which y is on lane 1's centre [s]
  std::vector<std::pair<double, double>> samples;  ///< (t, y)
};

LateralMotion measure_lane_change(double duration, bool global_option) {
  LateralMotion m;
  run(scenario_from(lane_change_scenario(duration, global_option)), 8.0, [&](double t) {
    const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition("changer");
    m.samples.emplace_back(t, p.y);
    if (!m.first_moved && p.y < -1.6 - 1e-6) m.first_moved = t;
    if (!m.arrived && std::abs(p.y + 4.8) < 1e-6) m.arrived = t;
  });
  return m;
}

class ScriptedLaneChange : public ::testing::TestWithParam<std::tuple<double, bool>> {};

TEST_P(ScriptedLaneChange, TakesItsDurationAsAnEvenLateralMotion) {
  const auto [duration, global_option] = GetParam();
  const LateralMotion m = measure_lane_change(duration, global_option);
  ASSERT_TRUE(m.first_moved);
  ASSERT_TRUE(m.arrived);
  // The first lateral step is the one after the trigger; the last one `duration` later.
  const double step = 0.1;
  EXPECT_NEAR(*m.arrived - (*m.first_moved - step), duration, step / 2);
  // Between, y moves 3.2 m / duration per second: at each step within 1 step's motion.
  const double speed = 3.2 / duration;
  for (const auto& [t, y] : m.samples) {
    if (t < *m.first_moved || t > *m.arrived) continue;
    const double expected = -1.6 - speed * (t - (*m.first_moved - step));
    EXPECT_NEAR(y, expected, speed * step + 1e-6) << "t = " << t;
  }
}

INSTANTIATE_TEST_SUITE_P(Durations, ScriptedLaneChange,
                         ::testing::Combine(::testing::Values(1.0, 3.0),
                                            ::testing::Values(false, true)));

TEST(ScriptedPerson, ItsSpeedActionStartsAtItsTrigger) {
  // On the signalised junction's south arm, walking on its sidewalk toward the junction.
  const std::string yaml =
      "network: ../networks/signalised/signalised.net.xml\n"
      "step_length: 0.1\n"
      "ads: {route: [n_in], depart: 30}\n"
      "initiators:\n"
      "  - id: walker\n"
      "    person: true\n"
      "    route: [s_in, n_out]\n"
      "    depart_pos: \"20\"\n"
      "    trigger: {time: 3.0}\n"
      "    action: {speed: 0.5}\n";
  std::vector<std::pair<double, double>> speeds;
  run(scenario_from(yaml), 6.0, [&](double t) {
    speeds.emplace_back(t, libsumo::Person::getSpeed("walker"));
  });
  bool before = false, after = false;
  for (const auto& [t, v] : speeds) {
    if (t > 1.0 && t < 2.9) {
      EXPECT_GT(v, 0.6) << "t = " << t;  // its vType's pace before the trigger
      before = true;
    }
    if (t > 3.15) {
      // At most the set speed; SUMO's pedestrian model dawdles by up to 20 %
      // (--pedestrian.striping.dawdling, default 0.2).
      EXPECT_LE(v, 0.5 + 1e-9) << "t = " << t;
      EXPECT_GE(v, 0.5 * (1 - 0.2) - 1e-9) << "t = " << t;
      after = true;
    }
  }
  EXPECT_TRUE(before);
  EXPECT_TRUE(after);
}

}  // namespace
}  // namespace fraccol::sumo_bridge
