// A robot as data: footprint, mass, drive geometry, limits, laser mounts and odometry errors.
// Source: the paper's robots (PSR1/PSR2 holonomic active-caster, Jinny differential drive).
#pragma once

#include <string>
#include <vector>

#include "core/common/pose2.h"
#include "robots/twist.h"

namespace dsloc {

enum class DriveType { kDifferential, kOmni };

// Systematic and non-systematic wheel errors. Scale factors are actual/nominal (1 = exact).
struct OdometryErrors {
  // Differential drive (UMBmark's Ed and Eb): actual radius of each wheel = nominal * scale.
  double left_wheel_scale = 1.0;
  double right_wheel_scale = 1.0;
  double wheel_base_scale = 1.0;  // actual track width / nominal
  // Omni drive: one radius scale per wheel (empty = all 1) and the wheel placement radius scale.
  std::vector<double> wheel_scales;
  double placement_radius_scale = 1.0;
  // Slip: the ground distance of a wheel differs from its rolled distance d by N(0, k^2 |d|).
  double slip_k = 0.0;            // sqrt(m)
  int encoder_ticks_per_rev = 0;  // 0 = no quantization
};

struct DriveGeometry {
  double wheel_radius = 0.1;  // m
  // Differential drive: distance between the two wheels.
  double wheel_base = 0.5;  // m
  // Omni drive: wheels at `placement_radius` from the centre, at these angles (rad, body frame),
  // each rolling tangentially (perpendicular to its radius).
  double placement_radius = 0.3;
  std::vector<double> wheel_angles;
};

struct LaserMount {
  std::string name = "front";
  Pose2 pose;                           // in base_link
  double height = 0.3;                  // m above the floor; sees fixtures taller than this
  double fov = 3.14159265358979323846;  // rad
  int beams = 181;
  double range_min = 0.02;  // m
  double range_max = 8.0;   // m
  double noise_sd = 0.01;   // m, Gaussian range noise
  double dropout = 0.0;     // probability that a beam reports no return
  double rate_hz = 10.0;
};

struct RobotDescription {
  std::string name;
  DriveType drive = DriveType::kDifferential;
  double radius = 0.3;          // m, round footprint, used when polygon is empty
  std::vector<Vec2> footprint;  // convex polygon in base_link (3..8 vertices), optional
  double mass = 50.0;           // kg
  double height = 1.2;          // m
  VelocityLimits limits;
  DriveGeometry geometry;
  OdometryErrors odometry;
  std::vector<LaserMount> lasers;
};

}  // namespace dsloc
