// The CARMEN reader's decisions, shared by its source files only: the front laser's fan from
// its PARAMs, the maximum range against the readings, timestamps checked or replaced by message
// order. Source: CARMEN logger formats (laser_front_laser_fov/resolution, robot_front_laser_max).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/io/carmen_log.h"

namespace dsloc::carmen_detail {

// The last value of a PARAM the reader uses, as written.
struct ParamLine {
  std::string value;
  int line = 0;
};
using Params = std::map<std::string, ParamLine>;

inline constexpr const char* kFovParam = "laser_front_laser_fov";
inline constexpr const char* kResolutionParam = "laser_front_laser_resolution";
inline constexpr const char* kRangeParam = "robot_front_laser_max";
inline constexpr const char* kFrontOffsetParam = "robot_frontlaser_offset";
inline constexpr const char* kRearOffsetParam = "robot_rearlaser_offset";

// strtod over the whole token; subnormal values are numbers, overflow and NaN are not.
bool ParseNumber(const std::string& s, double& v);
// "%g" of v.
std::string Num(double v);

// A laser message as read; old-format messages get their fan once the whole log is read.
struct RawScan {
  CarmenScan scan;
  std::vector<double> readings;        // FLASER / RLASER
  std::vector<std::string> pose_text;  // the laser pose's fields as written
};

// Everything read from the lines, before the decisions that need the whole log.
struct RawLog {
  std::vector<RawScan> scans;
  std::vector<CarmenOdometry> odometry;
  std::vector<int> odometry_scans_before;  // scans before each odometry message
  Params params;
};

// The whitespace-separated fields of a line.
std::vector<std::string> Split(const std::string& line);

// Readings in metres to a scan: at or beyond range_max "no return", below 1 mm invalid.
LaserScan MakeScan(const std::vector<double>& readings, double angle_min, double increment,
                   double range_max);

// What a PARAM the reader uses means, in words.
std::string Meaning(const std::string& key);

// One message line (`toks`, at least one field; `where` = "file:line") into `raw` and the
// counts of `report`. `previous_scan`: the laser message on the line before, if any (an ODOM
// repeating its pose is that pose written again, not wheel odometry: counted and ignored).
// Throws InputError for a malformed line.
void ParseLine(const std::vector<std::string>& toks, const std::string& where, int number,
               const CarmenReadOptions& options, const RawScan* previous_scan, RawLog& raw,
               CarmenReadReport& report);

// The front laser's fan for `beams` beams: field of view and resolution from the PARAMs, the
// override or the default, checked against each other. Appends to report.laser, warnings and
// overrides; throws InputError naming the PARAM and its line when they cannot agree.
struct Fan {
  double angle_min = 0.0;  // rad
  double increment = 0.0;  // rad
};
Fan ResolveFan(int beams, const Params& params, const CarmenReadOptions& options,
               const std::string& name, CarmenReadReport& report);

// The maximum range of the front laser over all its readings (`readings` as in the log).
CarmenRangeReport ResolveRange(const std::vector<const std::vector<double>*>& readings,
                               const Params& params, const CarmenReadOptions& options,
                               const std::string& name, CarmenReadReport& report);

// Whether the timestamps order the messages: scan times and odometry times, each in file order.
CarmenTimestampReport CheckTimestamps(const std::vector<double>& scan_times,
                                      const std::vector<double>& odometry_times);
// Message order: scan k at time k; the odometry messages between scans k - 1 and k spread over
// (k - 1, k], the last at k (a scan goes with the odometry logged before it). `scans_before[j]`
// is the number of scans before odometry message j in the file.
std::vector<double> OdometryOrderTimes(const std::vector<int>& scans_before);

}  // namespace dsloc::carmen_detail
