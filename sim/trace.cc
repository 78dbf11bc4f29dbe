// The run trace: JSONL records and the trace hash.
// Source: dsloc determinism rules; nlohmann-json.
#include "sim/trace.h"

#include <cstdio>

#include "sim/trace_format.h"

namespace dsloc {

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
  Json scan;
  scan["beams"] = s.beams;
  scan["returns"] = s.returns;
  scan["min"] = JsonFixed(s.min_range, 4);
  scan["mean"] = JsonFixed(s.mean_range, 4);
  scan["pedestrian_hits"] = s.pedestrian_hits;
  Json line;
  line["tick"] = e.tick;
  line["t"] = JsonFixed(time, 3);
  line["laser"] = laser_name;
  line["true"] = JsonPose(e.true_pose, 6);
  line["odom"] = JsonPose(e.odometry_pose, 6);
  line["scan"] = std::move(scan);
  line["pedestrians"] = pedestrians;
  return JsonText(line);
}

}  // namespace dsloc
