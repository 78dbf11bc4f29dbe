// The run trace: JSONL records and the trace hash.
// Source: dsloc determinism rules (DESIGN.md).
#include "sim/trace.h"

#include <cmath>
#include <cstdio>

namespace dsloc {
namespace {

std::string Num(double v, int digits) { return JsonNumber(v, digits); }
std::string PoseJson(const Pose2& p) { return JsonPose(p, 6); }

}  // namespace

std::string JsonNumber(double v, int digits) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string JsonPose(const Pose2& p, int digits) {
  return "[" + JsonNumber(p.x, digits) + "," + JsonNumber(p.y, digits) + "," +
         JsonNumber(p.theta, digits) + "]";
}

std::string HexDigest(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

void TraceHash::Add(const ScanEvent& e, int pedestrians) {
  h_.AddU64(static_cast<std::uint64_t>(e.tick));
  h_.AddU64(static_cast<std::uint64_t>(e.laser));
  for (const Pose2& p : {e.true_pose, e.odometry_pose}) {
    h_.AddDouble(p.x);
    h_.AddDouble(p.y);
    h_.AddDouble(p.theta);
  }
  for (double r : e.scan.scan.ranges) h_.AddDouble(r);
  h_.AddU64(static_cast<std::uint64_t>(pedestrians));
}

std::string TraceHash::Hex() const { return HexDigest(Digest()); }

std::string TraceLine(const ScanEvent& e, const std::string& laser_name, double time,
                      int pedestrians) {
  const ScanStats& s = e.scan.stats;
  return "{\"tick\":" + std::to_string(e.tick) + ",\"t\":" + Num(time, 3) + ",\"laser\":\"" +
         laser_name + "\",\"true\":" + PoseJson(e.true_pose) +
         ",\"odom\":" + PoseJson(e.odometry_pose) +
         ",\"scan\":{\"beams\":" + std::to_string(s.beams) +
         ",\"returns\":" + std::to_string(s.returns) + ",\"min\":" + Num(s.min_range, 4) +
         ",\"mean\":" + Num(s.mean_range, 4) +
         ",\"pedestrian_hits\":" + std::to_string(s.pedestrian_hits) +
         "},\"pedestrians\":" + std::to_string(pedestrians) + "}";
}

}  // namespace dsloc
