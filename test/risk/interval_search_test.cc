#include "fraccol/risk/interval_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <vector>

namespace fraccol::risk {
namespace {

double itself(double x) { return x; }

// Walked from the previous answer along growing values, the forward search is the bisection,
// at the sample values themselves and on both sides of the ends too.
TEST(IntervalSearch, WalkedForwardFromThePreviousAnswerIsTheBisection) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> gap(0.01, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> samples(2 + trial % 20);
    double x = -5;
    for (double& s : samples) s = x += gap(rng);
    std::vector<double> values(samples);  // every sample value exactly, and values between
    std::uniform_real_distribution<double> within(samples.front() - 3, samples.back() + 3);
    for (int k = 0; k < 100; ++k) values.push_back(within(rng));
    std::sort(values.begin(), values.end());
    std::size_t i = 0;
    for (double t : values) {
      i = interval_index_from(samples, t, i, itself);
      ASSERT_EQ(i, interval_index(samples, t, itself)) << "trial " << trial << " t " << t;
    }
  }
}

// A hint past the answer is kept (the walk never goes back); n − 2 bounds the walk.
TEST(IntervalSearch, WalkNeverGoesBackAndStopsAtTheLastInterval) {
  const std::vector<double> samples = {0, 1, 2, 3};
  EXPECT_EQ(interval_index_from(samples, 0.5, 2, itself), 2u);
  EXPECT_EQ(interval_index_from(samples, 1.0, 0, itself), 1u);
  EXPECT_EQ(interval_index_from(samples, 99, 0, itself), 2u);
  EXPECT_EQ(interval_index_from(samples, -1, 0, itself), 0u);
}

}  // namespace
}  // namespace fraccol::risk
