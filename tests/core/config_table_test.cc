// core/config_table.h: a section declared as rows is read, checked and documented from the rows.
#include "core/config_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/config.h"

namespace swarmnav {
namespace {

using config_table::Field;
using config_table::Interval;
using config_table::Key;
using config_table::Span;

TEST(ConfigTable, IntervalsParseTheirText) {
  const Interval a = Interval::Parse("(0, 1e6]");
  EXPECT_FALSE(a.Contains(0));
  EXPECT_TRUE(a.Contains(1e-9));
  EXPECT_TRUE(a.Contains(1e6));
  EXPECT_FALSE(a.Contains(1e6 + 1));
  EXPECT_FALSE(a.Contains(NAN));
  const Interval b = Interval::Parse("[-10, 2)");
  EXPECT_TRUE(b.Contains(-10));
  EXPECT_FALSE(b.Contains(2));
  const Interval c = Interval::Parse("<= 1000");
  EXPECT_TRUE(c.Contains(-1e300));
  EXPECT_TRUE(c.Contains(1000));
  EXPECT_FALSE(c.Contains(1000.5));
  EXPECT_FALSE(c.Contains(INFINITY));  // every value must be finite
  const Interval d = Interval::Parse("> 0");
  EXPECT_FALSE(d.Contains(0));
  EXPECT_TRUE(d.Contains(0.5));
  for (const char* bad : {"", "[1, 2", "1, 2]", "[a, 2]", "[1 2]", "=> 3", "[0, v_max)"})
    EXPECT_THROW(Interval::Parse(bad), std::logic_error) << bad;
}

struct Demo {
  int count = 3;
  double rate = -1;  // < 0: not set
  std::string mode = "fast";
  std::optional<double> scale;
  int lo = 1, hi = 1;
  std::vector<std::string> names = {"a"};
  int derived = 0;
};

const std::vector<Field<Demo>>& DemoFields() {
  static const std::vector<Field<Demo>> f = {
      Key("count", &Demo::count, "how many").In("[1, 10]"),
      Key("rate", &Demo::rate, "a rate").In("(0, 1]").Note("leave it out for none").WhenGiven(),
      Key("mode", &Demo::mode, "speed").OneOf({"fast", "slow", "exact"}),
      Key("scale", &Demo::scale, "a scale").In("[0, 2]").Unit("m"),
      Key("span", Span<Demo, int>{&Demo::lo, &Demo::hi}, "a span").In("[1, 100]"),
      Key("names", &Demo::names, "a list").ListOf("names"),
      Key("derived", &Demo::derived, "hi unless given").IfAbsent([](Demo& d) { d.derived = d.hi; }),
  };
  return f;
}

std::string Error(const std::string& yaml) {
  Demo d;
  try {
    config_table::Read(YAML::Load(yaml), "f.yaml", "demo", DemoFields(), d);
    config_table::Validate(d, "f.yaml", "demo", DemoFields());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigTable, ReadsEveryKindOfRow) {
  Demo d;
  config_table::Read(YAML::Load("{count: 4, rate: 0.5, mode: slow, scale: 1.5, span: [2, 7], names: [x, y]}"), "f.yaml",
                     "demo", DemoFields(), d);
  EXPECT_EQ(d.count, 4);
  EXPECT_EQ(d.rate, 0.5);
  EXPECT_EQ(d.mode, "slow");
  EXPECT_EQ(d.scale, 1.5);
  EXPECT_EQ(d.lo, 2);
  EXPECT_EQ(d.hi, 7);
  EXPECT_EQ(d.names, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(d.derived, 7);  // absent: from the span's max
  Demo e;
  config_table::Read(YAML::Load("{span: 5, derived: 2}"), "f.yaml", "demo", DemoFields(), e);
  EXPECT_EQ(e.lo, 5);
  EXPECT_EQ(e.hi, 5);
  EXPECT_EQ(e.derived, 2);
  EXPECT_EQ(e.count, 3);  // defaults stay
  EXPECT_FALSE(e.scale.has_value());
}

TEST(ConfigTable, MessagesComeFromTheRows) {
  EXPECT_EQ(Error("{count: 0}"), "f.yaml: demo.count: must be in [1, 10]");
  EXPECT_EQ(Error("{count: 2.5}"), "f.yaml: demo.count: expected an integer");
  EXPECT_EQ(Error("{rate: 2}"), "f.yaml: demo.rate: must be in (0, 1] (leave it out for none)");
  EXPECT_EQ(Error("{rate: -1}"), "f.yaml: demo.rate: must be in (0, 1] (leave it out for none)");  // checked once given
  EXPECT_EQ(Error("{mode: slowest}"), "f.yaml: demo.mode: expected fast, slow or exact");
  EXPECT_EQ(Error("{scale: 3}"), "f.yaml: demo.scale: must be in [0, 2] m");
  EXPECT_EQ(Error("{span: [5, 2]}"), "f.yaml: demo.span: min exceeds max");
  EXPECT_EQ(Error("{span: [0, 2]}"), "f.yaml: demo.span: must be in [1, 100]");
  EXPECT_EQ(Error("{names: []}"), "f.yaml: demo.names: expected a non-empty list of names");
  EXPECT_EQ(Error("{bogus: 1}"), "f.yaml: demo.bogus: unknown key");
  EXPECT_EQ(Error("[1]"), "f.yaml: demo: expected a mapping");
  EXPECT_EQ(Error("{count: 10, rate: 1, scale: 0}"), "");
  // A default outside the range fails the check too (a key without a usable default is required).
  Demo d;
  d.count = 11;
  EXPECT_THROW(config_table::Validate(d, "f.yaml", "demo", DemoFields()), InputError);
}

TEST(ConfigTable, ReferenceRowsShowDefaultsAndRequirements) {
  const std::string md = config_table::Markdown(DemoFields(), Demo{});
  EXPECT_NE(md.find("| `count` | `3` | must be in [1, 10] | how many |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `mode` | `fast` | expected fast, slow or exact | speed |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `span` | `1` | must be in [1, 100] | a span |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `scale` |  | must be in [0, 2] m | a scale |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `names` | `[a]` |  | a list |"), std::string::npos) << md;
}

// table_i and world are such tables: their reference holds every key the reader accepts.
TEST(ConfigTable, TableIAndWorldReference) {
  const std::string md = ConfigKeysMarkdown();
  EXPECT_NE(md.find("| `R_goal` | `0.2` | must be in [0.01, 10] | goal radius [m] |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `dynamics` | `holonomic` | expected holonomic or ackermann |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `v_min` | `-1.5` | must be in [-100, v_max) |"), std::string::npos) << md;
}

}  // namespace
}  // namespace swarmnav
