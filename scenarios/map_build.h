// A map built from a map source (CARMEN log or simulated run), by scan registration + HIMM or from
// the reference poses, with trajectory error and, for simulations, agreement with the true map.
// Source: Lee & Chung (2006) Sec. II-C and Fig. 5; core/MAPPING.md.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/common/trajectory_error.h"
#include "core/mapping/map_builder.h"
#include "core/mapping/map_compare.h"
#include "scenarios/map_source.h"

namespace dsloc {

struct MapBuildOptions {
  bool original_himm = false;    // the paper's 0..15 HIMM with GRO, else the modified one
  bool reference_poses = false;  // place the scans at the reference poses (no registration)
  bool registration = true;      // false: odometry poses only
  bool loop_closure = true;      // false: the front end's poses, no pose graph
  std::string matcher = "field";
  double resolution = 0.05;  // m per cell
  // The registration's prediction: the source's odometry, or each scan's motion matched against
  // the scan before it (core/matching/scan_odometry.h). Without registration: the odometry.
  MotionSource motion = MotionSource::kAuto;
  // After registration, the source's odometry poses replace the registered ones when their map
  // holds more of its scans' end points on occupied cells (core/mapping/end_point_agreement.h).
  bool odometry_fallback = true;
  MapProgress progress;  // of the registration
};

// The two candidate trajectories of a registered build, by their maps' end-point agreement.
struct PoseChoice {
  double registered = 0.0;  // share of the end points on occupied cells, registered poses
  double odometry = 0.0;    // the same for the source's odometry poses (-1: no map, grid cap)
  bool odometry_chosen = false;
};

struct MapBuildReport {
  MapBuildResult map;
  TrajectoryError ate;                // built poses vs the reference poses
  std::optional<MapAgreement> truth;  // simulated runs: occupied cells vs the true map
  std::size_t phantom_cells = 0;      // occupied cells farther than 2 truth cells from any obstacle
  bool motion_from_scans = false;     // the registration predicted from the scans' motion
  std::optional<PoseChoice> choice;   // registered builds with the odometry fallback
};

// The map frame is the reference frame at the first scan, so that maps and trajectories compare
// with those of the reference poses directly.
MapBuildReport BuildMapFromSource(const MapSource& source, const MapBuildOptions& options);

// The built poses against the source's reference poses, one CSV row per scan:
// time_s,x,y,theta,ref_x,ref_y,ref_theta,error_m (m, rad, fixed decimals).
std::string TrajectoryCsv(const MapSource& source, const std::vector<Pose2>& poses);

}  // namespace dsloc
