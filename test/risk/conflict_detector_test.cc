#include "fraccol/risk/conflict_detector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace fraccol::risk {
namespace {

using std::numbers::pi;
constexpr double kDt = 0.1;  // simulation step of the scenes [s]

AgentSnapshot agent(int handle, double x, double y, double heading, double speed,
                    double yaw_rate = 0, double length = 4.5, double width = 1.8) {
  return {handle, AgentType::kPassenger, OrientedBox{Vec2(x, y), heading, length, width}, speed,
          yaw_rate};
}

// Step time n·kDt, as a runner counting steps would form it.
double step_time(int n) { return n * kDt; }

// Two cars 30 m from the origin, heading for it at 10 m/s, one from the west, one from the
// south. Their 4.5 × 1.8 m boxes first touch when both fronts are 0.9 m from the origin:
// 10·t = 30 − 2.25 − 0.9, t = 2.685 s; they overlap until the rears are 0.9 m past it:
// 10·t = 30 + 2.25 + 0.9, t = 3.315 s.
constexpr double kCrossingContact = 2.685;
std::vector<AgentSnapshot> crossing_at(double t) {
  return {agent(0, -30 + 10 * t, 0, 0, 10), agent(1, 0, -30 + 10 * t, pi / 2, 10)};
}

// ---------------------------------------------------------------------------------------------
// Prediction.

TEST(PredictedBox, FollowsTheTurningCircle) {
  // v = 10 m/s, ω = 0.5 rad/s: a circle of radius 20 m about (0, 20), entered heading east.
  const AgentSnapshot a = agent(0, 0, 0, 0, 10, 0.5);
  for (double t : {0.0, 0.7, 2.0, pi / 0.5, 9.0}) {
    const OrientedBox box = predicted_box(a, t);
    EXPECT_NEAR(box.center.x(), 20 * std::sin(0.5 * t), 1e-9) << t;
    EXPECT_NEAR(box.center.y(), 20 - 20 * std::cos(0.5 * t), 1e-9) << t;
    EXPECT_NEAR(wrap_angle(box.heading - 0.5 * t), 0, 1e-12) << t;
    EXPECT_EQ(box.length, 4.5);
    EXPECT_EQ(box.width, 1.8);
  }
}

TEST(PredictedBox, MovesStraightWithoutYawRateAndBackwardsWithNegativeSpeed) {
  const OrientedBox ahead = predicted_box(agent(0, 1, 2, pi / 3, 6), 2.0);
  EXPECT_NEAR(ahead.center.x(), 1 + 12 * std::cos(pi / 3), 1e-12);
  EXPECT_NEAR(ahead.center.y(), 2 + 12 * std::sin(pi / 3), 1e-12);
  const OrientedBox back = predicted_box(agent(0, 0, 0, 0, -2, 1e-12), 3.0);
  EXPECT_NEAR(back.center.x(), -6, 1e-9);
  EXPECT_NEAR(back.center.y(), 0, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// Episodes from worked scenes.

TEST(ConflictDetector, CrossingCourseTtcMatchesTheAnalyticValue) {
  ConflictDetector detector{DetectorConfig{}};
  EXPECT_TRUE(detector.step(0.0, crossing_at(0.0)).empty());
  EXPECT_EQ(detector.open_episodes(), 1u);
  const std::vector<Episode> e = detector.flush();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].a, 0);
  EXPECT_EQ(e[0].b, 1);
  EXPECT_FALSE(e[0].contact);
  // The bisection returns the end of a bracket no wider than kTtcResolution.
  EXPECT_GE(e[0].min_ttc, kCrossingContact - 1e-9);
  EXPECT_LE(e[0].min_ttc, kCrossingContact + kTtcResolution);
  EXPECT_EQ(detector.open_episodes(), 0u);
}

TEST(ConflictDetector, HeadOnTtcMatchesTheAnalyticValue) {
  // Centres 40 m apart closing at 10 + 15 m/s touch when 4.5 m apart: t = 35.5/25 = 1.42 s.
  ConflictDetector detector{DetectorConfig{}};
  detector.step(0.0, std::vector{agent(3, 0, 0, 0, 10), agent(7, 40, 0, pi, 15)});
  const std::vector<Episode> e = detector.flush();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].a, 3);
  EXPECT_EQ(e[0].b, 7);
  EXPECT_GE(e[0].min_ttc, 1.42 - 1e-9);
  EXPECT_LE(e[0].min_ttc, 1.42 + kTtcResolution);
}

