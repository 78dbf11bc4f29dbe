// `dsloc run --artifacts DIR`: calls scenarios/artifacts and says what it wrote.
// Source: README.md (`dsloc run --artifacts`); scenarios/artifacts/failure_artifacts.h.
#include "tools/cmd_run_artifacts.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "core/io/input_error.h"
#include "tools/cli_common.h"

namespace dsloc::cli {

std::string ReproduceCommand(const std::string& file, std::uint64_t seed,
                             bool no_status_switching) {
  return "dsloc run " + file + " --seed " + std::to_string(seed) +
         (no_status_switching ? " --no-status-switching" : "");
}

void PrepareArtifactsFolder(const std::string& dir) {
  if (dir.empty()) throw InputError("--artifacts: expected a folder");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir, ec) || ::access(dir.c_str(), W_OK) != 0) {
    throw InputError("--artifacts " + dir + ": cannot create or write the folder");
  }
}

FailureArtifacts KeepFailedRun(const std::string& dir, const std::string& file,
                               const RunScenario& scenario, std::uint64_t seed,
                               bool no_status_switching) {
  ArtifactRun run;
  run.scenario_path = file;
  run.scenario = scenario;
  run.seed = seed;
  if (no_status_switching) run.status_switching = false;
  run.command = ReproduceCommand(file, seed, no_status_switching);
  std::cerr << "artifacts: " << scenario.name << " seed " << seed
            << " failed: running it again for its trace and clip\n";
  return WriteFailureArtifacts(dir, run);
}

std::string DescribeArtifacts(const FailureArtifacts& a) {
  if (!a.written) return "artifacts: none (the run passed when run again)";
  std::string s = "artifacts " + a.folder + ":";
  for (const std::string& f : a.files) {
    s += " " + f;
    if (f == "clip.mp4") {
      s += " (" + Fixed(a.clip_from_s) + " - " + Fixed(a.clip_to_s) + " s)";
    }
  }
  return s;
}

}  // namespace dsloc::cli
