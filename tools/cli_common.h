// Shared pieces of the dsloc command-line program: exit codes, atomic files (core/io), numbers.
// Source: dsloc CLI conventions (exit 0 ok, 1 expectation failed, 2 bad input).
#pragma once

#include <optional>
#include <string>

#include "core/io/atomic_file.h"
#include "sim/trace_format.h"

namespace dsloc::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;

// `v` with `digits` decimals ("%.*f") for human output; JSON numbers go through JsonFixed.
inline std::string Fixed(double v, int digits = 2) { return FormatFixed(v, digits); }

// JsonFixed of the value, or null when there is none.
inline Json OptionalFixed(const std::optional<double>& v, int digits) {
  return v ? JsonFixed(*v, digits) : Json(nullptr);
}

}  // namespace dsloc::cli
