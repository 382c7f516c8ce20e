// The built-in planners: one entry each, in the order every list shows them. A new planner is one more
// entry here (or a RegisterPlanner call in the program that brings it, planners/registry.h).
#include <stdexcept>

#include "planners/orca_planner.h"
#include "planners/pca_planner.h"
#include "planners/registry.h"
#include "planners/rvo_planner.h"

namespace swarmnav {
namespace {

// A scene's value of one of the planner's keys, if the host gave it and it is > 0 (the swarmnav/orca/*
// keys' default 0 means "the planner's own value").
bool PositiveKey(const PlannerArgs& a, const std::string& key, double* value) {
  const auto it = a.keys.find(key);
  if (it == a.keys.end() || !(it->second > 0.0)) return false;
  *value = it->second;
  return true;
}

std::unique_ptr<Planner> MakeOrca(const PlannerArgs& a) {
  OrcaParams p = OrcaParams::FromConfig(a.config);
  PositiveKey(a, "orca/time_horizon", &p.time_horizon);
  PositiveKey(a, "orca/time_horizon_obstacle", &p.time_horizon_obstacle);
  return OrcaPlanner::Create(p);
}

// The learned planners are checkpoints of the policy layer: the host's loader reads them.
std::unique_ptr<Planner> LoadCheckpoint(const PlannerArgs& a) {
  if (!a.load_checkpoint) throw std::logic_error("a learned planner was made without a checkpoint loader");
  return a.load_checkpoint(a.checkpoint, a.config);
}

PlannerInfo Geometric(std::string name, std::string title, std::string description, PlannerMaker make,
                      std::vector<std::string> keys = {}) {
  return {std::move(name), std::move(title), std::move(description), false, "", std::move(keys), std::move(make)};
}

PlannerInfo Learned(std::string name, std::string title, std::string description, std::string checkpoint) {
  return {std::move(name), std::move(title), std::move(description), true, std::move(checkpoint), {}, LoadCheckpoint};
}

}  // namespace

std::vector<PlannerInfo> BuiltinPlanners() {
  return {
      Geometric("orca", "ORCA", "optimal reciprocal collision avoidance (van den Berg et al. 2011)", MakeOrca,
                {"orca/time_horizon", "orca/time_horizon_obstacle"}),
      Geometric("rvo", "RVO", "reciprocal velocity obstacles, sampled (van den Berg et al. 2008)",
                [](const PlannerArgs& a) { return RvoPlanner::Create(RvoParams::FromConfig(a.config)); }),
      Geometric("pca", "PCA", "velocity obstacles with right-hand diversion (Xu et al., T-Mech)",
                [](const PlannerArgs& a) { return PcaPlanner::Create(PcaParams::FromConfig(a.config)); }),
      Learned("swarmnav", "SwarmNav", "SwarmNav's learned policy", "models/policies/swarmnav.pt"),
      Learned("rl-rvo", "RL-RVO", "RL-RVO, its authors' trained policy converted by import-rl-rvo",
              "models/policies/rl_rvo_authors.pt"),
      Learned("rl-rvo-ours", "RL-RVO (ours)", "RL-RVO retrained with its authors' recipe, models/configs/rl_rvo.yaml",
              "models/policies/rl_rvo.pt"),
  };
}

}  // namespace swarmnav
