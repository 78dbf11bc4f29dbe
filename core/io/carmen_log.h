// CARMEN log files (FLASER, RLASER, ROBOTLASER1, ODOM, PARAM), plain or gzip, read into scans with
// odometry interpolated to scan times, and a report of what was done. Source: CARMEN logger
// message formats (carmen/logger).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"
#include "core/io/carmen_report.h"

namespace dsloc {

// One laser message with the poses the log gives and raw odometry interpolated to its time.
struct CarmenScan {
  double timestamp = 0.0;  // s, the message's own; the scan's index when timestamps are unusable
  LaserScan scan;
  Pose2 laser_pose;  // pose in the log (FLASER/RLASER: robot pose; corrected logs: reference)
  Pose2 robot_pose;  // the second pose of the message
  Pose2 odometry;    // ODOM interpolated to `timestamp` (robot_pose when the log has no ODOM)
  bool has_odometry = false;
  std::string type;  // "FLASER", "RLASER" or "ROBOTLASER1"
  int line = 0;      // 1-based line number in the file
};

struct CarmenOdometry {
  double timestamp = 0.0;
  Pose2 pose;
};

struct CarmenLog {
  std::vector<CarmenScan> scans;         // in file order
  std::vector<CarmenOdometry> odometry;  // sorted by time (file order when timestamps are unusable)
  int skipped_lines = 0;                 // malformed lines skipped (skip_malformed only)
  int ignored_lines = 0;                 // comments, NEFF, SYNC, TRUEPOS, pose echoes, ...
  double front_laser_offset = 0.0;       // m, PARAM robot_frontlaser_offset (along x)
  double rear_laser_offset = 0.0;        // m, PARAM robot_rearlaser_offset
  // The front laser in the robot frame: (offset, 0, 0) when CarmenReadOptions::laser_offset is
  // given, identity otherwise (the logs' laser poses are used as the robot's).
  Pose2 laser_mount;
  CarmenReadReport report;
};

struct CarmenReadOptions {
  bool skip_malformed = false;  // count and skip malformed lines instead of throwing
  // Defaults for laser messages that do not carry their geometry (FLASER/RLASER): the SICK LMS
  // 180 degree fan centred on the x axis, unless PARAM laser_front_laser_fov/resolution say more.
  double default_fov = 3.14159265358979323846;  // rad
  double default_range_max = 50.0;              // m; readings >= this are "no return"
  bool include_rear_laser = false;              // RLASER messages are skipped unless set
  // Command-line overrides: the front laser's field of view (rad) and maximum range (m; readings
  // at or beyond it are "no return"), and its offset along the robot's x axis (m, applied).
  std::optional<double> fov;
  std::optional<double> range_max;
  std::optional<double> laser_offset;
  // A PARAM maximum range below readings that occur keeps the readings (the range is raised to
  // the largest) unless this is set: then readings at or beyond the PARAM are "no return".
  bool clip_to_range_param = false;
};

// Caps of CarmenReadOptions' overrides: the field of view in (0, 2 pi] rad, the maximum range in
// (0, 1000] m, the offset within +-10 m.
inline constexpr double kCarmenMaxRangeCap = 1000.0;
inline constexpr double kCarmenOffsetCap = 10.0;

// Parses CARMEN text. `name` is used in error messages ("file:line: ...").
// Throws InputError on the first malformed line unless options.skip_malformed, and on PARAMs
// that contradict the beams they describe (naming the line and the PARAM).
CarmenLog ParseCarmenLog(const std::string& text, const std::string& name,
                         const CarmenReadOptions& options = {});

// Reads a file (gzip detected by its magic bytes and inflated with zlib) and parses it.
// Throws InputError when the file cannot be read or the gzip stream is corrupt.
CarmenLog ReadCarmenLog(const std::string& path, const CarmenReadOptions& options = {});

// Linear interpolation of the odometry (sorted by time) at time t, angle interpolated on the
// shortest arc; clamped to the first/last sample outside the recorded interval.
Pose2 InterpolateOdometry(const std::vector<CarmenOdometry>& odometry, double t);

}  // namespace dsloc
