// Map inputs from CARMEN logs (raw ODOM interpolated, FLASER reference poses) or a sim scenario.
// Source: CARMEN log format; sim/simulation.h ScanEvents.
#include "scenarios/map_source.h"

#include <cmath>

#include "core/io/carmen_log.h"
#include "core/io/input_error.h"
#include "scenarios/sim_scenario.h"
#include "sim/simulation.h"

namespace dsloc {
namespace {

bool EndsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

bool IsSimScenario(const std::string& path) {
  return EndsWith(path, ".yaml") || EndsWith(path, ".yml");
}

MapSource FromSim(const std::string& path) {
  const SimScenario s = LoadSimScenario(path);
  Simulation sim(s.config);
  MapSource out;
  if (!s.config.robot.lasers.empty()) out.laser_mount = s.config.robot.lasers.front().pose;
  out.drive = s.config.robot.drive;
  const auto total = static_cast<std::int64_t>(std::llround(s.duration * sim.physics_hz()));
  while (sim.tick() < total) {
    sim.Command(s.motion.At(sim.time()));
    for (const ScanEvent& e : sim.Step()) {
      if (e.laser != 0) continue;
      out.inputs.push_back({e.odometry_pose, e.scan.scan});
      out.reference.push_back(e.true_pose);
      out.times.push_back(sim.time());
    }
  }
  if (out.inputs.empty()) {
    throw InputError(path +
                     ": the run gives no laser scans (expected a robot with a laser and a "
                     "duration of at least one scan period)");
  }
  out.truth = sim.world().Rasterize(0.05, 0.5);
  return out;
}

MapSource FromLog(const std::string& path, const CarmenReadOptions& opt) {
  const CarmenLog log = ReadCarmenLog(path, opt);
  if (log.scans.empty()) throw InputError(path + ": no laser scans in the log");
  MapSource out;
  out.drive = kCarmenLogDrive;
  out.skipped_lines = log.skipped_lines;
  out.laser_mount = log.laser_mount;
  out.log_report = log.report;
  const Pose2 mount_inverse = log.laser_mount.Inverse();
  for (const CarmenScan& s : log.scans) {
    out.inputs.push_back({s.odometry, s.scan});
    out.reference.push_back(s.laser_pose * mount_inverse);
    out.times.push_back(s.timestamp - log.scans.front().timestamp);
  }
  return out;
}

}  // namespace

MapSource LoadMapSource(const std::string& path, const CarmenReadOptions& log_options) {
  if (IsSimScenario(path)) return FromSim(path);
  return FromLog(path, log_options);
}

MapSource LoadMapSource(const std::string& path, bool skip_malformed) {
  CarmenReadOptions o;
  o.skip_malformed = skip_malformed;
  return LoadMapSource(path, o);
}

DriveType MapSourceDrive(const std::string& path) {
  if (IsSimScenario(path)) return LoadSimScenario(path).config.robot.drive;
  return kCarmenLogDrive;
}

std::vector<std::string> MapSourceFiles(const std::string& path) {
  if (IsSimScenario(path)) return SimScenarioFiles(LoadSimScenario(path));
  return {path};
}

bool MotionFromScans(const MapSource& source, MotionSource choice) {
  return choice == MotionSource::kScans || (choice == MotionSource::kAuto && source.log_report &&
                                            !source.log_report->odometry.usable);
}

}  // namespace dsloc
