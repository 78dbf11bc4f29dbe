// A map's agreement with its own scans: the share of end points on occupied cells.
// Source: core/MAPPING.md ("Choosing the poses").
#include "core/mapping/end_point_agreement.h"

#include <cmath>
#include <cstddef>
#include <stdexcept>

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
      const double a = sensor.theta + s.BeamAngle(j);
      const Vec2 end =
          sensor.Translation() + Vec2{s.ranges[j] * std::cos(a), s.ranges[j] * std::sin(a)};
      ++points;
      if (grid.AtOrUnknown(grid.WorldToCell(end)) == Cell::kOccupied) ++occupied;
    }
  }
  return points == 0 ? 0.0 : static_cast<double>(occupied) / static_cast<double>(points);
}

}  // namespace dsloc
