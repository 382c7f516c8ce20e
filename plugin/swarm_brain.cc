#include "plugin/swarm_brain.h"

#include <chrono>

namespace swarmnav {

SwarmBrain::SwarmBrain(const PluginConfig& config, std::unique_ptr<Planner> planner, WorkerPool* pool)
    : config_(config), planner_(std::move(planner)), pool_(pool) {
  if (!planner_) throw InputError(config.source + ": no planner");
  agents_.reserve(config.agents.size());
  for (int i = 0; i < static_cast<int>(config.agents.size()); ++i) agents_.emplace_back(config_.Onboard(i), i);
  views_.resize(agents_.size());
  velocities_.resize(agents_.size());
}

void SwarmBrain::Reset(uint64_t seed) {
  planner_->Reset(seed);
  for (OnboardPipeline& a : agents_) a.Reset(seed);
  for (Vec2& v : velocities_) v = {};
  profile_ = {};
}

void SwarmBrain::Step(std::span<const CarMeasurement> measurements, std::vector<AckermannCommand>& commands) {
  Perceive(measurements);
  Decide(commands);
}

namespace {
using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
}  // namespace

template <typename F>
void SwarmBrain::ForEachAgent(F f) {
  RunBlocks(pool_, static_cast<int>(agents_.size()), [&](int begin, int end, int) {
    for (int i = begin; i < end; ++i) f(i);
  });
}

void SwarmBrain::Perceive(std::span<const CarMeasurement> measurements) {
  const auto t0 = Clock::now();
  ForEachAgent([&](int i) { agents_[i].Perceive(measurements[i], views_[i]); });
  profile_.perception += Seconds(t0, Clock::now());
}

void SwarmBrain::Decide(std::vector<AckermannCommand>& commands) {
  const auto t1 = Clock::now();
  planner_->Plan(views_, velocities_);
  const auto t2 = Clock::now();
  commands.resize(agents_.size());
  const double dt = 1.0 / config_.control_rate;
  ForEachAgent([&](int i) {
    commands[i] = agents_[i].Act(velocities_[i], dt);
    velocities_[i] = agents_[i].last_command();  // what the controller got (parked, a manoeuvre, ...)
  });
  profile_.planner += Seconds(t1, t2);
  profile_.control += Seconds(t2, Clock::now());
}

}  // namespace swarmnav
