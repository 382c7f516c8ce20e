// Small helpers for writing MJCF text deterministically (fixed number formatting, XML escaping, the
// <custom> elements of scene keys).
#pragma once

#include <initializer_list>
#include <ostream>
#include <string>

#include "keys/scene_settings.h"

namespace swarmnav {

// Shortest round-trippable-enough text for a model number: up to 9 significant digits, "-0" -> "0".
std::string Num(double v);
// Space-separated Num() of each value ("1 0.5 0").
std::string Nums(std::initializer_list<double> values);
// Escapes &, <, >, " for an XML attribute value.
std::string XmlEscape(const std::string& s);

// One element of a model's <custom> section, indented for it: <numeric name="NAME" data="DATA"/> or
// <text name="NAME" data="DATA"/> (a text's data escaped).
void WriteCustomElement(std::ostream& os, bool numeric, const std::string& name, const std::string& data);
// The element of scene key `key` (its <car>/<ped> segment `entity`): <numeric> with `data` for a
// numeric key, <text> for a text key.
void WriteCustomKey(std::ostream& os, const SceneKey& key, const std::string& data, const std::string& entity = "");
// The same with the key's value: its numbers as Num()s separated by spaces, or its text.
void WriteCustomKey(std::ostream& os, const SceneKey& key, const KeyValue& value, const std::string& entity = "");
// Every key of pedestrian `name`, in the table's order.
void WritePedestrianKeys(std::ostream& os, const PedestrianKeys& keys, const std::string& name);

}  // namespace swarmnav

namespace swarmnav {
// Writes `text` to `path` through a temporary file in the same directory and a rename, so readers never
// see a half-written file. Throws InputError naming `path` when it cannot be written.
void WriteTextFileAtomically(const std::string& path, const std::string& text);
}  // namespace swarmnav
