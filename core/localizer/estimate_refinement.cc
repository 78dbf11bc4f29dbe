// Refinement of a local estimate by matching the scan on the map's distance field.
// Source: core/localizer/estimate_refinement.h.
#include "core/localizer/estimate_refinement.h"

#include <Eigen/Dense>
#include <cmath>

#include "core/common/range_check.h"

namespace dsloc {
namespace {

constexpr double kFieldCap = 0.5;  // m: points farther from any wall pull no more than this
constexpr double kInlier = 0.2;    // m: the points that constrain the match (the matcher's cutoff)
// A direction of translation along which the inliers' distance gradients give less than this
// share of the strongest direction's information is unconstrained (a corridor's length).
constexpr double kDegenerateRatio = 0.1;

// Information of the translation at `pose`: sum over the inliers of g g^T (g: the distance
// field's gradient at the point), as in the Gauss-Newton normal equations.
Eigen::Matrix2d TranslationInformation(const ReferenceField& field, const std::vector<Vec2>& points,
                                       const Pose2& pose) {
  Eigen::Matrix2d h = Eigen::Matrix2d::Zero();
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (const Vec2& p : points) {
    const FieldSample f = field.At({pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y});
    if (!(f.distance < kInlier)) continue;
    const Eigen::Vector2d g{f.gradient.x, f.gradient.y};
    h += g * g.transpose();
  }
  return h;
}

}  // namespace

void ValidateEstimateRefinementParams(const EstimateRefinementParams& p) {
  RequireNumberIn(p.window_xy, 0.0, 1.0, "estimate_refinement window_xy");
  RequireNumberIn(p.window_theta, 0.0, 0.5, "estimate_refinement window_theta");
}

Vec2 ConstrainedShift(double ixx, double ixy, double iyy, Vec2 shift, double ratio) {
  Eigen::Matrix2d h;
  h << ixx, ixy, ixy, iyy;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(h);
  const Eigen::Vector2d lambda = eigen.eigenvalues();  // ascending
  if (lambda(0) >= ratio * lambda(1)) return shift;
  const Eigen::Vector2d weak = eigen.eigenvectors().col(0);
  const double along = weak.x() * shift.x + weak.y() * shift.y;
  return {shift.x - along * weak.x(), shift.y - along * weak.y()};
}

EstimateRefiner::EstimateRefiner(const OccupancyGrid& map, const EstimateRefinementParams& p)
    : field_(map, kFieldCap) {
  match_.search_xy = p.window_xy;
  match_.search_theta = p.window_theta;
}

Pose2 EstimateRefiner::Refine(const std::vector<Vec2>& points_in_base,
                              const Pose2& estimate) const {
  const Pose2 matched = MatchOnField(field_, points_in_base, estimate, match_).pose;
  // Along a direction the matched points do not constrain the position stays the estimate's.
  const Eigen::Matrix2d h = TranslationInformation(field_, points_in_base, matched);
  const Vec2 shift =
      ConstrainedShift(h(0, 0), h(0, 1), h(1, 1), {matched.x - estimate.x, matched.y - estimate.y},
                       kDegenerateRatio);
  return {estimate.x + shift.x, estimate.y + shift.y, matched.theta};
}

}  // namespace dsloc
