// `dsloc run --artifacts DIR`: the folder of each failing run (scenarios/artifacts), and the
// command that reproduces a run, shared by single and --seeds runs.
// Source: README.md (`dsloc run --artifacts`); scenarios/artifacts/failure_artifacts.h.
#pragma once

#include <cstdint>
#include <string>

#include "scenarios/artifacts/failure_artifacts.h"

namespace dsloc::cli {

// "dsloc run FILE --seed N [--no-status-switching]".
std::string ReproduceCommand(const std::string& file, std::uint64_t seed, bool no_status_switching);

// Fails early (InputError) when DIR cannot be created or written.
void PrepareArtifactsFolder(const std::string& dir);

// Writes DIR/<stem>_seed<N>/ for a failed run (progress on stderr) and returns what was written.
FailureArtifacts KeepFailedRun(const std::string& dir, const std::string& file,
                               const RunScenario& scenario, std::uint64_t seed,
                               bool no_status_switching);

// "artifacts DIR/x_seed3: README.txt clip.mp4 (0.00 - 5.00 s) trace.jsonl".
std::string DescribeArtifacts(const FailureArtifacts& a);

}  // namespace dsloc::cli
