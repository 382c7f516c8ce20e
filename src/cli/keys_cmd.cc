// swarmnav keys [NAME...]: the scene-key table (keys/scene_keys.h) as Markdown — every swarmnav/ key a
// scene's <custom>, `--set` or the C ABI's options may hold, with type, unit, default, allowed values,
// when it is required and what it means. docs/scene-keys.md is this output
// (scripts/reference_docs.sh writes it; the ctest cli.reference_docs keeps them equal).
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/command.h"
#include "core/config.h"
#include "keys/scene_keys.h"

namespace {

struct KeysArgs {
  std::vector<std::string> names;
};

std::function<int()> SetupKeys(CLI::App& sub) {
  auto a = std::make_shared<KeysArgs>();
  sub.add_option("names", a->names, "only these keys (without swarmnav/; e.g. safety/range goal/car0)");
  return [a]() {
    const std::string table = swarmnav::SceneKeysMarkdown();
    if (a->names.empty()) {
      std::cout << table;
      return 0;
    }
    // The header and the rows of the named keys, in the order asked.
    std::istringstream in(table);
    std::string header, rule, row;
    std::getline(in, header);
    std::getline(in, rule);
    std::vector<std::string> rows;
    while (std::getline(in, row)) rows.push_back(row);
    std::ostringstream out;
    out << header << "\n" << rule << "\n";
    const auto& keys = swarmnav::SceneKeyTable();
    for (const std::string& name : a->names) {
      const swarmnav::SceneKey* k = swarmnav::FindSceneKey(name);
      if (!k) throw swarmnav::InputError("keys: unknown key '" + name + "' (swarmnav keys lists them all)");
      out << rows[static_cast<size_t>(k - keys.data())] << "\n";
    }
    std::cout << out.str();
    return 0;
  };
}

SWARMNAV_COMMAND("keys", "Print the scene-key table: every swarmnav/ key, its type, default and range", SetupKeys);

}  // namespace
