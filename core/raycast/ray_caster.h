// The reference-range interface (refDist of eq. (2)): ranges from a pose to the first occupied
// cell. Source: Lee & Chung (2006) Sec. II-A; implementations: exact DDA, distance-field marching,
// strips.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"
#include "core/map/occupancy_grid.h"

namespace dsloc {

// Beams of one scan: angle_min + i * angle_increment in the sensor frame, i < count.
struct BeamFan {
  double angle_min = 0.0;
  double angle_increment = 0.0;
  int count = 0;
  double max_range = 0.0;  // m
};

// The beams of `scan`: its angles, its beam count and its range_max.
inline BeamFan FanOf(const LaserScan& scan) {
  return {scan.angle_min, scan.angle_increment, static_cast<int>(scan.ranges.size()),
          scan.range_max};
}

// Common semantics of every method: a ray stops at the first occupied cell (free and unknown cells
// are transparent, the space outside the grid is empty); the range is the distance from the
// origin to where the ray enters that cell; +inf (kNoReturn) when no hit lies within max_range.
// An origin inside an occupied cell gives 0. An origin outside the grid still sees the grid.
class RayCaster {
 public:
  virtual ~RayCaster() = default;
  virtual std::string_view name() const = 0;
  // origin and angle are in the map frame.
  virtual double Range(Vec2 origin, double angle, double max_range) const = 0;
  // Bytes of precomputed tables held by the method (excluding the grid itself).
  virtual std::size_t MemoryBytes() const = 0;

  // Every beam of `fan` from every pose: entry i * fan.count + j is beam j of pose i. Methods may
  // reorder the work for cache locality; results equal Range() of each beam, up to the rounding
  // of the beam direction where a method says so.
  virtual std::vector<double> ScanBatch(const std::vector<Pose2>& sensor_poses,
                                        const BeamFan& fan) const {
    const std::size_t beams = static_cast<std::size_t>(std::max(fan.count, 0));
    std::vector<double> out(sensor_poses.size() * beams);
    for (std::size_t i = 0; i < sensor_poses.size(); ++i) {
      const Pose2& p = sensor_poses[i];
      for (std::size_t j = 0; j < beams; ++j) {
        const double a = p.theta + fan.angle_min + static_cast<double>(j) * fan.angle_increment;
        out[i * beams + j] = Range(p.Translation(), a, fan.max_range);
      }
    }
    return out;
  }

  // All beams of `fan` from `sensor_pose` (map frame): ScanBatch of the one pose.
  std::vector<double> Scan(const Pose2& sensor_pose, const BeamFan& fan) const {
    return ScanBatch({sensor_pose}, fan);
  }
};

// Map-frame points to grid-local cell units (cell (i, j) spans [i, i+1) x [j, j+1)).
class GridFrame {
 public:
  explicit GridFrame(const OccupancyGrid& g)
      : c_(std::cos(g.origin().theta)),
        s_(std::sin(g.origin().theta)),
        ox_(g.origin().x),
        oy_(g.origin().y),
        theta_(g.origin().theta),
        inv_res_(1.0 / g.resolution()) {}
  Vec2 ToCells(Vec2 p) const {
    const double dx = p.x - ox_, dy = p.y - oy_;
    return {(c_ * dx + s_ * dy) * inv_res_, (-s_ * dx + c_ * dy) * inv_res_};
  }
  double ToLocalAngle(double map_angle) const { return map_angle - theta_; }
  double inv_res() const { return inv_res_; }

 private:
  double c_, s_, ox_, oy_, theta_, inv_res_;
};

// The parameter interval [t0, t1] of a ray inside a box.
struct RaySpan {
  double t0 = 0.0;
  double t1 = 0.0;
};

// Clips the ray o + t*d, t in [0, t_max], to the box [0, w] x [0, h]; nullopt if it misses.
inline std::optional<RaySpan> ClipRayToBox(Vec2 o, Vec2 d, double t_max, double w, double h) {
  RaySpan span{0.0, t_max};
  const double hi[2] = {w, h}, oo[2] = {o.x, o.y}, dd[2] = {d.x, d.y};
  for (int a = 0; a < 2; ++a) {
    if (dd[a] == 0.0) {
      if (oo[a] < 0.0 || oo[a] >= hi[a]) return std::nullopt;
      continue;
    }
    double ta = -oo[a] / dd[a], tb = (hi[a] - oo[a]) / dd[a];
    if (ta > tb) std::swap(ta, tb);
    span.t0 = std::max(span.t0, ta);
    span.t1 = std::min(span.t1, tb);
  }
  if (span.t0 > span.t1) return std::nullopt;
  return span;
}

// Builds a caster by name: "exact" (cell DDA), "marching" (distance-field ray marching, the
// range_libc RM baseline), "strip_table" (heading-quantised strips) or "range_image" (the fast
// method: stored hit faces, exact range to them). Throws std::invalid_argument.
std::unique_ptr<RayCaster> MakeRayCaster(std::string_view name, const OccupancyGrid& grid);

}  // namespace dsloc
