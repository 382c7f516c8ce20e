// Method name → planner factory, config and data-file resolution shared by the CLI subcommands.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/data_path.h"
#include "core/output_file.h"  // ResolveDataPath: data files from any working directory
#include "eval/evaluation.h"

namespace swarmnav::cli {

// "a,b,,c" → {"a", "b", "c"} (empty items dropped): the comma lists of --methods, --rows, --scenes.
std::vector<std::string> SplitList(const std::string& s);

// Rank 0 of an MPI job (or the one process) takes the output lock of `path` (core/output_file.h
// OutputLock) for the command's run; other ranks, which write nothing, get none. An output file
// (`is_file`) is checked first (ResolveOutput's refusals); a device or FIFO gets no lock.
std::unique_ptr<OutputLock> LockOutput(const std::string& path, const std::string& option, bool is_file = true);

// Loads the YAML config (InputError on bad input).
Config LoadCliConfig(const std::string& path);

// The 2-D world's factory of a registered planner (planners/factory.h MakeWorldPlannerFactory) with this
// build's checkpoint loader: the policy layer's where it is built, else none (the learned planners are
// then refused). Throws InputError for an unknown method, --policy with a planner that is not learned, or
// a bad checkpoint; one planner is made here, so errors surface before any trial runs.
// `option` names the command-line option in messages ("--method", or "--methods" for the tables).
PlannerFactory MakePlannerFactory(const std::string& method, const std::string& policy_path, const Config& config,
                                  const std::string& option = "--method");

// Help of a --methods option: "comma-separated, each one of orca,rvo,...".
std::string MethodListHelp();

}  // namespace swarmnav::cli
