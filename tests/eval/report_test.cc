#include "eval/report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace swarmnav {
namespace {

TEST(PaperTable2, ReadsTheTwelveRows) {
  const PaperTable2 t = LoadPaperTable2(SWARMNAV_SOURCE_DIR "/media/paper/table2.csv");
  ASSERT_EQ(t.rows.size(), 12u);
  const TableRowKey k{10.0, 10, 5};
  EXPECT_EQ(t.rows[4], k);
  EXPECT_DOUBLE_EQ(*t.values.at(k).at("success_rate").at("SwarmNav"), 0.96);
  EXPECT_DOUBLE_EQ(*t.values.at(k).at("avg_compute_ms").at("ORCA"), 0.51);
  EXPECT_FALSE(t.values.at(TableRowKey{5.0, 5, 0}).at("avg_speed").at("ORCA").has_value());  // "-"
}

TEST(PaperTable2, MarkdownPutsOursBesideThePaper) {
  const PaperTable2 t = LoadPaperTable2(SWARMNAV_SOURCE_DIR "/media/paper/table2.csv");
  EvalResult r;
  r.success_rate = 0.5;
  r.avg_speed = 1.234;
  r.avg_distance = 10.0;
  r.avg_compute_ms = 0.01;
  std::map<TableRowKey, std::map<std::string, EvalResult>> res;
  res[{10.0, 10, 5}]["orca"] = r;
  const std::string md = Table2Markdown(t, res, {"orca"});
  EXPECT_NE(md.find("| 10 × 10 | 10 / 5 | 0.50 (0.71) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 10 × 10 | 10 / 5 | 1.23 (0.85) |"), std::string::npos) << md;
}

TEST(PaperTable2, MalformedFileNamesTheLine) {
  const auto p = std::filesystem::temp_directory_path() / "sn_bad_table2.csv";
  std::ofstream(p) << "# map_m,robots,obstacles,metric,ORCA\n10,x,5,success_rate,0.5\n";
  try {
    LoadPaperTable2(p.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

TEST(WriteFileAtomic, WritesAndLeavesNoTemp) {
  const auto dir = std::filesystem::temp_directory_path() / "sn_atomic";
  std::filesystem::remove_all(dir);
  WriteFileAtomic((dir / "a.txt").string(), "hello");
  std::ifstream in(dir / "a.txt");
  std::string s;
  in >> s;
  EXPECT_EQ(s, "hello");
  EXPECT_FALSE(std::filesystem::exists(dir / "a.txt.tmp"));
}

std::string ReadAll(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(WriteFilesAtomic, WritesEveryFileAndLeavesNoJournal) {
  const auto dir = std::filesystem::temp_directory_path() / ("sn_files_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  WriteFilesAtomic({{(dir / "t.md").string(), "md"}, {(dir / "t.csv").string(), "csv"}});
  EXPECT_EQ(ReadAll(dir / "t.md"), "md");
  EXPECT_EQ(ReadAll(dir / "t.csv"), "csv");
  EXPECT_FALSE(std::filesystem::exists(dir / ".swarmnav-commit-t.md"));
  EXPECT_FALSE(std::filesystem::exists(dir / "t.md.tmp"));
  std::filesystem::remove_all(dir);
}

// A kill after the journal and the first rename, before the second: the next start completes the set.
TEST(WriteFilesAtomic, RecoverCommitCompletesAnInterruptedSet) {
  const auto dir = std::filesystem::temp_directory_path() / ("sn_recover_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "t.md") << "new md";       // already renamed
  std::ofstream(dir / "t.csv") << "old csv";     // still the old run's
  std::ofstream(dir / "t.csv.tmp") << "new csv";  // the new one, complete
  std::ofstream(dir / ".swarmnav-commit-t.md") << (dir / "t.md").string() << "\n" << (dir / "t.csv").string() << "\n";
  RecoverCommit((dir / "t.md").string());
  EXPECT_EQ(ReadAll(dir / "t.md"), "new md");
  EXPECT_EQ(ReadAll(dir / "t.csv"), "new csv");
  EXPECT_FALSE(std::filesystem::exists(dir / ".swarmnav-commit-t.md"));
  EXPECT_FALSE(std::filesystem::exists(dir / "t.csv.tmp"));
  RecoverCommit((dir / "t.md").string());  // nothing to do
  EXPECT_EQ(ReadAll(dir / "t.csv"), "new csv");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace swarmnav
