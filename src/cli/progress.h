// Progress on stderr: a rewritten line on a terminal, one line per 10% otherwise (logs, CI).
#pragma once

#include <unistd.h>

#include <cstdio>
#include <string>

#include "dist/job.h"

namespace swarmnav::cli {

// In an MPI job rank 0 reports its share of the round-robin schedule (the others are silent); its share
// runs in step with the whole job's.
inline void ReportProgress(const std::string& label_in, int done, int total) {
  if (!dist::IsRoot()) return;
  const std::string label =
      dist::Active() ? label_in + " (rank 0's share of " + std::to_string(dist::Size()) + " ranks)" : label_in;
  static const bool tty = isatty(2);
  if (tty) {
    std::fprintf(stderr, "\r%s %d/%d", label.c_str(), done, total);
    if (done == total) std::fprintf(stderr, "\n");
  } else if (done == total || (total >= 10 && done % (total / 10) == 0)) {
    std::fprintf(stderr, "%s %d/%d\n", label.c_str(), done, total);
  }
}

}  // namespace swarmnav::cli
