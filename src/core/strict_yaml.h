// YAML as SwarmNav's files are read: one document, and every mapping's keys distinct (yaml-cpp alone
// keeps the first of two equal keys and the first of several documents, silently). Every YAML reader
// (configs, scene specs, tolerance files) loads through these.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace swarmnav {

// The document of `text`; InputError naming `source` and the line for a syntax error, a second
// document, or a key that appears twice in one mapping (with the line of its first appearance).
YAML::Node LoadStrictYaml(const std::string& text, const std::string& source);

// The same for a file: a regular file of at most 16 MiB (InputError naming `path` otherwise).
YAML::Node LoadStrictYamlFile(const std::string& path);

}  // namespace swarmnav
