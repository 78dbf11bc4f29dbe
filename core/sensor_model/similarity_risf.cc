// RISF, the range image similarity function, eq. (2)-(3).
// Source: Lee & Chung (2006) Sec. II-A.
#include "core/sensor_model/similarity_risf.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dsloc {

double RisfScanDist(const LaserScan& scan, std::size_t i) {
  const double r = scan.ranges[i];
  if (r == kNoReturn) return scan.range_max;
  if (scan.IsValid(i)) return r;
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> Risf::Score(const Observation& obs,
                                const std::vector<Pose2>& sensor_poses) const {
  const std::size_t beams = obs.scan.ranges.size();
  std::vector<double> scan_dist(beams);
  for (std::size_t j = 0; j < beams; ++j) scan_dist[j] = RisfScanDist(obs.scan, j);
  std::vector<double> out(sensor_poses.size(), 0.0);
  // Poses in chunks: the reference ranges of one chunk stay in the cache (and in the allocator's
  // free list) instead of a 1.4 MB array per update for 1000 x 181.
  constexpr std::size_t kChunk = 64;
  std::vector<Pose2> chunk;
  for (std::size_t first = 0; first < sensor_poses.size(); first += kChunk) {
    const std::size_t n = std::min(kChunk, sensor_poses.size() - first);
    chunk.assign(sensor_poses.begin() + static_cast<std::ptrdiff_t>(first),
                 sensor_poses.begin() + static_cast<std::ptrdiff_t>(first + n));
    const std::vector<double> ref = caster_.ScanBatch(chunk, obs.fan);
    for (std::size_t i = 0; i < n; ++i) {
      double sum = 0.0;
      for (std::size_t j = 0; j < beams; ++j) {
        if (std::isnan(scan_dist[j])) continue;
        const double ref_prime = std::min(ref[i * beams + j], obs.scan.range_max);  // eq. (2)
        sum += 1.0 / std::max(std::abs(scan_dist[j] - ref_prime), p_.floor);        // eq. (3)
      }
      out[first + i] = sum;
    }
  }
  return out;
}

}  // namespace dsloc
