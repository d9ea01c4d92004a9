// InOrderPool: items computed on several threads are delivered in submission order, and
// the error reported is the first in that order, whichever thread met one first.
#include "fraccol/offline/in_order_pool.h"

#include <atomic>
#include <future>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace {

using fraccol::sumo_bridge::InOrderPool;

TEST(InOrderPool, DeliversInSubmissionOrderWhateverOrderTheItemsFinish) {
  // Item 0 cannot finish before every other item has: a pool that delivered in completion
  // order would hand item 0 over last.
  constexpr int kItems = 6;
  std::promise<void> others_done;
  std::shared_future<void> go = others_done.get_future().share();
  std::atomic<int> finished{0};
  std::vector<int> delivered;
  InOrderPool<int> pool(2, [&](int&& i) { delivered.push_back(i); }, /*window=*/kItems);
  pool.submit([go] {
    go.wait();
    return 0;
  });
  for (int i = 1; i < kItems; ++i) {
    pool.submit([i, &finished, &others_done] {
      if (++finished == kItems - 1) others_done.set_value();
      return i;
    });
  }
  pool.finish();
  EXPECT_EQ(delivered, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

TEST(InOrderPool, TheFirstErrorInSubmissionOrderWinsEvenWhenALaterOneFailsFirst) {
  // Item 2 fails only after item 3 has failed; items 0 and 1 are still delivered.
  std::promise<void> later_failed;
  std::shared_future<void> go = later_failed.get_future().share();
  std::vector<int> delivered;
  InOrderPool<int> pool(2, [&](int&& i) { delivered.push_back(i); }, /*window=*/8);
  pool.submit([] { return 0; });
  pool.submit([] { return 1; });
  pool.submit([go]() -> int {
    go.wait();
    throw std::runtime_error("item 2");
  });
  pool.submit([&later_failed]() -> int {
    later_failed.set_value();
    throw std::runtime_error("item 3");
  });
  try {
    pool.finish();
    FAIL() << "no error was rethrown";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "item 2");
  }
  EXPECT_EQ(delivered, (std::vector<int>{0, 1}));
}

TEST(InOrderPool, AnErrorOfTheCallingThreadsStepComesAfterTheItemsSubmittedBeforeIt) {
  std::vector<int> delivered;
  InOrderPool<int> pool(2, [&](int&& i) { delivered.push_back(i); });
  pool.submit([] { return 7; });
  EXPECT_THROW(pool.in_order([]() -> int { throw std::invalid_argument("bad row"); }),
               std::invalid_argument);
  EXPECT_EQ(delivered, (std::vector<int>{7}));
  // ...but an earlier item's error wins over the step's.
  InOrderPool<int> failing(2, [](int&&) {});
  failing.submit([]() -> int { throw std::runtime_error("earlier"); });
  EXPECT_THROW(failing.in_order([]() -> int { throw std::invalid_argument("bad row"); }),
               std::runtime_error);
}

TEST(InOrderPool, OneThreadComputesAndDeliversInsideSubmitOnTheCallingThread) {
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::thread::id> computed_on;
  int delivered = 0;
  InOrderPool<int> pool(1, [&](int&&) { ++delivered; });
  pool.submit([&] {
    computed_on.push_back(std::this_thread::get_id());
    return 0;
  });
  EXPECT_EQ(delivered, 1);  // before finish()
  ASSERT_EQ(computed_on.size(), 1U);
  EXPECT_EQ(computed_on[0], caller);
}

TEST(InOrderPool, NeverHoldsMoreThanItsWindowInFlight) {
  // With 2 threads and a window of 1, submitting the third item delivers the first.
  std::vector<int> delivered;
  InOrderPool<int> pool(2, [&](int&& i) { delivered.push_back(i); }, /*window=*/1);
  pool.submit([] { return 0; });
  pool.submit([] { return 1; });
  EXPECT_TRUE(delivered.empty());
  pool.submit([] { return 2; });
  EXPECT_EQ(delivered, (std::vector<int>{0}));
  pool.finish();
  EXPECT_EQ(delivered, (std::vector<int>{0, 1, 2}));
}

}  // namespace
