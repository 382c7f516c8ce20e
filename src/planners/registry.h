// The planner registry: every navigation method, declared once with its name, whether it is learned
// (and its default checkpoint), a line of help, the scene keys it reads and its factory. Every list of
// planner names asks it: the CLI's --method / --planner choices, help and messages, the scene-key
// table's swarmnav/planner choices, the scene generator's and scene spec's checks, the plugin's factory.
//
// The table starts with the built-in planners (BuiltinPlanners, planners/builtin_planners.cc); a program
// that adds its own calls RegisterPlanner first thing in main, before anything reads the registry
// (tables made from it, e.g. the scene-key table, copy it once). Reads are thread-safe; the storage is a
// function-local static, so nothing depends on the order in which static objects are initialised.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/config.h"
#include "planners/planner.h"

namespace swarmnav {

// Loads a learned planner from a checkpoint file. The policy layer sits above this one, so a host that
// has it passes its loader (policy/policy_planner.h LoadPolicyPlanner) in PlannerArgs.
using CheckpointLoader = std::function<std::unique_ptr<Planner>(const std::string& checkpoint, const Config& config)>;

// What one planner is made from.
struct PlannerArgs {
  Config config;                       // Table I and the world; world.dt is the control period
  std::string checkpoint;              // a learned planner's checkpoint file, resolved ("" for the others)
  CheckpointLoader load_checkpoint;    // the host's checkpoint loader (empty: the host has none)
  std::map<std::string, double> keys;  // a MuJoCo scene's values of PlannerInfo::keys (the 2-D world: none)
};

using PlannerMaker = std::function<std::unique_ptr<Planner>(const PlannerArgs& args)>;

struct PlannerInfo {
  std::string name;                // what --method, --planner and swarmnav/planner say: [A-Za-z0-9_.-]+
  std::string title;               // the tables' column name ("RL-RVO (ours)")
  std::string description;         // one line for help texts
  bool learned = false;            // runs a checkpoint: --policy and swarmnav/policy apply to it only
  std::string default_checkpoint;  // learned: used when none is given, relative to the data root
                                   // (core/data_path.h); "" for the others
  std::vector<std::string> keys;   // scene keys it reads (after "swarmnav/"; declared in keys/scene_keys.cc)
  PlannerMaker make;               // one planner; InputError for a bad config or checkpoint
};

// The built-in planners, in the order every list shows them: orca, rvo, pca, swarmnav, rl-rvo,
// rl-rvo-ours (planners/builtin_planners.cc).
std::vector<PlannerInfo> BuiltinPlanners();

// Adds a planner. std::logic_error for an invalid name, a name already registered, no factory, a learned
// planner without a default checkpoint (or another with one), or a call after the registry was first read.
void RegisterPlanner(PlannerInfo info);

// The planner called `name`, or nullptr.
const PlannerInfo* FindPlanner(std::string_view name);

// Every registered name, in registration order.
std::vector<std::string> PlannerNames();
// The learned ones (`learned`) or the others, in registration order.
std::vector<std::string> PlannerNames(bool learned);

// "a, b or c" (`last` = " or "), "a, b, c" (`last` = ", "), "a | b | c" (sep = last = " | ").
std::string JoinNames(const std::vector<std::string>& names, std::string_view sep = ", ",
                      std::string_view last = " or ");

// The planner `name`; otherwise InputError "<option>: unknown <noun> 'name' (expected orca, ... or
// rl-rvo-ours)", listing every registered name.
const PlannerInfo& RequirePlanner(std::string_view name, std::string_view option, std::string_view noun = "planner");

// A checkpoint (`--policy`) goes with a learned planner only: InputError "--policy and <option> <name>
// cannot be combined: a checkpoint is for the learned <nouns> (swarmnav, rl-rvo, rl-rvo-ours)" when
// `name` is not a registered learned planner.
void RefusePolicyUnlessLearned(std::string_view name, std::string_view option, std::string_view nouns);

// The names for an option's help: "orca | rvo | pca | swarmnav | rl-rvo | rl-rvo-ours" (`sep` between them).
std::string PlannerChoices(std::string_view sep = " | ");

// Help text: every planner on its own line, "  name  description" (a learned one's ending
// "; default checkpoint <file>"), the descriptions in one column.
std::string PlannerHelp();

}  // namespace swarmnav
