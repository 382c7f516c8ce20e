#include "sim/custom_section.h"

#include <cstring>

#include "keys/scene_settings.h"

namespace swarmnav {

CustomKeys ReadCustomKeys(const mjModel* m, const std::string& source) {
  constexpr const char* kPrefix = "swarmnav/";
  CustomKeys keys;
  keys.source = source;
  for (int i = 0; i < m->nnumeric; ++i) {
    const char* name = m->names + m->name_numericadr[i];
    if (std::strncmp(name, kPrefix, std::strlen(kPrefix)) != 0) continue;
    const mjtNum* v = m->numeric_data + m->numeric_adr[i];
    keys.numeric[name] = std::vector<double>(v, v + m->numeric_size[i]);
  }
  for (int i = 0; i < m->ntext; ++i) {
    const char* name = m->names + m->name_textadr[i];
    if (std::strncmp(name, kPrefix, std::strlen(kPrefix)) != 0) continue;
    keys.text[name] = std::string(m->text_data + m->text_adr[i]);  // text_size counts the terminating 0
  }
  return keys;
}

bool IsSwarmnavScene(const CustomKeys& keys) { return keys.Has(AgentsKey().Full()); }

}  // namespace swarmnav