TEST(ConflictDetector, CollisionEpisodeRunsFromFirstHotStepUntilGraceAfterSeparation) {
  ConflictDetector detector{DetectorConfig{}};
  std::vector<std::pair<int, Episode>> closed;  // (step, episode)
  for (int n = 0; n <= 60; ++n) {
    for (const Episode& e : detector.step(step_time(n), crossing_at(step_time(n)))) {
      closed.emplace_back(n, e);
    }
  }
  ASSERT_EQ(closed.size(), 1u);
  const auto& [n_closed, e] = closed[0];
  // Hot from the first step (TTC 2.685 s < 3 s); in contact from 2.7 s to 3.3 s (the last
  // step before 3.315 s); closed at the first step ≥ 1 s after 3.3 s.
  EXPECT_EQ(n_closed, 43);
  EXPECT_NEAR(e.t_first, 0.0, 1e-12);
  EXPECT_NEAR(e.t_last, 3.3, 1e-9);
  EXPECT_TRUE(e.contact);
  EXPECT_NEAR(e.t_contact, 2.7, 1e-9);
  EXPECT_EQ(e.min_ttc, 0);
  EXPECT_NEAR(e.t_min_ttc, 2.7, 1e-9);
}

TEST(ConflictDetector, TtcShrinksWithTheStepsOfACollisionCourse) {
  ConflictDetector detector{DetectorConfig{}};
  for (int n = 0; n <= 10; ++n) detector.step(step_time(n), crossing_at(step_time(n)));
  const std::vector<Episode> e = detector.flush();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NEAR(e[0].t_min_ttc, 1.0, 1e-9);
  EXPECT_GE(e[0].min_ttc, kCrossingContact - 1.0 - 1e-9);
  EXPECT_LE(e[0].min_ttc, kCrossingContact - 1.0 + kTtcResolution);
}

TEST(ConflictDetector, TruckTurningInPlaceReachesCarsBesideAndAheadOfItsCorners) {
  // A 12 × 2.5 m truck at the origin turning in place at 0.5 rad/s: its corners, at
  // r = √(6² + 1.25²) and ±φ0 = ±atan(1.25/6) from its axis, sweep beyond both the length and
  // the width of the box. Its front-right corner reaches x = 6.08, where the rear of a car
  // ahead is, after turning by β = φ0 − acos(6.08/r) (at y = −0.78, within the car); its
  // front-left corner reaches y = 3, the right side of a car beside it, after
  // β = asin(3/r) − φ0 (at x = 5.35, within the car).
  const double r = std::hypot(6.0, 1.25);
  const double phi0 = std::atan2(1.25, 6.0);
  const double ttc_ahead = (phi0 - std::acos(6.08 / r)) / 0.5;
  const double ttc_beside = (std::asin(3 / r) - phi0) / 0.5;
  ConflictDetector detector{DetectorConfig{}};
  detector.step(0.0, std::vector{agent(0, 0, 0, 0, 0, 0.5, 12, 2.5), agent(1, 8.33, 0, 0, 0),
                                 agent(2, 6.25, 3.9, 0, 0)});
  const std::vector<Episode> e = detector.flush();
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(std::pair(e[0].b, e[1].b), std::pair(1, 2));
  EXPECT_GE(e[0].min_ttc, ttc_ahead - 1e-9);
  EXPECT_LE(e[0].min_ttc, ttc_ahead + kTtcResolution);
  EXPECT_GE(e[1].min_ttc, ttc_beside - 1e-9);
  EXPECT_LE(e[1].min_ttc, ttc_beside + kTtcResolution);
}

TEST(ConflictDetector, ParallelCarsInAdjacentLanesAtEqualSpeedNeverConflict) {
  ConflictDetector detector{DetectorConfig{}};
  const auto scene = [](double t) {
    return std::vector{agent(0, 10 * t, 0, 0, 10), agent(1, 2 + 10 * t, 3.5, 0, 10)};
  };
  for (int n = 0; n < 50; ++n) {
    EXPECT_TRUE(detector.step(step_time(n), scene(step_time(n))).empty());
    // Straight agents sweep axis-aligned footprints 1.8 m wide, 3.5 m apart: not even a
    // candidate pair.
    EXPECT_EQ(detector.last_narrow_pairs(), 0u);
  }
  EXPECT_TRUE(detector.flush().empty());
}

