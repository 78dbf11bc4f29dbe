// Loop closures of a map build: key scans matched against submaps of earlier key scans near them.
// Source: Hess, Kohler, Rapp & Andor (2016), "Real-time loop closure in 2D LIDAR SLAM", Sec. V.
#pragma once

#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"
#include "core/mapping/scan_match_field.h"

namespace dsloc {

struct LoopClosureParams {
  bool enabled = true;
  int submap_keys = 10;          // consecutive key scans per submap
  double search_radius = 5.0;    // m: submaps whose anchor lies this close to a key scan are tried
  int min_key_gap = 30;          // key scans between a submap's last one and the key scan matched
  int every_key = 3;             // every n-th key scan looks for closures
  double min_inliers = 0.6;      // share of end points within inlier_distance at the match
  double inlier_distance = 0.1;  // m
  double resolution = 0.05;      // m, submap lattice
  double max_range = 20.0;       // m, longer readings are not used
  int beam_stride = 2;
  FieldMatchParams match = WideMatch();

  static FieldMatchParams WideMatch() {
    FieldMatchParams m;
    m.search_xy = 1.0;
    m.search_theta = 0.3;
    return m;
  }
};

// "Scan `node` lies at `relative` in the frame of scan `anchor`" (robot poses).
struct LoopClosure {
  int anchor = 0;
  int node = 0;
  Pose2 relative;
  double inlier_fraction = 0.0;
};

// keys: indices of the key scans in `scans`, ascending; poses: the front end's robot poses of all
// scans; laser_mount: laser frame in the robot frame. A submap is the end points of submap_keys
// consecutive key scans placed by the front end's poses relative to its first (the anchor).
std::vector<LoopClosure> FindLoopClosures(const std::vector<LaserScan>& scans,
                                          const std::vector<Pose2>& poses,
                                          const std::vector<int>& keys, const Pose2& laser_mount,
                                          const LoopClosureParams& params);

}  // namespace dsloc
