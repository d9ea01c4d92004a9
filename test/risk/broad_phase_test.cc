// The broad phase kept across steps finds exactly the overlapping pairs an all-pairs check
// finds, step after step, as agents move, change size, come, go and come back under a reused
// key, whatever the cell size.
#include "fraccol/risk/broad_phase.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace fraccol::risk {
namespace {

using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

std::pair<std::uint32_t, std::uint32_t> ordered(std::uint32_t i, std::uint32_t j) {
  return {std::min(i, j), std::max(i, j)};
}

// Unordered pairs as (low, high); fails the test if one appears twice.
std::set<std::pair<std::uint32_t, std::uint32_t>> as_set(const Pairs& pairs) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const auto& [i, j] : pairs) {
    EXPECT_NE(i, j);
    EXPECT_TRUE(out.insert(ordered(i, j)).second) << "pair " << i << "-" << j << " twice";
  }
  return out;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> all_pairs(const std::vector<Aabb>& boxes) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::uint32_t i = 0; i < boxes.size(); ++i) {
    for (std::uint32_t j = i + 1; j < boxes.size(); ++j) {
      if (overlap(boxes[i], boxes[j])) out.emplace(i, j);
    }
  }
  return out;
}

// Agents on a 1 km square moving a little each step, boxes from a metre to 300 m (those span
// more cells than the grid takes and are paired directly); each step some leave and others
// come, under the keys freed earlier or new ones. `scale` grows the boxes over the run (the
// automatic cell size is then picked again), `drift` moves the whole crowd away (the cells
// it leaves empty are cleared).
struct Crowd {
  struct Member {
    int key;
    double x, y, vx, vy, length, width;
  };
  std::mt19937 rng;
  std::vector<Member> members;
  std::vector<int> free_keys;
  int next_key = 0;

  explicit Crowd(unsigned seed, int n) : rng(seed) {
    for (int k = 0; k < n; ++k) add();
  }
  double uniform(double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng); }
  void add() {
    int key = next_key;
    if (!free_keys.empty() && uniform(0, 1) < 0.7) {
      std::swap(free_keys.back(), free_keys[static_cast<std::size_t>(uniform(0, 1) *
                                                                      free_keys.size())]);
      key = free_keys.back();
      free_keys.pop_back();
    } else {
      ++next_key;
    }
    const double big = uniform(0, 1) < 0.03 ? 300 : 1;
    members.push_back({key, uniform(0, 1000), uniform(0, 1000), uniform(-2, 2), uniform(-2, 2),
                       big * uniform(1, 40), big * uniform(1, 5)});
  }
  // The step's keys and boxes, shuffled.
  std::pair<std::vector<int>, std::vector<Aabb>> step(double scale, double drift) {
    for (std::size_t i = 0; i < members.size();) {
      if (uniform(0, 1) < 0.02) {
        free_keys.push_back(members[i].key);
        members[i] = members.back();
        members.pop_back();
      } else {
        ++i;
      }
    }
    while (uniform(0, 1) < 0.8) add();
    std::shuffle(members.begin(), members.end(), rng);
    std::vector<int> keys;
    std::vector<Aabb> boxes;
    for (Member& m : members) {
      m.x += m.vx + drift;
      m.y += m.vy;
      if (uniform(0, 1) < 0.05) m.length = std::max(1.0, m.length + uniform(-10, 10));
      keys.push_back(m.key);
      const double l = scale * m.length, w = scale * m.width;
      boxes.push_back({m.x - 0.5 * l, m.y - 0.5 * w, m.x + 0.5 * l, m.y + 0.5 * w});
    }
    return {keys, boxes};
  }
};

void expect_all_pairs(double cell, unsigned seed, double growth, double drift) {
  Crowd crowd(seed, 400);
  BroadPhase broad(cell);
  Pairs pairs;
  std::size_t found = 0;
  double scale = 1;
  for (int step = 0; step < 60; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    const auto [keys, boxes] = crowd.step(scale, drift);
    broad.find(keys, boxes, pairs);
    const auto expected = all_pairs(boxes);
    ASSERT_EQ(as_set(pairs), expected);
    found += expected.size();
    scale *= growth;
  }
  EXPECT_GT(found, 60u * 50u);  // the scene has pairs to find
}

TEST(BroadPhase, FindsTheOverlappingPairsOfAllPairsStepAfterStep) {
  for (const double cell : {0.0, 0.7, 20.0, 5000.0}) {
    SCOPED_TRACE("cell " + std::to_string(cell));
    expect_all_pairs(cell, 1, 1.0, 0.0);
  }
}

TEST(BroadPhase, FindsThemWhenTheBoxesGrowAndTheCellSizeIsPickedAgain) {
  expect_all_pairs(0.0, 2, 1.06, 0.0);  // × 33 over the run
  expect_all_pairs(0.0, 3, 1 / 1.06, 0.0);
}

TEST(BroadPhase, FindsThemWhenTheCrowdMovesAwayFromTheCellsItFilled) {
  expect_all_pairs(0.0, 4, 1.0, 150.0);
  expect_all_pairs(10.0, 5, 1.0, 150.0);
}

TEST(BroadPhase, BoxesWithNanOverlapNothingAndInfiniteOnesEverything) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Aabb> boxes{{0, 0, 1, 1},      {0.5, 0.5, 2, 2}, {nan, 0, 1, 1},
                                {-inf, -inf, inf, inf}, {5, 5, 6, 6}};
  BroadPhase broad;
  Pairs pairs;
  for (int step = 0; step < 3; ++step) {
    broad.find(std::vector<int>{0, 1, 2, 3, 4}, boxes, pairs);
    EXPECT_EQ(as_set(pairs), all_pairs(boxes));
    EXPECT_EQ(as_set(pairs).size(), 4u);  // 0-1, and 3 with 0, 1 and 4
  }
}

TEST(BroadPhase, AKeyThatLeftAndCameBackIsListedWhereItIsNow) {
  BroadPhase broad(1.0);
  Pairs pairs;
  broad.find(std::vector<int>{0, 1}, std::vector<Aabb>{{0, 0, 1, 1}, {0.5, 0, 1.5, 1}}, pairs);
  EXPECT_EQ(pairs.size(), 1u);
  broad.find(std::vector<int>{0}, std::vector<Aabb>{{0, 0, 1, 1}}, pairs);
  EXPECT_TRUE(pairs.empty());
  // Key 1 back far away, key 2 where key 1 was.
  broad.find(std::vector<int>{2, 0, 1},
             std::vector<Aabb>{{0.5, 0, 1.5, 1}, {0, 0, 1, 1}, {50, 50, 51, 51}}, pairs);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(ordered(pairs[0].first, pairs[0].second), std::pair(0u, 1u));
}

}  // namespace
}  // namespace fraccol::risk
