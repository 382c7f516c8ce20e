#include "core/strict_yaml.h"

#include "core/input_file.h"

#include <yaml-cpp/eventhandler.h>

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

// Counts the parser's events and stops it past a bound. Every event of a healthy parse consumes input
// (aliases are one event each, not expanded), so a parse emits fewer events than the text has bytes
// plus a few per document; yaml-cpp 0.7 has inputs on which it never stops emitting (a top-level
// quoted scalar followed by ',': `"",`), allocating nodes until memory runs out.
class EventBudget final : public YAML::EventHandler {
 public:
  explicit EventBudget(size_t limit) : left_(limit) {}
  struct Runaway {
    YAML::Mark mark;
  };
  void OnDocumentStart(const YAML::Mark& m) override { Spend(m); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { Spend(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { Spend(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { Spend(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Spend(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    Spend(m);
  }
  void OnMapEnd() override {}

 private:
  void Spend(const YAML::Mark& m) {
    if (left_-- == 0) throw Runaway{m};
  }
  size_t left_;
};

// Refuses text on which the parser would not terminate; syntax errors are left to the real parse.
void CheckParserTerminates(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  EventBudget budget(2 * text.size() + 64);
  try {
    while (parser.HandleNextDocument(budget)) {
    }
  } catch (const EventBudget::Runaway& r) {
    throw InputError(source + ": " + Line(r.mark) +
                     ": the YAML parser does not come to an end on this text (a ',' outside [] or {}?)");
  } catch (const YAML::Exception&) {
  }
}

}  // namespace

YAML::Node LoadStrictYaml(const std::string& text, const std::string& source) {
  CheckParserTerminates(text, source);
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
