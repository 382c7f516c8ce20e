// Content hashes of files: golden files of `swarmnav regress` record them for the scene and checkpoint
// they ran, so a check can tell "scene changed since recording" from a regression.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace swarmnav {

// SHA-256 of the file's bytes as 64 lower-case hex digits (OpenSSL's EVP). Throws InputError naming the
// file when it cannot be read.
std::string Sha256File(const std::string& path);

// SHA-256 of `bytes`, as above.
std::string Sha256Hex(const std::string& bytes);

// CRC-32 of `bytes` (ISO 3309 / zip: reflected polynomial 0xEDB88320, initial and final XOR 0xFFFFFFFF),
// the check value a zip archive records for each entry. Crc32("123456789") == 0xCBF43926.
uint32_t Crc32(std::string_view bytes);

}  // namespace swarmnav
