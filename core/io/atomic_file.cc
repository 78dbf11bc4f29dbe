// Files written through a temporary beside the target and a rename into place.
// Source: POSIX rename(2) atomicity within one file system.
#include "core/io/atomic_file.h"

#include <unistd.h>

#include <fstream>

#include "core/io/input_error.h"

namespace dsloc {

std::filesystem::path TempPathBeside(const std::filesystem::path& target) {
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp-dsloc-";
  name += std::to_string(::getpid());
  return target.parent_path() / name;
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::filesystem::path target(path);
  const std::filesystem::path tmp = TempPathBeside(target);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write (folder missing or not writable)");
    out << text;
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp);
      throw InputError(path + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw InputError(path + ": cannot replace file: " + ec.message());
  }
}

}  // namespace dsloc
