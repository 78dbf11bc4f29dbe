// CARMEN log reader: message lines to scans, raw odometry interpolated to scan times, and a
// report of what was read, skipped, ignored and decided. Source: CARMEN logger message formats
// (carmen/logger, readlog).
#include "core/io/carmen_log.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/io/carmen_log_parts.h"
#include "core/io/input_error.h"

namespace dsloc {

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

namespace {

// At least one ODOM message per two scans, or none (the laser messages' robot poses serve).
CarmenOdometryReport OdometryUse(int messages, int scans) {
  CarmenOdometryReport r;
  r.messages = messages;
  r.scans = scans;
  r.usable = messages == 0 || 2 * messages >= scans;
  const std::string counts =
      std::to_string(messages) + " ODOM messages for " + std::to_string(scans) + " scans";
  r.decision = messages == 0 ? "no ODOM messages: the laser messages' robot poses"
               : r.usable    ? "used (" + counts + ")"
                             : "too sparse to predict the motion between scans: " + counts;
  return r;
}

// The laser geometry, maximum range and timestamps decided over the whole log, into `log`.
void Assemble(carmen_detail::RawLog& raw, const std::string& name, const CarmenReadOptions& options,
              CarmenLog& log) {
  CarmenReadReport& report = log.report;
  std::vector<const std::vector<double>*> readings;
  for (const carmen_detail::RawScan& s : raw.scans) {
    if (s.scan.type != "ROBOTLASER1") readings.push_back(&s.readings);
  }
  report.range = carmen_detail::ResolveRange(readings, raw.params, options, name, report);
  std::map<int, carmen_detail::Fan> fans;  // by beam count
  for (carmen_detail::RawScan& s : raw.scans) {
    if (s.scan.type == "ROBOTLASER1") continue;
    const int n = static_cast<int>(s.readings.size());
    if (!fans.count(n)) {
      fans[n] = carmen_detail::ResolveFan(n, raw.params, options, name, report);
    }
    const carmen_detail::Fan& fan = fans[n];
    s.scan.scan =
        carmen_detail::MakeScan(s.readings, fan.angle_min, fan.increment, report.range.range_max_m);
  }
  std::vector<double> scan_times, odometry_times;
  for (const carmen_detail::RawScan& s : raw.scans) scan_times.push_back(s.scan.timestamp);
  for (const CarmenOdometry& o : raw.odometry) odometry_times.push_back(o.timestamp);
  report.timestamps = carmen_detail::CheckTimestamps(scan_times, odometry_times);
  if (!report.timestamps.usable) {
    report.warnings.push_back(report.timestamps.decision);
    for (std::size_t i = 0; i < raw.scans.size(); ++i) {
      raw.scans[i].scan.timestamp = static_cast<double>(i);
    }
    const std::vector<double> t = carmen_detail::OdometryOrderTimes(raw.odometry_scans_before);
    for (std::size_t j = 0; j < raw.odometry.size(); ++j) raw.odometry[j].timestamp = t[j];
  }
  log.odometry = std::move(raw.odometry);
  std::stable_sort(
      log.odometry.begin(), log.odometry.end(),
      [](const CarmenOdometry& a, const CarmenOdometry& b) { return a.timestamp < b.timestamp; });
  for (carmen_detail::RawScan& s : raw.scans) {
    s.scan.has_odometry = !log.odometry.empty();
    s.scan.odometry = s.scan.has_odometry ? InterpolateOdometry(log.odometry, s.scan.timestamp)
                                          : s.scan.robot_pose;
    log.scans.push_back(std::move(s.scan));
  }
  report.odometry =
      OdometryUse(static_cast<int>(log.odometry.size()), static_cast<int>(log.scans.size()));
  if (!report.odometry.usable) report.warnings.push_back("odometry " + report.odometry.decision);
  for (const auto& [key, p] : raw.params) {
    report.params_used.push_back({key, p.value, p.line, carmen_detail::Meaning(key)});
    double v = 0.0;
    const bool number = carmen_detail::ParseNumber(p.value, v) && std::isfinite(v);
    if ((key == carmen_detail::kFrontOffsetParam || key == carmen_detail::kRearOffsetParam) &&
        !number) {
      throw InputError(name + ":" + std::to_string(p.line) + ": PARAM " + key +
                       " is not a number: '" + p.value + "'");
    }
    if (key == carmen_detail::kFrontOffsetParam) log.front_laser_offset = v;
    if (key == carmen_detail::kRearOffsetParam) log.rear_laser_offset = v;
  }
  std::stable_sort(
      report.params_used.begin(), report.params_used.end(),
      [](const CarmenParamUse& a, const CarmenParamUse& b) { return a.line < b.line; });
  const auto offset = raw.params.find(carmen_detail::kFrontOffsetParam);
  const std::string param = offset == raw.params.end()
                                ? ""
                                : "PARAM " + offset->first + " " + offset->second.value +
                                      " (line " + std::to_string(offset->second.line) + ")";
  if (options.laser_offset) {
    log.laser_mount = {*options.laser_offset, 0.0, 0.0};
    report.laser_offset = "--laser-offset " + carmen_detail::Num(*options.laser_offset) +
                          " m applied: the laser ahead of the robot centre by it, the log's "
                          "laser poses moved back by it for the robot's";
    report.overrides.push_back({"laser offset", param.empty() ? "none applied" : param,
                                carmen_detail::Num(*options.laser_offset) + " m (--laser-offset)"});
  } else {
    report.laser_offset = (param.empty() ? "none given" : param + " recorded") +
                          ", none applied (the log's laser poses are the robot's; "
                          "--laser-offset applies one)";
  }
}

}  // namespace

CarmenLog ParseCarmenLog(const std::string& text, const std::string& name,
                         const CarmenReadOptions& options) {
  CarmenLog log;
  carmen_detail::RawLog raw;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool previous_was_scan = false;  // the line before held the last laser message read
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> toks = carmen_detail::Split(line);
    if (toks.empty() || toks[0][0] == '#') {
      ++log.ignored_lines;
      ++log.report.messages[toks.empty() ? "" : "#"].ignored;
      previous_was_scan = false;
      continue;
    }
    const std::string where = name + ":" + std::to_string(number);
    const std::size_t scans_before = raw.scans.size();
    const carmen_detail::RawScan* previous = previous_was_scan ? &raw.scans.back() : nullptr;
    try {
      carmen_detail::ParseLine(toks, where, number, options, previous, raw, log.report);
    } catch (const InputError& e) {
      if (!options.skip_malformed) {
        const std::string msg = e.what();
        throw InputError(msg.rfind(where, 0) == 0 ? msg : where + ": " + msg);
      }
      ++log.skipped_lines;
      ++log.report.messages[toks[0]].skipped;
    }
    previous_was_scan = raw.scans.size() > scans_before;
  }
  for (const auto& [type, c] : log.report.messages) {
    if (type != "" && type != "#" && type.find(' ') == std::string::npos) {
      log.ignored_lines += c.ignored;
    }
  }
  Assemble(raw, name, options, log);
  return log;
}

}  // namespace dsloc
