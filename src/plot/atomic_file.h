// Output files are written under a temporary name next to the target and renamed on success, so a
// failed or interrupted run never leaves a partial file at the target path.
#pragma once

#include <string>

namespace swarmnav::plot {

// "<path>.partial-<pid>": same directory, so the final rename is atomic. Partial files of `path` left
// by a killed run (their pid no longer runs), and their logs, are removed first, saying so on stderr.
std::string TempPathFor(const std::string& path);

// Renames `tmp` to `path`; on failure removes `tmp` and throws std::runtime_error naming `path`.
void CommitTempFile(const std::string& tmp, const std::string& path);

}  // namespace swarmnav::plot
