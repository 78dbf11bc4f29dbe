// A scenario run twice by the dsloc program in two separate processes, each writing its trace into
// a temporary folder (removed afterwards), and the two traces compared row by row.
// Source: POSIX posix_spawn/waitpid; README.md (Determinism); sim/trace_diff.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "sim/trace_diff.h"

namespace dsloc {

struct DeterminismCheckOptions {
  std::string program;                // the dsloc executable spawned for both runs
  std::optional<std::uint64_t> seed;  // passed on as --seed
  bool no_status_switching = false;   // passed on as --no-status-switching
  double timeout_seconds = 3600.0;    // per pair of runs; both are killed after it (cap)
};

struct DeterminismReport {
  std::size_t rows_first = 0, rows_second = 0;
  std::optional<TraceDifference> difference;  // none: the traces are byte-identical
};

// The command line of one run (without the --trace argument), for messages and READMEs.
std::string DeterminismRunCommand(const std::string& scenario_path,
                                  const DeterminismCheckOptions& options);

// Runs `program run SCENARIO --trace DIR/runK.jsonl [--seed N] [--no-status-switching]` twice at
// once (exit 0 or 1 both count: an expectation may fail, the trace is still written). A run that
// exits otherwise (bad input: InputError with its stderr) or times out throws.
DeterminismReport CheckDeterminism(const std::string& scenario_path,
                                   const DeterminismCheckOptions& options);

}  // namespace dsloc
