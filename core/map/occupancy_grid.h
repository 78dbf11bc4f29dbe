// A 2D occupancy grid (free / occupied / unknown) with resolution and an origin pose (with yaw).
// Source: ROS nav_msgs/OccupancyGrid and map_server conventions; cell (0,0) is the lower-left cell.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose2.h"

namespace dsloc {

enum class Cell : std::int8_t { kUnknown = -1, kFree = 0, kOccupied = 100 };

struct CellIndex {
  int x = 0;
  int y = 0;
  friend bool operator==(CellIndex, CellIndex) = default;
};

// The most cells a grid may hold (e.g. 5000 x 5000): a map at a fine resolution over a large
// area would take gigabytes with its distance fields. Larger grids are refused.
inline constexpr std::int64_t kMaxGridCells = 25'000'000;

// Empty when a width x height grid (given as doubles: before any integer conversion) is within
// kMaxGridCells; else the reason, naming the cap.
std::string GridSizeProblem(double width, double height);

class OccupancyGrid {
 public:
  // origin: the pose of the lower-left corner of cell (0,0) in the map frame (map_server origin).
  OccupancyGrid(int width, int height, double resolution, Pose2 origin = {},
                Cell fill = Cell::kUnknown);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Pose2& origin() const { return origin_; }
  const std::vector<Cell>& cells() const { return cells_; }

  bool Contains(CellIndex c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  Cell At(CellIndex c) const { return cells_[Index(c)]; }
  // Outside the grid counts as unknown.
  Cell AtOrUnknown(CellIndex c) const { return Contains(c) ? At(c) : Cell::kUnknown; }
  void Set(CellIndex c, Cell v) { cells_[Index(c)] = v; }

  // The cell holding map-frame point p (may lie outside the grid: check Contains).
  CellIndex WorldToCell(Vec2 p) const;
  // Map-frame point p in grid-local metres (origin corner at 0,0, axes along the grid).
  Vec2 WorldToLocal(Vec2 p) const;
  Vec2 LocalToWorld(Vec2 local) const;
  Vec2 CellCenter(CellIndex c) const;

  std::size_t CountOf(Cell v) const;
  // Equal sizes, resolutions, origins and cells (the cached rotations follow from the origin).
  friend bool operator==(const OccupancyGrid& a, const OccupancyGrid& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && a.resolution_ == b.resolution_ &&
           a.origin_ == b.origin_ && a.cells_ == b.cells_;
  }

 private:
  std::size_t Index(CellIndex c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }
  int width_;
  int height_;
  double resolution_;
  Pose2 origin_;
  // origin_.Inverse() and the cosines and sines of both yaws, computed once: the transforms
  // give what Pose2's operators give, without a cos/sin per call.
  Pose2 inverse_origin_;
  double origin_cos_, origin_sin_, inverse_cos_, inverse_sin_;
  std::vector<Cell> cells_;
};

}  // namespace dsloc
