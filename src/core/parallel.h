// The worker pool of the trial runner and of MuJoCo rollouts: each item once, on a few threads, with
// per-thread state, serialised progress and the first error rethrown. Header-only.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace swarmnav {

// Runs body(items[i]) for every i on up to `threads` threads (this one included), in any order.
// make_body() is called once in each thread and returns that thread's body, so per-thread state (a
// planner) lives in it. progress(done, items.size()) runs under a lock after each item. The first
// exception stops the threads from taking new items and is rethrown once all have ended.
template <typename MakeBody>
void ParallelFor(const std::vector<size_t>& items, int threads, MakeBody make_body,
                 const std::function<void(int done, int total)>& progress = {}) {
  const int total = static_cast<int>(items.size());
  std::atomic<int> next{0};
  std::mutex mu;
  int done = 0;
  std::exception_ptr error;
  auto worker = [&] {
    try {
      auto body = make_body();
      for (int i = next++; i < total; i = next++) {
        body(items[i]);
        std::lock_guard<std::mutex> lock(mu);
        ++done;
        if (progress) progress(done, total);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!error) error = std::current_exception();
      next = total;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, total); ++t) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace swarmnav
