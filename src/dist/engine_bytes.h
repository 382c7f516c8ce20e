// A random engine to bytes and back (dist/bytes.h), by its standard text form: exact and portable, for
// states saved in checkpoints (World, VecEnv).
#pragma once

#include <random>
#include <sstream>
#include <stdexcept>

#include "dist/bytes.h"

namespace swarmnav::dist {

inline void PutEngine(ByteWriter& out, const std::mt19937_64& engine) {
  std::ostringstream os;
  os << engine;
  out.Put(os.str());
}

// Throws std::runtime_error when the text is not an engine state.
inline std::mt19937_64 GetEngine(ByteReader& in) {
  std::istringstream is(in.GetString());
  std::mt19937_64 engine;
  is >> engine;
  if (!is) throw std::runtime_error("unreadable RNG state");
  return engine;
}

}  // namespace swarmnav::dist
