// Loop closure search: submap grids, their distance fields, wide branch-and-bound matches.
// Source: core/mapping/loop_closure.h.
#include "core/mapping/loop_closure.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/map/occupancy_grid.h"
#include "core/mapping/reference_field.h"

namespace dsloc {
namespace {

constexpr double kFieldCap = 0.5;  // m

std::vector<Vec2> EndPoints(const LaserScan& s, int stride, double max_range) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < s.ranges.size(); i += static_cast<std::size_t>(std::max(stride, 1))) {
    if (!s.IsValid(i) || s.ranges[i] > max_range) continue;
    const double a = s.BeamAngle(i);
    out.push_back({s.ranges[i] * std::cos(a), s.ranges[i] * std::sin(a)});
  }
  return out;
}

// The end points of the submap's scans in the anchor's frame, as an occupancy grid with a margin
// of the search window around them.
OccupancyGrid SubmapGrid(const std::vector<std::vector<Vec2>>& points_in_anchor, double res,
                         double margin) {
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
  for (const auto& scan : points_in_anchor) {
    for (const Vec2& q : scan) {
      lo_x = std::min(lo_x, q.x);
      lo_y = std::min(lo_y, q.y);
      hi_x = std::max(hi_x, q.x);
      hi_y = std::max(hi_y, q.y);
    }
  }
  if (!(lo_x <= hi_x)) return OccupancyGrid(1, 1, res);
  const double ox = std::floor((lo_x - margin) / res) * res;
  const double oy = std::floor((lo_y - margin) / res) * res;
  const int w = static_cast<int>(std::ceil((hi_x + margin - ox) / res));
  const int h = static_cast<int>(std::ceil((hi_y + margin - oy) / res));
  OccupancyGrid g(w, h, res, {ox, oy, 0.0}, Cell::kFree);
  for (const auto& scan : points_in_anchor) {
    for (const Vec2& q : scan) {
      g.Set({static_cast<int>(std::floor((q.x - ox) / res)),
             static_cast<int>(std::floor((q.y - oy) / res))},
            Cell::kOccupied);
    }
  }
  return g;
}

}  // namespace

std::vector<LoopClosure> FindLoopClosures(const std::vector<LaserScan>& scans,
                                          const std::vector<Pose2>& poses,
                                          const std::vector<int>& keys, const Pose2& laser_mount,
                                          const LoopClosureParams& p) {
  std::vector<LoopClosure> out;
  if (!p.enabled || p.submap_keys < 1) return out;
  const Pose2 mount_inv = laser_mount.Inverse();
  std::vector<std::vector<Vec2>> key_points(keys.size());  // sensor frame
  for (std::size_t k = 0; k < keys.size(); ++k) {
    key_points[k] = EndPoints(scans[static_cast<std::size_t>(keys[k])], p.beam_stride, p.max_range);
  }
  const std::size_t size = static_cast<std::size_t>(p.submap_keys);
  const std::size_t gap = static_cast<std::size_t>(std::max(p.min_key_gap, 1));
  const std::size_t every = static_cast<std::size_t>(std::max(p.every_key, 1));
  for (std::size_t first = 0; first + size <= keys.size(); first += size) {
    const std::size_t last = first + size - 1;
    const Pose2& anchor = poses[static_cast<std::size_t>(keys[first])];
    // The key scans that may close a loop with this submap: min_key_gap or more key scans after
    // its last, every every_key-th of them, within search_radius of the anchor by the front end.
    std::vector<std::size_t> queries;
    for (std::size_t k = last + gap; k < keys.size(); k += every) {
      if (Distance(poses[static_cast<std::size_t>(keys[k])], anchor) <= p.search_radius) {
        queries.push_back(k);
      }
    }
    if (queries.empty()) continue;
    std::vector<std::vector<Vec2>> in_anchor;
    for (std::size_t k = first; k <= last; ++k) {
      const Pose2 sensor = Between(anchor, poses[static_cast<std::size_t>(keys[k])]) * laser_mount;
      std::vector<Vec2> pts;
      for (const Vec2& q : key_points[k]) pts.push_back(sensor * q);
      in_anchor.push_back(std::move(pts));
    }
    const OccupancyGrid grid = SubmapGrid(in_anchor, p.resolution, p.match.search_xy + 1.0);
    const ReferenceField field(grid, kFieldCap, PyramidLevelsFor(p.match, p.resolution));
    for (const std::size_t k : queries) {
      const std::vector<Vec2>& pts = key_points[k];
      if (pts.empty()) continue;
      const int node = keys[k];
      const Pose2 predicted = Between(anchor, poses[static_cast<std::size_t>(node)]) * laser_mount;
      const FieldMatch m = MatchOnField(field, pts, predicted, p.match);
      int inliers = 0;
      for (const Vec2& q : pts)
        inliers += field.At(m.pose * q).distance < p.inlier_distance ? 1 : 0;
      const double share = static_cast<double>(inliers) / static_cast<double>(pts.size());
      if (share < p.min_inliers) continue;
      out.push_back({keys[first], node, m.pose * mount_inv, share});
    }
  }
  return out;
}

}  // namespace dsloc
