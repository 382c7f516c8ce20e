// A scene's `swarmnav/` keys as values (MuJoCo-free), checked against the key table (keys/scene_keys.h),
// and the one typed reader of them. sim/custom_section.h gathers them from a model's <custom> section;
// ApplyOptions lays `--set` / the C ABI's options on top.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "keys/scene_keys.h"

namespace swarmnav {

// The scene's <numeric> and <text> elements whose names start with "swarmnav/", by full name.
struct CustomKeys {
  std::string source;  // the scene file, for messages
  std::map<std::string, std::vector<double>> numeric;
  std::map<std::string, std::string> text;
  std::set<std::string> from_options;  // keys set by ApplyOptions (--set, the host's options), for messages

  bool Has(const std::string& key) const { return numeric.count(key) > 0 || text.count(key) > 0; }
};

// Where `key` (full name) came from, for a message: "<source>: <custom> key \"swarmnav/x\"", or for a
// key given by the options "<source>: option \"x\" (--set or the host's options)".
std::string KeyWhere(const CustomKeys& keys, const std::string& key);

// Refuses (InputError naming keys.source and the key) any swarmnav/ key that the table does not
// declare, a <car>/<ped> key for a car or pedestrian the scene does not list, a value of the wrong
// kind (<text> for a number key, or the reverse), size, integrality, range or choice, and a name list
// that repeats a name.
void ValidateKeys(const CustomKeys& keys);

// Applies host options "key=value;key=value" on top of the scene's keys: each entry sets the key
// "swarmnav/<key>"; a text key (by the table) keeps its value as text, any other key's value is a list
// of numbers (spaces or commas), or text when it is not one (ValidateKeys then refuses it, naming the
// option). An option is the key's plugin attribute (SceneKey::PluginAttribute: "seed" is the run seed,
// swarmnav/run_seed; the scene's own swarmnav/seed is the generator's). Throws InputError naming
// "options" for an entry without '='.
void ApplyOptions(const std::string& options, CustomKeys& keys);

// Typed access to the keys. The constructor validates them (ValidateKeys). Names are given without the
// "swarmnav/" prefix and must be declared in the table (std::logic_error otherwise); defaults come from
// the table. Holds a reference: `keys` must outlive the reader.
class KeyReader {
 public:
  explicit KeyReader(const CustomKeys& keys) : k_(keys) { ValidateKeys(keys); }

  const CustomKeys& keys() const { return k_; }
  bool Has(const std::string& name) const { return k_.Has(Full(name)); }
  // "<source>: <custom> key ..." / "<source>: option ..." for `name`.
  std::string Where(const std::string& name) const { return KeyWhere(k_, Full(name)); }

  // A kNumber/kInteger key's value, or its table default (logic_error when it has none).
  double Number(const std::string& name) const;
  int Integer(const std::string& name) const;
  // The value when present.
  std::optional<double> FindNumber(const std::string& name) const;
  std::optional<std::vector<double>> FindNumbers(const std::string& name) const;
  // kText/kChoice: the value, or the table default.
  std::string Text(const std::string& name) const;
  std::optional<std::string> FindText(const std::string& name) const;
  // kNames: the names (empty when absent).
  std::vector<std::string> Names(const std::string& name) const;

  // Required variants: InputError "<source>: <custom> has no <numeric name=\"swarmnav/x\">" (or <text>)
  // when absent.
  double RequireNumber(const std::string& name) const;
  std::vector<double> RequireNumbers(const std::string& name) const;
  std::string RequireText(const std::string& name) const;
  std::vector<std::string> RequireNames(const std::string& name) const;
  // The one of the above that fits the key's type (its value unused): refuses an absent key.
  void Require(const std::string& name) const;

 private:
  static std::string Full(const std::string& name) { return "swarmnav/" + name; }
  const CustomKeys& k_;
};

// Whitespace-separated words ("car0 car1" -> {"car0", "car1"}).
std::vector<std::string> SplitWords(const std::string& text);

}  // namespace swarmnav
