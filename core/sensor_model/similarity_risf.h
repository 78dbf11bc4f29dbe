// RISF, the range image similarity function, eq. (2)-(3).
// Source: Lee & Chung (2006) Sec. II-A.
#pragma once

#include "core/sensor_model/similarity.h"

namespace dsloc {

// p(o|s,m) = sum_j 1 / max(|scanDist_j - refDist'_j|, floor)                        eq. (3)
// refDist'_j (eq. (2)) is the reference range seen through the laser model: a ray with no hit
// within range_max reads range_max, like a no-return reading (+inf) of the scan does. So a
// no-return beam agrees with a reference without a hit and disagrees with a near wall by
// (range_max - refDist). Invalid readings (NaN, below range_min) are skipped.
class Risf final : public Similarity {
 public:
  Risf(const RayCaster& caster, RisfParams p) : caster_(caster), p_(p) {}
  std::string_view name() const override { return "risf"; }
  std::vector<double> Score(const Observation& obs,
                            const std::vector<Pose2>& sensor_poses) const override;

 private:
  const RayCaster& caster_;
  RisfParams p_;
};

// scanDist of beam i as eq. (3) uses it: valid reading, range_max for no return, NaN to skip.
double RisfScanDist(const LaserScan& scan, std::size_t i);

}  // namespace dsloc
