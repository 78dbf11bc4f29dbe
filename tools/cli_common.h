// Shared pieces of the dsloc command-line program: exit codes, atomic files (core/io), numbers.
// Source: dsloc CLI conventions (exit 0 ok, 1 expectation failed, 2 bad input).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/output_guard.h"
#include "core/io/yaml_map.h"
#include "sim/trace_format.h"

namespace dsloc::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;

// A short decimal for messages ("0.01", "1", "3600").
inline std::string FormatShort(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// Before any long work: every given output (empty ones are skipped) must be writable
// (ResolveOutput) and must not be one of `inputs` or another output. Throws InputError.
inline void PrepareOutputs(const std::vector<std::string>& outputs,
                           const std::vector<std::string>& inputs) {
  std::vector<std::string> given;
  for (const std::string& o : outputs) {
    if (o.empty()) continue;
    ResolveOutput(o);
    given.push_back(o);
  }
  RefuseOutputsOverInputs(given, inputs);
}

// `--seed N`: decimal digits only, 0 .. 2^64-1, parsed like the YAML key (ParseSeed); anything
// else ("-1", 2^64) is a usage error (exit 2).
inline CLI::Option* AddSeedOption(CLI::App* app, std::optional<std::uint64_t>& seed,
                                  const std::string& help) {
  return app->add_option_function<std::string>(
      "--seed",
      [&seed](const std::string& text) {
        seed = ParseSeed(text);
        if (!seed) {
          throw CLI::ValidationError("--seed", "expected an unsigned 64-bit integer (0 .. " +
                                                   std::to_string(UINT64_MAX) + "), got '" + text +
                                                   "'");
        }
      },
      help);
}

// A flag's value must be a number in [lo, hi] (a stated cap), e.g. "expected a number in
// [0.01, 1] m per cell, got '0'".
inline CLI::Validator NumberIn(double lo, double hi, const std::string& unit) {
  return CLI::Validator(
      [lo, hi, unit](std::string& text) -> std::string {
        double v = 0.0;
        std::size_t used = 0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size() || !(v >= lo && v <= hi)) {
          return "expected a number in [" + FormatShort(lo) + ", " + FormatShort(hi) + "] " + unit +
                 ", got '" + text + "'";
        }
        return "";
      },
      "in [" + FormatShort(lo) + ", " + FormatShort(hi) + "]");
}

// `v` with `digits` decimals ("%.*f") for human output; JSON numbers go through JsonFixed.
inline std::string Fixed(double v, int digits = 2) { return FormatFixed(v, digits); }

// JsonFixed of the value, or null when there is none.
inline Json OptionalFixed(const std::optional<double>& v, int digits) {
  return v ? JsonFixed(*v, digits) : Json(nullptr);
}

}  // namespace dsloc::cli
