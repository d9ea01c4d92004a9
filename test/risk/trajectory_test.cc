#include "fraccol/risk/trajectory.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace fraccol::risk {
namespace {

using std::numbers::pi;

Trajectory make(std::vector<AgentState> samples) {
  Trajectory tr;
  tr.id = "veh";
  tr.length = 4.5;
  tr.width = 1.8;
  tr.samples = std::move(samples);
  return tr;
}

// t, x, y, heading, speed.
const Trajectory kThree =
    make({{0.0, 0, 0, 0.0, 10}, {1.0, 10, 2, 0.4, 12}, {3.0, 20, 10, 0.2, 4}});

TEST(Trajectory, InterpolatesLinearlyBetweenSamples) {
  const AgentState s = kThree.state_at(0.25);
  EXPECT_DOUBLE_EQ(s.t, 0.25);
  EXPECT_NEAR(s.x, 2.5, 1e-12);
  EXPECT_NEAR(s.y, 0.5, 1e-12);
  EXPECT_NEAR(s.heading, 0.1, 1e-12);
  EXPECT_NEAR(s.speed, 10.5, 1e-12);
  const AgentState u = kThree.state_at(2.5);  // three quarters into [1, 3]
  EXPECT_NEAR(u.x, 17.5, 1e-12);
  EXPECT_NEAR(u.y, 8.0, 1e-12);
  EXPECT_NEAR(u.heading, 0.25, 1e-12);
  EXPECT_NEAR(u.speed, 6.0, 1e-12);
}

TEST(Trajectory, ReproducesSamplesAtTheirTimes) {
  for (const AgentState& a : kThree.samples) {
    const AgentState s = kThree.state_at(a.t);
    EXPECT_NEAR(s.x, a.x, 1e-12);
    EXPECT_NEAR(s.y, a.y, 1e-12);
    EXPECT_NEAR(s.heading, a.heading, 1e-12);
    EXPECT_NEAR(s.speed, a.speed, 1e-12);
  }
}

TEST(Trajectory, ClampsOutsideTheLoggedInterval) {
  const AgentState before = kThree.state_at(-5);
  EXPECT_EQ(before.x, 0);
  EXPECT_EQ(before.speed, 10);
  const AgentState after = kThree.state_at(100);
  EXPECT_EQ(after.x, 20);
  EXPECT_EQ(after.y, 10);
  EXPECT_EQ(after.heading, 0.2);
  EXPECT_EQ(after.speed, 4);
}

TEST(Trajectory, HeadingTakesTheShorterArcAcrossPi) {
  // 179° → −179°: the short way passes through ±180°, not through 0°.
  const double h0 = 179 * pi / 180;
  const Trajectory tr = make({{0.0, 0, 0, h0, 5}, {1.0, -5, 0, -h0, 5}});
  EXPECT_NEAR(std::abs(tr.state_at(0.5).heading), pi, 1e-12);
  EXPECT_NEAR(tr.state_at(0.25).heading, 179.5 * pi / 180, 1e-12);
  EXPECT_NEAR(tr.state_at(0.75).heading, -179.5 * pi / 180, 1e-12);
  EXPECT_NEAR(tr.yaw_rate_at(0.5), 2 * pi / 180, 1e-12);  // +2° over 1 s, counter-clockwise
}

TEST(Trajectory, AccelerationIsTheSlopeOfTheContainingInterval) {
  EXPECT_NEAR(kThree.acceleration_at(0.5), 2.0, 1e-12);   // (12 − 10)/1
  EXPECT_NEAR(kThree.acceleration_at(1.0), -4.0, 1e-12);  // a sample starts its interval
  EXPECT_NEAR(kThree.acceleration_at(2.0), -4.0, 1e-12);  // (4 − 12)/2
  EXPECT_NEAR(kThree.acceleration_at(-1.0), 2.0, 1e-12);  // clamped to the first interval
  EXPECT_NEAR(kThree.acceleration_at(9.0), -4.0, 1e-12);  // and to the last
}

TEST(Trajectory, YawRateIsTheWrappedHeadingSlope) {
  EXPECT_NEAR(kThree.yaw_rate_at(0.5), 0.4, 1e-12);
  EXPECT_NEAR(kThree.yaw_rate_at(2.0), -0.1, 1e-12);  // (0.2 − 0.4)/2
  const Trajectory wrap = make({{0.0, 0, 0, 3.1, 5}, {0.1, 0, 0, -3.1, 5}});
  EXPECT_NEAR(wrap.yaw_rate_at(0.05), (2 * pi - 6.2) / 0.1, 1e-9);
}

TEST(Trajectory, SingleSampleIsConstant) {
  const Trajectory one = make({{2.0, 3, 4, 1.0, 7}});
  const AgentState s = one.state_at(10);
  EXPECT_EQ(s.x, 3);
  EXPECT_EQ(s.y, 4);
  EXPECT_EQ(s.speed, 7);
  EXPECT_EQ(one.acceleration_at(2.0), 0);
  EXPECT_EQ(one.yaw_rate_at(2.0), 0);
  EXPECT_EQ(one.t_begin(), 2.0);
  EXPECT_EQ(one.t_end(), 2.0);
}

TEST(Trajectory, FindsTheIntervalOnIrregularTimeSteps) {
  // x = t², speed = 5·sin t at irregular times: both must use the bracketing pair.
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> step(0.01, 0.7);
  std::vector<AgentState> samples;
  for (double t = 0; t < 20; t += step(rng)) samples.push_back({t, t * t, 0, 0, 5 * std::sin(t)});
  const Trajectory tr = make(samples);
  std::uniform_real_distribution<double> when(0, tr.t_end());
  for (int k = 0; k < 2000; ++k) {
    const double t = when(rng);
    std::size_t i = 0;
    while (samples[i + 1].t <= t) ++i;
    const AgentState& a = samples[i];
    const AgentState& b = samples[i + 1];
    const double expected = a.x + (t - a.t) / (b.t - a.t) * (b.x - a.x);
    EXPECT_NEAR(tr.state_at(t).x, expected, 1e-9) << "t = " << t;
    EXPECT_NEAR(tr.acceleration_at(t), (b.speed - a.speed) / (b.t - a.t), 1e-9);
  }
}

// A walk's answers are the point queries' at every time, bit for bit: on irregular samples
// whose headings cross ±pi, at times before, inside (at samples and between them, repeated)
// and after the log; for a single sample too.
TEST(TrajectoryWalk, AnswersAsThePointQueriesBitForBit) {
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> step(0.005, 0.5), value(-1, 1);
  std::vector<AgentState> samples;
  double heading = 3.0;
  for (double t = 0.25; t < 15; t += step(rng)) {
    heading = std::remainder(heading + 0.8 * value(rng), 2 * pi);
    samples.push_back({t, 100 * value(rng), 100 * value(rng), heading, 20 * value(rng)});
  }
  std::vector<double> times = {-1.0, 0.25, 0.25};
  std::uniform_real_distribution<double> when(-0.5, 16);
  for (int k = 0; k < 3000; ++k) times.push_back(when(rng));
  for (std::size_t i = 0; i < samples.size(); i += 7) times.push_back(samples[i].t);
  times.push_back(samples.back().t);
  std::sort(times.begin(), times.end());
  for (const Trajectory& tr : {make(samples), make({{2.0, 3, 4, 1.0, 7}})}) {
    TrajectoryWalk states(tr), rates(tr);
    for (double t : times) {
      const AgentState a = states.state_at(t), b = tr.state_at(t);
      ASSERT_EQ(bits(a.t), bits(b.t)) << t;
      ASSERT_EQ(bits(a.x), bits(b.x)) << t;
      ASSERT_EQ(bits(a.y), bits(b.y)) << t;
      ASSERT_EQ(bits(a.heading), bits(b.heading)) << t;
      ASSERT_EQ(bits(a.speed), bits(b.speed)) << t;
      const TrajectoryWalk::Rates r = rates.rates_at(t);
      ASSERT_EQ(bits(r.acceleration), bits(tr.acceleration_at(t))) << t;
      ASSERT_EQ(bits(r.yaw_rate), bits(tr.yaw_rate_at(t))) << t;
    }
  }
}

}  // namespace
}  // namespace fraccol::risk
