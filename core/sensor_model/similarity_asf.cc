// ASF, the angular similarity function, eq. (4).
// Source: Lee & Chung (2006) Sec. II-B.
#include "core/sensor_model/similarity_asf.h"

#include <cmath>

namespace dsloc {

std::vector<double> Asf::Score(const Observation& obs,
                               const std::vector<Pose2>& sensor_poses) const {
  std::vector<double> out(sensor_poses.size(), 1.0);
  if (obs.lines.empty()) return out;
  std::vector<ScanLine> ref;
  for (std::size_t i = 0; i < sensor_poses.size(); ++i) {
    ref.clear();
    for (const LineFeature& f : features_.lines) {
      if (const auto l = ToSensorFrame(f, sensor_poses[i], obs.scan.range_max)) ref.push_back(*l);
    }
    double sum = 0.0;
    for (const ScanLine& s : obs.lines) {
      double best = p_.max_squared_difference;
      for (const ScanLine& r : ref) {
        const double dt = NormalizeAngle(r.theta - s.theta), dr = r.rho - s.rho;
        best = std::min(best, dt * dt + dr * dr);
      }
      sum += s.votes * best;  // eq. (4)
    }
    out[i] = 1.0 / std::max(sum, p_.floor);
  }
  return out;
}

}  // namespace dsloc
