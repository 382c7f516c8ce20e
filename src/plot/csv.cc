#include "plot/csv.h"

#include "core/input_file.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/config.h"

namespace swarmnav::plot {

namespace {

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(Trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

CsvTable CsvTable::Read(const std::string& path) {
  return Parse(ReadInputFile(path, "CSV file"), path);
}

CsvTable CsvTable::Parse(const std::string& text, const std::string& source) {
  CsvTable t;
  t.source_ = source;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    std::vector<std::string> fields = Split(trimmed);
    if (t.header_.empty()) {
      t.header_ = std::move(fields);
      continue;
    }
    if (fields.size() != t.header_.size())
      throw InputError(source + ":" + std::to_string(number) + ": " + std::to_string(fields.size()) +
                       " fields, the header has " + std::to_string(t.header_.size()));
    t.rows_.push_back(std::move(fields));
    t.line_.push_back(number);
  }
  if (t.header_.empty()) throw InputError(source + ": empty CSV file (no header row)");
  return t;
}

int CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < header_.size(); ++i)
    if (header_[i] == name) return static_cast<int>(i);
  return -1;
}

int CsvTable::RequireColumn(const std::string& name) const {
  const int c = Column(name);
  if (c >= 0) return c;
  std::string have;
  for (const auto& h : header_) have += (have.empty() ? "" : ", ") + h;
  throw InputError(source_ + ": no column '" + name + "' (columns: " + have + ")");
}

double CsvTable::Number(size_t row, int col) const {
  const std::string& s = rows_[row][col];
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size())
    throw InputError(source_ + ":" + std::to_string(line_[row]) + ": column '" + header_[col] + "': '" + s +
                     "' is not a number");
  return v;
}

std::vector<double> CsvTable::Numbers(int col) const {
  std::vector<double> v(rows_.size());
  for (size_t r = 0; r < rows_.size(); ++r) v[r] = Number(r, col);
  return v;
}

}  // namespace swarmnav::plot
