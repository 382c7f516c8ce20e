// WorkerPool: each thread gets the block the header documents, every item once, the caller runs block
// 0, many short jobs in a row neither hang nor lose work, and an exception reaches the caller.
#include "core/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace swarmnav {
namespace {

TEST(WorkerPool, EachThreadTakesItsBlockAndEveryItemOnce) {
  for (int threads : {1, 2, 3, 4}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (int n : {0, 1, 2, 5, 7, 100}) {
      std::mutex mu;
      std::vector<int> seen(n, 0);
      std::vector<std::pair<int, int>> block(threads, {-1, -1});
      const std::thread::id caller = std::this_thread::get_id();
      bool caller_ran_block0 = true;
      pool.Run(n, [&](int begin, int end, int thread) {
        std::lock_guard<std::mutex> lock(mu);
        block[thread] = {begin, end};
        for (int i = begin; i < end; ++i) ++seen[i];
        if (thread == 0 && std::this_thread::get_id() != caller) caller_ran_block0 = false;
      });
      for (int i = 0; i < n; ++i) EXPECT_EQ(seen[i], 1) << "item " << i << " of " << n << ", " << threads << " threads";
      EXPECT_TRUE(caller_ran_block0);
      // n = 7 on 3 threads: [0, 2), [2, 4), [4, 7); n = 1 runs whole on the caller; empty blocks are skipped.
      for (int t = 0; t < threads && n > 1; ++t) {
        const int begin = t * n / threads, end = (t + 1) * n / threads;
        if (begin < end) EXPECT_EQ(block[t], std::make_pair(begin, end)) << n << " items, thread " << t;
        else EXPECT_EQ(block[t], std::make_pair(-1, -1));
      }
      if (n == 1) EXPECT_EQ(block[0], std::make_pair(0, 1));
    }
  }
}

TEST(WorkerPool, ManyShortJobsInARow) {
  WorkerPool pool(2);
  std::atomic<long long> sum{0};
  long long want = 0;
  for (int round = 0; round < 20000; ++round) {
    const int n = 2 + round % 5;
    pool.Run(n, [&](int begin, int end, int) {
      for (int i = begin; i < end; ++i) sum += i + 1;
    });
    want += n * (n + 1) / 2;
    if (round % 5000 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));  // the workers asleep
  }
  EXPECT_EQ(sum.load(), want);
}

TEST(WorkerPool, AnExceptionReachesTheCallerAndThePoolGoesOn) {
  WorkerPool pool(3);
  EXPECT_THROW(pool.Run(9, [](int begin, int, int thread) {
    if (thread == 2) throw std::runtime_error("block at " + std::to_string(begin));
  }), std::runtime_error);
  try {
    pool.Run(9, [](int, int, int thread) {
      if (thread == 0) throw std::logic_error("caller's block");
    });
    ADD_FAILURE() << "no exception";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "caller's block");
  }
  std::atomic<int> items{0};
  pool.Run(9, [&](int begin, int end, int) { items += end - begin; });
  EXPECT_EQ(items.load(), 9);
  EXPECT_THROW(WorkerPool(0), std::invalid_argument);
}

}  // namespace
}  // namespace swarmnav
