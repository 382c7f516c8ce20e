#include "core/worker_pool.h"

#include <chrono>
#include <stdexcept>

namespace swarmnav {
namespace {

// Waits up to kSpin for done() by polling (a control step's jobs come a few tens of microseconds apart,
// and waking a sleeping thread costs about 100 µs); false if it is not done by then.
constexpr auto kSpin = std::chrono::microseconds(200);

template <typename Done>
bool SpinUntil(Done done) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (int k = 1;; ++k) {
    if (done()) return true;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
    if (k % 64 == 0 && std::chrono::steady_clock::now() > until) return done();
  }
}

}  // namespace

WorkerPool::WorkerPool(int threads) : threads_(threads) {
  if (threads < 1) throw std::invalid_argument("WorkerPool: threads must be >= 1");
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { Loop(t); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void WorkerPool::Run(int n, const std::function<void(int, int, int)>& body) {
  if (threads_ == 1 || n <= 1) {
    if (n > 0) body(0, n, 0);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    body_ = &body;
    n_ = n;
    error_ = nullptr;
    busy_.store(threads_ - 1);
    round_.fetch_add(1);
  }
  start_.notify_all();
  try {
    const int end = n / threads_;
    if (end > 0) body(0, end, 0);
  } catch (...) {
    std::lock_guard<std::mutex> lock(mu_);
    if (!error_) error_ = std::current_exception();
  }
  if (!SpinUntil([this] { return busy_.load() == 0; })) {
    std::unique_lock<std::mutex> lock(mu_);
    done_.wait(lock, [this] { return busy_.load() == 0; });
  }
  std::exception_ptr error;
  {
    std::lock_guard<std::mutex> lock(mu_);
    body_ = nullptr;
    error = error_;
    error_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

void WorkerPool::Loop(int thread) {
  uint64_t seen = 0;
  const long long T = threads_;
  while (true) {
    const std::function<void(int, int, int)>* body;
    int n;
    // The next job: polled for a moment after the last one, then asleep until Run's notify.
    if (!SpinUntil([&] { return round_.load() != seen; })) {
      std::unique_lock<std::mutex> lock(mu_);
      start_.wait(lock, [&] { return stop_ || round_.load() != seen; });
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (stop_) return;
      seen = round_.load();
      body = body_;
      n = n_;
    }
    try {
      const int begin = static_cast<int>(thread * n / T), end = static_cast<int>((thread + 1) * n / T);
      if (begin < end) (*body)(begin, end, thread);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu_);
      if (!error_) error_ = std::current_exception();
    }
    if (busy_.fetch_sub(1) == 1) {
      std::lock_guard<std::mutex> lock(mu_);  // so that Run is either not yet waiting or woken
      done_.notify_one();
    }
  }
}

}  // namespace swarmnav
