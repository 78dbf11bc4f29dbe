// Baseline sensor models: the beam model multiplied over beams and an AMCL-style likelihood field.
// Source: Thrun et al., Probabilistic Robotics, Tables 6.1 and 6.3; ROS nav2_amcl likelihood field.
#pragma once

#include "core/map/distance_field.h"
#include "core/sensor_model/similarity.h"

namespace dsloc {

// p(o|s,m) = prod_j (z_hit N(scan_j; ref'_j, sigma_hit) + z_rand / range_max + z_max [no return])
// as the Markov-localization model the paper contrasts with RISF. Evaluated in logs; the scores
// are exp(log p_i - max_k log p_k) so that the largest is 1 and none underflows to NaN.
class BeamProduct final : public Similarity {
 public:
  BeamProduct(const RayCaster& caster, BeamProductParams p) : caster_(caster), p_(p) {}
  std::string_view name() const override { return "beam_product"; }
  std::vector<double> Score(const Observation& obs,
                            const std::vector<Pose2>& sensor_poses) const override;

 private:
  const RayCaster& caster_;
  BeamProductParams p_;
};

// nav2_amcl LikelihoodFieldModel: p = 1 + sum_j pz_j^3 with pz = z_hit exp(-d^2 / 2 sigma^2) +
// z_rand / range_max, d the distance of the beam end point to the nearest occupied cell (capped
// at max_distance; outside the grid counts as max_distance). No-return and invalid beams skipped.
class LikelihoodField final : public Similarity {
 public:
  LikelihoodField(const OccupancyGrid& grid, LikelihoodFieldParams p);
  std::string_view name() const override { return "likelihood_field"; }
  std::vector<double> Score(const Observation& obs,
                            const std::vector<Pose2>& sensor_poses) const override;

 private:
  const OccupancyGrid& grid_;
  DistanceField field_;
  LikelihoodFieldParams p_;
};

// P9 of the paper: w_risf * RISF + w_asf * ASF. The two scales differ (RISF ~ beams / floor, ASF
// ~ 1 / rad^2), so each is first normalised over the sample set (divided by its sum, as eta of
// eq. (1) would) and the weights then mix two distributions over the same samples.
class WeightedSum final : public Similarity {
 public:
  WeightedSum(std::unique_ptr<Similarity> a, double wa, std::unique_ptr<Similarity> b, double wb)
      : a_(std::move(a)), b_(std::move(b)), wa_(wa), wb_(wb) {}
  std::string_view name() const override { return "risf+asf"; }
  std::vector<double> Score(const Observation& obs,
                            const std::vector<Pose2>& sensor_poses) const override;

 private:
  std::unique_ptr<Similarity> a_, b_;
  double wa_, wb_;
};

}  // namespace dsloc
