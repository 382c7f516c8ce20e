#include "sim/mjcf_text.h"

#include <cmath>
#include <cstdio>

namespace swarmnav {

std::string Num(double v) {
  if (std::abs(v) < 1e-12) v = 0.0;  // no "-0" or 1e-17 noise from trigonometry
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

std::string Nums(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) {
    if (!out.empty()) out += ' ';
    out += Num(v);
  }
  return out;
}

std::string XmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

void WriteCustomElement(std::ostream& os, bool numeric, const std::string& name, const std::string& data) {
  os << "    <" << (numeric ? "numeric" : "text") << " name=\"" << XmlEscape(name) << "\" data=\""
     << (numeric ? data : XmlEscape(data)) << "\"/>\n";
}

void WriteCustomKey(std::ostream& os, const SceneKey& key, const std::string& data, const std::string& entity) {
  WriteCustomElement(os, key.numeric(), key.Full(entity), data);
}

void WriteCustomKey(std::ostream& os, const SceneKey& key, const KeyValue& value, const std::string& entity) {
  std::string data = value.text;
  if (key.numeric()) {
    data.clear();
    for (double v : value.numbers) data += (data.empty() ? "" : " ") + Num(v);
  }
  WriteCustomKey(os, key, data, entity);
}

void WritePedestrianKeys(std::ostream& os, const PedestrianKeys& keys, const std::string& name) {
  for (const SceneKey& k : SceneKeyTable())
    if (k.pedestrian) WriteCustomKey(os, k, ValueOf(k, keys), name);
}

}  // namespace swarmnav

#include <filesystem>
#include <fstream>

#include "core/config.h"
#include "core/output_file.h"

namespace swarmnav {

void WriteTextFileAtomically(const std::string& path, const std::string& text) {
  WriteOutput(ResolveOutput(path), text);  // core/output_file.h: links followed, devices written in place
}

}  // namespace swarmnav
