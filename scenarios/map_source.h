// The (odometry, scan) sequence of a CARMEN log or a simulated scenario, with reference poses,
// the robot's drive and, for simulations, the true map: the input of map building and replay.
// Source: CARMEN log format (carmen.sourceforge.net); sim/simulation.h ScanEvents.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/io/carmen_log.h"
#include "core/map/occupancy_grid.h"
#include "core/mapping/map_builder.h"
#include "robots/robot_description.h"

namespace dsloc {

// The robots that recorded the CARMEN logs drive differentially (stated here only).
inline constexpr DriveType kCarmenLogDrive = DriveType::kDifferential;

struct MapSource {
  std::vector<MapInput> inputs;
  std::vector<Pose2> reference;  // corrected log poses or simulated true poses, one per input
  std::vector<double> times;     // s since the first scan
  Pose2 laser_mount;
  DriveType drive = kCarmenLogDrive;   // the recording robot's
  std::optional<OccupancyGrid> truth;  // simulated runs: the world rasterised
  int skipped_lines = 0;
  std::optional<CarmenReadReport> log_report;  // CARMEN logs: what the reader did
};

// Where the motion between scans comes from: the source's odometry, or the scans themselves
// (core/matching/scan_odometry.h); kAuto takes the scans when the reader found a log's odometry
// too sparse (CarmenOdometryReport).
enum class MotionSource { kAuto, kOdometry, kScans };

// True when `choice` takes the motion from the scans for this source.
bool MotionFromScans(const MapSource& source, MotionSource choice);

// `.yaml`/`.yml`: a sim scenario (run headless, first laser); anything else: a CARMEN log (.gz
// read directly, with `log_options`). Throws InputError for bad files. A log's reference poses
// are its laser poses, moved back by the laser mount when an offset is applied.
MapSource LoadMapSource(const std::string& path, const CarmenReadOptions& log_options);
MapSource LoadMapSource(const std::string& path, bool skip_malformed);
// The drive of LoadMapSource(path)'s robot without running anything: a sim scenario's robot
// (the scenario is loaded and validated), kCarmenLogDrive for a log (not read).
DriveType MapSourceDrive(const std::string& path);
// The files LoadMapSource(path) reads: the log, or the scenario and the files it refers to.
std::vector<std::string> MapSourceFiles(const std::string& path);

}  // namespace dsloc
