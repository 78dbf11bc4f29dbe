// Correlative search + Gauss-Newton refinement of a scan on a reference distance field.
// Source: Olson (2009) correlative scan matching; Kohlbrecher et al. (2011) Gauss-Newton on a map.
#include "core/mapping/scan_match_field.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace dsloc {
namespace {

Vec2 Transform(const Pose2& pose, double c, double s, Vec2 p) {
  return {pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y};
}

// Brute force over whole-cell translations and step_theta headings around the prediction; each
// pose scores the mean Gaussian of its points' distances times a prior on the correction.
FieldMatch Correlative(const ReferenceField& field, const std::vector<Vec2>& points,
                       const Pose2& predicted, const FieldMatchParams& p) {
  const double res = field.resolution();
  const int n_xy = static_cast<int>(std::ceil(p.search_xy / res));
  const int n_t = static_cast<int>(std::ceil(p.search_theta / p.step_theta));
  // exp(-d^2 / 2 sigma^2) tabulated in res / 16 steps up to the field's cap.
  const double table_step = res / 16.0;
  std::vector<double> gauss(static_cast<std::size_t>(field.max_distance() / table_step) + 2);
  for (std::size_t i = 0; i < gauss.size(); ++i) {
    const double d = static_cast<double>(i) * table_step;
    gauss[i] = std::exp(-d * d / (2.0 * p.sigma * p.sigma));
  }
  const double inv_n = 1.0 / static_cast<double>(points.size());
  FieldMatch best{predicted, -1.0, 0, 0};
  std::vector<CellIndex> cells(points.size());
  for (int k = -n_t; k <= n_t; ++k) {
    const double theta = predicted.theta + k * p.step_theta;
    const double c = std::cos(theta), s = std::sin(theta);
    for (std::size_t i = 0; i < points.size(); ++i) {
      cells[i] = field.CellOf(Transform(predicted, c, s, points[i]));
    }
    const double prior_t = p.prior_theta * (k * p.step_theta) * (k * p.step_theta);
    for (int dy = -n_xy; dy <= n_xy; ++dy) {
      for (int dx = -n_xy; dx <= n_xy; ++dx) {
        double sum = 0.0;
        for (const CellIndex& q : cells) {
          sum += gauss[static_cast<std::size_t>(field.AtCell(q.x + dx, q.y + dy) / table_step)];
        }
        const double shift2 = (dx * dx + dy * dy) * res * res;
        const double score = sum * inv_n * std::exp(-(p.prior_xy * shift2 + prior_t));
        ++best.candidates;
        if (score > best.coarse_score) {
          best.coarse_score = score;
          best.pose = {predicted.x + dx * res, predicted.y + dy * res, NormalizeAngle(theta)};
        }
      }
    }
  }
  return best;
}

}  // namespace

FieldMatch MatchOnField(const ReferenceField& field, const std::vector<Vec2>& points,
                        const Pose2& predicted, const FieldMatchParams& p) {
  if (points.empty() || field.empty()) return {predicted, 0.0, 0, 0};
  FieldMatch m = Correlative(field, points, predicted, p);
  // Gauss-Newton on sum_i D(R s_i + t)^2 + stiffness |pose - predicted|^2 (bilinear D).
  const Eigen::Vector3d stiffness{p.stiffness_xy, p.stiffness_xy, p.stiffness_theta};
  Pose2 x = m.pose;
  // Annealing: converge with the loose outlier distance, then halve it down to the tight one,
  // so far points misplaced by the coarse heading step still pull first and people do not at
  // the end.
  for (double outlier = p.outlier_distance;; outlier *= 0.5) {
    const double cutoff = std::max(outlier, p.outlier_min_distance);
    for (int it = 0; it < p.iterations; ++it) {
      Eigen::Matrix3d h = stiffness.asDiagonal();
      Eigen::Vector3d b = stiffness.cwiseProduct(Eigen::Vector3d{
          x.x - predicted.x, x.y - predicted.y, NormalizeAngle(x.theta - predicted.theta)});
      const double c = std::cos(x.theta), s = std::sin(x.theta);
      for (const Vec2& pt : points) {
        const FieldSample f = field.At(Transform(x, c, s, pt));
        if (!(f.distance < cutoff)) continue;
        const Vec2 dq{-s * pt.x - c * pt.y, c * pt.x - s * pt.y};  // d point / d theta
        const Eigen::Vector3d j{f.gradient.x, f.gradient.y, Dot(f.gradient, dq)};
        h += j * j.transpose();
        b += j * f.distance;
      }
      Eigen::Vector3d delta = -h.ldlt().solve(b);
      // Steps stay within a cell and a hundredth of a radian: the field is linear only locally.
      const double step_xy = std::hypot(delta.x(), delta.y()), cap = field.resolution();
      if (step_xy > cap) delta.head<2>() *= cap / step_xy;
      delta.z() = std::clamp(delta.z(), -0.01, 0.01);
      x = {x.x + delta.x(), x.y + delta.y(), NormalizeAngle(x.theta + delta.z())};
      ++m.iterations;
      if (step_xy < 1e-5 && std::abs(delta.z()) < 1e-6) break;
    }
    if (cutoff <= p.outlier_min_distance) break;
  }
  // Gauss-Newton refines the correlative winner; a result outside the correlative window (plus a
  // cell) left the basin the search established (e.g. a ring of points sliding towards a
  // pillar), so the correlative pose stands.
  const Pose2 moved = Between(predicted, x);
  if (std::abs(moved.x) <= p.search_xy + field.resolution() &&
      std::abs(moved.y) <= p.search_xy + field.resolution() &&
      std::abs(moved.theta) <= p.search_theta + p.step_theta) {
    m.pose = x;
  }
  return m;
}

}  // namespace dsloc
