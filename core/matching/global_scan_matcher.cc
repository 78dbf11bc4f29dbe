// Branch-and-bound scan matching over a map or a window of it (exact at the grid resolution).
// Source: Hess et al. (2016), Real-time loop closure in 2D LIDAR SLAM, Sec. V, Algorithm 3.
#include "core/matching/global_scan_matcher.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/matching/internal/max_pyramid.h"

namespace dsloc {
namespace {

using CellOffsets = std::vector<std::array<int, 2>>;

struct Node {
  int heading = 0;
  int x = 0, y = 0;  // lower-left leaf cell of the node
  float bound = 0.0f;
};

// Ties broken by position so the search order (and the answer) never depends on the sort.
bool Before(const Node& a, const Node& b) {
  if (a.bound != b.bound) return a.bound > b.bound;
  if (a.heading != b.heading) return a.heading < b.heading;
  if (a.y != b.y) return a.y < b.y;
  return a.x < b.x;
}

struct Search {
  const ScoreGrid& grid;
  const internal::MaxPyramid& pyramid;
  const std::vector<double>& headings;             // grid-local
  const std::vector<CellOffsets>& offsets;         // per heading: the points' cell offsets
  int x0, y0, x1, y1;                              // leaf cells searched, inclusive
  const std::optional<MatchExclusion>& exclusion;  // in grid-local coordinates
  float best_sum;
  std::optional<Node> best;

