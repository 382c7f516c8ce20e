#include "regress/junit.h"

#include <cstdio>
#include <sstream>

namespace swarmnav::regress {

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') out += c;
    }
  }
  return out;
}

std::string JunitXml(const std::string& suite, const std::vector<CaseResult>& cases) {
  int failures = 0;
  double total = 0.0;
  for (const CaseResult& c : cases) {
    failures += !c.findings.empty();
    total += c.wall_s;
  }
  auto seconds = [](double s) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", s);
    return std::string(b);
  };
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites name=\"swarmnav regress\" tests=\"" << cases.size() << "\" failures=\"" << failures
    << "\" errors=\"0\" time=\"" << seconds(total) << "\">\n"
    << "  <testsuite name=\"" << XmlEscape(suite) << "\" tests=\"" << cases.size() << "\" failures=\"" << failures
    << "\" errors=\"0\" skipped=\"0\" time=\"" << seconds(total) << "\">\n";
  for (const CaseResult& c : cases) {
    x << "    <testcase classname=\"" << XmlEscape(suite + "." + c.scene) << "\" name=\"seed " << c.seed
      << "\" time=\"" << seconds(c.wall_s) << "\"";
    if (c.findings.empty()) {
      x << "/>\n";
      continue;
    }
    bool hard = false;
    std::string first, body;
    for (const Finding& f : c.findings) {
      hard = hard || f.hard;
      const std::string line = f.metric + ": " + f.message;
      if (first.empty()) first = line;
      body += (f.hard ? "regression " : "drift ") + line + "\n";
    }
    x << ">\n      <failure type=\"" << (hard ? "regression" : "drift") << "\" message=\"" << XmlEscape(first)
      << "\">" << XmlEscape(body) << "</failure>\n    </testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

}  // namespace swarmnav::regress
