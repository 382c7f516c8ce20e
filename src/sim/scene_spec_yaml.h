// A scene a user writes: a short YAML spec (map, cars with start and goal, boxes and cylinders,
// pedestrians, plugin keys; format: models/scenes/README.md, "Writing a scene") read into the generator's
// SceneLayout and settings, which SceneXml (sim/scene.h) expands into the full MJCF.
#pragma once

#include <string>

#include "sim/car_spec.h"
#include "sim/scene.h"

namespace swarmnav {

struct SceneSpecFile {
  SceneSpec settings;  // header and <custom> settings; `command` is left empty (the caller records it)
  SceneLayout layout;  // cars, obstacles and pedestrians, checked
  CarSpec car;         // the car given to the reader, with the spec's lidar settings
};

// Reads the YAML spec in `yaml`; `source` (the file name) starts every message. Every field is checked:
// unknown fields at any level, wrong types, non-finite or out-of-range numbers, points outside the arena,
// overlapping car starts (CarFootprint), cars or pedestrians starting inside an obstacle, bad or repeated
// names, and `keys:` entries the generator writes itself are refused with one InputError
// "<source>: <field>: <what>" (e.g. "my.yaml: cars[2].goal: must be a list of 2 finite numbers");
// a YAML syntax error is "<source>: line N: <what>". Defaults are SceneSpec's and CarSpec's, i.e.
// those of `swarmnav scene`.
SceneSpecFile ParseSceneSpec(const std::string& yaml, const std::string& source, const CarSpec& car);

// ParseSceneSpec of the file at `path` (messages start with `path`); a missing or unreadable file is an
// InputError too.
SceneSpecFile ReadSceneSpecFile(const std::string& path, const CarSpec& car);

}  // namespace swarmnav
