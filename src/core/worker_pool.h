// Threads started once that split short, frequent jobs (a control step's per-car work) with the
// caller: Run(n, body) hands each thread one contiguous block of [0, n), the caller the first, and
// returns when every block is done (the threads poll for a moment between jobs, then sleep). Which block a thread gets depends only on n and the thread count,
// so work whose items are independent gives the same results on any count. (ParallelFor in
// parallel.h starts its threads per call: for long batches of trials.)
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace swarmnav {

class WorkerPool {
 public:
  // threads >= 1 (1: everything runs on the caller, no thread is started). Throws std::invalid_argument.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return threads_; }
  // body(begin, end, thread) for thread t's block [t·n/T, (t+1)·n/T) of [0, n), T = threads(), empty
  // blocks skipped; thread 0 is the caller. The first exception thrown is rethrown here once every
  // block has ended. Not reentrant: one Run at a time per pool.
  void Run(int n, const std::function<void(int begin, int end, int thread)>& body);

 private:
  void Loop(int thread);
  int threads_;
  std::vector<std::thread> workers_;
  std::mutex mu_;
  std::condition_variable start_, done_;
  const std::function<void(int, int, int)>* body_ = nullptr;  // the job in hand
  int n_ = 0;
  std::atomic<uint64_t> round_{0};  // jobs handed out so far (written under mu_)
  std::atomic<int> busy_{0};         // workers still on this job
  bool stop_ = false;
  std::exception_ptr error_;
};

// pool->Run(n, body), or body(0, n, 0) on the caller when there is no pool (for the classes that take
// an optional pool).
inline void RunBlocks(WorkerPool* pool, int n, const std::function<void(int begin, int end, int thread)>& body) {
  if (pool)
    pool->Run(n, body);
  else if (n > 0)
    body(0, n, 0);
}

}  // namespace swarmnav
