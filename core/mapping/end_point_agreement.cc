// A map's agreement with its own scans: the share of end points on occupied cells.
// Source: core/MAPPING.md ("Choosing the poses").
#include "core/mapping/end_point_agreement.h"

#include <cstddef>
#include <stdexcept>

#include "core/mapping/internal/beam_end.h"

namespace dsloc {

double EndPointAgreement(const std::vector<MapInput>& inputs, const std::vector<Pose2>& poses,
                         const OccupancyGrid& grid, const Pose2& laser_mount, double map_range) {
  if (poses.size() != inputs.size()) {
    throw std::invalid_argument("EndPointAgreement: one pose per input expected");
  }
  long long points = 0, occupied = 0;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const LaserScan& s = inputs[i].scan;
    const Pose2 sensor = poses[i] * laser_mount;
    for (std::size_t j = 0; j < s.ranges.size(); ++j) {
      if (!s.IsValid(j) || s.ranges[j] > map_range) continue;
      const Vec2 end = internal::BeamEnd(sensor, s.BeamAngle(j), s.ranges[j]);
      ++points;
      if (grid.AtOrUnknown(grid.WorldToCell(end)) == Cell::kOccupied) ++occupied;
    }
  }
  return points == 0 ? 0.0 : static_cast<double>(occupied) / static_cast<double>(points);
}

}  // namespace dsloc
