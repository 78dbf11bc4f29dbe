// Fast reference ranges: per quantised orientation, the occupied runs of every parallel strip.
// Source: dsloc design, in the spirit of range_libc's CDDT (Walsh & Karaman 2018) but with exact
// run endpoints, fine orientations and sub-cell strips so long-hall errors stay small.
#pragma once

#include <cstdint>

#include "core/raycast/ray_caster.h"

namespace dsloc {

struct StripTableParams {
  int orientations = 1024;   // K orientations over [0, pi); a ray uses the nearest of 2K headings
  double strip_width = 0.5;  // cells; strip centre lines are where the runs are measured exactly
};

// Build: for each orientation phi_k = k*pi/K the grid is cut into strips of width h parallel to
// phi_k; along each strip's centre line the exact intervals [s_in, s_out] covered by occupied cells
// are stored, merged and sorted. Query: nearest heading, strip of the origin, binary search for the
// next run ahead (or behind, for headings in [pi, 2 pi)). No trigonometry, no marching.
// Error sources (measured in tests/core/raycast/ray_cast_strip_table_test.cc and
// core_ray_cast_bench): the heading is rounded by up to pi/(4K) rad (lateral offset r*pi/(4K) at
// range r) and the ray is shifted by up to h/2 cells sideways to the strip centre line; both move
// the hit point along the wall (range error ~ offset * tan(incidence)) and flip hits at silhouette
// edges.
class StripTableRayCaster final : public RayCaster {
 public:
  explicit StripTableRayCaster(const OccupancyGrid& grid, StripTableParams params = {});
  std::string_view name() const override { return "strip_table"; }
  double Range(Vec2 origin, double angle, double max_range) const override;
  std::size_t MemoryBytes() const override;
  // Sorts the rays by heading first so that each orientation's table is read while it is cached.
  std::vector<double> ScanBatch(const std::vector<Pose2>& sensor_poses,
                                const BeamFan& fan) const override;

 private:
  struct Run {
    float in;
    float out;
  };
  struct Orientation {
    double cos_phi, sin_phi, l_min;
    std::uint32_t first_strip;  // index into strip_begin_
    std::uint32_t strips;
  };
  void BuildOrientation(const OccupancyGrid& grid, int k);
  // Heading index in [0, 2K) of a grid-local angle.
  std::uint32_t HeadingIndex(double local_angle) const;
  // Range in metres from o (cell units) along heading index `heading`.
  double RangeAtHeading(Vec2 o, std::uint32_t heading, double max_range) const;

  StripTableParams params_;
  double resolution_;
  double heading_scale_;  // K / pi
  double inv_strip_width_;
  GridFrame frame_;
  std::vector<Orientation> orientations_;
  std::vector<std::uint32_t> strip_begin_;  // runs of strip j: [strip_begin_[j], strip_begin_[j+1])
  std::vector<Run> runs_;
};

}  // namespace dsloc
