// Odometry motion models (prediction step of eq. (1)) for differential-drive and holonomic robots.
// Source: Thrun et al., Probabilistic Robotics, Table 5.6 (sample_motion_model_odometry) in the
// variance ("corrected") form of ROS nav2_amcl's DifferentialMotionModel and OmniMotionModel.
#pragma once

#include <variant>

#include "core/filter/sample_set.h"

namespace dsloc {

// Differential drive: rot1, trans, rot2 decomposition. Standard deviations (variance form):
//   sd_rot1  = sqrt(alpha1 rot1^2 + alpha2 trans^2)
//   sd_trans = sqrt(alpha3 trans^2 + alpha4 (rot1^2 + rot2^2))
//   sd_rot2  = sqrt(alpha1 rot2^2 + alpha2 trans^2)
// where the rotations enter the noise as the smaller of |rot| and |pi - rot| (backward driving).
struct DiffDriveNoise {
  double alpha1 = 0.2, alpha2 = 0.2, alpha3 = 0.2, alpha4 = 0.2;
};

// Holonomic drive: the odometry increment (trans along the travel bearing, strafe across it, rot).
//   sd_trans  = sqrt(alpha3 trans^2 + alpha1 rot^2)
//   sd_rot    = sqrt(alpha4 rot^2 + alpha2 trans^2)
//   sd_strafe = sqrt(alpha1 rot^2 + alpha5 trans^2)
struct OmniNoise {
  double alpha1 = 0.2, alpha2 = 0.2, alpha3 = 0.2, alpha4 = 0.2, alpha5 = 0.2;
};

using MotionModel = std::variant<DiffDriveNoise, OmniNoise>;

// One sample moved by the odometry increment odom_prev -> odom_now (both in the odom frame).
Pose2 SampleMotion(const Pose2& sample, const Pose2& odom_prev, const Pose2& odom_now,
                   const MotionModel& model, Rng& rng);

// Every sample moved independently (weights kept). Zero alphas give the exact odometry motion.
SampleSet Predict(const SampleSet& samples, const Pose2& odom_prev, const Pose2& odom_now,
                  const MotionModel& model, Rng& rng);

}  // namespace dsloc
