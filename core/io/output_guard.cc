// The rule that no output of a command is one of its inputs: compared by device and inode, so
// another name, a symlink or a hard link of an input is caught too. Source: POSIX stat(2).
#include "core/io/output_guard.h"

#include <sys/stat.h>

#include <filesystem>
#include <optional>
#include <utility>

#include "core/io/input_error.h"

namespace dsloc {
namespace {

using FileId = std::pair<dev_t, ino_t>;

std::optional<FileId> IdOf(const std::string& path) {
  struct stat s {};
  if (path.empty() || ::stat(path.c_str(), &s) != 0 || !S_ISREG(s.st_mode)) return std::nullopt;
  return FileId{s.st_dev, s.st_ino};
}

// The file a new output would be created as: when the name does not exist yet it cannot be an
// input, but two outputs with the same (normalised) name still clash.
std::string NormalName(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

}  // namespace

void RefuseOutputsOverInputs(const std::vector<std::string>& outputs,
                             const std::vector<std::string>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const std::optional<FileId> out = IdOf(outputs[i]);
    if (out) {
      for (const std::string& in : inputs) {
        if (IdOf(in) == out) {
          throw InputError("cannot write " + outputs[i] + ": it is the input file " + in +
                           " (an output never replaces an input)");
        }
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      const bool same_file = out && IdOf(outputs[j]) == out;
      if (same_file || (!outputs[i].empty() && NormalName(outputs[i]) == NormalName(outputs[j]))) {
        struct stat s {};
        const bool device = ::stat(outputs[i].c_str(), &s) == 0 && !S_ISREG(s.st_mode);
        if (!device) {
          throw InputError("cannot write " + outputs[i] + ": it is also the output " + outputs[j]);
        }
      }
    }
  }
}

}  // namespace dsloc
