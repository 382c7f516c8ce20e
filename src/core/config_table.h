// Config sections declared as tables, CleanRL-dataclass style: each key of a YAML section is one row
// (its YAML name, the struct member it sets, the values it allows and a one-line doc), and the reader,
// the range checks, the unknown-key message and the key reference all come from the rows. A row reads
// as one declaration: Key("envs", &TrainingParams::envs, "parallel 2-D worlds").In("[1, 256]").
// Header-only; the including library links yaml-cpp.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "core/yaml_fields.h"

namespace swarmnav::config_table {

// An interval of allowed values, declared as the text its messages and the reference show:
// "[1, 256]", "(0, 1e6]", "[0, 1)", "<= 1000", "> 0".
struct Interval {
  double lo = -INFINITY, hi = INFINITY;
  bool lo_open = false, hi_open = false;

  // A malformed declaration is a programming error (std::logic_error).
  static Interval Parse(const std::string& text) {
    auto number = [&](const std::string& s) {
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0') throw std::logic_error("config table: bad interval '" + text + "'");
      return v;
    };
    auto trim = [](std::string s) {
      while (!s.empty() && s.front() == ' ') s.erase(s.begin());
      while (!s.empty() && s.back() == ' ') s.pop_back();
      return s;
    };
    Interval r;
    if (text.size() > 2 && (text[0] == '<' || text[0] == '>')) {
      const bool inclusive = text[1] == '=';
      const double v = number(trim(text.substr(inclusive ? 2 : 1)));
      if (text[0] == '<') r.hi = v, r.hi_open = !inclusive;
      else r.lo = v, r.lo_open = !inclusive;
      return r;
    }
    const size_t comma = text.find(',');
    if (text.size() < 5 || comma == std::string::npos || (text.front() != '[' && text.front() != '(') ||
        (text.back() != ']' && text.back() != ')'))
      throw std::logic_error("config table: bad interval '" + text + "'");
    r.lo = number(trim(text.substr(1, comma - 1)));
    r.hi = number(trim(text.substr(comma + 1, text.size() - comma - 2)));
    r.lo_open = text.front() == '(';
    r.hi_open = text.back() == ')';
    return r;
  }
  bool Contains(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
};

// `key: v` or `key: [min, max]` (inclusive) into two members.
template <class S, class T>
struct Span {
  T S::*lo;
  T S::*hi;
};

// A key read by code of its own (the field name is the dotted one for messages).
template <class S>
using Reader = void (*)(const YAML::Node& node, const std::string& file, const std::string& field, S& out);

// A check of a row's own: "" when the value is fine, else what is wrong.
template <class S>
using Check = std::string (*)(const S& s);

template <class S>
struct Field {
  using Member = std::variant<int S::*, double S::*, bool S::*, std::string S::*, std::optional<bool> S::*,
                              std::optional<double> S::*, std::vector<std::string> S::*, Span<S, int>, Span<S, double>,
                              Reader<S>>;
  std::string key;
  Member member;
  std::string doc;
  std::string range;                 // an Interval's text; "" any value
  std::vector<std::string> choices;  // a text key's allowed values
  std::string unit, note;            // after the range in messages: "must be in [0, 1] m (note)"
  std::string what;                  // the message instead of the derived one (with `check`: the reference's)
  std::optional<double> unset;       // this value (the member's default) means "not set" and passes
  bool when_given = false;           // checked as it is read (a key whose default lies outside the range)
  Check<S> check = nullptr;          // instead of range and choices
  std::string list_of;               // a list key's message: "expected a non-empty list of <list_of>"
  void (*if_absent)(S&) = nullptr;   // fills the member when the section does not hold the key
  std::string default_text;          // the reference's default where the member's value says too little

  Field In(std::string r) && { range = std::move(r); return std::move(*this); }
  Field OneOf(std::vector<std::string> c) && { choices = std::move(c); return std::move(*this); }
  Field Unit(std::string u) && { unit = std::move(u); return std::move(*this); }
  Field Note(std::string n) && { note = std::move(n); return std::move(*this); }
  Field What(std::string w) && { what = std::move(w); return std::move(*this); }
  Field Unset(double v) && { unset = v; return std::move(*this); }
  Field WhenGiven() && { when_given = true; return std::move(*this); }
  Field Checked(Check<S> c) && { check = c; return std::move(*this); }
  Field ListOf(std::string what_items) && { list_of = std::move(what_items); return std::move(*this); }
  Field IfAbsent(void (*f)(S&)) && { if_absent = f; return std::move(*this); }
  Field Default(std::string text) && { default_text = std::move(text); return std::move(*this); }

