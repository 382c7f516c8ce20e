// Where the project's data files (configs, scenes, checkpoints, the paper's tables) are found at run
// time, so that build/bin/swarmnav, the tests and libswarmnav_mujoco.so work from any directory.
#pragma once

#include <string>

namespace swarmnav {

// `path` as given when it is empty, absolute or exists (relative to the working directory); else the
// first existing of $SWARMNAV_ROOT/path, <prefix>/share/swarmnav/path of an installed tree (found from
// the running executable, then from the library holding this code: <prefix>/bin/swarmnav,
// <prefix>/lib/libswarmnav_mujoco.so) and <source tree this library was built from>/path; else `path`
// unchanged (the caller's loader then reports it missing, naming it).
std::string ResolveDataPath(const std::string& path);

}  // namespace swarmnav
