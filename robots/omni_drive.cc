// Holonomic omnidirectional kinematics: body twist <-> wheel rates for N tangential wheels.
// Source: standard omni-wheel platform model; least squares through Eigen's QR.
#include "robots/omni_drive.h"

#include <Eigen/Dense>
#include <cmath>

namespace dsloc {
namespace {

Eigen::MatrixXd Jacobian(const OmniGeometry& g) {
  Eigen::MatrixXd j(static_cast<Eigen::Index>(g.angles.size()), 3);
  for (std::size_t i = 0; i < g.angles.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    j(r, 0) = -std::sin(g.angles[i]);
    j(r, 1) = std::cos(g.angles[i]);
    j(r, 2) = g.placement_radius;
  }
  return j;
}

}  // namespace

std::vector<double> OmniInverse(const OmniGeometry& g, const Twist& t) {
  const Eigen::VectorXd rim = Jacobian(g) * Eigen::Vector3d(t.vx, t.vy, t.w);
  std::vector<double> out(g.angles.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = rim(static_cast<Eigen::Index>(i)) / g.radii[i];
  return out;
}

Twist OmniForward(const OmniGeometry& g, const std::vector<double>& rates) {
  Eigen::VectorXd rim(static_cast<Eigen::Index>(rates.size()));
  for (std::size_t i = 0; i < rates.size(); ++i) {
    rim(static_cast<Eigen::Index>(i)) = rates[i] * g.radii[i];
  }
  const Eigen::Vector3d v = Jacobian(g).colPivHouseholderQr().solve(rim);
  return {v(0), v(1), v(2)};
}

}  // namespace dsloc
