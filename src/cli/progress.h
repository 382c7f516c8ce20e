// Progress on stderr: a rewritten line on a terminal, one line per 10% otherwise (logs, CI).
#pragma once

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "dist/job.h"

namespace swarmnav::cli {

// In an MPI job rank 0 reports its share of the round-robin schedule (the others are silent); its share
// runs in step with the whole job's.
inline void ReportProgress(const std::string& label_in, int done, int total) {
  if (!dist::IsRoot()) return;
  const std::string label =
      dist::Active() ? label_in + " (rank 0's share of " + std::to_string(dist::Size()) + " ranks)" : label_in;
  static const bool tty = isatty(2);
  if (tty) {
    std::fprintf(stderr, "\r%s %d/%d", label.c_str(), done, total);
    if (done == total) std::fprintf(stderr, "\n");
  } else if (done == total || (total >= 10 && done % (total / 10) == 0)) {
    std::fprintf(stderr, "%s %d/%d\n", label.c_str(), done, total);
  }
}

// Prints `line()` on stderr every `period` while alive (from a thread of its own), so that long work
// whose own progress comes in large steps (a rollout of a big scene) still shows it is running.
class Heartbeat {
 public:
  Heartbeat(std::function<std::string()> line, std::chrono::seconds period = std::chrono::seconds(5))
      : line_(std::move(line)), period_(period), thread_([this] { Run(); }) {}
  ~Heartbeat() {
    {
      std::lock_guard<std::mutex> lock(m_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  Heartbeat(const Heartbeat&) = delete;
  Heartbeat& operator=(const Heartbeat&) = delete;

 private:
  void Run() {
    std::unique_lock<std::mutex> lock(m_);
    while (!cv_.wait_for(lock, period_, [this] { return stop_; }))
      if (dist::IsRoot()) std::fprintf(stderr, "%s\n", line_().c_str());
  }
  std::function<std::string()> line_;
  std::chrono::seconds period_;
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;  // last: started once the rest is initialised
};

}  // namespace swarmnav::cli
