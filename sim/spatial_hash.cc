// A uniform grid of buckets (counting sort by cell) and its neighbour query.
// Source: Teschner et al. (2003), as a bounded uniform grid.
#include "sim/spatial_hash.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dsloc {

long SpatialHash::CellX(double x) const {
  return std::clamp(static_cast<long>(std::floor((x - origin_.x) / cell_)), 0L, nx_ - 1);
}

long SpatialHash::CellY(double y) const {
  return std::clamp(static_cast<long>(std::floor((y - origin_.y) / cell_)), 0L, ny_ - 1);
}

void SpatialHash::Build(const std::vector<Vec2>& points, double reach) {
  if (!(reach > 0.0) || !std::isfinite(reach)) {
    throw std::invalid_argument("spatial hash: reach must be a positive number");
  }
  points_ = &points;
  reach2_ = reach * reach;
  Vec2 lo{0.0, 0.0}, hi{0.0, 0.0};
  if (!points.empty()) lo = hi = points.front();
  for (const Vec2& p : points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  const double span = std::max(hi.x - lo.x, hi.y - lo.y);
  cell_ = std::max(reach, span / (kMaxCellsPerAxis - 1));
  origin_ = lo;
  nx_ = static_cast<long>((hi.x - lo.x) / cell_) + 1;
  ny_ = static_cast<long>((hi.y - lo.y) / cell_) + 1;
  const auto cells = static_cast<std::size_t>(nx_ * ny_);
  start_.assign(cells + 1, 0);
  cell_of_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    cell_of_[i] = static_cast<std::uint32_t>(CellY(points[i].y) * nx_ + CellX(points[i].x));
    ++start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  items_.resize(points.size());
  // Filled in index order, so each cell lists its points ascending.
  for (std::size_t i = 0; i < points.size(); ++i) {
    items_[start_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
  }
  // The fill advanced every start by its cell's count: shift back by one cell.
  for (std::size_t c = cells; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

void SpatialHash::NeighboursAfter(std::size_t i, std::vector<std::size_t>& out) const {
  out.clear();
  const std::vector<Vec2>& pts = *points_;
  const Vec2 p = pts[i];
  const long cx = CellX(p.x), cy = CellY(p.y);
  for (long y = std::max(0L, cy - 1); y <= std::min(ny_ - 1, cy + 1); ++y) {
    for (long x = std::max(0L, cx - 1); x <= std::min(nx_ - 1, cx + 1); ++x) {
      const auto c = static_cast<std::size_t>(y * nx_ + x);
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
        const std::size_t j = items_[k];
        if (j <= i) continue;
        const Vec2 d = pts[j] - p;
        if (Dot(d, d) <= reach2_) out.push_back(j);
      }
    }
  }
  std::sort(out.begin(), out.end());
}

}  // namespace dsloc
