// Odometry from the laser alone: each scan matched against the map around the robot's last
// estimate, or against the scan before it. Source: Hess et al. (2016) branch and bound (Sec. V).
#pragma once

#include <optional>

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"
#include "core/map/occupancy_grid.h"
#include "core/matching/global_scan_matcher.h"

namespace dsloc {

// The search window holds the largest motion between two scans the odometry can follow.
struct ScanOdometryParams {
  double window_xy = 3.5;     // m, each axis, in (0, 10]
  double window_theta = 1.4;  // rad, in (0, pi]
  int max_points = 90;        // scan points matched, in [1, 10000]
};

// Throws std::invalid_argument naming the key for non-finite or out-of-range values.
void ValidateScanOdometryParams(const ScanOdometryParams& p);

// The robot's motion from the pose of `before` to that of `after`, seen from `before`: `after`
// matched against `before`'s end points (up to 25 m, on the score grid's cells) within the
// window; none when nothing matches (e.g. a scan without returns).
std::optional<Pose2> MotionBetweenScans(const LaserScan& before, const LaserScan& after,
                                        const Pose2& laser_in_base,
                                        const ScanOdometryParams& p = {});

class ScanOdometry {
 public:
  ScanOdometry(const OccupancyGrid& map, const Pose2& laser_in_base,
               const ScanOdometryParams& p = {});
  // Without a map: every motion from the previous scan (Next's estimate must be empty).
  explicit ScanOdometry(const Pose2& laser_in_base, const ScanOdometryParams& p = {});

  // The odometry pose at `scan` (the first scan: the origin): the pose at the previous scan
  // moved by the motion between the two. With `estimate` (the robot's pose at the previous scan)
  // the scan is matched against the map within the window around it, and the motion takes the
  // estimate to the match; without, the scan is matched against the previous scan's end points
  // (MotionBetweenScans) within the window. No match: no motion. Throws std::logic_error for an
  // estimate when there is no map.
  Pose2 Next(const LaserScan& scan, const std::optional<Pose2>& estimate);

 private:
  ScanOdometryParams p_;
  Pose2 laser_in_base_;
  std::optional<GlobalScanMatcher> map_matcher_;
  std::optional<LaserScan> previous_;
  Pose2 odometry_;
};

}  // namespace dsloc
