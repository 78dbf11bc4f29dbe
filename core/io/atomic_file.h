// Files written through a temporary beside the target and a rename into place.
// Source: POSIX rename(2) atomicity within one file system.
#pragma once

#include <filesystem>
#include <string>

namespace dsloc {

// A hidden name beside `target`, unique per process, for writes that rename into place (two
// processes writing the same target never share it).
std::filesystem::path TempPathBeside(const std::filesystem::path& target);

// Writes `text` to `path` through a temporary file and a rename, so a failure never leaves a
// half-written file in place of a good one. Throws InputError when the folder is not writable.
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace dsloc
