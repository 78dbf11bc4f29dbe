// CARMEN message lines (FLASER, RLASER, ROBOTLASER1, ODOM, PARAM) to raw messages and counts.
// Source: CARMEN logger message formats (carmen/logger, readlog).
#include <cmath>
#include <limits>
#include <sstream>

#include "core/io/carmen_log_parts.h"
#include "core/io/input_error.h"

namespace dsloc::carmen_detail {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string tok;
  while (in >> tok) out.push_back(tok);
  return out;
}

LaserScan MakeScan(const std::vector<double>& readings, double angle_min, double increment,
                   double range_max) {
  LaserScan s;
  s.angle_min = angle_min;
  s.angle_increment = increment;
  s.range_min = 1e-3;
  s.range_max = range_max;
  s.ranges.reserve(readings.size());
  for (double r : readings) {
    if (r >= range_max) {
      s.ranges.push_back(kNoReturn);
    } else if (r < s.range_min) {
      s.ranges.push_back(std::numeric_limits<double>::quiet_NaN());
    } else {
      s.ranges.push_back(r);
    }
  }
  return s;
}

namespace {

constexpr int kMaxBeams = 100000;

// The cursor over one line's fields; every read checks that the field exists and is a number.
class Fields {
 public:
  Fields(std::vector<std::string> toks, const std::string& where)
      : toks_(std::move(toks)), where_(where) {}
  double Number(const char* what) {
    if (i_ >= toks_.size()) throw InputError(where_ + ": line ends before " + what);
    const std::string& s = toks_[i_++];
    double v = 0.0;
    if (!ParseNumber(s, v)) {
      throw InputError(where_ + ": " + what + " is not a number: '" + s + "'");
    }
    return v;
  }
  int Count(const char* what, int min, int max) {
    const double v = Number(what);
    if (v < min || v > max || v != std::floor(v)) {
      throw InputError(where_ + ": " + what + ": expected an integer in [" + std::to_string(min) +
                       ", " + std::to_string(max) + "], got " + Token(-1));
    }
    return static_cast<int>(v);
  }
  const std::string& where() const { return where_; }
  // The field just read (offset -1) as written in the line.
  std::string Token(int offset) const {
    const std::size_t i = i_ + static_cast<std::size_t>(static_cast<long>(offset));
    return i < toks_.size() ? "'" + toks_[i] + "'" : "nothing";
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(where_ + ": " + what + ", got " + Token(-1));
  }
  // The three fields from `from` (1-based, after the message name) as written.
  std::vector<std::string> Raw(std::size_t from) const {
    std::vector<std::string> r;
    for (std::size_t i = from; i < from + 3 && i < toks_.size(); ++i) r.push_back(toks_[i]);
    return r;
  }

 private:
  std::vector<std::string> toks_;
  std::string where_;
  std::size_t i_ = 1;  // after the message name
};

std::vector<double> Readings(Fields& f, int n) {
  std::vector<double> r(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < r.size(); ++i) {
    r[i] = f.Number("range reading");
    if (r[i] < 0.0) f.Fail("range reading " + std::to_string(i) + ": expected a range >= 0 m");
  }
  return r;
}

Pose2 ReadPose(Fields& f) {
  const double x = f.Number("x"), y = f.Number("y"), t = f.Number("theta");
  return {x, y, NormalizeAngle(t)};
}

// FLASER / RLASER n r1..rn x y theta odom_x odom_y odom_theta timestamp host logger_timestamp
RawScan ParseOldLaser(Fields& f, const std::string& type) {
  RawScan s;
  s.scan.type = type;
  const int n = f.Count("beam count", 1, kMaxBeams);
  s.readings = Readings(f, n);
  s.pose_text = f.Raw(static_cast<std::size_t>(n) + 2);
  s.scan.laser_pose = ReadPose(f);
  s.scan.robot_pose = ReadPose(f);
  s.scan.timestamp = f.Number("timestamp");
  return s;
}

// ROBOTLASER1 type start_angle fov resolution max_range accuracy remission_mode n r1..rn
//   m rem1..remm laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv fsd ssd turn_axis
//   timestamp host logger_timestamp
RawScan ParseRobotLaser(Fields& f) {
  RawScan s;
  s.scan.type = "ROBOTLASER1";
  f.Number("laser type");
  const double start = f.Number("start angle");
  f.Number("field of view");
  const double res = f.Number("angular resolution");
  const double max_range = f.Number("maximum range");
  f.Number("accuracy");
  f.Number("remission mode");
  const int n = f.Count("beam count", 1, kMaxBeams);
  const std::vector<double> r = Readings(f, n);
  const int m = f.Count("remission count", 0, kMaxBeams);
  for (int i = 0; i < m; ++i) f.Number("remission");
  s.scan.laser_pose = ReadPose(f);
  s.scan.robot_pose = ReadPose(f);
  for (const char* w : {"tv", "rv", "forward safety", "side safety", "turn axis"}) f.Number(w);
  s.scan.timestamp = f.Number("timestamp");
  if (!(max_range > 0.0)) throw InputError(f.where() + ": maximum range must be > 0");
  s.scan.scan = MakeScan(r, start, res, max_range);
  return s;
}

bool IsUsedParam(const std::string& key) {
  for (const char* k :
       {kFovParam, kResolutionParam, kRangeParam, kFrontOffsetParam, kRearOffsetParam}) {
    if (key == k) return true;
  }
  return false;
}

}  // namespace

std::string Meaning(const std::string& key) {
  if (key == kFovParam) return "front laser field of view";
  if (key == kResolutionParam) return "front laser angular resolution (deg)";
  if (key == kRangeParam) return "front laser maximum range (m)";
  if (key == kFrontOffsetParam) return "front laser offset along x (m), recorded";
  return "rear laser offset along x (m), recorded";
}

void ParseLine(const std::vector<std::string>& toks, const std::string& where, int number,
               const CarmenReadOptions& options, const RawScan* previous_scan, RawLog& raw,
               CarmenReadReport& report) {
  const std::string& type = toks[0];
  CarmenMessageCount& count = report.messages[type];
  Fields f(toks, where);
  if (type == "FLASER" || type == "RLASER" || type == "ROBOTLASER1") {
    RawScan s = type == "ROBOTLASER1" ? ParseRobotLaser(f) : ParseOldLaser(f, type);
    s.scan.line = number;
    if (type == "RLASER" && !options.include_rear_laser) {
      ++count.ignored;
      return;
    }
    ++count.read;
    raw.scans.push_back(std::move(s));
  } else if (type == "ODOM") {
    CarmenOdometry o;
    const std::vector<std::string> pose_text = f.Raw(1);
    o.pose = ReadPose(f);
    for (const char* w : {"tv", "rv", "accel"}) f.Number(w);
    o.timestamp = f.Number("timestamp");
    if (previous_scan && previous_scan->pose_text == pose_text) {
      ++count.ignored;
      ++report.messages["ODOM repeating the laser pose before it"].ignored;
      return;
    }
    ++count.read;
    raw.odometry.push_back(o);
    raw.odometry_scans_before.push_back(static_cast<int>(raw.scans.size()));
  } else if (type == "PARAM") {
    if (toks.size() < 3) throw InputError(where + ": PARAM needs a name and a value");
    const std::string& key = toks[1];
    if (!IsUsedParam(key)) {
      ++count.ignored;
      return;
    }
    ++count.read;
    const auto it = raw.params.find(key);
    if (it != raw.params.end() && it->second.value != toks[2]) {
      report.overrides.push_back({key,
                                  "PARAM " + key + " " + it->second.value + " (line " +
                                      std::to_string(it->second.line) + ")",
                                  toks[2] + " (PARAM, line " + std::to_string(number) + ")"});
    }
    raw.params[key] = ParamLine{toks[2], number};
  } else {
    ++count.ignored;  // NEFF, SYNC, TRUEPOS and messages of other robots
  }
}

}  // namespace dsloc::carmen_detail