  // Sum over the points of the level-h window maxima: an upper bound of every leaf below.
  float Bound(int heading, int x, int y, int h) const {
    float sum = 0.0f;
    for (const auto& q : offsets[static_cast<std::size_t>(heading)]) {
      sum += pyramid.Max(h, q[0] + x, q[1] + y);
    }
    return sum;
  }
  bool Excluded(int heading, int x, int y) const {
    if (!exclusion) return false;
    const Vec2 c{(x + 0.5) * grid.resolution(), (y + 0.5) * grid.resolution()};
    return (c - exclusion->pose.Translation()).Norm() < exclusion->radius &&
           AngleDistance(headings[static_cast<std::size_t>(heading)], exclusion->pose.theta) <
               exclusion->angle;
  }
  void Descend(const Node& n, int h) {
    if (n.bound <= best_sum) return;
    if (h == 0) {
      if (!grid.Free(n.x, n.y) || Excluded(n.heading, n.x, n.y)) return;
      best_sum = n.bound;
      best = n;
      return;
    }
    const int s = 1 << (h - 1);
    std::array<Node, 4> children;
    int count = 0;
    const std::array<std::array<int, 2>, 4> shifts{{{0, 0}, {s, 0}, {0, s}, {s, s}}};
    for (const auto& shift : shifts) {
      const int cx = n.x + shift[0], cy = n.y + shift[1];
      if (cx > x1 || cy > y1 || cx + s - 1 < x0 || cy + s - 1 < y0) continue;
      children[static_cast<std::size_t>(count++)] = {n.heading, cx, cy,
                                                     Bound(n.heading, cx, cy, h - 1)};
    }
    std::sort(children.begin(), children.begin() + count, Before);
    for (int i = 0; i < count; ++i) Descend(children[static_cast<std::size_t>(i)], h - 1);
  }
};

}  // namespace

void ValidateGlobalMatchParams(const GlobalMatchParams& p) {
  ValidateScoreGridParams(p.grid);
  if (!std::isfinite(p.angular_step) || p.angular_step < 0.001 || p.angular_step > 0.5) {
    throw std::invalid_argument("global match angular_step: expected a number in [0.001, 0.5] rad");
  }
  if (p.depth < 0 || p.depth > 12) {
    throw std::invalid_argument("global match depth: expected an integer in [0, 12], got " +
                                std::to_string(p.depth));
  }
  if (p.max_points < 1 || p.max_points > 10000) {
    throw std::invalid_argument("global match max_points: expected an integer in [1, 10000], got " +
                                std::to_string(p.max_points));
  }
}

GlobalScanMatcher::GlobalScanMatcher(const OccupancyGrid& map, const GlobalMatchParams& p)
    : p_((ValidateGlobalMatchParams(p), p)),
      grid_(map, p.grid),
      pyramid_(std::make_unique<internal::MaxPyramid>(grid_, p.depth)) {}

GlobalScanMatcher::~GlobalScanMatcher() = default;

std::optional<MatchCandidate> GlobalScanMatcher::Best(
    const std::vector<Vec2>& points, double min_score, const MatchWindow& window,
    const std::optional<MatchExclusion>& exclusion) const {
  if (points.empty()) return std::nullopt;
  const double r = grid_.resolution();
  const Pose2 to_local = grid_.origin().Inverse();
  std::vector<double> headings;
  int x0 = 0, y0 = 0, x1 = grid_.width() - 1, y1 = grid_.height() - 1;
  if (window.centre) {
    const Pose2 c = to_local * *window.centre;
    const int k = static_cast<int>(std::ceil(window.half_theta / p_.angular_step));
    for (int i = -k; i <= k; ++i) headings.push_back(NormalizeAngle(c.theta + i * p_.angular_step));
    const int cx = static_cast<int>(std::floor(c.x / r)),
              cy = static_cast<int>(std::floor(c.y / r));
    const int kxy = static_cast<int>(std::ceil(window.half_xy / r));
    x0 = std::max(x0, cx - kxy), x1 = std::min(x1, cx + kxy);
    y0 = std::max(y0, cy - kxy), y1 = std::min(y1, cy + kxy);
    if (x0 > x1 || y0 > y1) return std::nullopt;
  } else {
    const int n = static_cast<int>(std::ceil(2.0 * std::numbers::pi / p_.angular_step));
    for (int i = 0; i < n; ++i) headings.push_back(-std::numbers::pi + i * p_.angular_step);
  }
  // Candidate (x, y) puts the base at the centre of leaf cell (x, y): a point p falls into cell
  // (x, y) + floor(R p / r + 1/2).
  std::vector<CellOffsets> offsets(headings.size());
  for (std::size_t k = 0; k < headings.size(); ++k) {
    const double c = std::cos(headings[k]), s = std::sin(headings[k]);
    offsets[k].reserve(points.size());
    for (const Vec2& q : points) {
      offsets[k].push_back({static_cast<int>(std::floor((c * q.x - s * q.y) / r + 0.5)),
                            static_cast<int>(std::floor((s * q.x + c * q.y) / r + 0.5))});
    }
  }
  std::optional<MatchExclusion> local_exclusion = exclusion;
  if (local_exclusion) local_exclusion->pose = to_local * exclusion->pose;
  Search search{grid_,
                *pyramid_,
                headings,
                offsets,
                x0,
                y0,
                x1,
                y1,
                local_exclusion,
                static_cast<float>(min_score * static_cast<double>(points.size())),
                {}};
  const int depth = pyramid_->depth(), stride = 1 << depth;
  std::vector<Node> roots;
  for (int k = 0; k < static_cast<int>(headings.size()); ++k) {
    for (int y = y0; y <= y1; y += stride) {
      for (int x = x0; x <= x1; x += stride)
        roots.push_back({k, x, y, search.Bound(k, x, y, depth)});
    }
  }
  std::sort(roots.begin(), roots.end(), Before);
  for (const Node& n : roots) {
    if (n.bound <= search.best_sum) break;  // sorted: no later root can win either
    search.Descend(n, depth);
  }
  if (!search.best) return std::nullopt;
  const Node& b = *search.best;
  const Pose2 local{(b.x + 0.5) * r, (b.y + 0.5) * r,
                    headings[static_cast<std::size_t>(b.heading)]};
  return MatchCandidate{grid_.origin() * local,
                        static_cast<double>(b.bound) / static_cast<double>(points.size())};
}

std::vector<Vec2> ScanPointsInBase(const LaserScan& scan, const Pose2& laser_in_base,
                                   int max_points) {
  std::vector<std::size_t> valid;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (scan.IsValid(i)) valid.push_back(i);
  }
  const std::size_t n = std::min(valid.size(), static_cast<std::size_t>(std::max(0, max_points)));
  std::vector<Vec2> points;
  points.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = valid[k * valid.size() / n];
    const double a = scan.BeamAngle(i), range = scan.ranges[i];
    points.push_back(laser_in_base * Vec2{range * std::cos(a), range * std::sin(a)});
  }
  return points;
}

}  // namespace dsloc
