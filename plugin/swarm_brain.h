// The decision side of a scene, MuJoCo-free: one OnboardPipeline per car (src/onboard) and one (batched) Planner for all.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "core/worker_pool.h"
#include "onboard/onboard_pipeline.h"
#include "plugin/plugin_config.h"

namespace swarmnav {

// Wall seconds spent in each stage of SwarmBrain::Step since Reset, all cars together.
struct BrainProfile {
  double perception = 0.0;  // OnboardPipeline::Perceive: localisation, LiDAR perception, goal modifiers, view
  double planner = 0.0;     // Planner::Plan (the batched policy forward pass, or ORCA, ...)
  double control = 0.0;     // OnboardPipeline::Act: goal approach, Ackermann controller, safety filter
};

class SwarmBrain {
 public:
  // Throws InputError for a bad config; `planner` must not be null. With a pool, each car's Perceive and
  // Act run on its threads (the cars are independent: the same commands on any thread count); the pool
  // must outlive the brain. The planner runs on the caller.
  SwarmBrain(const PluginConfig& config, std::unique_ptr<Planner> planner, WorkerPool* pool = nullptr);

  void Reset(uint64_t seed);

  // One control step: measurement[i] of agent i in, command[i] out (planner velocity → Ackermann).
  // Step = Perceive, then Decide; a caller that chooses the planner's input between the two (the MuJoCo
  // training environment, plugin/mujoco_vec_env.h) calls them itself.
  void Step(std::span<const CarMeasurement> measurements, std::vector<AckermannCommand>& commands);
  void Perceive(std::span<const CarMeasurement> measurements);  // fills view(i)
  void Decide(std::vector<AckermannCommand>& commands);          // Plan on the views, then each car's Act

  const PluginConfig& config() const { return config_; }
  int size() const { return static_cast<int>(agents_.size()); }
  const OnboardPipeline& agent(int i) const { return agents_[i]; }
  const LocalView& view(int i) const { return views_[i]; }
  Vec2 velocity_command(int i) const { return velocities_[i]; }
  const Planner& planner() const { return *planner_; }
  const BrainProfile& profile() const { return profile_; }

 private:
  template <typename F>
  void ForEachAgent(F f);  // f(i) for every car, on the pool when there is one
  PluginConfig config_;
  std::unique_ptr<Planner> planner_;
  WorkerPool* pool_;
  std::vector<OnboardPipeline> agents_;
  std::vector<LocalView> views_;
  std::vector<Vec2> velocities_;
  BrainProfile profile_;
};

}  // namespace swarmnav
