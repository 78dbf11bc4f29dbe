// Synthetic laser scans for tests and benchmarks: exact ray casting plus Gaussian noise.
// Source: dsloc synthetic inputs; scans follow sensor_msgs/LaserScan semantics (+inf = no return).
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/random.h"
#include "core/raycast/ray_cast_exact.h"

namespace dsloc {

inline LaserScan PaperScanGeometry() {
  LaserScan s;
  s.angle_min = -std::numbers::pi / 2;
  s.angle_increment = std::numbers::pi / 180.0;
  s.range_min = 0.05;
  s.range_max = 25.0;
  s.ranges.assign(181, kNoReturn);
  return s;
}

// The scan seen from sensor_pose in `world` (exact ranges, +N(0, noise_sd^2) on each return).
inline LaserScan SimulateScan(const OccupancyGrid& world, const Pose2& sensor_pose, double noise_sd,
                              Rng& rng) {
  LaserScan s = PaperScanGeometry();
  const ExactRayCaster c(world);
  s.ranges = c.Scan(sensor_pose, FanOf(s));
  for (double& r : s.ranges) {
    if (std::isfinite(r)) r = std::max(s.range_min, r + noise_sd * rng.Normal());
  }
  return s;
}

}  // namespace dsloc
