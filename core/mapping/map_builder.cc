// Map building driver: predict from odometry, register, add to the reference; then HIMM.
// Source: Lee & Chung (2006) Sec. II-C.
#include "core/mapping/map_builder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/mapping/internal/beam_end.h"
#include "core/pose_graph/pose_graph_2d.h"

namespace dsloc {

std::vector<Pose2> OdometryPoses(const std::vector<MapInput>& inputs, const Pose2& initial_pose) {
  std::vector<Pose2> out;
  out.reserve(inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    out.push_back(i == 0 ? initial_pose
                         : out.back() * Between(inputs[i - 1].odometry, inputs[i].odometry));
  }
  return out;
}

OccupancyGrid GridFromPoses(const std::vector<MapInput>& inputs, const std::vector<Pose2>& poses,
                            const MapBuilderParams& p) {
  const double res = p.registrar.resolution;
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
  auto grow = [&](Vec2 q) {
    lo_x = std::min(lo_x, q.x);
    lo_y = std::min(lo_y, q.y);
    hi_x = std::max(hi_x, q.x);
    hi_y = std::max(hi_y, q.y);
  };
  std::vector<LaserScan> scans;
  scans.reserve(inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    LaserScan s = inputs[i].scan;
    for (double& r : s.ranges) {
      if (std::isfinite(r) && r > p.map_range) r = kNoReturn;
    }
    const Pose2 sensor = poses[i] * p.laser_mount;
    grow(sensor.Translation());
    for (std::size_t j = 0; j < s.ranges.size(); ++j) {
      if (!s.IsValid(j)) continue;
      grow(internal::BeamEnd(sensor, s.BeamAngle(j), s.ranges[j]));
    }
    scans.push_back(std::move(s));
  }
  if (inputs.empty()) return OccupancyGrid(1, 1, res);
  // Snap the origin to the lattice so maps of the same run share cells.
  const double ox = std::floor((lo_x - p.margin) / res) * res;
  const double oy = std::floor((lo_y - p.margin) / res) * res;
  const double wd = std::ceil((hi_x + p.margin - ox) / res);
  const double hd = std::ceil((hi_y + p.margin - oy) / res);
  const std::string too_big = GridSizeProblem(wd, hd);
  if (!too_big.empty()) throw std::invalid_argument("map build: " + too_big);
  const int w = static_cast<int>(wd);
  const int h = static_cast<int>(hd);
  Himm himm(w, h, res, {ox, oy, 0.0}, p.himm);
  for (std::size_t i = 0; i < scans.size(); ++i) himm.Integrate(poses[i] * p.laser_mount, scans[i]);
  return himm.ToGrid();
}

namespace {

// The front end's poses corrected by the pose graph of its relative poses and the loop closures.
std::vector<Pose2> CloseLoops(const std::vector<MapInput>& inputs, const std::vector<Pose2>& poses,
                              const std::vector<int>& keys, const MapBuilderParams& p, int* found) {
  std::vector<LaserScan> scans;
  scans.reserve(inputs.size());
  for (const MapInput& in : inputs) scans.push_back(in.scan);
  const std::vector<LoopClosure> loops =
      FindLoopClosures(scans, poses, keys, p.laser_mount, p.loops);
  *found = static_cast<int>(loops.size());
  std::vector<PoseConstraint> cs;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    cs.push_back({static_cast<int>(i - 1), static_cast<int>(i), Between(poses[i - 1], poses[i]),
                  p.sequence_sigma_xy, p.sequence_sigma_theta, false});
  }
  for (const LoopClosure& l : loops) {
    cs.push_back({l.anchor, l.node, l.relative, p.loop_sigma_xy, p.loop_sigma_theta, true});
  }
  if (loops.empty()) return poses;
  PoseGraphSummary summary;
  PoseGraphOptions po;
  po.robust_scale = p.loop_robust_scale;
  std::vector<Pose2> out = OptimizePoseGraph(poses, cs, po, &summary);
  return summary.usable ? out : poses;
}

}  // namespace

MapBuildResult BuildMap(const std::vector<MapInput>& inputs, const MapBuilderParams& p,
                        const MapProgress& progress) {
  MapBuildResult out;
  out.poses.reserve(inputs.size());
  ScanRegistrar registrar(p.registrar);
  const Pose2 mount_inv = p.laser_mount.Inverse();
  std::optional<Pose2> last_key;  // robot pose of the last scan added to the reference
  std::vector<int> keys;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const Pose2 predicted =
        i == 0 ? p.initial_pose
               : out.poses.back() * Between(inputs[i - 1].odometry, inputs[i].odometry);
    Pose2 pose = predicted;
    bool add = true;
    if (p.registration && i > 0) {
      const RegistrationResult r = registrar.Register(predicted * p.laser_mount, inputs[i].scan);
      if (r.registered) {
        pose = r.pose * mount_inv;
        ++out.registered;
      } else if (r.novel) {
        ++out.novel;
      } else {
        ++out.rejected;
        add = false;  // a rejected scan (e.g. a person in front of the laser) stays out of the
                      // reference, so it cannot mislead the registration of later scans
      }
    }
    out.poses.push_back(pose);
    const bool key = !last_key || Distance(pose, *last_key) >= p.keyframe_xy ||
                     AngleDistance(pose.theta, last_key->theta) >= p.keyframe_theta;
    if (p.registration && add && key) {
      registrar.Add(pose * p.laser_mount, inputs[i].scan);
      last_key = pose;
      keys.push_back(static_cast<int>(i));
    }
    if (progress) progress(static_cast<int>(i + 1), static_cast<int>(inputs.size()));
  }
  if (p.registration && p.loops.enabled && inputs.size() > 1) {
    out.poses = CloseLoops(inputs, out.poses, keys, p, &out.loop_closures);
  }
  out.grid = GridFromPoses(inputs, out.poses, p);
  if (p.extract_features) out.features = ExtractFeatureMap(out.grid);
  return out;
}

}  // namespace dsloc
