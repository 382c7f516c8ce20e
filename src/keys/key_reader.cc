#include "keys/key_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>
#include <cstring>

#include "core/config.h"
#include "keys/scene_settings.h"

namespace swarmnav {
namespace {

constexpr const char* kPrefix = "swarmnav/";


// "a, b or c"
std::string OrList(const std::vector<std::string>& words) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i)
    out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return out;
}

// A key's name after its group, and the placeholder segment that follows the group ("ped/<ped>/speed":
// "speed" and "<ped>/"; lidar/rays: "rays" and "").
std::pair<std::string, std::string> AfterGroup(const SceneKey& k) {
  std::string rest = k.name.substr(k.Group().size()), placeholder;
  if (!rest.empty() && rest.front() == '<' && rest.find('/') != std::string::npos) {
    placeholder = rest.substr(0, rest.find('/') + 1);
    rest = rest.substr(placeholder.size());
  }
  return {rest, placeholder};
}

// The known names under a group ("lidar/": "rays, range, noise, height"), or the top level's names and
// the groups, for the message about an unknown key.
std::string KnownText(const std::string& group) {
  std::string names, groups, shown_group = group;
  std::set<std::string> seen_groups;
  for (const SceneKey& k : SceneKeyTable()) {
    const std::string g = k.Group();
    const auto [rest, placeholder] = AfterGroup(k);
    if (g == group) {
      names += (names.empty() ? "" : ", ") + rest;
      shown_group = group + placeholder;
    } else if (group.empty() && seen_groups.insert(g).second) {
      groups += ", " + g + placeholder;
    }
  }
  if (group.empty()) return "known: " + names + groups;
  return "known under swarmnav/" + shown_group + ": " + names;
}

// The group an undeclared name would belong to: its first segment when some key has that group.
std::string GroupOf(const std::string& name) {
  const size_t slash = name.find('/');
  if (slash == std::string::npos) return "";
  const std::string g = name.substr(0, slash + 1);
  for (const SceneKey& k : SceneKeyTable())
    if (k.Group() == g) return g;
  return "";
}

void CheckOne(const CustomKeys& keys, const std::string& key, const std::vector<double>* numbers,
              const std::string* text, const std::vector<std::string>& agents,
              const std::vector<std::string>& pedestrians) {
  const std::string where = KeyWhere(keys, key);
  const std::string name = key.substr(std::strlen(kPrefix));
  std::string stood;
  const SceneKey* k = FindSceneKey(name, &stood);
  if (!k) throw InputError(where + ": unknown key (" + KnownText(GroupOf(name)) + ")");
  if (k->name.find("<car>") != std::string::npos &&
      std::find(agents.begin(), agents.end(), stood) == agents.end())
    throw InputError(where + ": unknown key ('" + stood + "' is not in " + AgentsKey().Full() + ")");
  if (k->name.find("<ped>") != std::string::npos &&
      std::find(pedestrians.begin(), pedestrians.end(), stood) == pedestrians.end())
    throw InputError(where + ": unknown key ('" + stood + "' is not in " + KeyOf(&SceneSettings::pedestrians).Full() + ")");
  if (k->numeric()) {
    if (!numbers) throw InputError(where + " must be a number, got '" + *text + "'");
    const std::vector<double>& v = *numbers;
    const int want = k->type == KeyType::kNumbers ? k->size : k->type == KeyType::kPoints ? -1 : 1;
    if (want >= 0 && static_cast<int>(v.size()) != want)
      throw InputError(where + " must hold " + std::to_string(want) + " value(s), has " + std::to_string(v.size()));
    if (k->type == KeyType::kPoints && (v.empty() || v.size() % 2 != 0))
      throw InputError(where + " must hold x y pairs (an even number of values, at least 2), has " +
                       std::to_string(v.size()));
    for (double x : v) {
      if (!std::isfinite(x)) throw InputError(where + " must be finite");
      if (k->type == KeyType::kInteger && x != std::floor(x))
        throw InputError(where + " must be an integer, got " + KeyNumberText(x));
      if (!k->range.Contains(x)) throw InputError(where + " must be " + k->range.Requirement(k->unit) + ", got " + KeyNumberText(x));
    }
    return;
  }
  if (!text) throw InputError(where + " must be text (a <text> element), not numbers");
  if (k->type == KeyType::kChoice &&
      std::find(k->choices.begin(), k->choices.end(), *text) == k->choices.end())
    throw InputError(where + " must be " + OrList(k->choices) + ", not '" + *text + "'");
  if (k->type == KeyType::kNames) {
    std::set<std::string> seen;
    for (const std::string& w : SplitWords(*text))
      if (!seen.insert(w).second) throw InputError(where + " lists '" + w + "' twice (each name once)");
  }
}

}  // namespace

std::string KeyWhere(const CustomKeys& keys, const std::string& key) {
  if (keys.from_options.count(key)) {
    std::string shown = key.rfind(kPrefix, 0) == 0 ? key.substr(std::strlen(kPrefix)) : key;
    const SceneKey* k = FindSceneKey(shown);
    if (k && k->name == shown && !k->PluginAttribute().empty()) shown = k->PluginAttribute();  // run_seed: seed
    return keys.source + ": option \"" + shown + "\" (--set or the host's options)";
  }
  return keys.source + ": <custom> key \"" + key + "\"";
}

