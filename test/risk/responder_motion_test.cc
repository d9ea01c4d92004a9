#include "fraccol/risk/responder_motion.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace fraccol::risk {
namespace {

// Constant 20 m/s cruise logged from t = 0 to 10 s.
LoggedProgress cruise(double v = 20.0) {
  return LoggedProgress({0.0, 10.0}, {0.0, 10.0 * v}, {v, v});
}

TEST(ResponderMotion, FollowsTheLogUntilTheReaction) {
  const LoggedProgress log = cruise();
  const ResponderMotion m = make_motion(log, Response{2.0, 10.0, 6.0});
  EXPECT_DOUBLE_EQ(motion_s(m, 1.5, log.s_at(1.5)), 30.0);
  EXPECT_DOUBLE_EQ(motion_v(m, 1.5, log), 20.0);
}

TEST(ResponderMotion, StopsAtTheClosedFormDistance) {
  // Ramp 0 → 6 m/s² at 10 m/s³ takes 0.6 s: Δv = ½·10·0.36 = 1.8 m/s, distance
  // 20·0.6 − 10·0.216/6 = 11.64 m; then 18.2²/(2·6) = 27.6033 m at 6 m/s².
  const LoggedProgress log = cruise();
  const ResponderMotion m = make_motion(log, Response{2.0, 10.0, 6.0});
  const double expected_stop = 40.0 + 11.64 + 18.2 * 18.2 / 12.0;
  EXPECT_NEAR(m.s_stop, expected_stop, 1e-9);
  EXPECT_NEAR(m.t_stop, 2.0 + 0.6 + 18.2 / 6.0, 1e-12);
  EXPECT_NEAR(motion_s(m, 9.9, log.s_at(9.9)), expected_stop, 1e-9);
  EXPECT_DOUBLE_EQ(motion_v(m, 9.9, log), 0.0);
  EXPECT_NEAR(motion_v(m, 2.6, log), 18.2, 1e-12);
}

TEST(ResponderMotion, CanStopDuringTheJerkRamp) {
  // 2 m/s with jerk 1 m/s³ toward 9 m/s²: v = 2 − τ²/2 = 0 at τ = 2 s, before the ramp
  // (9 s) ends; distance 2·2 − 8/6 = 2.6667 m.
  const LoggedProgress log = cruise(2.0);
  const ResponderMotion m = make_motion(log, Response{0.0, 1.0, 9.0});
  EXPECT_NEAR(m.t_stop, 2.0, 1e-12);
  EXPECT_NEAR(m.s_stop, 4.0 - 8.0 / 6.0, 1e-12);
}

TEST(ResponderMotion, NoReactionKeepsThePorSpeed) {
  const LoggedProgress log({0.0, 2.0, 4.0}, {0.0, 30.0, 40.0}, {20.0, 10.0, 0.0});
  const ResponderMotion m = make_motion(log, no_reaction(1.0));
  // At t = 1 the log is at s = 15, v = 15; without braking it keeps 15 m/s.
  EXPECT_NEAR(motion_s(m, 3.0, log.s_at(3.0)), 15.0 + 30.0, 1e-12);
  EXPECT_NEAR(motion_v(m, 3.0, log), 15.0, 1e-12);
}

TEST(ResponderMotion, StartsItsRampFromTheLoggedDeceleration) {
  // Logged braking at 5 m/s² when the reaction comes; steady 8 m/s², jerk 10: the ramp
  // lasts 0.3 s, not 0.8 s.
  const LoggedProgress log({0.0, 4.0}, {0.0, 40.0}, {20.0, 0.0});
  const ResponderMotion m = make_motion(log, Response{1.0, 10.0, 8.0});
  EXPECT_NEAR(m.a0, 5.0, 1e-12);
  EXPECT_NEAR(m.t_ramp - m.t_react, 0.3, 1e-12);
}

TEST(ResponderMotion, NeverEasesOffALoggedBrakingHarderThanTheDrawnOne) {
  // Logged: 20 m/s at t = 0, braking at 8 m/s² to a stop at t = 2.5 s, s = 25 m. A reaction
  // at t = 1 s starts at v = 12 m/s, s = 16 m, already braking at 8 m/s². Every drawn
  // deceleration below 8 holds the logged 8 m/s²: it stops at 16 + 12²/16 = 25 m, t = 2.5 s,
  // like the log (before issue 10 it dropped to the drawn value: 5 m/s² stopped at 30.4 m).
  std::vector<double> t_log, s_log, v_log;
  for (int k = 0; k <= 25; ++k) {
    const double t = 0.1 * k;
    t_log.push_back(t);
    s_log.push_back(20.0 * t - 4.0 * t * t);
    v_log.push_back(20.0 - 8.0 * t);
  }
  const LoggedProgress log(t_log, s_log, v_log);
  for (double decel : {0.5, 2.0, 5.0, 7.99}) {
    for (double jerk : {1.0, 10.0, 50.0}) {
      const ResponderMotion m = make_motion(log, Response{1.0, jerk, decel});
      EXPECT_NEAR(m.a0, 8.0, 1e-12);
      EXPECT_NEAR(m.decel, 8.0, 1e-12);
      EXPECT_NEAR(m.s_stop, 25.0, 1e-9) << "drawn " << decel << " jerk " << jerk;
      EXPECT_NEAR(m.t_stop, 2.5, 1e-12);
      for (int k = 10; k <= 25; ++k) {  // at the logged samples: on the logged curve
        EXPECT_NEAR(motion_s(m, t_log[k], s_log[k]), s_log[k], 1e-9);
      }
    }
  }
  // A harder drawn deceleration still ramps up from the logged one: 8 → 10 at 10 m/s³.
  const ResponderMotion harder = make_motion(log, Response{1.0, 10.0, 10.0});
  EXPECT_NEAR(harder.t_ramp - harder.t_react, 0.2, 1e-12);
  EXPECT_LT(harder.s_stop, 25.0);
}

TEST(ResponderMotion, ArclengthIsContinuousAndMonotone) {
  const LoggedProgress log = cruise();
  const ResponderMotion m = make_motion(log, Response{1.0, 7.0, 5.0});
  double previous = -1;
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * 0.01;
    const double s = motion_s(m, t, log.s_at(t));
    EXPECT_GE(s, previous);
    if (previous >= 0) {
      EXPECT_LT(s - previous, 20.0 * 0.01 + 1e-9);  // never faster than v0
    }
    previous = s;
  }
}

TEST(ResponderMotion, LoggedOutcomeNeverReacts) {
  const LoggedProgress log = cruise();
  const ResponderMotion m = make_motion(log, Response{});
  EXPECT_FALSE(std::isfinite(m.t_react));
  EXPECT_DOUBLE_EQ(motion_s(m, 7.0, log.s_at(7.0)), 140.0);
}

TEST(LoggedProgress, ArclengthsAtManyTimesEqualEachLookedUpAlone) {
  // A log with uneven steps; times before it, on its samples (also repeated), between them
  // and past its end, in order.
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> step(0.01, 0.2), speed(0.0, 30.0);
  std::vector<double> t_log{0.5}, s_log{3.0}, v_log{speed(rng)};
  for (int k = 0; k < 200; ++k) {
    t_log.push_back(t_log.back() + step(rng));
    s_log.push_back(s_log.back() + 0.1 * speed(rng));
    v_log.push_back(speed(rng));
  }
  const LoggedProgress log(t_log, s_log, v_log);
  std::uniform_real_distribution<double> when(-1.0, t_log.back() + 2.0);
  std::vector<double> times(t_log.begin(), t_log.end());  // every sample, one twice
  times.push_back(t_log[7]);
  for (int k = 0; k < 600; ++k) times.push_back(when(rng));
  std::sort(times.begin(), times.end());
  const std::vector<double> walked = log.s_at(times);
  ASSERT_EQ(walked.size(), times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(walked[i]), std::bit_cast<std::uint64_t>(log.s_at(times[i])))
        << "t " << times[i];
  }
  // A single-sample log holds its one arclength, then moves on at its speed.
  const LoggedProgress one({2.0}, {5.0}, {3.0});
  EXPECT_EQ(one.s_at(std::vector<double>{1.0, 2.0, 4.0}), (std::vector<double>{5.0, 5.0, 11.0}));
}

}  // namespace
}  // namespace fraccol::risk
