// The closed loop of a scenario: sim step -> sensors -> localizer -> net -> behaviour -> sim,
// in integer ticks, deterministic. Records every localizer update and checks the expectations.
// Source: Lee & Chung (2006) Fig. 2 (localization overview); README.md (Architecture, Determinism).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/localizer/discrete_status_localizer.h"
#include "scenarios/published_error.h"
#include "scenarios/run_scenario.h"
#include "sim/simulation.h"

namespace dsloc {

// Everything of one localizer update that traces, renders and checks need.
struct LoopRecord {
  std::int64_t tick = 0;
  double time = 0.0;
  LocalizerStep step;
  Pose2 truth;
  Pose2 odometry;
  int pedestrians = 0;
  int pedestrian_hits = 0;  // beams that truly hit a person (ground truth)
  UpdateRecord update;      // the checker's view
  // Filled only when RunOptions::record_samples (renders); never part of the trace or its hash.
  // `samples` is kept only in the record handed to on_update, not in RunResult::records.
  SampleSet samples;                    // the localizer's samples after this update
  std::vector<std::uint8_t> corrupted;  // per beam: 1 when its range error at the published
                                        // position is > range_error_fraction (0s while P17)
  std::vector<Vec2> path;               // the behaviour's planned path after this update
  std::optional<Vec2> goal;             // the behaviour's current goal
};

// Read-only views of the loop right after a localizer update, for recorders (e.g. MCAP export):
// the simulation (crowd, time), the map the localizer runs on, the localizer (samples, net and
// its firing log) and the scan event the update used.
struct LoopView {
  const Simulation& sim;
  const OccupancyGrid& map;
  const DiscreteStatusLocalizer& localizer;
  const ScanEvent& event;
};

struct RunOptions {
  std::optional<std::uint64_t> seed;
  std::optional<bool> status_switching;              // override the scenario's
  std::function<void(const LoopRecord&)> on_update;  // called after every localizer update
  bool record_samples = false;  // fill LoopRecord's samples, corrupted, path and goal
  // Called after every simulation step with its scan events (after their updates); read only.
  std::function<void(const Simulation&, const std::vector<ScanEvent>&)> on_step;
  // Called after on_update with the same record and the loop's views; read only.
  std::function<void(const LoopRecord&, const LoopView&)> on_observe;
};

struct RunResult {
  std::vector<LoopRecord> records;
  std::vector<ExpectationResult> checks;
  std::uint64_t trace_hash = 0;
  double sim_seconds = 0.0;
  double max_error = 0.0;           // m, of the published position while it was known
  std::optional<double> first_p16;  // s
  int goals_reached = 0;            // arrivals at the behaviour's goals
  // Over the P16 scans, against the scenario's published_error bounds (the defaults when off).
  PublishedErrorFigures published;
};

RunResult RunClosedLoop(const RunScenario& scenario, const RunOptions& options = {});

// One JSON object per update (JSONL trace line).
std::string LoopRecordJson(const LoopRecord& r);

}  // namespace dsloc
