#include "core/strict_yaml.h"

#include "core/input_file.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "core/config.h"

namespace swarmnav {
namespace {

constexpr std::uintmax_t kMaxYamlBytes = 16u << 20;

std::string Line(const YAML::Mark& m) { return "line " + std::to_string(m.line + 1); }

// Nodes CheckKeys may visit, aliases counted each time they are used: a "billion laughs" file (anchors
// nesting aliases of each other) would otherwise take hours to walk, here and in every reader after.
constexpr long kMaxYamlNodes = 1000000;
// Nesting levels CheckKeys follows: SwarmNav files nest a few levels; an alias inside its own anchor
// (`a: &a [*a]`) nests without end, and each level's path string would make the walk quadratic in memory.
constexpr int kMaxYamlDepth = 64;

void CheckKeys(const YAML::Node& node, const std::string& source, const std::string& where, long& budget,
               int depth = 0) {
  if (--budget < 0)
    throw InputError(source + ": more than 1000000 YAML nodes once aliases are expanded (not a SwarmNav YAML file)");
  if (depth > kMaxYamlDepth)
    throw InputError(source + ": " + Line(node.Mark()) + ": '" + where.substr(0, 80) + "...' nests deeper than " +
                     std::to_string(kMaxYamlDepth) + " levels (an alias inside its own anchor?)");
  if (node.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : YAML::Dump(kv.first);
      const std::string at = where.empty() ? key : where + "." + key;
      const auto [it, fresh] = seen.emplace(key, kv.first.Mark());
      if (!fresh)
        throw InputError(source + ": " + Line(kv.first.Mark()) + ": key '" + at + "' appears twice (first on " +
                         Line(it->second) + ")");
      CheckKeys(kv.second, source, at, budget, depth + 1);
    }
  } else if (node.IsSequence()) {
    size_t i = 0;
    for (const auto& item : node) CheckKeys(item, source, where + "[" + std::to_string(i++) + "]", budget, depth + 1);
  }
}

}  // namespace

YAML::Node LoadStrictYaml(const std::string& text, const std::string& source) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": " + Line(e.mark) + ": " + e.msg);
  }
  if (docs.size() > 1)
    throw InputError(source + ": " + Line(docs[1].Mark()) + ": a second YAML document (one file holds one)");
  const YAML::Node root = docs.empty() ? YAML::Node() : docs.front();
  long budget = kMaxYamlNodes;
  CheckKeys(root, source, "", budget);
  return root;
}

YAML::Node LoadStrictYamlFile(const std::string& path) {
  return LoadStrictYaml(ReadInputFile(path, "YAML file", kMaxYamlBytes), path);
}

}  // namespace swarmnav