TEST(ConflictDetector, HandsEachNearbyPairToTheNarrowPhaseOnce) {
  // Two crossing agents whose swept footprints share a dozen cells.
  DetectorConfig config;
  config.cell = 2.5;
  ConflictDetector detector{config};
  detector.step(0.0, std::vector{agent(0, 0, 0, 0.3, 2), agent(1, 3, -1, 2.0, 1.5)});
  EXPECT_EQ(detector.last_narrow_pairs(), 1u);
}

TEST(ConflictDetector, SlowlyClosingFollowerOpensAnEpisodeOnlyOnceTtcIsBelowThreshold) {
  // Bumper gap 20.1 m closing at 12 − 10 m/s: TTC(t) = 10.05 − t, below 3 s after 7.05 s.
  const auto scene = [](double t) {
    return std::vector{agent(0, 12 * t, 0, 0, 12), agent(1, 24.6 + 10 * t, 0, 0, 10)};
  };
  ConflictDetector detector{DetectorConfig{}};
  for (int n = 0; n <= 75; ++n) {
    EXPECT_TRUE(detector.step(step_time(n), scene(step_time(n))).empty());
    EXPECT_EQ(detector.open_episodes(), n >= 71 ? 1u : 0u) << "t = " << step_time(n);
  }
  const std::vector<Episode> e = detector.flush();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NEAR(e[0].t_first, 7.1, 1e-9);
  EXPECT_NEAR(e[0].t_last, 7.5, 1e-9);
  EXPECT_NEAR(e[0].t_min_ttc, 7.5, 1e-9);
  EXPECT_GE(e[0].min_ttc, 2.55 - 1e-9);
  EXPECT_LE(e[0].min_ttc, 2.55 + kTtcResolution);
  EXPECT_FALSE(e[0].contact);
}

TEST(ConflictDetector, AgentThatDisappearsClosesItsEpisodesAtThatStep) {
  ConflictDetector detector{DetectorConfig{}};
  for (int n = 0; n < 10; ++n) {
    EXPECT_TRUE(detector.step(step_time(n), crossing_at(step_time(n))).empty());
  }
  const std::vector<Episode> closed = detector.step(1.0, std::vector{crossing_at(1.0)[0]});
  ASSERT_EQ(closed.size(), 1u);
  EXPECT_NEAR(closed[0].t_first, 0.0, 1e-12);
  EXPECT_NEAR(closed[0].t_last, 0.9, 1e-9);
  EXPECT_EQ(detector.open_episodes(), 0u);
  // Back again: a new episode.
  detector.step(1.1, crossing_at(1.1));
  const std::vector<Episode> again = detector.flush();
  ASSERT_EQ(again.size(), 1u);
  EXPECT_NEAR(again[0].t_first, 1.1, 1e-9);
}

TEST(ConflictDetector, FlushClosesEveryOpenEpisodeOrderedByFirstStepThenHandles) {
  // Three crossing pairs far apart: handles (8, 9) and (4, 5) hot from t = 0, (2, 3) only
  // from t = 0.2, when it appears.
  const auto pair_at = [](int a, int b, double x0, double t) {
    std::vector<AgentSnapshot> s = crossing_at(t);
    s[0].handle = a;
    s[1].handle = b;
    for (AgentSnapshot& x : s) x.box.center.x() += x0;
    return s;
  };
  ConflictDetector detector{DetectorConfig{}};
  for (int n = 0; n <= 3; ++n) {
    const double t = step_time(n);
    std::vector<AgentSnapshot> scene = pair_at(8, 9, 0, t);
    const std::vector<AgentSnapshot> second = pair_at(5, 4, 500, t);
    scene.insert(scene.end(), second.begin(), second.end());
    if (n >= 2) {
      const std::vector<AgentSnapshot> third = pair_at(2, 3, -500, t);
      scene.insert(scene.begin(), third.begin(), third.end());
    }
    EXPECT_TRUE(detector.step(t, scene).empty());
  }
  EXPECT_EQ(detector.open_episodes(), 3u);
  const std::vector<Episode> e = detector.flush();
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(std::pair(e[0].a, e[0].b), std::pair(4, 5));
  EXPECT_EQ(std::pair(e[1].a, e[1].b), std::pair(8, 9));
  EXPECT_EQ(std::pair(e[2].a, e[2].b), std::pair(2, 3));
  EXPECT_NEAR(e[2].t_first, 0.2, 1e-9);
  EXPECT_EQ(detector.open_episodes(), 0u);
  EXPECT_TRUE(detector.flush().empty());
}