void ValidateKeys(const CustomKeys& keys) {
  auto names = [&](const std::string& key) {
    auto it = keys.text.find(key);
    return it == keys.text.end() ? std::vector<std::string>{} : SplitWords(it->second);
  };
  const std::vector<std::string> agents = names(AgentsKey().Full()),
                                 pedestrians = names(KeyOf(&SceneSettings::pedestrians).Full());
  // Text keys first (the name lists), so that a repeated car is reported before its goal.
  for (const auto& [key, v] : keys.text)
    if (key.rfind(kPrefix, 0) == 0) CheckOne(keys, key, nullptr, &v, agents, pedestrians);
  for (const auto& [key, v] : keys.numeric)
    if (key.rfind(kPrefix, 0) == 0) CheckOne(keys, key, &v, nullptr, agents, pedestrians);
}

void ApplyOptions(const std::string& options, CustomKeys& keys) {
  std::istringstream in(options);
  for (std::string entry; std::getline(in, entry, ';');) {
    const size_t b = entry.find_first_not_of(" \t\n");
    if (b == std::string::npos) continue;
    entry = entry.substr(b, entry.find_last_not_of(" \t\n") - b + 1);
    const size_t eq = entry.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("options: entry '" + entry + "' is not key=value");
    const std::string name = OptionKeyName(entry.substr(0, eq));
    const std::string value = entry.substr(eq + 1);
    const std::string key = kPrefix + name;
    const SceneKey* k = FindSceneKey(name);
    // A list of numbers (spaces or commas) is numeric, anything else text; a text key stays text.
    std::string spaced = value;
    for (char& ch : spaced)
      if (ch == ',') ch = ' ';
    std::istringstream nums(spaced);
    std::vector<double> v;
    double x;
    while (nums >> x) v.push_back(x);
    const bool numeric = (!k || k->numeric()) && !v.empty() && nums.eof();
    keys.from_options.insert(key);
    if (numeric) {
      keys.text.erase(key);
      keys.numeric[key] = v;
    } else {
      keys.numeric.erase(key);
      keys.text[key] = value;
    }
  }
}

double KeyReader::Number(const std::string& name) const {
  if (auto v = FindNumber(name)) return *v;
  const SceneKey& k = DeclaredKey(name);
  if (!k.default_number) throw std::logic_error("scene key '" + name + "' has no default: use FindNumber or RequireNumber");
  return *k.default_number;
}

int KeyReader::Integer(const std::string& name) const {
  if (DeclaredKey(name).type != KeyType::kInteger) throw std::logic_error("scene key '" + name + "' is not an integer");
  return static_cast<int>(Number(name));
}

std::optional<double> KeyReader::FindNumber(const std::string& name) const {
  const SceneKey& k = DeclaredKey(name);
  if (k.type != KeyType::kNumber && k.type != KeyType::kInteger)
    throw std::logic_error("scene key '" + name + "' is not a single number");
  auto v = FindNumbers(name);
  if (!v) return std::nullopt;
  return (*v)[0];
}

std::optional<std::vector<double>> KeyReader::FindNumbers(const std::string& name) const {
  if (!DeclaredKey(name).numeric()) throw std::logic_error("scene key '" + name + "' is not numeric");
  auto it = k_.numeric.find(Full(name));
  if (it == k_.numeric.end()) {
    // ValidateKeys refuses these; a reader of unvalidated keys refuses them too.
    if (auto t = k_.text.find(Full(name)); t != k_.text.end())
      throw InputError(Where(name) + " must be a number, got '" + t->second + "'");
    return std::nullopt;
  }
  return it->second;
}

std::string KeyReader::Text(const std::string& name) const {
  if (auto t = FindText(name)) return *t;
  return DeclaredKey(name).default_text;
}

std::optional<std::string> KeyReader::FindText(const std::string& name) const {
  if (DeclaredKey(name).numeric()) throw std::logic_error("scene key '" + name + "' is numeric");
  auto it = k_.text.find(Full(name));
  if (it == k_.text.end()) {
    if (k_.numeric.count(Full(name))) throw InputError(Where(name) + " must be text (a <text> element), not numbers");
    return std::nullopt;
  }
  return it->second;
}

std::vector<std::string> KeyReader::Names(const std::string& name) const {
  if (DeclaredKey(name).type != KeyType::kNames) throw std::logic_error("scene key '" + name + "' is not a name list");
  auto t = FindText(name);
  return t ? SplitWords(*t) : std::vector<std::string>{};
}

double KeyReader::RequireNumber(const std::string& name) const {
  auto v = FindNumber(name);
  if (!v) throw InputError(k_.source + ": <custom> has no <numeric name=\"" + Full(name) + "\">");
  return *v;
}

std::vector<double> KeyReader::RequireNumbers(const std::string& name) const {
  auto v = FindNumbers(name);
  if (!v) throw InputError(k_.source + ": <custom> has no <numeric name=\"" + Full(name) + "\">");
  return *v;
}

std::string KeyReader::RequireText(const std::string& name) const {
  auto t = FindText(name);
  if (!t) throw InputError(k_.source + ": <custom> has no <text name=\"" + Full(name) + "\">");
  return *t;
}

std::vector<std::string> KeyReader::RequireNames(const std::string& name) const {
  const std::vector<std::string> n = Names(name);
  if (n.empty()) throw InputError(k_.source + ": <custom> has no <text name=\"" + Full(name) + "\"> listing them");
  return n;
}

void KeyReader::Require(const std::string& name) const {
  const SceneKey& k = DeclaredKey(name);
  if (k.type == KeyType::kNames) {
    RequireNames(name);
  } else if (k.numeric()) {
    RequireNumbers(name);
  } else {
    RequireText(name);
  }
}

std::vector<std::string> SplitWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

}  // namespace swarmnav
