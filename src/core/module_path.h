// Where a run-time module of SwarmNav lies (libswarmnav_dist_mpi.so, libswarmnav_train.so): the path in
// the environment variable `env_var` when it is set, else `file` beside the binary that holds `anchor`
// (a function of the caller's), in ../lib or in ../<install libdir> (build tree: bin/ and lib/ side by
// side; an install: <prefix>/bin and <prefix>/lib).
#pragma once

#include <string>

namespace swarmnav {

// The first candidate that exists, or "" with `tried` listing the candidates (", "-separated).
std::string FindModule(const char* file, const char* env_var, const void* anchor, std::string& tried);

}  // namespace swarmnav
