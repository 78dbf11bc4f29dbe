// Exact reference ranges: cell-by-cell grid traversal (DDA) to the first occupied cell.
// Source: Amanatides & Woo, "A Fast Voxel Traversal Algorithm for Ray Tracing" (Eurographics 1987).
#pragma once

#include <vector>

#include "core/raycast/occupancy_mask.h"
#include "core/raycast/ray_caster.h"

namespace dsloc {

// Visits every cell the ray crosses, in order; the range is the ray parameter at which the first
// occupied cell is entered. Error: none beyond floating point (this is the reference).
class ExactRayCaster final : public RayCaster {
 public:
  explicit ExactRayCaster(const OccupancyGrid& grid);
  std::string_view name() const override { return "exact"; }
  double Range(Vec2 origin, double angle, double max_range) const override;
  std::size_t MemoryBytes() const override { return mask_.MemoryBytes(); }
  // Range() of every beam (the same angle sums, the same ranges bit for bit), the walks run in
  // batches (eight per AVX-512 register where the CPU has it).
  std::vector<double> ScanBatch(const std::vector<Pose2>& sensor_poses,
                                const BeamFan& fan) const override;

 private:
  double resolution_;
  GridFrame frame_;
  OccupancyMask mask_;
};

}  // namespace dsloc
