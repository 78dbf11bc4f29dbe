// `dsloc sim`: run a scenario's simulation headless, write a trace, print summary and hash.
// Source: dsloc CLI (README.md).
#pragma once

#include <CLI/CLI.hpp>

namespace dsloc::cli {

// Registers the subcommand; `exit_code` receives the command's result when it runs.
void AddSimCommand(CLI::App& app, int& exit_code);

}  // namespace dsloc::cli
