// Loads the simulation part of a scenario, validating every key.
// Source: dsloc scenario schema (scenarios/README.md).
#include "scenarios/sim_scenario.h"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/io/map_server.h"
#include "robots/robot_yaml.h"
#include "scenarios/crowd_reader.h"
#include "scenarios/place_check.h"
#include "sim/trace_format.h"
#include "sim/world_yaml.h"

namespace dsloc {

std::string DurationProblem(double seconds, int physics_hz) {
  if (!std::isfinite(seconds) || !(seconds > 0.0)) return "a finite number of seconds > 0";
  if (seconds > kMaxDurationSeconds) {
    return "at most " + FormatFixed(kMaxDurationSeconds, 0) + " s (the duration cap)";
  }
  if (std::llround(seconds * physics_hz) < 1) {
    return "at least one physics tick (" + FormatFixed(1.0 / physics_hz, 4) + " s at " +
           std::to_string(physics_hz) + " Hz)";
  }
  return "";
}

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The file named by `key` of m, resolved beside m's file; a missing one or a folder is an error
// naming the referring file and key.
std::string ReferencedFile(YamlMap& m, const std::string& key, const std::string& what) {
  const std::string path = ResolveBeside(m.file(), m.String(key));
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    m.Fail(key, "a " + what + " file, not the folder " + path);
  if (!std::filesystem::exists(path, ec)) {
    m.Fail(key, "an existing " + what + " file (" + path + ": cannot open file, no such file)");
  }
  return path;
}

}  // namespace

CrowdSpec ReadCrowd(YamlMap m) { return ReadCrowdChecked(std::move(m), nullptr); }

SimScenario ReadSimSection(YamlMap& m, const YamlPatch& robot_patch) {
  SimScenario s;
  s.file = m.file();
  s.world_file = ReferencedFile(m, "world", "world");
  s.robot_file = ReferencedFile(m, "robot", "robot");
  s.config.world = LoadWorld(s.world_file);
  YamlMap robot = LoadPatchedYaml(s.robot_file, robot_patch);
  s.config.robot = ReadRobot(robot);
  if (!s.config.world.bitmap_yaml.empty()) {
    s.config.bitmap = LoadMapServerMap(s.config.world.bitmap_yaml);
  }
  const auto start = m.Numbers("start", 3, Range::Coordinate());
  s.config.start = {start[0], start[1], NormalizeAngle(start[2] * kDeg)};
  s.config.seed = m.Seed("seed", 1);
  s.config.physics_hz = static_cast<int>(m.IntegerOr("physics_hz", 100, 10, 1000));
  s.duration = m.NumberOr("duration", 10.0, Range::Positive());
  const std::string bad_duration = DurationProblem(s.duration, s.config.physics_hz);
  if (!bad_duration.empty()) m.Fail("duration", bad_duration);
  const PlaceCheck places(s.config);
  places.Require(m, "start", {start[0], start[1]}, s.config.robot.radius);
  for (const auto& l : s.config.robot.lasers) {
    const double period = s.config.physics_hz / l.rate_hz;
    if (std::abs(period - std::round(period)) > 1e-9) {
      m.Fail("physics_hz", "a rate that every laser rate divides (laser " + l.name + ")");
    }
  }
  if (m.Has("motion")) {
    YamlMap mo = m.Map("motion");
    s.motion.loop = mo.BoolOr("loop", false);
    if (mo.MapList("segments").empty()) {
      mo.Fail("segments", "a list of at least one segment {duration, vx, vy, w_deg}");
    }
    for (YamlMap seg : mo.MapList("segments")) {
      MotionSegment ms;
      ms.duration = seg.Number("duration", Range::Positive());
      ms.twist.vx = seg.NumberOr("vx", 0.0, Range::Between(-5, 5));
      ms.twist.vy = seg.NumberOr("vy", 0.0, Range::Between(-5, 5));
      ms.twist.w = seg.NumberOr("w_deg", 0.0, Range::Between(-720, 720)) * kDeg;
      seg.Finish();
      s.motion.segments.push_back(ms);
    }
    mo.Finish();
  }
  if (m.Has("pedestrians")) s.config.crowd = ReadCrowdChecked(m.Map("pedestrians"), &places);
  return s;
}

std::vector<std::string> SimScenarioFiles(const SimScenario& s) {
  std::vector<std::string> files{s.file, s.world_file, s.robot_file};
  if (!s.config.world.bitmap_yaml.empty()) {
    for (const std::string& f : MapServerFiles(s.config.world.bitmap_yaml)) files.push_back(f);
  }
  return files;
}

SimScenario LoadSimScenario(const std::string& path) {
  YamlMap m = YamlMap::LoadFile(path);
  SimScenario s = ReadSimSection(m);
  m.Finish();
  return s;
}

}  // namespace dsloc
