// What the CARMEN reader did with a log: message counts, PARAMs used and overridden, the laser
// geometry, timestamp and maximum-range decisions, warnings. Source: CARMEN logger formats.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace dsloc {

// Lines of one message type (`#` for comments, "" for empty lines).
struct CarmenMessageCount {
  int read = 0;     // parsed and used
  int skipped = 0;  // malformed, skipped (skip_malformed only)
  int ignored = 0;  // well-formed or unknown, not used (NEFF, comments, RLASER, pose echoes, ...)
};

// One PARAM line the reader acted on.
struct CarmenParamUse {
  std::string name;
  std::string value;  // as written
  int line = 0;
  std::string meaning;  // what it was used for, in words
};

// A value that replaced another: a later PARAM line, a command-line option, or a decision of
// the reader (a field of view read as radians, a maximum range raised to the readings).
struct CarmenOverride {
  std::string what;  // e.g. "field of view"
  std::string from;  // e.g. "PARAM laser_front_laser_fov 3.14159 (line 12)"
  std::string to;    // e.g. "180 deg (--fov)"
};

// The geometry of the front laser for one beam count.
struct CarmenLaserGeometry {
  int beams = 0;
  double fov_deg = 0.0;         // the fan, centred on the laser's x axis
  double resolution_deg = 0.0;  // between two beams
  std::string decision;         // how it was chosen, in words
};

struct CarmenTimestampReport {
  bool usable = true;            // false: replaced by message order
  int scans_not_increasing = 0;  // consecutive scan pairs whose time does not increase
  int odometry_backwards = 0;    // consecutive odometry pairs whose time decreases
  int distinct_scan_times = 0;
  int distinct_odometry_times = 0;
  std::string decision;  // in words
};

// Whether the log's odometry can predict the motion between scans: ODOM messages must number at
// least half the scans (fewer leave most scans without a motion of their own). A log without ODOM
// lines has the laser messages' robot poses as its odometry.
struct CarmenOdometryReport {
  bool usable = true;
  int messages = 0;      // ODOM messages used (pose echoes not counted)
  int scans = 0;         // front laser scans
  std::string decision;  // in words
};

struct CarmenRangeReport {
  double range_max_m = 0.0;       // readings at or beyond it are "no return"
  std::string source;             // "PARAM robot_front_laser_max (line 7)", "--max-range", ...
  std::optional<double> param_m;  // the PARAM's value, when given
  int readings_above_param = 0;   // readings strictly above the PARAM value
  double largest_reading_m = 0.0;
  int largest_reading_count = 0;  // readings equal to the largest
  int no_return = 0;              // readings at or beyond range_max_m
  int readings = 0;               // front laser readings in the log
  std::string decision;
};

struct CarmenReadReport {
  std::map<std::string, CarmenMessageCount> messages;  // by type, sorted by name
  std::vector<CarmenParamUse> params_used;             // in line order
  std::vector<CarmenOverride> overrides;
  std::vector<CarmenLaserGeometry> laser;  // one per beam count of the front laser
  CarmenTimestampReport timestamps;
  CarmenOdometryReport odometry;
  CarmenRangeReport range;
  std::string laser_offset;  // what was done with the laser offset, in words
  std::vector<std::string> warnings;
};

}  // namespace dsloc
