// Several output files of one command written all or none: each to a temporary beside its
// target, renamed into place only once every one is written. Source: POSIX rename(2).
#include "core/io/output_batch.h"

#include "core/io/input_error.h"

namespace dsloc {

OutputBatch::~OutputBatch() {
  if (committed_) return;
  for (const Entry& e : entries_) {
    std::error_code ec;
    if (!e.tmp.empty()) std::filesystem::remove(e.tmp, ec);
  }
}

void OutputBatch::Add(const std::string& path, const std::string& bytes) {
  Entry e;
  e.target = ResolveOutput(path);
  for (const Entry& other : entries_) {
    if (!e.target.direct && other.target.path == e.target.path) {
      throw InputError("cannot write " + path + ": also written as " + other.target.given +
                       " by this command");
    }
  }
  if (e.target.direct) {
    e.bytes = bytes;
  } else {
    e.tmp = TempPathBeside(e.target.path);
    entries_.push_back(e);  // registered first: removed by the destructor whatever happens
    WriteTemporary(e.tmp, bytes, path);
    return;
  }
  entries_.push_back(std::move(e));
}

void OutputBatch::Commit() {
  for (Entry& e : entries_) {
    if (e.target.direct) continue;
    std::error_code ec;
    std::filesystem::rename(e.tmp, e.target.path, ec);
    if (ec) {
      throw InputError("cannot write " + e.target.given + ": cannot replace file: " + ec.message());
    }
    e.tmp.clear();
  }
  committed_ = true;
  for (const Entry& e : entries_) {
    if (e.target.direct) WriteDirect(e.target, e.bytes);
  }
}

}  // namespace dsloc
