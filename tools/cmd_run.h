// `dsloc run`: run closed-loop scenarios (the paper suite by default), print the marking
// timeline, metrics and PASS/FAIL per expectation. Source: dsloc CLI (README.md).
#pragma once

#include <CLI/CLI.hpp>

namespace dsloc::cli {

void AddRunCommand(CLI::App& app, int& exit_code);

}  // namespace dsloc::cli
