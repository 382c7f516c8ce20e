#include "core/input_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/config.h"

namespace swarmnav {

namespace fs = std::filesystem;

void CheckInputFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  if (path.empty()) throw InputError(what + ": an empty path");
  for (const auto& part : fs::path(path))
    if (part.string().size() > 255) throw InputError(path + ": a path component longer than 255 bytes");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec && ec.value() == ELOOP) throw InputError(path + ": a loop of symbolic links");
  if (!fs::exists(st)) throw InputError(path + ": " + what + " not found");
  if (fs::is_directory(st)) throw InputError(path + ": is a directory (a " + what + " is expected)");
  if (!fs::is_regular_file(st))
    throw InputError(path + ": not a regular file (a device, FIFO or socket cannot be the " + what + ")");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot read the " + what + " (" + ec.message() + ")");
  if (size > max_bytes)
    throw InputError(path + ": larger than " + std::to_string(max_bytes >> 20) + " MiB (too large for a " + what + ")");
}

std::string ReadInputFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  CheckInputFile(path, what, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the " + what);
  std::string bytes;
  bytes.resize(static_cast<std::size_t>(fs::file_size(path)));
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError(path + ": cannot read the " + what);
  return bytes;
}

}  // namespace swarmnav
