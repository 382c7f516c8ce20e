// swarmnav schemas [--check FILE...]: the output files' schemas (eval/output_schema.h) as Markdown — every
// file SwarmNav writes for users, each field with its unit and meaning (README.md "Output files" is this
// output; scripts/reference_docs.sh writes it). With --check, reads each FILE, finds its schema in it and
// reports fields that are missing or undeclared: exit 0 when every file agrees, 1 otherwise.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/input_file.h"
#include "cli/command.h"
#include "core/config.h"
#include "eval/output_schema.h"

namespace {

struct SchemasArgs {
  std::vector<std::string> check;
};

std::function<int()> SetupSchemas(CLI::App& sub) {
  auto a = std::make_shared<SchemasArgs>();
  sub.add_option("--check", a->check, "output files to check against their declared schema");
  return [a]() {
    if (a->check.empty()) {
      std::cout << swarmnav::OutputSchemasMarkdown();
      return 0;
    }
    // Read every file first: an unreadable one is refused before anything is reported.
    std::vector<std::string> texts;
    for (const std::string& f : a->check) {
      texts.push_back(swarmnav::ReadInputFile(f, "output file to check"));
    }
    int bad = 0;
    for (size_t i = 0; i < texts.size(); ++i) {
      const std::vector<std::string> problems = swarmnav::CheckOutputFile(texts[i], a->check[i]);
      std::cout << a->check[i] << ": " << (problems.empty() ? "ok" : "DIFFERS") << "\n";
      for (const std::string& p : problems) std::cout << "  " << p << "\n";
      bad += !problems.empty();
    }
    return bad ? 1 : 0;
  };
}

SWARMNAV_COMMAND("schemas", "Print the output files' schemas (every field, unit, meaning) or --check files against them",
                 SetupSchemas);

}  // namespace
