// A map built from a map source, with its trajectory error and truth agreement.
// Source: Lee & Chung (2006) Sec. II-C and Fig. 5; core/MAPPING.md.
#include "scenarios/map_build.h"

#include <stdexcept>

#include "core/mapping/end_point_agreement.h"
#include "core/matching/scan_odometry.h"
#include "sim/trace_format.h"

namespace dsloc {
namespace {

// The inputs with each scan's odometry replaced by the scans' own (ScanOdometry without a map).
std::vector<MapInput> WithMotionFromScans(std::vector<MapInput> inputs, const Pose2& laser_mount) {
  ScanOdometry odometry(laser_mount);
  for (MapInput& in : inputs) in.odometry = odometry.Next(in.scan, std::nullopt);
  return inputs;
}

// Replaces the registered poses and map by the odometry's when its map agrees better with its
// scans (a tie keeps the registration). An odometry whose map outgrows the grid cap loses.
PoseChoice ChoosePoses(const MapSource& src, const MapBuilderParams& p, MapBuildResult* map) {
  PoseChoice c;
  c.registered = EndPointAgreement(src.inputs, map->poses, map->grid, p.laser_mount, p.map_range);
  std::vector<Pose2> odometry = OdometryPoses(src.inputs, p.initial_pose);
  std::optional<OccupancyGrid> grid;
  try {
    grid = GridFromPoses(src.inputs, odometry, p);
  } catch (const std::invalid_argument&) {
    c.odometry = -1.0;
    return c;
  }
  c.odometry = EndPointAgreement(src.inputs, odometry, *grid, p.laser_mount, p.map_range);
  if (c.odometry > c.registered) {
    c.odometry_chosen = true;
    map->poses = std::move(odometry);
    map->grid = std::move(*grid);
    map->features = p.extract_features ? ExtractFeatureMap(map->grid) : FeatureMap{};
  }
  return c;
}

}  // namespace

MapBuildReport BuildMapFromSource(const MapSource& src, const MapBuildOptions& o) {
  MapBuilderParams p;
  p.himm = o.original_himm ? OriginalHimm() : ModifiedHimm();
  p.registrar.resolution = o.resolution;
  p.registrar.matcher = o.matcher;
  p.laser_mount = src.laser_mount;
  p.initial_pose = src.reference.front();
  p.registration = o.registration && !o.reference_poses;
  p.loops.enabled = o.loop_closure;
  p.loops.resolution = o.resolution;
  MapBuildReport out;
  if (o.reference_poses) {
    out.map.poses = src.reference;
    out.map.grid = GridFromPoses(src.inputs, out.map.poses, p);
  } else {
    out.motion_from_scans = p.registration && MotionFromScans(src, o.motion);
    out.map = out.motion_from_scans
                  ? BuildMap(WithMotionFromScans(src.inputs, src.laser_mount), p, o.progress)
                  : BuildMap(src.inputs, p, o.progress);
    if (p.registration && o.odometry_fallback) out.choice = ChoosePoses(src, p, &out.map);
  }
  out.ate = CompareTrajectories(out.map.poses, src.reference);
  if (src.truth) {
    out.truth = CompareOccupied(out.map.grid, *src.truth);
    out.phantom_cells =
        out.truth->built_occupied - CompareOccupied(out.map.grid, *src.truth, 2).built_matched;
  }
  return out;
}

std::string TrajectoryCsv(const MapSource& src, const std::vector<Pose2>& poses) {
  std::string csv = "time_s,x,y,theta,ref_x,ref_y,ref_theta,error_m\n";
  for (std::size_t i = 0; i < poses.size() && i < src.reference.size(); ++i) {
    const Pose2& a = poses[i];
    const Pose2& b = src.reference[i];
    csv += FormatFixed(src.times[i], 3) + "," + FormatFixed(a.x, 4) + "," + FormatFixed(a.y, 4) +
           "," + FormatFixed(a.theta, 5) + "," + FormatFixed(b.x, 4) + "," + FormatFixed(b.y, 4) +
           "," + FormatFixed(b.theta, 5) + "," + FormatFixed(Distance(a, b), 4) + "\n";
  }
  return csv;
}

}  // namespace dsloc
