// `dsloc render`: a scenario's run rendered off-screen (OSMesa) to MP4, PNG frames or one PNG
// snapshot. Source: sim/render/README.md (headless rendering and video).
#pragma once

#include <CLI/CLI.hpp>

namespace dsloc::cli {

// Registers the subcommand; `exit_code` receives the command's result when it runs.
void AddRenderCommand(CLI::App& app, int& exit_code);

}  // namespace dsloc::cli
