// `dsloc replay <log> --map map.yaml`: the discrete-status localizer on a recorded log from an
// unknown start; marking timeline and pose error against the log's reference poses.
// Source: core/MAPPING.md (replay); Lee & Chung (2006) Sec. III-IV.
#pragma once

#include <CLI/CLI.hpp>

namespace dsloc::cli {

void AddReplayCommand(CLI::App& app, int& exit_code);

}  // namespace dsloc::cli
