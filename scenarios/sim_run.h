// Runs the simulation part of a scenario headless: the motion script drives the robot, every scan
// goes into the trace hash and, when asked, a JSONL trace. Source: dsloc `sim` command.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "scenarios/sim_scenario.h"

namespace dsloc {

struct SimRunSummary {
  std::int64_t ticks = 0;
  int scans = 0;
  double sim_seconds = 0.0;
  std::uint64_t trace_hash = 0;
  Pose2 final_true;
  Pose2 final_odometry;
  double odometry_error = 0.0;  // m, final |true - odometry|
  int max_pedestrians = 0;
  int pedestrian_hits = 0;  // beams that hit a person, over the run
};

using TraceSink = std::function<void(const std::string& jsonl_line)>;
// Called for every scan event, after the trace line, with the simulation; read only.
using ScanObserver = std::function<void(const Simulation& sim, const ScanEvent& event)>;

SimRunSummary RunSim(const SimScenario& scenario, const TraceSink& sink = nullptr,
                     const ScanObserver& observe = nullptr);

}  // namespace dsloc
