// Reading the JSON files a user hands back (checkpoint sidecars, golden files) strictly: one value, no
// trailing data, no key twice in one object (nlohmann::json would keep the last silently).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace swarmnav {

// Throws InputError "<source>: ..." naming the duplicated key (with its object's path) or the parse error.
nlohmann::json ParseStrictJson(const std::string& text, const std::string& source);

}  // namespace swarmnav
