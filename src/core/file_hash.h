// Content hashes of files: golden files of `swarmnav regress` record them for the scene and checkpoint
// they ran, so a check can tell "scene changed since recording" from a regression.
#pragma once

#include <string>

namespace swarmnav {

// SHA-256 of the file's bytes as 64 lower-case hex digits (OpenSSL's EVP). Throws InputError naming the
// file when it cannot be read.
std::string Sha256File(const std::string& path);

// SHA-256 of `bytes`, as above.
std::string Sha256Hex(const std::string& bytes);

}  // namespace swarmnav
