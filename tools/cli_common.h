// Shared pieces of the dsloc command-line program: exit codes, atomic files, numbers.
// Source: dsloc CLI conventions (exit 0 ok, 1 expectation failed, 2 bad input).
#pragma once

#include <filesystem>
#include <string>

#include "sim/trace_format.h"

namespace dsloc::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;

// A hidden name beside `target`, unique per process, for writes that rename into place (two
// processes writing the same target never share it).
std::filesystem::path TempPathBeside(const std::filesystem::path& target);
// Writes `text` to `path` through a temporary file and a rename, so a failure never leaves a
// half-written file in place of a good one. Throws InputError when the folder is not writable.
void WriteFileAtomically(const std::string& path, const std::string& text);
// `v` with `digits` decimals ("%.*f") for human output; JSON numbers go through JsonFixed.
inline std::string Fixed(double v, int digits = 2) { return FormatFixed(v, digits); }

}  // namespace dsloc::cli
