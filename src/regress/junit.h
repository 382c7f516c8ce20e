// JUnit XML for CI servers (GitLab, Jenkins, GitHub): one <testcase> per scene × seed, a <failure> for
// each run that did not hold, in the common testsuites/testsuite/testcase/failure shape.
#pragma once

#include <string>
#include <vector>

#include "regress/compare.h"

namespace swarmnav::regress {

struct CaseResult {
  std::string scene;
  uint64_t seed = 0;
  double wall_s = 0.0;
  std::vector<Finding> findings;  // empty: the run holds
};

std::string JunitXml(const std::string& suite, const std::vector<CaseResult>& cases);

// &, <, >, " and ' as XML entities; other control characters than tab/newline dropped.
std::string XmlEscape(const std::string& text);

}  // namespace swarmnav::regress