  // What the value must be, for messages and the reference: "must be in [1, 256]", "expected a or b".
  std::string Requirement() const {
    if (!what.empty()) return what;
    if (!choices.empty()) {
      std::string s = "expected " + choices[0];
      for (size_t k = 1; k < choices.size(); ++k) s += (k + 1 == choices.size() ? " or " : ", ") + choices[k];
      return s;
    }
    std::string s = (range[0] == '<' || range[0] == '>' ? "must be " : "must be in ") + range;
    if (!unit.empty()) s += " " + unit;
    if (!note.empty()) s += " (" + note + ")";
    return s;
  }
};

template <class S, class M>
Field<S> Key(std::string key, M member, std::string doc) {
  Field<S> f;
  f.key = std::move(key);
  f.member = member;
  f.doc = std::move(doc);
  return f;
}
template <class S, class T>
Field<S> Key(std::string key, T S::*member, std::string doc) {
  return Key<S, T S::*>(std::move(key), member, std::move(doc));
}
template <class S, class T>
Field<S> Key(std::string key, Span<S, T> span, std::string doc) {
  return Key<S, Span<S, T>>(std::move(key), span, std::move(doc));
}

// `v` or `[min, max]` into lo and hi (a Span row's reader; also for readers of their own).
template <class T>
void ReadRange(const YAML::Node& n, const std::string& file, const std::string& field, T& lo, T& hi) {
  if (n.IsSequence()) {
    if (n.size() != 2) yaml_fields::Fail(file, field, "expected a value or a [min, max] pair");
    lo = yaml_fields::As<T>(n[0], file, field);
    hi = yaml_fields::As<T>(n[1], file, field);
  } else {
    lo = hi = yaml_fields::As<T>(n, file, field);
  }
  if (lo > hi) yaml_fields::Fail(file, field, "min exceeds max");
}

namespace detail {

// The row's value check on `s`: "" when it passes (or the row checks nothing).
template <class S>
std::string Violation(const Field<S>& f, const S& s) {
  if (f.check) return f.check(s);
  if (!f.choices.empty()) {
    const std::string& v = s.*std::get<std::string S::*>(f.member);
    for (const std::string& c : f.choices)
      if (v == c) return "";
    return f.Requirement();
  }
  if (f.range.empty()) return "";
  const Interval in = Interval::Parse(f.range);
  auto ok = [&](double v) { return (f.unset && v == *f.unset) || in.Contains(v); };
  const bool pass = std::visit(
      [&](const auto& m) -> bool {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, int S::*> || std::is_same_v<M, double S::*>) return ok(s.*m);
        else if constexpr (std::is_same_v<M, std::optional<double> S::*>) return !(s.*m) || ok(*(s.*m));
        else if constexpr (std::is_same_v<M, Span<S, int>> || std::is_same_v<M, Span<S, double>>)
          return ok(s.*m.lo) && ok(s.*m.hi);
        else throw std::logic_error("config table: a range on a key that is not a number");
      },
      f.member);
  return pass ? "" : f.Requirement();
}

}  // namespace detail

// Reads `section` (named `name` in messages: "training", "stages[0]") into `out`, each key by its row;
// a key without a row is "unknown key", a missing section keeps the defaults. Rows checked WhenGiven
// are checked as they are read; Validate checks the others.
template <class S>
void Read(const YAML::Node& section, const std::string& file, const std::string& name,
          const std::vector<Field<S>>& fields, S& out) {
  yaml_fields::Fields readers;
  std::set<std::string> given;
  for (const Field<S>& f : fields) {
    readers[f.key] = [&f, &file, &out, &given](const YAML::Node& v, const std::string& field) {
      using yaml_fields::As;
      std::visit(
          [&](const auto& m) {
            using M = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<M, Reader<S>>) m(v, file, field, out);
            else if constexpr (std::is_same_v<M, Span<S, int>> || std::is_same_v<M, Span<S, double>>)
              ReadRange(v, file, field, out.*m.lo, out.*m.hi);
            else if constexpr (std::is_same_v<M, std::vector<std::string> S::*>) {
              if (!v.IsSequence() || v.size() == 0)
                yaml_fields::Fail(file, field, "expected a non-empty list" + (f.list_of.empty() ? "" : " of " + f.list_of));
              (out.*m).clear();
              for (const auto& item : v) (out.*m).push_back(As<std::string>(item, file, field));
            } else {
              using T = std::decay_t<decltype(out.*m)>;
              if constexpr (std::is_same_v<T, std::optional<bool>>) out.*m = As<bool>(v, file, field);
              else if constexpr (std::is_same_v<T, std::optional<double>>) out.*m = As<double>(v, file, field);
              else out.*m = As<T>(v, file, field);
            }
          },
          f.member);
      given.insert(f.key);
      if (f.when_given) {
        const std::string error = detail::Violation(f, out);
        if (!error.empty()) yaml_fields::Fail(file, field, error);
      }
    };
  }
  yaml_fields::ReadMap(section, file, name, readers);
  for (const Field<S>& f : fields)
    if (f.if_absent && !given.count(f.key)) f.if_absent(out);
}