TEST(ConflictDetector, RejectsOutOfRangeSettingsNamingTheField) {
  const auto message = [](DetectorConfig c) {
    try {
      ConflictDetector d{c};
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  DetectorConfig c;
  c.horizon = 0;
  EXPECT_NE(message(c).find("DetectorConfig.horizon must be > 0"), std::string::npos);
  c = {};
  c.sample = 5;
  EXPECT_NE(message(c).find("DetectorConfig.sample must be in (0, horizon], got 5"),
            std::string::npos);
  c = {};
  c.ttc_threshold = 4.5;
  EXPECT_NE(message(c).find("DetectorConfig.ttc_threshold"), std::string::npos);
  c = {};
  c.grace = -1;
  EXPECT_NE(message(c).find("DetectorConfig.grace"), std::string::npos);
  c = {};
  c.cell = std::nan("");
  EXPECT_NE(message(c).find("DetectorConfig.cell"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Random scenes against a brute-force reference.

// A few hundred agents of all sizes in clusters, speeds up to 14 m/s (some reversing), yaw
// rates from none to tight turns (some beyond the 2 rad horizon turn at which the bound
// switches to a disc), evolving by their own prediction with random changes of speed and yaw
// rate; every tenth agent leaves for a few steps.
class RandomScene {
 public:
  RandomScene(unsigned seed, int agents) : rng_(seed) {
    std::uniform_real_distribution<double> u(0, 1);
    const std::vector<Vec2> clusters = {{0, 0}, {70, 10}, {-60, 50}, {20, -80}, {-40, -40}};
    for (int h = 0; h < agents; ++h) {
      const Vec2 c = clusters[static_cast<std::size_t>(h) % clusters.size()];
      const double kind = u(rng_);
      const double length = kind < 0.1 ? 12 : kind < 0.2 ? 0.5 : kind < 0.3 ? 1.8 : 4.5;
      const double width = kind < 0.1 ? 2.5 : kind < 0.2 ? 0.5 : kind < 0.3 ? 0.6 : 1.8;
      const double yaw = u(rng_) < 0.5 ? 0 : u(rng_) < 0.9 ? 0.6 * (2 * u(rng_) - 1) : 2.5;
      agents_.push_back(agent(h, c.x() + 60 * (u(rng_) - 0.5), c.y() + 60 * (u(rng_) - 0.5),
                              2 * pi * u(rng_), u(rng_) < 0.05 ? -2 : 14 * u(rng_), yaw, length,
                              width));
    }
  }

  // Snapshot at step n (call with n = 0, 1, 2, ... in order).
  std::vector<AgentSnapshot> next(int n) {
    std::normal_distribution<double> dv(0, 0.5), dw(0, 0.05);
    if (n > 0) {
      for (AgentSnapshot& a : agents_) {
        a.box = predicted_box(a, kDt);
        a.speed += dv(rng_);
        if (a.yaw_rate != 0) a.yaw_rate += dw(rng_);
      }
    }
    std::vector<AgentSnapshot> out;
    for (const AgentSnapshot& a : agents_) {
      const bool away = a.handle % 10 == 3 && n >= 8 + a.handle % 7 && n < 12 + a.handle % 7;
      if (!away) out.push_back(a);
    }
    return out;
  }

 private:
  std::mt19937 rng_;
  std::vector<AgentSnapshot> agents_;
};

// TTC by the definition: every pair, every sample of the horizon, boxes_overlap, bisection.
double brute_ttc(const AgentSnapshot& a, const AgentSnapshot& b,
                 const std::vector<OrientedBox>& ra, const std::vector<OrientedBox>& rb,
                 const DetectorConfig& c) {
  for (std::size_t k = 0; k < ra.size(); ++k) {
    const double reach = std::hypot(ra[k].length, ra[k].width) / 2 +
                         std::hypot(rb[k].length, rb[k].width) / 2;
    if ((ra[k].center - rb[k].center).norm() >= reach || !boxes_overlap(ra[k], rb[k])) continue;
    if (k == 0) return 0;
    double lo = static_cast<double>(k - 1) * c.sample;
    double hi = static_cast<double>(k) * c.sample;
    while (hi - lo > kTtcResolution) {
      const double mid = 0.5 * (lo + hi);
      (boxes_overlap(predicted_box(a, mid), predicted_box(b, mid)) ? hi : lo) = mid;
    }
    return hi;
  }
  return std::numeric_limits<double>::infinity();
}

// The detector's episode rules over all pairs; closed episodes per step, then the flush.
std::vector<std::vector<Episode>> brute_force(const std::vector<std::vector<AgentSnapshot>>& steps,
                                              const DetectorConfig& c) {
  const int samples = static_cast<int>(std::floor(c.horizon / c.sample + 1e-9));
  std::map<std::pair<int, int>, Episode> open;
  std::vector<std::vector<Episode>> out;
  for (std::size_t n = 0; n < steps.size(); ++n) {
    const double t = step_time(static_cast<int>(n));
    const std::vector<AgentSnapshot>& s = steps[n];
    std::vector<std::vector<OrientedBox>> rows(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      for (int k = 0; k <= samples; ++k) rows[i].push_back(predicted_box(s[i], k * c.sample));
    }
    std::map<std::pair<int, int>, bool> hot;
    for (std::size_t i = 0; i < s.size(); ++i) {
      for (std::size_t j = 0; j < s.size(); ++j) {
        if (s[i].handle >= s[j].handle) continue;
        const double ttc = brute_ttc(s[i], s[j], rows[i], rows[j], c);
        if (!(ttc < c.ttc_threshold || ttc == 0)) continue;
        const std::pair key(s[i].handle, s[j].handle);
        hot[key] = true;
        auto [it, inserted] = open.try_emplace(key);
        Episode& e = it->second;
        if (inserted) e = {key.first, key.second, t, t, ttc, t, false, 0};
        e.t_last = t;
        if (ttc < e.min_ttc) {
          e.min_ttc = ttc;
          e.t_min_ttc = t;
        }
        if (ttc == 0 && !e.contact) {
          e.contact = true;
          e.t_contact = t;
        }
      }
    }
    std::vector<Episode> closed;
    const auto present = [&s](int h) {
      return std::any_of(s.begin(), s.end(),
                         [h](const AgentSnapshot& x) { return x.handle == h; });
    };
    for (auto it = open.begin(); it != open.end();) {
      const Episode& e = it->second;
      const bool clear = !hot.count(it->first) && t - e.t_last >= c.grace - 1e-9;
      if (clear || !present(e.a) || !present(e.b)) {
        closed.push_back(e);
        it = open.erase(it);
      } else {
        ++it;
      }
    }
    out.push_back(closed);
  }
  std::vector<Episode> rest;
  for (const auto& [key, e] : open) rest.push_back(e);
  out.push_back(rest);
  for (std::vector<Episode>& v : out) {
    std::sort(v.begin(), v.end(), [](const Episode& x, const Episode& y) {
      return std::tie(x.t_first, x.a, x.b) < std::tie(y.t_first, y.a, y.b);
    });
  }
  return out;
}

std::vector<std::vector<Episode>> detect(const std::vector<std::vector<AgentSnapshot>>& steps,
                                         const DetectorConfig& c) {
  ConflictDetector detector{c};
  std::vector<std::vector<Episode>> out;
  for (std::size_t n = 0; n < steps.size(); ++n) {
    out.push_back(detector.step(step_time(static_cast<int>(n)), steps[n]));
  }
  out.push_back(detector.flush());
  return out;
}

std::vector<std::vector<AgentSnapshot>> random_run(unsigned seed, int agents, int steps) {
  RandomScene scene(seed, agents);
  std::vector<std::vector<AgentSnapshot>> out;
  for (int n = 0; n < steps; ++n) out.push_back(scene.next(n));
  return out;
}

// Equal episodes step by step; TTCs within `ttc_tol`.
void expect_same(const std::vector<std::vector<Episode>>& actual,
                 const std::vector<std::vector<Episode>>& expected, double ttc_tol) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t n = 0; n < actual.size(); ++n) {
    ASSERT_EQ(actual[n].size(), expected[n].size()) << "step " << n;
    for (std::size_t k = 0; k < actual[n].size(); ++k) {
      const Episode& x = actual[n][k];
      const Episode& y = expected[n][k];
      SCOPED_TRACE("step " + std::to_string(n) + " pair " + std::to_string(y.a) + "-" +
                   std::to_string(y.b));
      EXPECT_EQ(x.a, y.a);
      EXPECT_EQ(x.b, y.b);
      EXPECT_NEAR(x.t_first, y.t_first, 1e-9);
      EXPECT_NEAR(x.t_last, y.t_last, 1e-9);
      EXPECT_NEAR(x.min_ttc, y.min_ttc, ttc_tol);
      EXPECT_NEAR(x.t_min_ttc, y.t_min_ttc, 1e-9);
      EXPECT_EQ(x.contact, y.contact);
      if (y.contact) {
        EXPECT_NEAR(x.t_contact, y.t_contact, 1e-9);
      }
    }
  }
}

struct Counts {
  std::size_t episodes = 0;
  std::size_t contacts = 0;
  std::size_t closed_early = 0;  // closed before the flush
};

Counts count(const std::vector<std::vector<Episode>>& episodes) {
  Counts c;
  for (std::size_t n = 0; n < episodes.size(); ++n) {
    for (const Episode& e : episodes[n]) {
      ++c.episodes;
      c.contacts += e.contact;
      c.closed_early += n + 1 < episodes.size();
    }
  }
  return c;
}

TEST(ConflictDetector, BroadPhaseMissesNoConflictOfTheAllPairsReference) {
  const std::vector<std::vector<AgentSnapshot>> steps = random_run(11, 300, 40);
  DetectorConfig config;
  const std::vector<std::vector<Episode>> expected = brute_force(steps, config);
  const Counts c = count(expected);
  // The scene exercises what it should: many episodes, contacts, closures before the end.
  EXPECT_GT(c.episodes, 100u);
  EXPECT_GT(c.contacts, 20u);
  EXPECT_GT(c.closed_early, 30u);
  // Automatic cells, cells far smaller than a footprint (fast agents then overflow the grid
  // and are paired directly), and one cell for the whole scene.
  for (double cell : {0.0, 2.0, 30.0, 5000.0}) {
    SCOPED_TRACE("cell " + std::to_string(cell));
    config.cell = cell;
    expect_same(detect(steps, config), expected, 1e-9);
  }
}

TEST(ConflictDetector, MatchesTheReferenceWithAShortHorizonAndThreshold) {
  const std::vector<std::vector<AgentSnapshot>> steps = random_run(5, 200, 30);
  DetectorConfig config;
  config.horizon = 2.0;
  config.sample = 0.25;
  config.ttc_threshold = 1.5;
  config.grace = 0.5;
  const std::vector<std::vector<Episode>> expected = brute_force(steps, config);
  EXPECT_GT(count(expected).episodes, 50u);
  expect_same(detect(steps, config), expected, 1e-9);
}

TEST(ConflictDetector, ResultsDoNotDependOnTheOrderOfAgentsInTheSnapshot) {
  std::vector<std::vector<AgentSnapshot>> steps = random_run(3, 300, 30);
  const std::vector<std::vector<Episode>> forward = detect(steps, DetectorConfig{});
  std::mt19937 rng(4);
  for (std::vector<AgentSnapshot>& s : steps) std::shuffle(s.begin(), s.end(), rng);
  const std::vector<std::vector<Episode>> shuffled = detect(steps, DetectorConfig{});
  EXPECT_GT(count(forward).episodes, 50u);
  expect_same(shuffled, forward, 0);
}

TEST(ConflictDetector, AGivenHeadingVectorGivesWhatTheHeadingGives) {
  std::vector<std::vector<AgentSnapshot>> steps = random_run(6, 300, 30);
  const std::vector<std::vector<Episode>> computed = detect(steps, DetectorConfig{});
  for (std::vector<AgentSnapshot>& s : steps) {
    for (AgentSnapshot& a : s) a.u = direction(a.box.heading);
  }
  EXPECT_GT(count(computed).episodes, 50u);
  expect_same(detect(steps, DetectorConfig{}), computed, 0);
}

TEST(ConflictDetector, ResultsDoNotChangeWhenTheSceneIsTranslatedAndRotated) {
  const std::vector<std::vector<AgentSnapshot>> steps = random_run(8, 300, 30);
  const std::vector<std::vector<Episode>> original = detect(steps, DetectorConfig{});
  EXPECT_GT(count(original).episodes, 50u);
  for (const auto& [angle, shift] : {std::pair(0.0, Vec2(1000.5, -250.25)),
                                     std::pair(0.7, Vec2(0, 0)),
                                     std::pair(-2.2, Vec2(-3.1e5, 4.2e6))}) {
    SCOPED_TRACE("angle " + std::to_string(angle));
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    std::vector<std::vector<AgentSnapshot>> moved = steps;
    for (std::vector<AgentSnapshot>& step : moved) {
      for (AgentSnapshot& a : step) {
        const Vec2 p = a.box.center;
        a.box.center = Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y()) + shift;
        a.box.heading += angle;
      }
    }
    // Rounding moves the first overlap by far less than the bisection's resolution.
    expect_same(detect(moved, DetectorConfig{}), original, kTtcResolution);
  }
}

}  // namespace
}  // namespace fraccol::risk
