#include "core/output_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/config.h"

namespace swarmnav {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void Refuse(const std::string& option, const std::string& path, const std::string& why) {
  throw InputError((option.empty() ? "" : option + ": ") + path + ": " + why);
}

}  // namespace

OutputPath ResolveOutput(const std::string& path, const std::string& option) {
  OutputPath out;
  out.given = path;
  if (path.empty()) Refuse(option, "''", "an empty output path");
  for (const auto& part : fs::path(path))
    if (part.string().size() > 255) Refuse(option, path, "a path component longer than 255 bytes");
  std::error_code ec;
  // What the kernel finds there, every link followed (also /proc's, e.g. /dev/stdout on a pipe).
  const fs::file_status st = fs::status(path, ec);
  if (ec && ec.value() == ELOOP) Refuse(option, path, "a loop of symbolic links");
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    Refuse(option, path, ec.message());  // ENOTDIR: the ancestor check below names the file in the way
  if (fs::is_directory(st)) Refuse(option, path, "is a directory (an output file is expected)");
  if (fs::is_character_file(st) || fs::is_block_file(st) || fs::is_fifo(st)) {
    out.target = path;  // open(2) reaches it through any link; it is never renamed over
    out.direct = true;
    return out;
  }
  if (fs::exists(st) && !fs::is_regular_file(st)) Refuse(option, path, "is not a regular file, a device or a FIFO");
  fs::path p(path);
  if (fs::exists(st)) {
    p = fs::canonical(path, ec);  // an existing file: the link chain's end
    if (ec) Refuse(option, path, ec.message());
  } else {
    // A new file, or a dangling link: follow the links by hand to where the file will be created.
    for (int hops = 0; fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
      if (hops > 40) Refuse(option, path, "a loop of symbolic links");
      const fs::path link = fs::read_symlink(p, ec);
      if (ec) Refuse(option, path, ec.message());
      p = link.is_absolute() ? link : p.parent_path() / link;
    }
  }
  out.target = p.string();
  // The nearest existing ancestor must be a directory (a file there would make create_directories fail).
  for (fs::path parent = p.parent_path(); !parent.empty(); parent = parent.parent_path()) {
    const fs::file_status ps = fs::status(parent, ec);
    if (fs::exists(ps)) {
      if (!fs::is_directory(ps)) Refuse(option, path, parent.string() + " is not a directory");
      break;
    }
    if (parent == parent.parent_path()) break;
  }
  return out;
}

void RefuseInputAsOutput(const std::string& output, const std::string& output_option,
                         const std::vector<std::pair<std::string, std::string>>& inputs) {
  std::error_code ec;
  if (!fs::exists(output, ec)) return;
  for (const auto& [option, input] : inputs) {
    if (input.empty() || !fs::exists(input, ec)) continue;
    if (fs::equivalent(output, input, ec) && !ec)
      throw InputError(output_option + ": " + output + " is the input given by " + option +
                       " (writing it would destroy the input; choose another output)");
  }
}

std::vector<std::string> MissingDirectories(const std::string& dir) {
  std::vector<std::string> missing;
  std::error_code ec;
  for (fs::path d = dir; !d.empty() && !fs::exists(d, ec); d = d.parent_path()) {
    missing.insert(missing.begin(), d.string());
    if (d == d.parent_path()) break;
  }
  return missing;
}

std::string TemporaryFor(const OutputPath& out) {
  return out.target + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
}

OutputLock::OutputLock(const std::string& path, const std::string& option) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);  // one lock whatever the spelling
  if (ec || p.filename().empty()) Refuse(option, path, "cannot name a lock for this output");
  const fs::path parent = p.parent_path();
  if (!fs::is_directory(parent, ec)) {
    made_dirs_ = MissingDirectories(parent.string());
    std::reverse(made_dirs_.begin(), made_dirs_.end());  // removed innermost first
    fs::create_directories(parent, ec);
    if (ec) Refuse(option, path, "cannot create " + parent.string() + " (" + ec.message() + ")");
  }
  lock_path_ = (parent / ("." + p.filename().string() + ".swarmnav-lock")).string();
  try {
    Take(path, option);
  } catch (...) {
    for (const std::string& d : made_dirs_) fs::remove(d, ec);
    throw;
  }
}

void OutputLock::Take(const std::string& path, const std::string& option) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) Refuse(option, path, "cannot create its lock " + lock_path_ + " (" + std::strerror(errno) + ")");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      char buf[32] = {};
      const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
      ::close(fd);
      const std::string pid = n > 0 ? std::string(buf, static_cast<size_t>(n)) : "?";
      Refuse(option, path, "is being written by another swarmnav (pid " + pid.substr(0, pid.find('\n')) +
                               "); wait for it to finish or choose another output");
    }
    // The holder before us may have removed the file between our open and our lock: then try again.
    struct stat a {}, b {};
    if (::fstat(fd, &a) == 0 && ::stat(lock_path_.c_str(), &b) == 0 && a.st_ino == b.st_ino && a.st_dev == b.st_dev) {
      const std::string pid = std::to_string(static_cast<long>(::getpid())) + "\n";
      if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
        ::close(fd);
        Refuse(option, path, "cannot write its lock " + lock_path_);
      }
      fd_ = fd;
      return;
    }
    ::close(fd);
  }
  Refuse(option, path, "cannot take its lock " + lock_path_);
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) {
    ::unlink(lock_path_.c_str());  // while still holding it: a waiter that opened it retries (see above)
    ::close(fd_);
  }
  std::error_code ec;
  for (const std::string& d : made_dirs_) fs::remove(d, ec);  // innermost first; only if empty
}

void WriteOutput(const OutputPath& out, const std::string& content) {
  if (out.direct) {
    // open(2) without O_CREAT/O_TRUNC: the device or FIFO stays what it is.
    const int fd = ::open(out.target.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(out.given + ": cannot open for writing (" + std::strerror(errno) + ")");
    size_t done = 0;
    while (done < content.size()) {
      const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const std::string why = n < 0 ? std::strerror(errno) : "no progress";
        ::close(fd);
        throw InputError(out.given + ": write failed (" + why + ")");
      }
      done += static_cast<size_t>(n);
    }
    if (::close(fd) != 0) throw InputError(out.given + ": write failed (" + std::strerror(errno) + ")");
    return;
  }
  const fs::path target(out.target);
  std::error_code ec;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw InputError(out.given + ": cannot create its directory (" + ec.message() + ")");
  }
  const std::string tmp = TemporaryFor(out);
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw InputError(out.given + ": cannot write the output file (" + std::strerror(errno) + ")");
    f << content;
    f.close();
    if (!f) {
      fs::remove(tmp, ec);
      throw InputError(out.given + ": write failed");
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError(out.given + ": cannot rename the temporary file into place (" + ec.message() + ")");
  }
}

}  // namespace swarmnav
