#include "core/strict_json.h"

#include <set>
#include <vector>

#include "core/config.h"

namespace swarmnav {

nlohmann::json ParseStrictJson(const std::string& text, const std::string& source) {
  using json = nlohmann::json;
  // One set of keys per open object; arrays push an empty frame so that depths line up.
  std::vector<std::set<std::string>> keys;
  std::string duplicate;
  const json::parser_callback_t cb = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        keys.emplace_back();
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!keys.empty()) keys.pop_back();
        break;
      case json::parse_event_t::key:
        if (!keys.empty() && !keys.back().insert(parsed.get<std::string>()).second && duplicate.empty())
          duplicate = parsed.get<std::string>();
        break;
      default:
        break;
    }
    return true;
  };
  json j;
  try {
    j = json::parse(text, cb);  // the whole text: trailing data is a parse error
  } catch (const json::exception& e) {
    throw InputError(source + ": not valid JSON (" + e.what() + ")");
  }
  if (!duplicate.empty()) throw InputError(source + ": key '" + duplicate + "' appears twice in one object");
  return j;
}

}  // namespace swarmnav
