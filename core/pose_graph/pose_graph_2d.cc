// 2D pose graph by Ceres: one residual block per constraint, poses as (x, y, theta) blocks.
// Source: Grisetti et al. (2010) eq. (30)-(31), the error of a relative-pose constraint.
#include "core/pose_graph/pose_graph_2d.h"

#include <ceres/ceres.h>

#include <cmath>
#include <memory>
#include <stdexcept>

namespace dsloc {
namespace {

// e_ij = ( R_i^T (t_j - t_i) - z_t ) / sigma_xy,  ( theta_j - theta_i - z_theta ) / sigma_theta,
// the heading difference wrapped into (-pi, pi].
class RelativePoseError {
 public:
  RelativePoseError(const Pose2& z, double sigma_xy, double sigma_theta)
      : z_(z), inv_xy_(1.0 / sigma_xy), inv_theta_(1.0 / sigma_theta) {}

  template <typename T>
  bool operator()(const T* a, const T* b, T* e) const {
    using std::atan2;
    using std::cos;
    using std::sin;
    const T c = cos(a[2]), s = sin(a[2]);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    e[0] = (c * dx + s * dy - T(z_.x)) * T(inv_xy_);
    e[1] = (-s * dx + c * dy - T(z_.y)) * T(inv_xy_);
    const T d = b[2] - a[2] - T(z_.theta);
    e[2] = atan2(sin(d), cos(d)) * T(inv_theta_);
    return true;
  }

 private:
  Pose2 z_;
  double inv_xy_, inv_theta_;
};

void Validate(const std::vector<Pose2>& initial, const std::vector<PoseConstraint>& cs) {
  const int n = static_cast<int>(initial.size());
  for (const PoseConstraint& c : cs) {
    if (c.from < 0 || c.to < 0 || c.from >= n || c.to >= n || c.from == c.to) {
      throw std::invalid_argument("pose graph: constraint " + std::to_string(c.from) + " -> " +
                                  std::to_string(c.to) + " outside poses 0.." +
                                  std::to_string(n - 1) + " or joining a pose to itself");
    }
    if (!(c.sigma_xy > 0.0) || !(c.sigma_theta > 0.0) || !std::isfinite(c.sigma_xy) ||
        !std::isfinite(c.sigma_theta)) {
      throw std::invalid_argument("pose graph: constraint " + std::to_string(c.from) + " -> " +
                                  std::to_string(c.to) + " needs positive finite sigmas");
    }
  }
}

}  // namespace

std::vector<Pose2> OptimizePoseGraph(const std::vector<Pose2>& initial,
                                     const std::vector<PoseConstraint>& constraints,
                                     const PoseGraphOptions& options, PoseGraphSummary* summary) {
  Validate(initial, constraints);
  std::vector<double> x(3 * initial.size());
  for (std::size_t i = 0; i < initial.size(); ++i) {
    x[3 * i] = initial[i].x;
    x[3 * i + 1] = initial[i].y;
    x[3 * i + 2] = initial[i].theta;
  }
  ceres::Problem problem;
  for (const PoseConstraint& c : constraints) {
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseError, 3, 3, 3>(
        new RelativePoseError(c.relative, c.sigma_xy, c.sigma_theta));
    ceres::LossFunction* loss = c.robust ? new ceres::CauchyLoss(options.robust_scale) : nullptr;
    problem.AddResidualBlock(cost, loss, &x[3 * static_cast<std::size_t>(c.from)],
                             &x[3 * static_cast<std::size_t>(c.to)]);
  }
  if (!initial.empty() && problem.HasParameterBlock(x.data())) {
    problem.SetParameterBlockConstant(x.data());  // the map frame
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.num_threads = 1;
  so.max_num_iterations = options.max_iterations;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary s;
  if (problem.NumResidualBlocks() > 0) ceres::Solve(so, &problem, &s);
  if (summary) {
    summary->iterations = static_cast<int>(s.iterations.size());
    summary->initial_cost = s.initial_cost;
    summary->final_cost = s.final_cost;
    summary->usable = problem.NumResidualBlocks() == 0 || s.IsSolutionUsable();
    summary->report = s.BriefReport();
  }
  std::vector<Pose2> out(initial.size());
  for (std::size_t i = 0; i < initial.size(); ++i) {
    out[i] = {x[3 * i], x[3 * i + 1], NormalizeAngle(x[3 * i + 2])};
  }
  return out;
}

}  // namespace dsloc
