// Reading user files strictly and boundedly (core/input_file.h, core/strict_json.h).
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include "core/config.h"
#include "core/input_file.h"
#include "core/strict_json.h"

namespace swarmnav {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StrictJson, RefusesADuplicateKeyAndTrailingDataAndKeepsEverythingElse) {
  EXPECT_EQ(ParseStrictJson(R"({"a": 1, "b": {"a": 2}, "c": [{"a": 3}, {"a": 4}]})", "f.json")["c"][1]["a"], 4);
  EXPECT_NE(ErrorOf([] { ParseStrictJson(R"({"a": 1, "a": 2})", "f.json"); }).find("f.json: key 'a' appears twice"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseStrictJson(R"({"x": {"b": 1, "b": 1}})", "g.json"); }).find("key 'b' appears twice"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseStrictJson("{} {}", "t.json"); }).find("t.json: not valid JSON"), std::string::npos);
  EXPECT_NE(ErrorOf([] { ParseStrictJson("", "e.json"); }).find("e.json: not valid JSON"), std::string::npos);
}

TEST(InputFile, ReadsRegularFilesOnlyAndBoundsTheirSize) {
  const std::string dir = ::testing::TempDir() + "/sn_input_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string f = dir + "/a.txt";
  std::ofstream(f) << "hello";
  EXPECT_EQ(ReadInputFile(f, "test file"), "hello");
  EXPECT_NE(ErrorOf([&] { ReadInputFile(f, "test file", 4); }).find("larger than"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { ReadInputFile(dir + "/none", "test file"); }).find("none: test file not found"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { ReadInputFile(dir, "test file"); }).find("is a directory (a test file is expected)"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ReadInputFile("/dev/zero", "test file"); }).find("/dev/zero: not a regular file"),
            std::string::npos);
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(ErrorOf([&] { ReadInputFile(fifo, "test file"); }).find("not a regular file"), std::string::npos);
  std::filesystem::create_symlink("loop_b", dir + "/loop_a");
  std::filesystem::create_symlink("loop_a", dir + "/loop_b");
  EXPECT_NE(ErrorOf([&] { ReadInputFile(dir + "/loop_a", "test file"); }).find("a loop of symbolic links"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarmnav
