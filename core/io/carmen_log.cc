// CARMEN log reader: message lines to scans, raw odometry interpolated to scan times.
// Source: CARMEN logger message formats (carmen/logger, readlog); gzip through zlib.
#include "core/io/carmen_log.h"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "core/io/input_error.h"

namespace dsloc {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string tok;
  while (in >> tok) out.push_back(tok);
  return out;
}

// The cursor over one line's fields; every read checks that the field exists and is a number.
class Fields {
 public:
  Fields(std::vector<std::string> toks, const std::string& where)
      : toks_(std::move(toks)), where_(where) {}
  double Number(const char* what) {
    if (i_ >= toks_.size()) throw InputError(where_ + ": line ends before " + what);
    const std::string& s = toks_[i_++];
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0' || errno == ERANGE || std::isnan(v)) {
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
  void Skip(std::size_t n) { i_ += n; }
  const std::string& where() const { return where_; }
  // The field just read (offset -1) as written in the line.
  std::string Token(int offset) const {
    const std::size_t i = i_ + static_cast<std::size_t>(static_cast<long>(offset));
    return i < toks_.size() ? "'" + toks_[i] + "'" : "nothing";
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(where_ + ": " + what + ", got " + Token(-1));
  }
  std::size_t remaining() const { return i_ < toks_.size() ? toks_.size() - i_ : 0; }

 private:
  std::vector<std::string> toks_;
  std::string where_;
  std::size_t i_ = 1;  // after the message name
};

constexpr int kMaxBeams = 100000;

struct LaserDefaults {
  double fov = std::numbers::pi;
  double resolution = 0.0;  // rad; 0 = from the beam count
  double range_max = 50.0;
};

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
CarmenScan ParseOldLaser(Fields& f, const std::string& type, const LaserDefaults& d) {
  CarmenScan s;
  s.type = type;
  const int n = f.Count("beam count", 1, kMaxBeams);
  const std::vector<double> r = Readings(f, n);
  s.laser_pose = ReadPose(f);
  s.robot_pose = ReadPose(f);
  s.timestamp = f.Number("timestamp");
  double inc = d.resolution;
  if (inc <= 0.0) inc = n > 1 ? d.fov / (n % 2 == 1 ? n - 1 : n) : 0.0;
  s.scan = MakeScan(r, -0.5 * d.fov, inc, d.range_max);
  return s;
}

// ROBOTLASER1 type start_angle fov resolution max_range accuracy remission_mode n r1..rn
//   m rem1..remm laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv fsd ssd turn_axis
//   timestamp host logger_timestamp
CarmenScan ParseRobotLaser(Fields& f) {
  CarmenScan s;
  s.type = "ROBOTLASER1";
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
  s.laser_pose = ReadPose(f);
  s.robot_pose = ReadPose(f);
  for (const char* w : {"tv", "rv", "forward safety", "side safety", "turn axis"}) f.Number(w);
  s.timestamp = f.Number("timestamp");
  if (!(max_range > 0.0)) throw InputError(f.where() + ": maximum range must be > 0");
  s.scan = MakeScan(r, start, res, max_range);
  return s;
}

}  // namespace

Pose2 InterpolateOdometry(const std::vector<CarmenOdometry>& odo, double t) {
  if (odo.empty()) return {};
  if (t <= odo.front().timestamp) return odo.front().pose;
  if (t >= odo.back().timestamp) return odo.back().pose;
  const auto it = std::upper_bound(
      odo.begin(), odo.end(), t, [](double v, const CarmenOdometry& o) { return v < o.timestamp; });
  const CarmenOdometry& b = *it;
  const CarmenOdometry& a = *(it - 1);
  const double span = b.timestamp - a.timestamp;
  const double u = span > 0.0 ? (t - a.timestamp) / span : 0.0;
  const double dth = NormalizeAngle(b.pose.theta - a.pose.theta);
  return {a.pose.x + u * (b.pose.x - a.pose.x), a.pose.y + u * (b.pose.y - a.pose.y),
          NormalizeAngle(a.pose.theta + u * dth)};
}

