// Loads a RobotDescription from YAML with strict validation (unknown keys, types, ranges).
// Source: dsloc robot schema (robots/README.md).
#include "robots/robot_yaml.h"

#include <cmath>
#include <numbers>

namespace dsloc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void ReadLimits(YamlMap m, VelocityLimits& l) {
  l.max_linear = m.Number("max_linear", Range::Positive());
  l.max_angular = m.Number("max_angular", Range::Positive());
  l.max_linear_accel = m.Number("max_linear_accel", Range::Positive());
  l.max_angular_accel = m.Number("max_angular_accel", Range::Positive());
  m.Finish();
}

void ReadFootprint(YamlMap m, RobotDescription& r) {
  if (m.Has("polygon")) {
    r.footprint = m.Points("polygon", 3);
    if (r.footprint.size() > 8) m.Fail("polygon", "at most 8 vertices (a Box2D polygon)");
    double area2 = 0.0, max_r = 0.0;
    for (std::size_t i = 0; i < r.footprint.size(); ++i) {
      const Vec2 a = r.footprint[i], b = r.footprint[(i + 1) % r.footprint.size()];
      area2 += Cross(a, b);
      max_r = std::max(max_r, a.Norm());
    }
    if (!(area2 > 0.0)) m.Fail("polygon", "a counter-clockwise convex polygon");
    r.radius = max_r;
    if (r.radius > kMaxRobotRadius) {
      m.Fail("polygon", "vertices within 5 m of the centre (the robot size cap)");
    }
  } else {
    r.radius = m.Number("radius", Range{0.0, kMaxRobotRadius, true});
  }
  m.Finish();
}

void ReadWheels(YamlMap m, RobotDescription& r) {
  r.geometry.wheel_radius = m.Number("radius", Range::Positive());
  if (r.drive == DriveType::kDifferential) {
    r.geometry.wheel_base = m.Number("base", Range::Positive());
  } else {
    r.geometry.placement_radius = m.Number("placement_radius", Range::Positive());
    const std::int64_t n = m.Integer("count", 3, 8);
    const double offset = m.NumberOr("first_angle_deg", 0.0, Range::Between(-360, 360));
    r.geometry.wheel_angles.clear();
    for (std::int64_t i = 0; i < n; ++i) {
      r.geometry.wheel_angles.push_back(
          (offset + 360.0 * static_cast<double>(i) / static_cast<double>(n)) * kDeg);
    }
  }
  m.Finish();
}

void ReadOdometry(YamlMap m, RobotDescription& r) {
  auto& e = r.odometry;
  const Range scale = Range::Between(0.5, 1.5);
  e.left_wheel_scale = m.NumberOr("left_wheel_scale", 1.0, scale);
  e.right_wheel_scale = m.NumberOr("right_wheel_scale", 1.0, scale);
  e.wheel_base_scale = m.NumberOr("wheel_base_scale", 1.0, scale);
  e.placement_radius_scale = m.NumberOr("placement_radius_scale", 1.0, scale);
  if (m.Has("wheel_scales")) {
    e.wheel_scales = m.Numbers("wheel_scales", r.geometry.wheel_angles.size(), scale);
  } else {
    m.NumberOr("wheel_scales", 0.0);  // mark as known
  }
  e.slip_k = m.NumberOr("slip_k", 0.0, Range::Between(0.0, 1.0));
  e.encoder_ticks_per_rev =
      static_cast<int>(m.IntegerOr("encoder_ticks_per_rev", 0, 0, 10'000'000));
  if (r.drive == DriveType::kDifferential && m.Has("wheel_scales")) {
    m.Fail("wheel_scales", "no wheel_scales on a differential drive (use left/right_wheel_scale)");
  }
  m.Finish();
}

}  // namespace

LaserMount ReadLaserMount(YamlMap& m) {
  LaserMount l;
  l.name = m.StringOr("name", "front");
  const auto p = m.Numbers("pose", 3);
  l.pose = {p[0], p[1], NormalizeAngle(p[2] * kDeg)};
  l.height = m.NumberOr("height", 0.3, Range::Between(0.0, 10.0));
  const double fov_deg = m.NumberOr("fov_deg", 180.0, Range{0.0, 360.0, true});
  const double res_deg = m.NumberOr("resolution_deg", 1.0, Range{0.0, 10.0, true});
  const double beams = fov_deg / res_deg;
  if (beams > kMaxBeams) {
    m.Fail("resolution_deg", "at most " + std::to_string(kMaxBeams) +
                                 " beams per scan (the cap: fov_deg / resolution_deg)");
  }
  if (std::abs(beams - std::round(beams)) > 1e-6) {
    m.Fail("resolution_deg", "a value that divides fov_deg into whole steps");
  }
  l.fov = fov_deg * kDeg;
  l.beams = static_cast<int>(std::round(beams)) + (fov_deg < 360.0 ? 1 : 0);
  l.range_min = m.NumberOr("range_min", 0.02, Range::NonNegative());
  l.range_max = m.NumberOr("range_max", 8.0, Range::Positive());
  if (l.range_max <= l.range_min) m.Fail("range_max", "a value > range_min");
  l.noise_sd = m.NumberOr("noise_sd", 0.01, Range::NonNegative());
  l.dropout = m.NumberOr("dropout", 0.0, Range::Between(0.0, 1.0));
  l.rate_hz = m.NumberOr("rate_hz", 10.0, Range::Between(0.1, 100.0));
  m.Finish();
  return l;
}

RobotDescription ReadRobot(YamlMap& m) {
  RobotDescription r;
  r.name = m.String("name");
  r.drive = m.Choice("drive", {"differential", "omni"}, "differential") == "omni"
                ? DriveType::kOmni
                : DriveType::kDifferential;
  r.mass = m.Number("mass", Range::Positive());
  r.height = m.NumberOr("height", 1.2, Range::Positive());
  ReadFootprint(m.Map("footprint"), r);
  ReadLimits(m.Map("limits"), r.limits);
  ReadWheels(m.Map("wheels"), r);
  if (m.Has("odometry")) {
    ReadOdometry(m.Map("odometry"), r);
  }
  for (YamlMap& l : m.MapList("lasers")) {
    r.lasers.push_back(ReadLaserMount(l));
    const std::string& name = r.lasers.back().name;
    if (name.empty()) l.Fail("name", "a non-empty laser name");
    for (std::size_t i = 0; i + 1 < r.lasers.size(); ++i) {
      if (r.lasers[i].name == name) {
        l.Fail("name", "a name no other laser of the robot has (lasers[" + std::to_string(i) +
                           "] is '" + name + "')");
      }
    }
  }
  m.Finish();
  return r;
}

RobotDescription LoadRobot(const std::string& path) {
  YamlMap m = YamlMap::LoadFile(path);
  return ReadRobot(m);
}

}  // namespace dsloc
