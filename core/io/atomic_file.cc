// Output files: a target resolved for safe writing, and whole-file writes through a temporary
// beside the target renamed into place. Source: POSIX rename(2), open(2), stat(2).
#include "core/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/io/input_error.h"

namespace dsloc {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Refuse(const std::string& given, const std::string& why) {
  throw InputError("cannot write " + given + ": " + why);
}

std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "it is a folder";
  if (S_ISBLK(mode))
    return "it is a block device (only regular files, character devices and FIFOs)";
  if (S_ISSOCK(mode)) return "it is a socket (only regular files, character devices and FIFOs)";
  return "it is not a regular file, character device or FIFO";
}

}  // namespace

OutputTarget ResolveOutput(const std::string& given) {
  OutputTarget t;
  t.given = given;
  if (given.empty()) Refuse("''", "empty file name");
  struct stat ls {};
  if (::lstat(given.c_str(), &ls) != 0) {
    if (errno != ENOENT) Refuse(given, std::strerror(errno));
    const fs::path p(given);
    fs::path dir = p.parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) Refuse(given, "folder " + dir.string() + " does not exist");
    if (p.filename().empty()) Refuse(given, "no file name");
    t.path = p;
    return t;
  }
  struct stat s = ls;
  if (S_ISLNK(ls.st_mode)) {
    if (::stat(given.c_str(), &s) != 0) {
      Refuse(given, "it is a symlink to a missing file (symlinks are followed, not replaced)");
    }
  }
  if (S_ISCHR(s.st_mode) || S_ISFIFO(s.st_mode)) {
    t.path = given;
    t.direct = true;
    return t;
  }
  if (!S_ISREG(s.st_mode)) Refuse(given, KindOf(s.st_mode));
  std::error_code ec;
  t.path = S_ISLNK(ls.st_mode) ? fs::canonical(given, ec) : fs::path(given);
  if (ec) Refuse(given, "cannot resolve the symlink: " + ec.message());
  return t;
}

std::filesystem::path TempPathBeside(const std::filesystem::path& target) {
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp-dsloc-";
  name += std::to_string(::getpid());
  return target.parent_path() / name;
}

void WriteTemporary(const fs::path& tmp, const std::string& bytes, const std::string& given) {
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) Refuse(given, "folder not writable");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  out.close();
  if (!out) {
    std::error_code ec;
    fs::remove(tmp, ec);
    Refuse(given, "write failed (disk full?)");
  }
}

void WriteDirect(const OutputTarget& target, const std::string& bytes) {
  // O_NONBLOCK: a FIFO nobody reads fails with ENXIO instead of blocking forever.
  const int fd = ::open(target.path.c_str(), O_WRONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENXIO) Refuse(target.given, "a FIFO without a reader");
    Refuse(target.given, std::strerror(errno));
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(n < 0 ? errno : EIO);
      ::close(fd);
      Refuse(target.given, "write failed: " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) Refuse(target.given, std::string("write failed: ") + std::strerror(errno));
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const OutputTarget target = ResolveOutput(path);
  if (target.direct) {
    WriteDirect(target, text);
    return;
  }
  const fs::path tmp = TempPathBeside(target.path);
  WriteTemporary(tmp, text, path);
  std::error_code ec;
  fs::rename(tmp, target.path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    Refuse(path, "cannot replace file: " + ec.message());
  }
}

}  // namespace dsloc
