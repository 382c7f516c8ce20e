// Reading a whole input file, bounded: the one way a file the user names is read into memory.
#pragma once

#include <cstddef>
#include <string>

namespace swarmnav {

inline constexpr std::size_t kMaxInputBytes = std::size_t{64} << 20;  // 64 MiB: text inputs (YAML, JSON, CSV, MJCF)

// The bytes of `path`. Throws InputError "<path>: <why>" (`what` names the file's role without an article, e.g. "
// golden file") when it is missing, a directory, not a regular file (a device, a FIFO or a socket,
// which could block or never end), larger than `max_bytes`, or unreadable; a symlink loop or an
// over-long name is reported the same way.
std::string ReadInputFile(const std::string& path, const std::string& what, std::size_t max_bytes = kMaxInputBytes);

// Throws the same InputError as ReadInputFile when `path` is not a regular file of at most `max_bytes`,
// for readers that open the file themselves (MuJoCo's compiler, torch archives).
void CheckInputFile(const std::string& path, const std::string& what, std::size_t max_bytes = kMaxInputBytes);

}  // namespace swarmnav
