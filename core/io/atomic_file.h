// Output files: a target resolved for safe writing, and whole-file writes through a temporary
// beside the target renamed into place. Source: POSIX rename(2), open(2), stat(2).
#pragma once

#include <filesystem>
#include <string>

namespace dsloc {

// Where an output goes. A new or regular file (also one reached through symlinks, which are
// followed: `path` is then the resolved target) is replaced atomically. A character device or a
// FIFO is written through directly (`direct`), never replaced. Anything else (a folder, a
// socket, a block device, a symlink to nothing, a missing folder) is refused.
struct OutputTarget {
  std::string given;           // as the user wrote it, for messages
  std::filesystem::path path;  // the file written or renamed onto
  bool direct = false;         // a character device or FIFO: opened and written in place
};

// Throws InputError naming `given` and why it cannot be written.
OutputTarget ResolveOutput(const std::string& given);

// A hidden name beside `target`, unique per process, for writes that rename into place (two
// processes writing the same target never share it).
std::filesystem::path TempPathBeside(const std::filesystem::path& target);

// Writes `bytes` to a new temporary file `tmp`; on failure removes it and throws InputError
// naming `given`.
void WriteTemporary(const std::filesystem::path& tmp, const std::string& bytes,
                    const std::string& given);

// Writes `bytes` through an opened character device or FIFO (a FIFO without a reader is an
// error, not a wait). Throws InputError naming `given`, e.g. on ENOSPC from /dev/full.
void WriteDirect(const OutputTarget& target, const std::string& bytes);

// Writes `text` to `path` (ResolveOutput) through a temporary file and a rename, so a failure
// never leaves a half-written file in place of a good one. Throws InputError.
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace dsloc
