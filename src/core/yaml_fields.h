// Reading YAML config sections field by field with messages that name the file and the field
// ("file: section.key: unknown key"). Shared by every YAML reader of the project (core, policy).
// Header-only; the including library links yaml-cpp.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <type_traits>

#include "core/config.h"

namespace swarmnav::yaml_fields {

[[noreturn]] inline void Fail(const std::string& file, const std::string& field, const std::string& what) {
  throw InputError(file + ": " + field + ": " + what);
}

// node.as<T>() with an InputError naming file and field on a type mismatch.
// Every floating-point value must be finite (.inf, .nan and 1e999 are refused here, the one place YAML
// numbers are read); ranges are checked by the caller.
template <typename T>
T As(const YAML::Node& node, const std::string& file, const std::string& field) {
  try {
    const T v = node.as<T>();
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v)) Fail(file, field, "must be a finite number");
    }
    return v;
  } catch (const YAML::Exception&) {
    if constexpr (std::is_same_v<T, bool>) Fail(file, field, "expected true or false");
    else if constexpr (std::is_same_v<T, std::string>) Fail(file, field, "expected a string");
    else Fail(file, field, std::is_integral_v<T> ? "expected an integer" : "expected a number");
  }
}

// A mapping key as text; a key that is not a plain scalar (a list, a mapping, "? [a, b]") is an error.
inline std::string KeyOf(const YAML::Node& key, const std::string& file, const std::string& section) {
  if (!key.IsScalar()) Fail(file, section.empty() ? "(top level)" : section, "keys must be plain names");
  return key.Scalar();
}

// key → reader of that key's node (the second argument is the dotted field name for messages).
using Fields = std::map<std::string, std::function<void(const YAML::Node&, const std::string&)>>;

// Hands every key of `section` (named `name` in messages) to its reader; an unknown key is an error.
// A missing section is fine (defaults stay).
inline void ReadMap(const YAML::Node& section, const std::string& file, const std::string& name, const Fields& fields) {
  if (!section) return;
  if (!section.IsMap()) Fail(file, name, "expected a mapping");
  for (const auto& kv : section) {
    const std::string key = KeyOf(kv.first, file, name);
    auto it = fields.find(key);
    if (it == fields.end()) Fail(file, name + "." + key, "unknown key");
    it->second(kv.second, name + "." + key);
  }
}

}  // namespace swarmnav::yaml_fields
