// ASF, the angular similarity function, eq. (4): scan Hough lines against feature-map lines.
// Source: Lee & Chung (2006) Sec. II-B.
#pragma once

#include "core/sensor_model/similarity.h"

namespace dsloc {

// p(o|s,m) = 1 / sum_j votes_j ((refHT_theta_j - scanHT_theta_j)^2 + (refHT_rho_j -
// scanHT_rho_j)^2) (eq. (4)) with theta in rad and rho in m as in the paper. refHT_j is the
// feature-map line, in the sample's sensor frame, nearest to scanHT_j in that squared difference
// (capped at max_squared_difference, also used when no map line is visible). The denominator is
// floored. Without scan lines the ASF carries no information and scores every sample 1.
class Asf final : public Similarity {
 public:
  Asf(const FeatureMap& features, AsfParams p) : features_(features), p_(p) {}
  std::string_view name() const override { return "asf"; }
  std::vector<double> Score(const Observation& obs,
                            const std::vector<Pose2>& sensor_poses) const override;

 private:
  const FeatureMap& features_;
  AsfParams p_;
};

}  // namespace dsloc