CarmenLog ParseCarmenLog(const std::string& text, const std::string& name,
                         const CarmenReadOptions& options) {
  CarmenLog log;
  LaserDefaults front{options.default_fov, 0.0, options.default_range_max};
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> toks = Split(line);
    if (toks.empty() || toks[0][0] == '#') {
      ++log.ignored_lines;
      continue;
    }
    const std::string where = name + ":" + std::to_string(number);
    const std::string type = toks[0];
    try {
      Fields f(toks, where);
      if (type == "FLASER" || type == "RLASER") {
        CarmenScan s = ParseOldLaser(f, type, front);
        s.line = number;
        if (type == "FLASER" || options.include_rear_laser) log.scans.push_back(std::move(s));
      } else if (type == "ROBOTLASER1") {
        CarmenScan s = ParseRobotLaser(f);
        s.line = number;
        log.scans.push_back(std::move(s));
      } else if (type == "ODOM") {
        CarmenOdometry o;
        o.pose = ReadPose(f);
        for (const char* w : {"tv", "rv", "accel"}) f.Number(w);
        o.timestamp = f.Number("timestamp");
        log.odometry.push_back(o);
      } else if (type == "PARAM") {
        if (toks.size() < 3) throw InputError(where + ": PARAM needs a name and a value");
        const std::string& key = toks[1];
        const std::string& value = toks[2];
        auto number_of = [&]() {
          char* end = nullptr;
          const double v = std::strtod(value.c_str(), &end);
          if (end == value.c_str() || *end != '\0' || !std::isfinite(v)) {
            throw InputError(where + ": PARAM " + key + " is not a number: '" + value + "'");
          }
          return v;
        };
        if (key == "robot_frontlaser_offset") log.front_laser_offset = number_of();
        if (key == "robot_rearlaser_offset") log.rear_laser_offset = number_of();
        if (key == "robot_front_laser_max" && number_of() > 0.0) front.range_max = number_of();
        if (key == "laser_front_laser_resolution" && number_of() > 0.0) {
          front.resolution = number_of() * std::numbers::pi / 180.0;
        }
        if (key == "laser_front_laser_fov" && number_of() > 0.0) {
          front.fov = number_of() * std::numbers::pi / 180.0;
        }
      } else {
        ++log.ignored_lines;  // NEFF, SYNC, TRUEPOS and other messages
      }
    } catch (const InputError& e) {
      if (!options.skip_malformed) {
        const std::string msg = e.what();
        throw InputError(msg.rfind(where, 0) == 0 ? msg : where + ": " + msg);
      }
      ++log.skipped_lines;
    }
  }
  std::stable_sort(
      log.odometry.begin(), log.odometry.end(),
      [](const CarmenOdometry& a, const CarmenOdometry& b) { return a.timestamp < b.timestamp; });
  for (CarmenScan& s : log.scans) {
    s.has_odometry = !log.odometry.empty();
    s.odometry = s.has_odometry ? InterpolateOdometry(log.odometry, s.timestamp) : s.robot_pose;
  }
  return log;
}

namespace {

std::string Inflate(const std::string& data, const std::string& path) {
  z_stream zs{};
  if (inflateInit2(&zs, 15 + 32) != Z_OK) throw InputError(path + ": zlib init failed");
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  zs.avail_in = static_cast<uInt>(data.size());
  std::string out;
  char buf[1 << 16];
  int rc = Z_OK;
  while (true) {
    zs.next_out = reinterpret_cast<Bytef*>(buf);
    zs.avail_out = sizeof(buf);
    rc = inflate(&zs, Z_NO_FLUSH);
    out.append(buf, sizeof(buf) - zs.avail_out);
    if (rc == Z_STREAM_END) {
      if (zs.avail_in == 0) break;
      inflateReset(&zs);  // concatenated gzip members
      continue;
    }
    if (rc != Z_OK) break;
    if (zs.avail_in == 0 && zs.avail_out != 0) break;
  }
  inflateEnd(&zs);
  if (rc != Z_STREAM_END) {
    throw InputError(path + ": corrupt or truncated gzip data (zlib " + std::to_string(rc) +
                     ") after " + std::to_string(out.size()) + " bytes");
  }
  return out;
}

}  // namespace

CarmenLog ReadCarmenLog(const std::string& path, const CarmenReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string data = ss.str();
  if (data.size() >= 2 && static_cast<unsigned char>(data[0]) == 0x1f &&
      static_cast<unsigned char>(data[1]) == 0x8b) {
    data = Inflate(data, path);
  }
  return ParseCarmenLog(data, path, options);
}

}  // namespace dsloc
