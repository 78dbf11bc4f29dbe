// Correlative search + Gauss-Newton refinement of a scan on a reference distance field.
// Source: Olson (2009) correlative scan matching; Kohlbrecher et al. (2011) Gauss-Newton on a map.
#include "core/mapping/scan_match_field.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

namespace dsloc {
namespace {

Vec2 Transform(const Pose2& pose, double c, double s, Vec2 p) {
  return {pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y};
}

// One heading of the correlative search: the points' cells at the predicted translation.
struct Heading {
  int k = 0;  // heading step index, theta = predicted + k step_theta
  double prior_t = 0.0;
  std::vector<CellIndex> cells;
};

// Whole-cell translations and step_theta headings around the prediction; each pose scores the mean
// Gaussian of its points' distances times a prior on the correction. Branch and bound (Olson 2009)
// over 2^h x 2^h blocks of translations: a block's bound reads each point's smallest distance over
// the block from the field's pyramid and the prior at the block's point nearest the prediction,
// so it is never below the score of a pose inside it, and a block whose bound is below the best
// score so far holds no winner. The winner is the brute force's: the highest score, ties to the
// first pose in (heading, dy, dx) order.
class Correlative {
 public:
  Correlative(const ReferenceField& field, const std::vector<Vec2>& points, const Pose2& predicted,
              const FieldMatchParams& p)
      : field_(field),
        predicted_(predicted),
        p_(p),
        res_(field.resolution()),
        n_xy_(static_cast<int>(std::ceil(p.search_xy / res_))),
        n_t_(static_cast<int>(std::ceil(p.search_theta / p.step_theta))),
        side_(2 * n_xy_ + 1),
        inv_n_(1.0 / static_cast<double>(points.size())),
        table_step_(res_ / 16.0) {
    // exp(-d^2 / 2 sigma^2) tabulated in res / 16 steps up to the field's cap.
    gauss_.resize(static_cast<std::size_t>(field.max_distance() / table_step_) + 2);
    for (std::size_t i = 0; i < gauss_.size(); ++i) {
      const double d = static_cast<double>(i) * table_step_;
      gauss_[i] = std::exp(-d * d / (2.0 * p.sigma * p.sigma));
    }
    for (int k = -n_t_; k <= n_t_; ++k) {
      Heading h;
      h.k = k;
      const double theta = predicted.theta + k * p.step_theta;
      const double c = std::cos(theta), s = std::sin(theta);
      for (const Vec2& pt : points) h.cells.push_back(field.CellOf(Transform(predicted, c, s, pt)));
      h.prior_t = p.prior_theta * (k * p.step_theta) * (k * p.step_theta);
      headings_.push_back(std::move(h));
    }
  }

  FieldMatch Run() {
    const int levels = field_.pyramid_levels();
    const int top = 1 << levels;
    struct Root {
      double bound;
      std::size_t heading;
      int x0, y0;
    };
    std::vector<Root> roots;
    for (std::size_t i = 0; i < headings_.size(); ++i) {
      for (int y0 = -n_xy_; y0 <= n_xy_; y0 += top) {
        for (int x0 = -n_xy_; x0 <= n_xy_; x0 += top) {
          roots.push_back({Bound(headings_[i], levels, x0, y0), i, x0, y0});
        }
      }
    }
    // The most promising blocks first, so that the rest are mostly cut.
    std::stable_sort(roots.begin(), roots.end(),
                     [](const Root& a, const Root& b) { return a.bound > b.bound; });
    for (const Root& r : roots) {
      if (r.bound < best_.coarse_score) break;
      Explore(headings_[r.heading], levels, r.x0, r.y0, r.bound);
    }
    if (best_order_ < 0) return {predicted_, 0.0, candidates_, 0};
    best_.candidates = candidates_;
    return best_;
  }

 private:
  // The score of every pose in the block starting at (x0, y0) is at most this.
  double Bound(const Heading& h, int level, int x0, int y0) {
    if (level == 0) return Score(h, x0, y0);
    double sum = 0.0;
    for (const CellIndex& q : h.cells) {
      sum += gauss_[Index(field_.MinOverBlock(level, q.x + x0, q.y + y0))];
    }
    const int x1 = std::min(x0 + (1 << level) - 1, n_xy_);
    const int y1 = std::min(y0 + (1 << level) - 1, n_xy_);
    const int dx = std::clamp(0, x0, x1), dy = std::clamp(0, y0, y1);
    const double shift2 = (dx * dx + dy * dy) * res_ * res_;
    return sum * inv_n_ * std::exp(-(p_.prior_xy * shift2 + h.prior_t));
  }

  double Score(const Heading& h, int dx, int dy) {
    ++candidates_;
    double sum = 0.0;
    for (const CellIndex& q : h.cells) sum += gauss_[Index(field_.AtCell(q.x + dx, q.y + dy))];
    const double shift2 = (dx * dx + dy * dy) * res_ * res_;
    return sum * inv_n_ * std::exp(-(p_.prior_xy * shift2 + h.prior_t));
  }

  std::size_t Index(double d) const { return static_cast<std::size_t>(d / table_step_); }

  void Explore(const Heading& h, int level, int x0, int y0, double bound) {
    if (bound < best_.coarse_score) return;
    if (level == 0) {
      const long order =
          (static_cast<long>(h.k + n_t_) * side_ + (y0 + n_xy_)) * side_ + (x0 + n_xy_);
      if (bound > best_.coarse_score || (bound == best_.coarse_score && order < best_order_)) {
        best_.coarse_score = bound;
        best_.pose = {predicted_.x + x0 * res_, predicted_.y + y0 * res_,
                      NormalizeAngle(predicted_.theta + h.k * p_.step_theta)};
        best_order_ = order;
      }
      return;
    }
    const int half = 1 << (level - 1);
    for (int cy = y0; cy <= std::min(y0 + half, n_xy_); cy += half) {
      for (int cx = x0; cx <= std::min(x0 + half, n_xy_); cx += half) {
        Explore(h, level - 1, cx, cy, Bound(h, level - 1, cx, cy));
      }
    }
  }

  const ReferenceField& field_;
  Pose2 predicted_;
  const FieldMatchParams& p_;
  double res_;
  int n_xy_, n_t_, side_;
  double inv_n_, table_step_;
  std::vector<double> gauss_;
  std::vector<Heading> headings_;
  FieldMatch best_{Pose2{}, -1.0, 0, 0};
  long best_order_ = -1;
  int candidates_ = 0;
};

}  // namespace

int PyramidLevelsFor(const FieldMatchParams& p, double resolution) {
  const int side = 2 * static_cast<int>(std::ceil(p.search_xy / resolution)) + 1;
  int levels = 0;
  while ((1 << levels) < side && levels < 8) ++levels;
  return levels;
}

FieldMatch MatchOnField(const ReferenceField& field, const std::vector<Vec2>& points,
                        const Pose2& predicted, const FieldMatchParams& p) {
  if (points.empty() || field.empty()) return {predicted, 0.0, 0, 0};
  FieldMatch m = Correlative(field, points, predicted, p).Run();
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
