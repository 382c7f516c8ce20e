// swarmnav: the command-line entry point. Subcommands register themselves (see command.h).
#include <filesystem>
#include <algorithm>
#include <exception>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "core/config.h"
#include "dist/job.h"
#ifdef SWARMNAV_WITH_MUJOCO
#include <mujoco/mujoco.h>

#include "cli/plugin_brain.h"
#include "plugin/engine_plugin.h"
#endif

namespace swarmnav::cli {
std::vector<CommandSpec>& Registry() {
  static std::vector<CommandSpec> registry;
  return registry;
}
}  // namespace swarmnav::cli

namespace {

// Exit with `code`; in an MPI job of several ranks the whole job ends (no rank left waiting).
int Exit(int code) {
  namespace dist = swarmnav::dist;
  if (code != 0 && dist::Active()) dist::Abort(code);
  dist::Finalize();
  return code;
}

std::string RankTag() {
  namespace dist = swarmnav::dist;
  return dist::Active() ? " (rank " + std::to_string(dist::Rank()) + " of " + std::to_string(dist::Size()) + ")" : "";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace swarmnav::cli;
  swarmnav::dist::Init(&argc, &argv);
#ifdef SWARMNAV_WITH_MUJOCO
  // The scenes' engine plugin, with every planner this build has (the learned policy too).
  swarmnav::RegisterEnginePlugin(swarmnav::cli::MakePluginBrain);
#endif
  CLI::App app{"SwarmNav: swarm-robot navigation with RVO-shaped RL, baselines and MuJoCo simulation"};
  // swarmnav --version: this build and, with the simulation, the MuJoCo library it runs on.
  app.set_version_flag("--version", [] {
    std::string v = "swarmnav " SWARMNAV_VERSION;
#ifdef SWARMNAV_WITH_MUJOCO
    v += std::string(" (MuJoCo ") + mj_versionString() + ")";
#endif
    return v;
  });
  app.require_subcommand(1);
  auto& reg = Registry();
  std::sort(reg.begin(), reg.end(), [](const CommandSpec& a, const CommandSpec& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, std::function<int()>>> actions;
  for (const CommandSpec& spec : reg) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.description);
    actions.emplace_back(sub, spec.setup(*sub));
  }
  // An unknown command gets its own message (CLI11 says only "A subcommand is required").
  if (argc > 1 && argv[1][0] != '-') {
    const std::string name = argv[1];
    if (std::none_of(reg.begin(), reg.end(), [&](const CommandSpec& c) { return c.name == name; })) {
      std::string names;
      for (const CommandSpec& c : reg) names += (names.empty() ? "" : ", ") + c.name;
      std::cerr << "swarmnav: unknown command '" << name << "' (commands: " << names << "; swarmnav --help)\n";
      return Exit(2);
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return Exit(swarmnav::dist::IsRoot() ? app.exit(e) : 0);
  } catch (const CLI::CallForAllHelp& e) {
    return Exit(swarmnav::dist::IsRoot() ? app.exit(e) : 0);
  } catch (const CLI::CallForVersion& e) {
    if (swarmnav::dist::IsRoot()) std::cout << e.what() << "\n";
    return Exit(0);
  } catch (const CLI::ParseError& e) {
    std::cerr << "swarmnav: " << e.what() << RankTag() << "\n";
    return Exit(2);
  }
  // Under mpirun only the commands that split their work across ranks run (the others would do the same
  // work K times and race on their output files).
  if (swarmnav::dist::Active() && argc > 1) {
    static const char* kSharded[] = {"eval", "table2", "table3", "rollout-table", "regress", "train"};
    if (std::none_of(std::begin(kSharded), std::end(kSharded), [&](const char* c) { return argv[1] == std::string(c); })) {
      if (swarmnav::dist::IsRoot())
        std::cerr << "swarmnav: '" << argv[1] << "' does not run under mpirun (these do: eval, table2, table3, "
                     "rollout-table, regress, train)\n";
      swarmnav::dist::Finalize();  // every rank takes this branch: no rank is left waiting
      return 2;
    }
  }
  try {
    // Every rank of an MPI job runs the same command (rank 0's command line is compared with each).
    std::string command;
    for (int i = 1; i < argc; ++i) command += std::string(i > 1 ? " " : "") + argv[i];
    swarmnav::dist::RequireSame(command, "the command line");
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return Exit(action());
  } catch (const swarmnav::InputError& e) {
    std::cerr << "swarmnav: error" << RankTag() << ": " << e.what() << "\n";
    return Exit(2);
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the user gave that the file system refuses (a symlink loop, an over-long name, a directory
    // where a file is read): the path and the reason, as for any bad input.
    std::cerr << "swarmnav: error" << RankTag() << ": " << (e.path1().empty() ? "" : e.path1().string() + ": ")
              << e.code().message() << "\n";
    return Exit(2);
  } catch (const std::exception& e) {
    std::cerr << "swarmnav: error" << RankTag() << ": " << e.what() << "\n";  // environment or runtime failure
    return Exit(1);
  }
  return Exit(0);
}
