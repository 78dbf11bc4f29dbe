// The run trace: JSONL records and the trace hash.
// Source: dsloc determinism rules; nlohmann-json.
#include "sim/trace.h"

#include <box2d/box2d.h>

#include <cstdio>
#include <vector>

#include "sim/trace_format.h"

namespace dsloc {

std::string HexDigest(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

void HashPose(WordHash& h, const Pose2& p) {
  h.AddDouble(p.x);
  h.AddDouble(p.y);
  h.AddDouble(p.theta);
}

void TraceHash::AddRun(std::uint64_t seed, int physics_hz, std::int64_t total_ticks) {
  h_.AddU64(seed);
  h_.AddI64(physics_hz);
  h_.AddI64(total_ticks);
}

void TraceHash::AddTick(const Simulation& sim) {
  h_.AddI64(sim.tick());
  const RobotBody& robot = sim.robot();
  HashPose(h_, robot.TruePose());
  const b2Vec2 v = robot.body()->GetLinearVelocity();
  h_.AddDouble(v.x);
  h_.AddDouble(v.y);
  h_.AddDouble(robot.body()->GetAngularVelocity());
  HashPose(h_, robot.OdometryPose());
  const Twist& c = robot.CommandedTwist();
  h_.AddDouble(c.vx);
  h_.AddDouble(c.vy);
  h_.AddDouble(c.w);
  const std::vector<PedestrianState> walkers = sim.crowd().States();
  h_.AddU64(walkers.size());
  for (const PedestrianState& w : walkers) {
    h_.AddI64(w.id);
    h_.AddDouble(w.position.x);
    h_.AddDouble(w.position.y);
    h_.AddDouble(w.velocity.x);
    h_.AddDouble(w.velocity.y);
    h_.AddDouble(w.heading);
    h_.AddDouble(w.radius);
    h_.AddBool(w.gathering);
  }
}

void TraceHash::AddScan(const ScanEvent& e) {
  h_.AddI64(e.tick);
  h_.AddI64(e.laser);
  HashPose(h_, e.true_pose);
  HashPose(h_, e.odometry_pose);
  const LaserScan& scan = e.scan.scan;
  h_.AddDouble(scan.angle_min);
  h_.AddDouble(scan.angle_increment);
  h_.AddDouble(scan.range_min);
  h_.AddDouble(scan.range_max);
  h_.AddU64(scan.ranges.size());
  for (const double r : scan.ranges) h_.AddDouble(r);
  h_.AddI64(e.scan.stats.pedestrian_hits);
  h_.AddI64(e.scan.stats.robot_hits);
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
