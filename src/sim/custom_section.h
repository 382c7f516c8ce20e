// The one reader of a model's <custom> section: gathers every <numeric> and <text> element named
// "swarmnav/..." into a CustomKeys table (keys/key_reader.h), which KeyReader then checks against the
// key table (keys/scene_keys.h) and reads. Nothing else in SwarmNav looks at numeric_data or text_data.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include "keys/key_reader.h"

namespace swarmnav {

// `source` names the file in messages.
CustomKeys ReadCustomKeys(const mjModel* m, const std::string& source);

// Whether the model is a SwarmNav scene (it lists its cars in swarmnav/agents).
bool IsSwarmnavScene(const CustomKeys& keys);

}  // namespace swarmnav
