// The folder of a failed run for CI: its trace, its MCAP recording, an H.264 clip of the window
// before the first failed check and a README.txt with the reproducing command and failed checks.
// Source: scenarios/README.md (`dsloc run --artifacts`); sim/render/README.md (the video).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/expectations.h"
#include "scenarios/run_scenario.h"

namespace dsloc {

// One run to keep: the scenario as loaded, its seed and how it was run.
struct ArtifactRun {
  std::string scenario_path;  // as given on the command line
  RunScenario scenario;       // LoadRunScenario(scenario_path)
  std::uint64_t seed = 0;
  std::optional<bool> status_switching;  // the run's override (--no-status-switching)
  std::string command;                   // the exact command that reproduces the run
};

struct ArtifactOptions {
  double clip_seconds = 10.0;  // the window before the first failed check; (0, 120]
  double fps = 30.0;
  int width = 1280, height = 720;
  // Called last, with the folder being filled (not yet in place) and the run: more files of the
  // run go here. Files it writes are listed in README.txt.
  std::function<void(const std::filesystem::path& folder, const ArtifactRun& run)> add_files;
};

struct FailureArtifacts {
  bool written = false;      // false: the run passed when run again (nothing written)
  std::string folder;        // DIR/<scenario file stem>_seed<N>
  std::string first_failed;  // the check whose failure the clip ends at
  double clip_from_s = 0.0, clip_to_s = 0.0;  // simulated time of the clip
  std::vector<std::string> files;             // in the folder, sorted
};

// "<scenario file stem>_seed<N>", e.g. "fig6_global_to_local_seed3".
std::string ArtifactFolderName(const std::string& scenario_path, std::uint64_t seed);

// The failed check that failed first in simulated time (ties: the earlier check) and that time,
// `run_end` for a check judged at the end; nullopt when every check passed.
struct FirstFailure {
  std::size_t index = 0;
  double time_s = 0.0;
};
std::optional<FirstFailure> FirstFailedCheck(const std::vector<ExpectationResult>& checks,
                                             double run_end);

// Runs `run` again (deterministic: the same run), and when a check fails fills DIR/<name>/:
// trace.jsonl (as `dsloc run --trace`), run.mcap (as `dsloc run --mcap`), clip.mp4 (H.264, the
// clip_seconds before the first failed check, cut at the start of the run), README.txt, and
// whatever add_files writes. The folder is built under a temporary name and renamed into place (an
// older folder of the name is replaced). Throws InputError when DIR cannot be written.
FailureArtifacts WriteFailureArtifacts(const std::string& dir, const ArtifactRun& run,
                                       const ArtifactOptions& options = {});

}  // namespace dsloc
