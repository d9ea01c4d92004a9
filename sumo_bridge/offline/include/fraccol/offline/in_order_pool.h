#pragma once
// Work items computed on a pool of threads and handed on in the order they were submitted:
// the scene loop of `fraccol score` and `fraccol verify` reads scenes on the calling thread,
// scores them on the pool and writes them in file order, so that outputs (and which error
// is reported when several scenes are bad) do not depend on the number of threads.
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <utility>

#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>

namespace fraccol::sumo_bridge {

template <class T>
class InOrderPool {
 public:
  /// `threads` <= 1: every item is computed and delivered inside submit(), on the calling
  /// thread (no pool). Otherwise at most `window` items per thread are in flight; deliver
  /// runs on the calling thread, in submission order.
  InOrderPool(int threads, std::function<void(T&&)> deliver, std::size_t window = 4)
      : deliver_(std::move(deliver)),
        limit_(threads > 1 ? window * static_cast<std::size_t>(threads) : 0) {
    if (threads > 1) pool_.emplace(static_cast<std::size_t>(threads));
  }
  InOrderPool(const InOrderPool&) = delete;
  InOrderPool& operator=(const InOrderPool&) = delete;
  /// Items still in flight are abandoned (a pending one never starts; a running one is
  /// waited for), as when an earlier one threw.
  ~InOrderPool() {
    if (pool_) {
      pool_->stop();
      pool_->join();
    }
  }

  /// Computes `work` (on the pool) and delivers the oldest items whose turn has come. An
  /// exception of an item's work is rethrown here or by finish(), when its turn comes:
  /// the first one in submission order, whatever thread met its error first.
  template <class Work>
  void submit(Work work) {
    if (!pool_) {
      deliver_(work());
      return;
    }
    auto task = std::make_shared<std::packaged_task<T()>>(std::move(work));
    in_flight_.push_back(task->get_future());
    boost::asio::post(*pool_, [task] { (*task)(); });
    while (in_flight_.size() > limit_) deliver_oldest();
  }

  /// Delivers every item still in flight, in order.
  void finish() {
    while (!in_flight_.empty()) deliver_oldest();
  }

  /// Runs `step` (e.g. reading the next item, which can throw); if it throws, the items
  /// submitted before are delivered first (so an error of theirs wins, being earlier),
  /// then its exception is rethrown.
  template <class Step>
  auto in_order(Step&& step) -> decltype(step()) {
    try {
      return step();
    } catch (...) {
      const std::exception_ptr error = std::current_exception();
      finish();
      std::rethrow_exception(error);
    }
  }

 private:
  void deliver_oldest() {
    std::future<T> next = std::move(in_flight_.front());
    in_flight_.pop_front();
    deliver_(next.get());
  }

  std::function<void(T&&)> deliver_;
  std::size_t limit_;
  std::deque<std::future<T>> in_flight_;
  std::optional<boost::asio::thread_pool> pool_;  // last: joined before the futures go
};

}  // namespace fraccol::sumo_bridge