// Checks every row not checked WhenGiven, in table order; the first failure is an InputError
// "<file>: <name>.<key>: <requirement>".
template <class S>
void Validate(const S& s, const std::string& file, const std::string& name, const std::vector<Field<S>>& fields) {
  for (const Field<S>& f : fields) {
    if (f.when_given) continue;
    const std::string error = detail::Violation(f, s);
    if (!error.empty()) yaml_fields::Fail(file, name.empty() ? f.key : name + "." + f.key, error);
  }
}

// The reference of a section: one Markdown table row per key (key, default, allowed values, doc), the
// defaults those of `defaults`.
template <class S>
std::string Markdown(const std::vector<Field<S>>& fields, const S& defaults) {
  std::ostringstream os;
  os << "| Key | Default | Allowed | Meaning |\n|---|---|---|---|\n";
  for (const Field<S>& f : fields) {
    std::string value = f.default_text;
    if (value.empty()) {
      std::ostringstream v;
      std::visit(
          [&](const auto& m) {
            using M = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<M, Reader<S>>) v << "";
            else if constexpr (std::is_same_v<M, Span<S, int>> || std::is_same_v<M, Span<S, double>>) {
              if (defaults.*m.lo == defaults.*m.hi) v << defaults.*m.lo;
              else v << '[' << defaults.*m.lo << ", " << defaults.*m.hi << ']';
            } else if constexpr (std::is_same_v<M, std::vector<std::string> S::*>) {
              for (size_t k = 0; k < (defaults.*m).size(); ++k) v << (k ? ", " : "[") << (defaults.*m)[k];
              v << ((defaults.*m).empty() ? "" : "]");
            } else {
              using T = std::decay_t<decltype(defaults.*m)>;
              if constexpr (std::is_same_v<T, bool>) v << (defaults.*m ? "true" : "false");
              else if constexpr (std::is_same_v<T, std::optional<bool>> || std::is_same_v<T, std::optional<double>>) {
                if (defaults.*m) v << *(defaults.*m);
              } else {
                v << defaults.*m;
              }
            }
          },
          f.member);
      value = v.str();
    }
    std::string allowed;
    if (!f.choices.empty()) allowed = Field<S>(f).What("").Requirement();  // the choices, whatever the message
    else if (!f.range.empty() || !f.what.empty()) allowed = f.Requirement();
    auto cell = [](const std::string& text) {  // a '|' inside a cell ("|value|") would end it
      std::string out;
      for (const char ch : text) {
        if (ch == '|') out += '\\';
        out += ch;
      }
      return out;
    };
    os << "| `" << f.key << "` | " << (value.empty() ? "" : "`" + value + "`") << " | " << cell(allowed) << " | "
       << cell(f.doc) << " |\n";
  }
  return os.str();
}

}  // namespace swarmnav::config_table
