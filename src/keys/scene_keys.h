// The scene-key table: every `swarmnav/` key a scene's MJCF <custom> section, `--set` or the C ABI's
// options may hold, declared once with its type, unit, default, allowed range or choices, when it is
// required, a one-line doc, the member of SceneSettings it sets (keys/scene_settings.h, where its
// default comes from), the YAML spec field and the `swarmnav scene` option that set it. MuJoCo-free.
// Everything that reads a key goes through `KeyReader` (keys/key_reader.h), which checks the key against
// this table; `swarmnav keys` prints it and the key reference docs/scene-keys.md is generated from it
// (scripts/reference_docs.sh; a test keeps them equal).
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace swarmnav {

struct SceneSettings;   // keys/scene_settings.h
struct PedestrianKeys;  // keys/scene_settings.h

enum class KeyType {
  kNumber,   // <numeric>, one finite value
  kInteger,  // <numeric>, one integer value
  kNumbers,  // <numeric>, exactly `size` finite values
  kPoints,   // <numeric>, x y pairs (at least one pair)
  kText,     // <text>, any string (e.g. a path)
  kChoice,   // <text>, one of `choices`
  kNames,    // <text>, whitespace-separated names, each at most once
};

// An interval of allowed values; open ends exclude the bound.
struct KeyRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  bool Contains(double v) const;
  // "(0, 10000]", ">= 0", "> 0", "any" (when unbounded).
  std::string Text() const;
  // What a value must be, for messages: "in (0, 10000] m", ">= 0 m/s".
  std::string Requirement(const std::string& unit) const;
};

// A number as the table and its messages show it: up to 9 significant digits, 1e6 and beyond as "1e6".
std::string KeyNumberText(double v);

// SceneKey::required of the keys every scene must hold, and of those every pedestrian must.
inline constexpr const char* kRequiredByScene = "scene";
inline constexpr const char* kRequiredByPedestrian = "each pedestrian";

// One key's value: the numbers of a numeric key, or the text of a text key.
struct KeyValue {
  std::vector<double> numbers;
  std::string text;
};

// How a key reaches the member it is bound to, in an `Owner` (SceneSettings or PedestrianKeys).
template <class Owner>
struct KeyField {
  std::function<void(Owner&, const KeyValue&)> set;  // a (validated) value into the member
  std::function<KeyValue(const Owner&)> get;         // the member's value as the key's
  std::function<const void*(const Owner&)> address;  // where the member lies (KeyOf finds keys by it)
  std::function<void(Owner&)> derive;                // a derived default, applied when the key is absent
};

struct SceneKey {
  // After the "swarmnav/" prefix. A segment in angle brackets stands for a name the scene lists:
  // "<car>" one of swarmnav/agents, "<ped>" one of swarmnav/pedestrians.
  std::string name;
  KeyType type = KeyType::kNumber;
  int size = 1;                           // values of a kNumbers key
  std::string unit;                       // "m", "s", "rad", "m/s", "Hz", "" (dimensionless)
  std::optional<double> default_number;   // kNumber/kInteger default (absent: required or derived)
  std::string default_text;               // kText/kChoice default, or how a derived default is made
  KeyRange range;                         // each value of a numeric key
  std::vector<std::string> choices;       // kChoice
  std::string required;                   // "" optional, else when: e.g. "scene", "pedestrians"
  std::string doc;                        // one line
  // How a YAML spec (sim/scene_spec_yaml.h) sets a key the scene generator writes: its spec field
  // ("lidar.rays", "map", "cars[].goal"), or else why a spec cannot ("it is the car's, from its URDF
  // ..."); both empty for a key the generator does not write (a spec's `keys:` may set it).
  std::string spec_field;
  std::string spec_note;
  std::optional<double> generator_max;  // the generator's upper bound, where it is below the range's
  std::string flag;                     // the `swarmnav scene` option that sets it ("--rays"), if any
  std::shared_ptr<const KeyField<SceneSettings>> setting;      // its member of SceneSettings
  std::shared_ptr<const KeyField<PedestrianKeys>> pedestrian;  // its member of PedestrianKeys

  // The group a key belongs to: "" for top-level keys, else its first segment with the slash ("lidar/").
  std::string Group() const;
  // Shown in the reference: "0.3", "`orca`", or the derived default's description.
  std::string DefaultText() const;
  // "number", "integer", "2 numbers", "x y pairs", "text", "choice", "names".
  std::string TypeText() const;
  // Its name as an attribute of the engine plugin's <config> (plugin/engine_plugin.h), or "" when it is
  // none: per-car and per-pedestrian keys stay in <custom>; the run seed is the attribute "seed" (as
  // in `--set seed=`), so the generator's own swarmnav/seed has none.
  std::string PluginAttribute() const;
  // A <numeric> key (kNumber, kInteger, kNumbers, kPoints), as opposed to a <text> one.
  bool numeric() const;
  // The name with its placeholder segment replaced by `entity` ("ped/<ped>/speed", "ped0":
  // "ped/ped0/speed"); the name itself for a key without one.
  std::string Instance(const std::string& entity = "") const;
  // "swarmnav/" + Instance(entity): the name in the scene's <custom> section.
  std::string Full(const std::string& entity = "") const;
  // The allowed values of a generated scene's value: the range, below generator_max where there is one.
  KeyRange GeneratorRange() const;
};

// Every key, grouped: top-level keys first, then each group in a fixed order.
const std::vector<SceneKey>& SceneKeyTable();

// The declaration `name` (after "swarmnav/") matches, or nullptr. Placeholder segments match any
// non-empty segment; `placeholder` (if given) receives the name that stood for it ("car0").
const SceneKey* FindSceneKey(const std::string& name, std::string* placeholder = nullptr);

// The declaration of a key the code reads; an undeclared name is a programming error (std::logic_error).
const SceneKey& DeclaredKey(const std::string& name);

// Checks one numeric value against `name`'s declaration (integer, finite, range); throws InputError
// "<where> must be ..." otherwise. For option values outside a scene (e.g. `swarmnav scene --rays`).
void CheckKeyValue(const std::string& name, double value, const std::string& where);

// The key an option of the host's option string sets ("seed": run_seed, else the key of that name).
std::string OptionKeyName(const std::string& option);

// The table as Markdown (the key reference docs/scene-keys.md).
std::string SceneKeysMarkdown();

}  // namespace swarmnav
