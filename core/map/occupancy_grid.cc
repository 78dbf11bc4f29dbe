// A 2D occupancy grid with resolution and an origin pose (with yaw).
// Source: ROS map_server conventions.
#include "core/map/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace dsloc {

std::string GridSizeProblem(double width, double height) {
  if (!(width * height <= static_cast<double>(kMaxGridCells))) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "a %.4g x %.4g cell grid is above the cap of %lld cells (coarser resolution "
                  "or a smaller area)",
                  width, height, static_cast<long long>(kMaxGridCells));
    return text;
  }
  return "";
}

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, Pose2 origin, Cell fill)
    : width_(width),
      height_(height),
      resolution_(resolution),
      origin_(origin),
      inverse_origin_(origin.Inverse()),
      origin_cos_(std::cos(origin.theta)),
      origin_sin_(std::sin(origin.theta)),
      inverse_cos_(std::cos(inverse_origin_.theta)),
      inverse_sin_(std::sin(inverse_origin_.theta)) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("OccupancyGrid: size must be > 0");
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("OccupancyGrid: resolution must be finite and > 0");
  }
  const std::string too_big = GridSizeProblem(width, height);
  if (!too_big.empty()) throw std::invalid_argument("map: " + too_big);
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
}

// origin_.Inverse() * p and origin_ * local, term for term as Pose2's operator* computes them.
Vec2 OccupancyGrid::WorldToLocal(Vec2 p) const {
  return {inverse_origin_.x + inverse_cos_ * p.x - inverse_sin_ * p.y,
          inverse_origin_.y + inverse_sin_ * p.x + inverse_cos_ * p.y};
}

Vec2 OccupancyGrid::LocalToWorld(Vec2 local) const {
  return {origin_.x + origin_cos_ * local.x - origin_sin_ * local.y,
          origin_.y + origin_sin_ * local.x + origin_cos_ * local.y};
}

CellIndex OccupancyGrid::WorldToCell(Vec2 p) const {
  const Vec2 l = WorldToLocal(p);
  return {static_cast<int>(std::floor(l.x / resolution_)),
          static_cast<int>(std::floor(l.y / resolution_))};
}

Vec2 OccupancyGrid::CellCenter(CellIndex c) const {
  return LocalToWorld({(c.x + 0.5) * resolution_, (c.y + 0.5) * resolution_});
}

std::size_t OccupancyGrid::CountOf(Cell v) const {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), v));
}

}  // namespace dsloc
