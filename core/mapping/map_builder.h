// Offline map building: scan registration against all previous scans, then HIMM, then the
// feature map. Source: Lee & Chung (2006) Sec. II-C and Fig. 5.
#pragma once

#include <functional>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"
#include "core/features/feature_map.h"
#include "core/map/occupancy_grid.h"
#include "core/mapping/himm.h"
#include "core/mapping/loop_closure.h"
#include "core/mapping/scan_registration.h"

namespace dsloc {

// One recorded step: the robot's odometry pose and the scan taken there.
struct MapInput {
  Pose2 odometry;
  LaserScan scan;
};

struct MapBuilderParams {
  bool registration = true;  // false: poses from odometry only
  RegistrationParams registrar;
  HimmParams himm = ModifiedHimm();
  Pose2 laser_mount;   // laser frame in the robot frame
  Pose2 initial_pose;  // map-frame robot pose of the first scan
  // Key scans: a registered scan joins the reference only once the robot has moved this far
  // since the last scan that joined it, so certainty counts distinct viewpoints (a person walking
  // by is hit once, then carved) whatever the scan rate. Every scan is registered and mapped.
  double keyframe_xy = 0.2;     // m
  double keyframe_theta = 0.1;  // rad
  double map_range = 30.0;      // m, longer readings are not mapped
  double margin = 1.0;          // m around the mapped end points
  bool extract_features = true;
  // Pose graph after the front end: every scan a pose, consecutive scans joined by the front
  // end's relative pose (sigma_xy per axis, sigma_theta), loop closures robustly (core/pose_graph).
  LoopClosureParams loops;
  double sequence_sigma_xy = 0.03;      // m
  double sequence_sigma_theta = 0.005;  // rad
  double loop_sigma_xy = 0.05;          // m
  double loop_sigma_theta = 0.01;       // rad
  double loop_robust_scale = 1.0;       // sigmas, of the closures' Cauchy loss
};

struct MapBuildResult {
  std::vector<Pose2> poses;  // corrected robot poses, one per input
  OccupancyGrid grid{1, 1, 0.05};
  FeatureMap features;
  int registered = 0;     // scans whose registration was accepted
  int rejected = 0;       // scans whose match was rejected (prediction kept, not added)
  int novel = 0;          // scans seeing mostly unmapped space (prediction kept, added)
  int loop_closures = 0;  // constraints found by the loop closure search
};

// Progress callback: (scans done, total).
using MapProgress = std::function<void(int, int)>;

// The robot poses of registration: pose_t = registered(pose_{t-1} * (odo_{t-1}^-1 odo_t)).
MapBuildResult BuildMap(const std::vector<MapInput>& inputs, const MapBuilderParams& params,
                        const MapProgress& progress = {});

// The grid of scans placed at the given robot poses (HIMM over the end points' bounding box).
OccupancyGrid GridFromPoses(const std::vector<MapInput>& inputs, const std::vector<Pose2>& poses,
                            const MapBuilderParams& params);

// Odometry re-anchored so that the first pose is params.initial_pose.
std::vector<Pose2> OdometryPoses(const std::vector<MapInput>& inputs, const Pose2& initial_pose);

}  // namespace dsloc
