// swarmnav: the command-line entry point. Subcommands register themselves (see command.h).
#include <algorithm>
#include <exception>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "core/config.h"

namespace swarmnav::cli {
std::vector<CommandSpec>& Registry() {
  static std::vector<CommandSpec> registry;
  return registry;
}
}  // namespace swarmnav::cli

int main(int argc, char** argv) {
  using namespace swarmnav::cli;
  CLI::App app{"SwarmNav: swarm-robot navigation with RVO-shaped RL, baselines and MuJoCo simulation"};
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
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "swarmnav: " << e.what() << "\n";
    return 2;
  }
  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
  } catch (const swarmnav::InputError& e) {
    std::cerr << "swarmnav: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "swarmnav: error: " << e.what() << "\n";  // environment or runtime failure
    return 1;
  }
  return 0;
}
