// How every output file is written, decided in one place: where its bytes go, whether it may be
// replaced, and how a set of files that belong together is committed.
//
// - A symlink is followed: the file it points to is replaced, the link stays a link.
// - A device or FIFO (/dev/null, /dev/stdout, a pipe) is written in place, never replaced; a write it
//   refuses (/dev/full) is an error.
// - A directory, a socket or a path that cannot name a file is refused, naming the option.
// - An output that is one of the command's inputs is refused (RefuseInputAsOutput).
// - Regular files are written to "<target>.tmp" and renamed over the target.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace swarmnav {

struct OutputPath {
  std::string given;   // as the user wrote it (messages)
  std::string target;  // where the bytes go: `given` with every symlink followed
  bool direct = false; // a device or FIFO: written in place
};

// Resolves `path` given for `option` ("--json", "-o"; may be empty). Throws InputError
// "<option>: <path>: <why>" for a directory, a socket, a symlink loop, an over-long or empty name, or a
// parent that is not a directory. Creates nothing.
OutputPath ResolveOutput(const std::string& path, const std::string& option = "");

// Throws InputError naming both options when `output` is the same file as one of `inputs`
// ({option, path}; paths that do not exist are skipped): writing it would destroy the input.
void RefuseInputAsOutput(const std::string& output, const std::string& output_option,
                         const std::vector<std::pair<std::string, std::string>>& inputs);

// "<target>.tmp-<pid>": the temporary a write of `out` goes through (unique per process, so two writers
// of one path never share one).
std::string TemporaryFor(const OutputPath& out);

// An advisory lock on an output (a --out directory or one output file) held for a command's run, so
// that two commands never write one output set at once: the second is refused with InputError
// "<option>: <path> is being written by another swarmnav (pid N) ...". The lock is the file
// "<parent>/.<name>.swarmnav-lock" holding the owner's pid; it is removed on release.
class OutputLock {
 public:
  OutputLock(const std::string& path, const std::string& option);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  void Take(const std::string& path, const std::string& option);
  int fd_ = -1;
  std::string lock_path_;
  std::vector<std::string> made_dirs_;  // directories made for the lock, removed at release if still empty
};

// `dir` and those of its ancestors that do not exist yet, outermost first: what create_directories(dir)
// will make, so that a writer that fails can remove exactly those again.
std::vector<std::string> MissingDirectories(const std::string& dir);

// Writes `content` to a resolved output: in place for a device or FIFO, else through "<target>.tmp"
// and a rename (the parent directories are created first). Throws InputError naming `given`.
void WriteOutput(const OutputPath& out, const std::string& content);

}  // namespace swarmnav
