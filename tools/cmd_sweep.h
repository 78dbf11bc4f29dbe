// `dsloc sweep plan|run|merge|report|rows`: parameter sweeps over seeded scenario runs into a
// SQLite results store. Source: dsloc sweep schema (scenarios/sweeps/README.md), README.md.
#pragma once

#include <CLI/CLI.hpp>

namespace dsloc::cli {

void AddSweepCommand(CLI::App& app, int& exit_code);

}  // namespace dsloc::cli
