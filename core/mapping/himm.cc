// HIMM certainty updates (+I on the hit cell, -I along the beam, GRO growth) and thresholding.
// Source: Borenstein & Koren (1991); Lee & Chung (2006) Sec. II-C; Amanatides & Woo (1987).
#include "core/mapping/himm.h"

#include <algorithm>
#include <cmath>

#include "core/mapping/internal/beam_end.h"

namespace dsloc {

HimmParams OriginalHimm() { return HimmParams{}; }

HimmParams ModifiedHimm() {
  HimmParams p;
  p.variant = HimmVariant::kModified;
  p.threshold = 3;
  p.growth = false;
  return p;
}

std::vector<CellIndex> TraverseCells(Vec2 a, Vec2 b) {
  std::vector<CellIndex> out;
  CellIndex c{static_cast<int>(std::floor(a.x)), static_cast<int>(std::floor(a.y))};
  const CellIndex end{static_cast<int>(std::floor(b.x)), static_cast<int>(std::floor(b.y))};
  const double dx = b.x - a.x, dy = b.y - a.y;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double tdx = dx != 0.0 ? std::abs(1.0 / dx) : inf;
  const double tdy = dy != 0.0 ? std::abs(1.0 / dy) : inf;
  double tx = dx != 0.0 ? ((dx > 0 ? c.x + 1 - a.x : a.x - c.x) * tdx) : inf;
  double ty = dy != 0.0 ? ((dy > 0 ? c.y + 1 - a.y : a.y - c.y) * tdy) : inf;
  const int max_steps = std::abs(end.x - c.x) + std::abs(end.y - c.y);
  out.push_back(c);
  for (int i = 0; i < max_steps && !(c == end); ++i) {
    if (tx < ty) {
      c.x += sx;
      tx += tdx;
    } else {
      c.y += sy;
      ty += tdy;
    }
    out.push_back(c);
  }
  return out;
}

Himm::Himm(int width, int height, double resolution, const Pose2& origin, const HimmParams& params)
    : width_(width),
      height_(height),
      resolution_(resolution),
      origin_(origin),
      params_(params),
      frame_(width, height, resolution, origin),
      certainty_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0),
      touched_(certainty_.size(), 0) {}

void Himm::Miss(CellIndex c) {
  int& v = certainty_[Index(c)];
  v -= params_.miss_decrement;
  if (params_.variant == HimmVariant::kOriginal) v = std::max(v, 0);
  touched_[Index(c)] = 1;
}

void Himm::Hit(CellIndex c) {
  int& v = certainty_[Index(c)];
  v += params_.hit_increment;
  if (params_.growth) {  // GRO: 3x3 mask, centre weight 1, neighbours 0.5
    double sum = v;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const CellIndex n{c.x + dx, c.y + dy};
        if ((dx != 0 || dy != 0) && frame_.Contains(n)) sum += 0.5 * certainty_[Index(n)];
      }
    }
    v = static_cast<int>(std::floor(sum));
  }
  if (params_.variant == HimmVariant::kOriginal) v = std::min(v, params_.max_certainty);
  touched_[Index(c)] = 1;
}

void Himm::Integrate(const Pose2& sensor_pose, const LaserScan& scan) {
  const Vec2 o = frame_.WorldToLocal(sensor_pose.Translation());
  const Vec2 oc{o.x / resolution_, o.y / resolution_};
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const bool valid = scan.IsValid(i);
    double r = scan.ranges[i];
    if (!valid) {
      if (r != kNoReturn || params_.no_return_clear_range <= 0.0) continue;
      r = std::min(params_.no_return_clear_range, scan.range_max);
    }
    const Vec2 end = frame_.WorldToLocal(internal::BeamEnd(sensor_pose, scan.BeamAngle(i), r));
    const std::vector<CellIndex> cells =
        TraverseCells(oc, {end.x / resolution_, end.y / resolution_});
    const std::size_t misses = valid ? cells.size() - 1 : cells.size();
    for (std::size_t k = 0; k < misses; ++k) {
      if (frame_.Contains(cells[k])) Miss(cells[k]);
    }
    if (valid && frame_.Contains(cells.back())) Hit(cells.back());
  }
}

int Himm::Certainty(CellIndex c) const { return certainty_[Index(c)]; }
bool Himm::Touched(CellIndex c) const { return touched_[Index(c)] != 0; }

OccupancyGrid Himm::ToGrid() const {
  OccupancyGrid g(width_, height_, resolution_, origin_, Cell::kUnknown);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const CellIndex c{x, y};
      if (!Touched(c)) continue;
      g.Set(c, Certainty(c) >= params_.threshold ? Cell::kOccupied : Cell::kFree);
    }
  }
  return g;
}

}  // namespace dsloc
