// The observation a filter update scores: the scan thinned to evenly spread beams.
// Source: nav2_amcl beam subsampling; Lee & Chung (2006) eq. (1).
#include "core/localizer/update_observation.h"

#include <algorithm>

namespace dsloc {

LaserScan EvenlySpreadBeams(const LaserScan& scan, int beams) {
  const int n = static_cast<int>(scan.ranges.size());
  if (beams <= 0 || beams >= n) return scan;
  const int step = (n - 1 + beams - 2) / std::max(1, beams - 1);  // rounded up: <= beams kept
  LaserScan out{scan.angle_min, scan.angle_increment * step, scan.range_min, scan.range_max, {}};
  out.ranges.reserve(static_cast<std::size_t>((n + step - 1) / step));
  for (int i = 0; i < n; i += step) out.ranges.push_back(scan.ranges[static_cast<std::size_t>(i)]);
  return out;
}

Observation UpdateObservation(const Observation& full, int beams) {
  Observation obs{EvenlySpreadBeams(full.scan, beams), {}, full.lines};
  obs.fan = FanOf(obs.scan);
  return obs;
}

}  // namespace dsloc
