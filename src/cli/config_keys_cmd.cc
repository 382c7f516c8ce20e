// swarmnav config-keys: every key of a YAML config (table_i, world, observation, network, training,
// stages) as Markdown, with its default, allowed values and meaning, from the tables the config reader
// checks with (core/config.cc, policy/policy_config.cc).
#include <iostream>

#include "cli/command.h"
#include "policy/policy_config.h"

namespace swarmnav::cli {
namespace {

SWARMNAV_COMMAND("config-keys", "Print every key of a YAML config (table_i, world, network, training, stages) as Markdown",
                 [](CLI::App&) {
                   return [] {
                     std::cout << PolicyConfigKeysMarkdown();
                     return 0;
                   };
                 });

}  // namespace
}  // namespace swarmnav::cli
