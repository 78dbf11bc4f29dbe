// `dsloc map build` (registration + HIMM from a log or a sim scenario) and `dsloc map compare`.
// Source: core/MAPPING.md; Lee & Chung (2006) Sec. II-C.
#pragma once

#include <CLI/CLI.hpp>

namespace dsloc::cli {

// Registers `map` with its subcommands; `exit_code` receives the command's result.
void AddMapCommand(CLI::App& app, int& exit_code);

}  // namespace dsloc::cli
