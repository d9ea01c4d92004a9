// The reaction measured from a logged speed: exact on the closed-form profile (speeds
// written here from the formula, not from responder_motion), and each unusable case named.
#include "fraccol/risk/reaction_measurement.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "scene_builders.h"

namespace fraccol::risk {
namespace {

using test::profile_speed;

// A responder logged every 0.1 s from 0 to `end` along +x with the speed `v(t)`.
Trajectory logged(const std::function<double(double)>& v, double end = 10.0) {
  Trajectory r;
  r.id = "responder";
  r.length = 4.5;
  r.width = 1.8;
  double x = 0;
  for (int k = 0; k * 0.1 <= end + 1e-9; ++k) {
    const double t = k * 0.1;
    if (k > 0) x += 0.05 * (v(t - 0.1) + v(t));
    r.samples.push_back({t, x, 0.0, 0.0, v(t)});
  }
  return r;
}

struct Case {
  double hrt, jerk, decel;
};

class ExactProfile : public ::testing::TestWithParam<Case> {};

TEST_P(ExactProfile, RecoversTheReaction) {
  const Case c = GetParam();
  const double por = 2.0;
  const Trajectory r =
      logged([&](double t) { return profile_speed(t, 25.0, por + c.hrt, c.jerk, c.decel); });
  const ReactionMeasurement m = measure_reaction(r, por, std::nullopt);
  ASSERT_EQ(m.onset, Unusable::kNone);
  ASSERT_EQ(m.profile, Unusable::kNone) << to_string(m.profile);
  EXPECT_NEAR(*m.hrt, c.hrt, 1e-4);
  EXPECT_NEAR(*m.jerk, c.jerk, 1e-3 * c.jerk);
  EXPECT_NEAR(*m.decel, c.decel, 1e-4 * c.decel);
  EXPECT_LT(m.rms, 1e-4);
}

// Off-grid onsets; a ramp shorter than a sample interval (23 m/s³ to 2 m/s²: 0.087 s) and
// a long one (3.5 m/s³ to 9 m/s²: 2.57 s).
INSTANTIATE_TEST_SUITE_P(Cases, ExactProfile,
                         ::testing::Values(Case{1.234, 12.0, 6.7}, Case{0.05, 23.0, 2.0},
                                           Case{0.71, 3.5, 9.0}, Case{2.5, 6.0, 4.0},
                                           Case{0.0, 10.0, 8.0}));

TEST(ReactionMeasurement, NoOnsetIsNotReactedCensoredAtTheWindowEnd) {
  const Trajectory r = logged([](double) { return 20.0; }, 6.0);
  const ReactionMeasurement m = measure_reaction(r, 2.0, std::nullopt);
  EXPECT_EQ(m.onset, Unusable::kNotReacted);
  EXPECT_FALSE(m.hrt);
  EXPECT_DOUBLE_EQ(m.window_end, 6.0);
  // A logged contact ends the window.
  EXPECT_DOUBLE_EQ(measure_reaction(r, 2.0, 3.55).window_end, 3.5);
}

TEST(ReactionMeasurement, AlreadyBrakingAtThePorHasNoOnset) {
  // 1 m/s² from t = 1 s on, so the interval ending at the PoR decelerates.
  const Trajectory r = logged([](double t) { return t < 1.0 ? 20.0 : 20.0 - (t - 1.0); });
  EXPECT_EQ(measure_reaction(r, 2.0, std::nullopt).onset, Unusable::kBrakingAtPor);
  // A gentler 0.3 m/s² is below the onset threshold: not braking.
  const Trajectory gentle = logged([](double t) { return 20.0 - 0.3 * t; });
  EXPECT_NE(measure_reaction(gentle, 2.0, std::nullopt).onset, Unusable::kBrakingAtPor);
}

TEST(ReactionMeasurement, ContactDuringTheRampKeepsTheHrtOnly) {
  // Onset at 3.0 s, ramp 6/6 = 1 s; contact at 3.45 s cuts it.
  const Trajectory r = logged([](double t) { return profile_speed(t, 20.0, 3.0, 6.0, 6.0); });
  const ReactionMeasurement m = measure_reaction(r, 2.0, 3.45);
  EXPECT_EQ(m.onset, Unusable::kNone);
  EXPECT_NEAR(*m.hrt, 1.0, 1e-3);
  EXPECT_EQ(m.profile, Unusable::kRampNotCompleted);
  EXPECT_FALSE(m.jerk);
  EXPECT_FALSE(m.decel);
}

TEST(ReactionMeasurement, StoppingEndsTheWindowBeforeTheStop) {
  // 5 m/s, onset 2.5 s, 20 m/s³ to 8 m/s² (0.4 s ramp, 1.6 m/s), stop at 2.9 + 3.4/8 s.
  const Trajectory r = logged([](double t) { return profile_speed(t, 5.0, 2.5, 20.0, 8.0); });
  const ReactionMeasurement m = measure_reaction(r, 2.0, std::nullopt);
  EXPECT_NEAR(m.window_end, 3.3, 1e-9);  // the last sample above the stop speed
  ASSERT_EQ(m.profile, Unusable::kNone);
  EXPECT_NEAR(*m.decel, 8.0, 1e-3);
}

TEST(ReactionMeasurement, AProfileThatDoesNotFitIsPoorFit) {
  // Brakes, releases and brakes again: speed oscillates by ±1.5 m/s about a slow decline.
  const Trajectory r = logged([](double t) {
    return t <= 3.0 ? 20.0 : 20.0 - 1.0 * (t - 3.0) - 1.5 * std::sin(3.0 * (t - 3.0));
  });
  const ReactionMeasurement m = measure_reaction(r, 2.0, std::nullopt);
  EXPECT_FALSE(m.hrt);
  EXPECT_EQ(m.onset, Unusable::kPoorFit);
  EXPECT_EQ(m.profile, Unusable::kPoorFit);
  EXPECT_GT(m.rms, kMaxRms);
}

}  // namespace
}  // namespace fraccol::risk
