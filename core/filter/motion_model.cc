// Odometry motion models (prediction step of eq. (1)) for differential-drive and holonomic robots.
// Source: Thrun et al., Probabilistic Robotics, Table 5.6; nav2_amcl motion models (variance form).
#include "core/filter/motion_model.h"

#include <cmath>
#include <numbers>

namespace dsloc {
namespace {

constexpr double kPi = std::numbers::pi;

// Rotation magnitude used for the noise: driving backwards is not a half turn.
double NoiseRotation(double rot) {
  return std::min(std::abs(NormalizeAngle(rot)), std::abs(NormalizeAngle(rot - kPi)));
}

Pose2 SampleDiff(const Pose2& s, const Pose2& prev, const Pose2& now, const DiffDriveNoise& a,
                 Rng& rng) {
  const double dx = now.x - prev.x, dy = now.y - prev.y;
  const double trans = std::hypot(dx, dy);
  const double rot1 = trans < 0.01 ? 0.0 : NormalizeAngle(std::atan2(dy, dx) - prev.theta);
  const double rot2 = NormalizeAngle(now.theta - prev.theta - rot1);
  const double r1 = NoiseRotation(rot1), r2 = NoiseRotation(rot2);
  const double sd_rot1 = std::sqrt(a.alpha1 * r1 * r1 + a.alpha2 * trans * trans);
  const double sd_trans = std::sqrt(a.alpha3 * trans * trans + a.alpha4 * (r1 * r1 + r2 * r2));
  const double sd_rot2 = std::sqrt(a.alpha1 * r2 * r2 + a.alpha2 * trans * trans);
  const double rot1_hat = rot1 - sd_rot1 * rng.Normal();
  const double trans_hat = trans - sd_trans * rng.Normal();
  const double rot2_hat = rot2 - sd_rot2 * rng.Normal();
  return {s.x + trans_hat * std::cos(s.theta + rot1_hat),
          s.y + trans_hat * std::sin(s.theta + rot1_hat),
          NormalizeAngle(s.theta + rot1_hat + rot2_hat)};
}

Pose2 SampleOmni(const Pose2& s, const Pose2& prev, const Pose2& now, const OmniNoise& a,
                 Rng& rng) {
  const double dx = now.x - prev.x, dy = now.y - prev.y;
  const double trans = std::hypot(dx, dy);
  const double rot = NormalizeAngle(now.theta - prev.theta);
  const double sd_trans = std::sqrt(a.alpha3 * trans * trans + a.alpha1 * rot * rot);
  const double sd_rot = std::sqrt(a.alpha4 * rot * rot + a.alpha2 * trans * trans);
  const double sd_strafe = std::sqrt(a.alpha1 * rot * rot + a.alpha5 * trans * trans);
  // Travel bearing relative to the robot, applied in the sample's own heading.
  const double bearing =
      (trans > 0.0 ? NormalizeAngle(std::atan2(dy, dx) - prev.theta) : 0.0) + s.theta;
  const double trans_hat = trans + sd_trans * rng.Normal();
  const double rot_hat = rot + sd_rot * rng.Normal();
  const double strafe_hat = sd_strafe * rng.Normal();
  const double c = std::cos(bearing), sn = std::sin(bearing);
  return {s.x + trans_hat * c - strafe_hat * sn, s.y + trans_hat * sn + strafe_hat * c,
          NormalizeAngle(s.theta + rot_hat)};
}

}  // namespace

Pose2 SampleMotion(const Pose2& sample, const Pose2& odom_prev, const Pose2& odom_now,
                   const MotionModel& model, Rng& rng) {
  if (const auto* d = std::get_if<DiffDriveNoise>(&model)) {
    return SampleDiff(sample, odom_prev, odom_now, *d, rng);
  }
  return SampleOmni(sample, odom_prev, odom_now, std::get<OmniNoise>(model), rng);
}

SampleSet Predict(const SampleSet& samples, const Pose2& odom_prev, const Pose2& odom_now,
                  const MotionModel& model, Rng& rng) {
  SampleSet out = samples;
  for (Sample& s : out) s.pose = SampleMotion(s.pose, odom_prev, odom_now, model, rng);
  return out;
}

}  // namespace dsloc
