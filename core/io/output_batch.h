// Several output files of one command written all or none: each to a temporary beside its
// target, renamed into place only once every one is written. Source: POSIX rename(2).
#pragma once

#include <string>
#include <vector>

#include "core/io/atomic_file.h"

namespace dsloc {

class OutputBatch {
 public:
  OutputBatch() = default;
  ~OutputBatch();  // removes the temporaries of an uncommitted batch
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;

  // Resolves `path` (ResolveOutput) and writes `bytes` to its temporary now; a character device
  // or FIFO is kept in memory and written at Commit. Throws InputError (the batch stays
  // uncommitted, so earlier temporaries go with it).
  void Add(const std::string& path, const std::string& bytes);
  // Renames every temporary into place (then writes the direct targets). Throws InputError.
  void Commit();

 private:
  struct Entry {
    OutputTarget target;
    std::filesystem::path tmp;  // empty for direct targets
    std::string bytes;          // direct targets only
  };
  std::vector<Entry> entries_;
  bool committed_ = false;
};

}  // namespace dsloc
