// Measurement noise: its estimate from a log, the smoothing width, the smoothed log, and the
// analysis of the shipped example scenes with 5 cm of position noise.
#include "fraccol/risk/measurement_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "fraccol/risk/conflict_analysis.h"
#include "fraccol/risk/geometry.h"
#include "fraccol/risk/scene_reader.h"

namespace fraccol::risk {
namespace {

constexpr double kPi = std::numbers::pi;

// 16 s at 10 Hz: 15 m/s, braking at 4 m/s² from t = 6 s to a stop, turning left at 0.2 rad/s
// from t = 3 s to 5 s — exact kinematics, heading crossing ±π on the way.
Trajectory manoeuvring_car() {
  Trajectory x;
  x.id = "car";
  x.length = 4.5;
  x.width = 1.8;
  double px = 0, py = 0, heading = 3.0, speed = 15;
  for (int k = 0; k <= 160; ++k) {
    const double t = 0.1 * k;
    x.samples.push_back({t, px, py, wrap_angle(heading), speed});
    const double yaw_rate = t >= 3 && t < 5 ? 0.2 : 0;
    const double accel = t >= 6 && speed > 0 ? -4 : 0;
    px += 0.1 * speed * std::cos(heading);
    py += 0.1 * speed * std::sin(heading);
    heading += 0.1 * yaw_rate;
    speed = std::max(0.0, speed + 0.1 * accel);
  }
  return x;
}

Trajectory with_noise(Trajectory x, double position, double heading, double speed,
                      unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  for (AgentState& s : x.samples) {
    s.x += position * n(rng);
    s.y += position * n(rng);
    s.heading = wrap_angle(s.heading + heading * n(rng));
    s.speed += speed * n(rng);
  }
  return x;
}

TEST(MeasurementNoise, ExactKinematicsHaveNone) {
  // Onsets of braking and turning are a few samples among 160: the median ignores them.
  const NoiseEstimate n = estimate_noise(manoeuvring_car());
  EXPECT_LT(n.position, 1e-9);
  EXPECT_LT(n.heading, 1e-9);
  EXPECT_LT(n.speed, 1e-9);
  EXPECT_FALSE(denoised_for_analysis(manoeuvring_car()).has_value());
}

TEST(MeasurementNoise, ASimulatorsCoarseStepsAreNotNoise) {
  // As SUMO logs a dawdling driver at 0.5 s on an OpenStreetMap lane whose length attribute
  // is 2 % short of its shape: the speed jumps by up to ±0.3 m/s each step and the position
  // advances 1.02·v·Δt along the heading, with one lane change (3.2 m sideways in a step).
  // Its third differences are far above every floor, but it moves along its heading.
  Trajectory x;
  x.id = "dawdler";
  x.length = 5;
  x.width = 1.8;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> dawdle(-0.3, 0.3);
  double px = 0, py = 0, speed = 24;
  const double heading = 0.7;
  for (int k = 0; k <= 60; ++k) {
    x.samples.push_back({0.5 * k, px, py, heading, speed});
    speed += dawdle(rng);
    px += 1.02 * 0.5 * speed * std::cos(heading);
    py += 1.02 * 0.5 * speed * std::sin(heading);
    if (k == 30) {
      px -= 3.2 * std::sin(heading);
      py += 3.2 * std::cos(heading);
    }
  }
  const NoiseEstimate n = estimate_noise(x);
  EXPECT_GT(n.position, kNoisyPosition);
  EXPECT_GT(n.speed, kNoisySpeed);
  EXPECT_LT(n.kinematic, 1e-9);
  EXPECT_FALSE(denoised_for_analysis(x).has_value());
}

TEST(MeasurementNoise, EstimatesTheNoiseAddedToEachColumn) {
  // Over 20 seeds the estimate's mean is within 5 % of what was added (its spread per log
  // is about 10 % at 160 samples), and the heading is read across the ±π seam.
  double position = 0, heading = 0, speed = 0, kinematic = 0;
  constexpr int kSeeds = 20;
  for (unsigned seed = 0; seed < kSeeds; ++seed) {
    const NoiseEstimate n = estimate_noise(with_noise(manoeuvring_car(), 0.05, 0.01, 0.2, seed));
    position += n.position / kSeeds;
    heading += n.heading / kSeeds;
    speed += n.speed / kSeeds;
    kinematic += n.kinematic / kSeeds;
  }
  // position is the larger of x's and y's: above 0.05 on average, by less than 10 %.
  EXPECT_GT(position, 0.05);
  EXPECT_LT(position, 0.055);
  EXPECT_NEAR(heading, 0.01, 0.0005);
  EXPECT_NEAR(kinematic, 0.05, 0.005);
  // The speed's: the braking's start and stop add a few large third differences (+5 %).
  EXPECT_NEAR(speed, 0.2, 0.015);
}

TEST(MeasurementNoise, WidthGrowsWithTheNoiseUpToItsBound) {
  // Without smoothing the rate over one interval has √2·σ/Δt of noise: a width is needed
  // above σ = 0.05·0.1/√2 = 3.5 mm for a 0.05 m/s bound.
  const double h5 = smoothing_width(0.05, 0.1, 0.05);
  const double h20 = smoothing_width(0.20, 0.1, 0.05);
  EXPECT_GT(h5, 0.1);
  // A local quadratic's rate noise falls as h^(-3/2): four times the noise, 4^(2/3) ≈ 2.5
  // times the width (within the ladder's step).
  EXPECT_NEAR(h20 / h5, std::pow(4.0, 2.0 / 3), 0.3);
  EXPECT_EQ(smoothing_width(10.0, 0.1, 0.05), kMaxSmoothingWidth);
}

TEST(MeasurementNoise, SmoothedRatesKeepANoiseWithinTheirBounds) {
  // On a straight constant-speed log with 5 cm of noise, the lateral speed read over one
  // sample interval has 0.71 m/s of noise raw; smoothed, at most the bound the analysis asks
  // (0.3 m/s / 6 = 0.05 m/s), up to the sampling error of 1,000 correlated intervals (10 %).
  Trajectory straight;
  straight.id = "s";
  straight.length = 4.5;
  straight.width = 1.8;
  for (int k = 0; k <= 1000; ++k) straight.samples.push_back({0.1 * k, 1.5 * k, 0, 0, 15});
  const Trajectory noisy = with_noise(straight, 0.05, 0, 0, 7);
  const std::optional<Trajectory> smooth = denoised_for_analysis(noisy);
  ASSERT_TRUE(smooth.has_value());
  const auto rate_noise = [](const Trajectory& x) {
    double sum = 0;
    int n = 0;
    for (std::size_t k = 20; k + 21 < x.samples.size(); ++k, ++n) {
      const double v = (x.samples[k + 1].y - x.samples[k].y) / 0.1;
      sum += v * v;
    }
    return std::sqrt(sum / n);
  };
  EXPECT_GT(rate_noise(noisy), 0.6);
  EXPECT_LT(rate_noise(*smooth), 0.05 * 1.10);
  // Only the noisy columns change: heading and speed are exact and stay as they were.
  for (std::size_t k = 0; k < noisy.samples.size(); ++k) {
    EXPECT_EQ(smooth->samples[k].heading, noisy.samples[k].heading);
    EXPECT_EQ(smooth->samples[k].speed, noisy.samples[k].speed);
    EXPECT_EQ(smooth->samples[k].t, noisy.samples[k].t);
  }
}

TEST(MeasurementNoise, AQuadraticMotionIsKeptByTheSmoothing) {
  // A local quadratic fit reproduces constant acceleration exactly: smoothing the noise off
  // a braking log leaves it near the true positions, not cut short by the braking.
  const Trajectory exact = manoeuvring_car();
  const Trajectory noisy = with_noise(exact, 0.05, 0, 0, 3);
  const std::optional<Trajectory> smooth = denoised_for_analysis(noisy);
  ASSERT_TRUE(smooth.has_value());
  double raw = 0, smoothed = 0;
  for (std::size_t k = 0; k < exact.samples.size(); ++k) {
    const auto error = [&](const Trajectory& x) {
      return std::hypot(x.samples[k].x - exact.samples[k].x, x.samples[k].y - exact.samples[k].y);
    };
    raw += error(noisy) * error(noisy);
    smoothed += error(*smooth) * error(*smooth);
  }
  EXPECT_LT(std::sqrt(smoothed), 0.5 * std::sqrt(raw));
}

// The example scenes (scenarios/examples) by id, each agent's positions moved by `sigma` of
// Gaussian noise (none when `seed` is 0).
std::map<std::string, Scene> example_scenes(unsigned seed, double sigma = 0.05) {
  SceneReader reader(std::filesystem::path(FRACCOL_SOURCE_DIR) / "scenarios/examples/scenes.csv");
  std::map<std::string, Scene> out;
  unsigned agent = 0;
  while (std::optional<Scene> s = reader.next()) {
    if (seed != 0) {
      for (Trajectory& t : s->agents) t = with_noise(t, sigma, 0, 0, seed * 100 + agent++);
    }
    out.emplace(s->id, std::move(*s));
  }
  return out;
}

ConflictAnalysis analysed(const Scene& s, bool smooth) {
  std::array<Trajectory, 2> agents = {s.agents[0], s.agents[1]};
  for (Trajectory& t : agents) {
    if (!smooth) continue;
    if (std::optional<Trajectory> d = denoised_for_analysis(t)) t = std::move(*d);
  }
  return analyse_conflict(agents[0], agents[1]);
}

TEST(MeasurementNoise, ExampleScenesWithFiveCentimetresOfNoiseKeepTypeRolesAndPor) {
  // Over 8 seeds every example keeps its type and initiator and its PoR within 0.2 s (two
  // 0.1 s samples). Read raw, the same logs move the head-on's PoR by up to 0.8 s: the
  // lateral speed over one interval is 0.7 m/s of noise against the 0.3 m/s cue.
  const std::map<std::string, Scene> clean = example_scenes(0);
  double raw_worst = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    for (const auto& [id, scene] : example_scenes(seed)) {
      const ConflictAnalysis truth = analysed(clean.at(id), true);
      const ConflictAnalysis smooth = analysed(scene, true);
      EXPECT_EQ(smooth.type, truth.type) << id << " seed " << seed;
      EXPECT_EQ(smooth.initiator, truth.initiator) << id << " seed " << seed;
      EXPECT_LE(std::abs(smooth.por - truth.por), 0.2 + 1e-9) << id << " seed " << seed;
      raw_worst = std::max(raw_worst, std::abs(analysed(scene, false).por - truth.por));
    }
  }
  EXPECT_GT(raw_worst, 0.3);
}

TEST(MeasurementNoise, AHeadingThatIsNotTheDirectionOfTravelIsFound) {
  constexpr double k30 = 30 * kPi / 180;
  // The manoeuvring car agrees with itself; so does every example with 10 cm of noise on its
  // positions, the walker's 0.14 m steps included (shorter than 10σ̂, they are not compared).
  EXPECT_FALSE(heading_disagreement(manoeuvring_car(), k30).has_value());
  for (unsigned seed = 1; seed <= 8; ++seed) {
    for (const auto& [id, scene] : example_scenes(seed, 0.10)) {
      for (const Trajectory& t : scene.agents) {
        EXPECT_FALSE(heading_disagreement(t, k30).has_value()) << id << " " << t.id;
      }
    }
  }
  // Turned by 40° (a heading off its travel), it is found, and the median says by how much;
  // an unsigned speed while reversing reads as 180°.
  Trajectory turned = manoeuvring_car();
  for (AgentState& a : turned.samples) a.heading = wrap_angle(a.heading + 40 * kPi / 180);
  const std::optional<double> off = heading_disagreement(turned, k30);
  ASSERT_TRUE(off.has_value());
  EXPECT_NEAR(*off, 40 * kPi / 180, 1e-3);
  Trajectory reversing = manoeuvring_car();
  for (AgentState& a : reversing.samples) a.heading = wrap_angle(a.heading + kPi);
  EXPECT_NEAR(heading_disagreement(reversing, k30).value_or(0), kPi, 0.01);
  for (AgentState& a : reversing.samples) a.speed = -a.speed;
  EXPECT_FALSE(heading_disagreement(reversing, k30).has_value());
}

// The counts that decide both checks stop once the rest of a log cannot change the answer, so
// a log whose first steps say no and whose later ones, more of them, say yes is still a yes.
TEST(MeasurementNoise, BothChecksCountTheStepsThatComeLate) {
  constexpr std::size_t kClean = 60;  // of 161 samples
  Trajectory noisy = manoeuvring_car();
  const Trajectory shaken = with_noise(noisy, 0.2, 0, 0, 3);
  for (std::size_t i = kClean; i < noisy.samples.size(); ++i) noisy.samples[i] = shaken.samples[i];
  EXPECT_TRUE(denoised_for_analysis(noisy).has_value());
  Trajectory early = manoeuvring_car();  // the other way round: the noisy steps are fewer
  for (std::size_t i = 0; i < kClean; ++i) early.samples[i] = shaken.samples[i];
  EXPECT_FALSE(denoised_for_analysis(early).has_value());
  // A heading off its travel from the 40th sample on, of the car's 98 moving steps.
  Trajectory turned = manoeuvring_car();
  for (std::size_t i = 40; i < turned.samples.size(); ++i) {
    turned.samples[i].heading = wrap_angle(turned.samples[i].heading + 40 * kPi / 180);
  }
  EXPECT_TRUE(heading_disagreement(turned, 30 * kPi / 180).has_value());
}

}  // namespace
}  // namespace fraccol::risk
