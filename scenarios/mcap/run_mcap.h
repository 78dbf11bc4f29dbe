// MCAP export of finished-or-running dsloc runs: a closed-loop scenario (`dsloc run`), a
// simulation-only scenario (`dsloc sim`) and a log replay (`dsloc replay`), each run exactly as
// without the export (the recorder only observes; trace hashes do not change).
// Source: scenarios/mcap/mcap_recorder.h (channels); scenarios/README.md (MCAP export).
#pragma once

#include <string>

#include "scenarios/closed_loop.h"
#include "scenarios/log_replay.h"
#include "scenarios/mcap/mcap_recorder.h"
#include "scenarios/sim_run.h"

namespace dsloc {

// Adds `recorder` to `options` (after any on_observe already there): at the first update the
// map, then per localizer update the status, samples, firings, poses, transforms, scan and
// pedestrians at the update's simulated time.
void RecordClosedLoop(McapRecorder& recorder, const RunScenario& scenario, RunOptions& options);

// RunAndCheck(scenario, options) recorded to `path` (written only when the run completes): the
// function behind `dsloc run --mcap`, also callable to record a run again after it finished
// (the same scenario and seed give the same run and a byte-identical file).
RunResult WriteRunMcap(const std::string& path, const RunScenario& scenario,
                       RunOptions options = {}, const McapExportOptions& mcap = {});

// RunSim(scenario, sink) recorded to `path`: map (at map_resolution 0.05 m), scans of the first
// laser, true and odometry poses, transforms and pedestrians.
SimRunSummary WriteSimMcap(const std::string& path, const SimScenario& scenario,
                           const TraceSink& sink = nullptr, const McapExportOptions& mcap = {});

// ReplayLog(source, map, options) recorded to `path`, at the log's times since its first scan;
// the log's reference poses on /pose/reference, its odometry in frame "odom".
ReplayResult WriteReplayMcap(const std::string& path, const MapSource& source,
                             const OccupancyGrid& map, ReplayOptions options = {},
                             const McapExportOptions& mcap = {});

}  // namespace dsloc
