// Wheel-encoder odometry with systematic (radius, track) errors, slip noise and quantization.
// Source: Borenstein & Feng, "Measurement and correction of systematic odometry errors" (1996).
#include "robots/wheel_odometry.h"

#include <cmath>
#include <numbers>

#include "robots/diff_drive.h"
#include "robots/omni_drive.h"

namespace dsloc {

Pose2 IntegrateMidpoint(const Pose2& p, double dx, double dy, double dtheta) {
  const double mid = p.theta + dtheta / 2.0;
  const double c = std::cos(mid), s = std::sin(mid);
  return {p.x + c * dx - s * dy, p.y + s * dx + c * dy, NormalizeAngle(p.theta + dtheta)};
}

WheelOdometry::WheelOdometry(const RobotDescription& robot, Rng rng, Pose2 start)
    : robot_(robot), rng_(rng), pose_(start) {
  const double r = robot.geometry.wheel_radius;
  const auto& e = robot.odometry;
  if (robot.drive == DriveType::kDifferential) {
    nominal_radius_ = {r, r};
    actual_radius_ = {r * e.left_wheel_scale, r * e.right_wheel_scale};
  } else {
    const std::size_t n = robot.geometry.wheel_angles.size();
    nominal_radius_.assign(n, r);
    actual_radius_.assign(n, r);
    for (std::size_t i = 0; i < n && i < e.wheel_scales.size(); ++i) {
      actual_radius_[i] = r * e.wheel_scales[i];
    }
  }
  angle_total_.assign(nominal_radius_.size(), 0.0);
  ticks_.assign(nominal_radius_.size(), 0);
}

std::vector<double> WheelOdometry::WheelRates(const Twist& command, bool actual) const {
  const auto& radii = actual ? actual_radius_ : nominal_radius_;
  if (robot_.drive == DriveType::kDifferential) {
    const double b = robot_.geometry.wheel_base * (actual ? robot_.odometry.wheel_base_scale : 1.0);
    const WheelRates2 u = DiffInverse({radii[0], radii[1], b}, command);
    return {u.left, u.right};
  }
  const double pr =
      robot_.geometry.placement_radius * (actual ? robot_.odometry.placement_radius_scale : 1.0);
  return OmniInverse({robot_.geometry.wheel_angles, radii, pr}, command);
}

// rim_rates: metres per second of rolling at each wheel (radius already applied).
Twist WheelOdometry::BodyFromRim(const std::vector<double>& rim_rates, bool actual) const {
  if (robot_.drive == DriveType::kDifferential) {
    const double b = robot_.geometry.wheel_base * (actual ? robot_.odometry.wheel_base_scale : 1.0);
    return DiffForward({1.0, 1.0, b}, {rim_rates[0], rim_rates[1]});
  }
  const double pr =
      robot_.geometry.placement_radius * (actual ? robot_.odometry.placement_radius_scale : 1.0);
  const std::vector<double> ones(rim_rates.size(), 1.0);
  return OmniForward({robot_.geometry.wheel_angles, ones, pr}, rim_rates);
}

double WheelOdometry::Encode(std::size_t wheel, double angle) {
  const int n = robot_.odometry.encoder_ticks_per_rev;
  if (n <= 0) return angle;
  const double per_tick = 2.0 * std::numbers::pi / n;
  const double before = angle_total_[wheel];
  angle_total_[wheel] += angle;
  const long long now = static_cast<long long>(std::floor(angle_total_[wheel] / per_tick));
  const long long was = static_cast<long long>(std::floor(before / per_tick));
  ticks_[wheel] += now - was;
  return static_cast<double>(now - was) * per_tick;
}

Twist WheelOdometry::Step(const Twist& command, double dt) {
  // The motor controller uses the nominal model: these are the wheels' true rotation rates.
  const std::vector<double> rates = WheelRates(command, /*actual=*/false);
  std::vector<double> ground(rates.size()), measured(rates.size());
  const double k = robot_.odometry.slip_k;
  for (std::size_t i = 0; i < rates.size(); ++i) {
    const double rolled = rates[i] * dt * actual_radius_[i];
    const double slip = k > 0.0 ? rng_.Normal(0.0, k * std::sqrt(std::abs(rolled))) : 0.0;
    ground[i] = (rolled + slip) / dt;
    measured[i] = Encode(i, rates[i] * dt) * nominal_radius_[i];
  }
  const Twist d = BodyFromRim(measured, /*actual=*/false);  // displacement over dt
  pose_ = IntegrateMidpoint(pose_, d.vx, d.vy, d.w);
  return BodyFromRim(ground, /*actual=*/true);
}

}  // namespace dsloc
