// Small occupancy-grid rooms and their exact scans for the localizer tests.
// Source: tests only (core/map/occupancy_grid.h, core/raycast/ray_caster.h).
#pragma once

#include <cmath>
#include <memory>
#include <numbers>

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"
#include "core/map/occupancy_grid.h"
#include "core/raycast/ray_caster.h"

namespace dsloc::testing_rooms {

inline constexpr double kResolution = 0.05;  // m

// Marks every cell whose centre lies in [x0, x1] x [y0, y1] (metres) occupied.
inline void FillBox(OccupancyGrid& grid, double x0, double y0, double x1, double y1) {
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Vec2 c = grid.CellCenter({x, y});
      if (c.x >= x0 && c.x <= x1 && c.y >= y0 && c.y <= y1) grid.Set({x, y}, Cell::kOccupied);
    }
  }
}

// A free room of width x height metres (origin at its lower-left corner) with one-cell walls.
inline OccupancyGrid Room(double width, double height) {
  OccupancyGrid grid(static_cast<int>(std::lround(width / kResolution)),
                     static_cast<int>(std::lround(height / kResolution)), kResolution, {},
                     Cell::kFree);
  for (int x = 0; x < grid.width(); ++x) {
    grid.Set({x, 0}, Cell::kOccupied);
    grid.Set({x, grid.height() - 1}, Cell::kOccupied);
  }
  for (int y = 0; y < grid.height(); ++y) {
    grid.Set({0, y}, Cell::kOccupied);
    grid.Set({grid.width() - 1, y}, Cell::kOccupied);
  }
  return grid;
}

// 6 m x 4 m with a 0.8 m x 0.7 m box near the upper-right corner: no symmetry.
inline OccupancyGrid AsymmetricRoom() {
  OccupancyGrid grid = Room(6.0, 4.0);
  FillBox(grid, 4.5, 2.6, 5.3, 3.3);
  return grid;
}

// The exact scan of `world` from base pose `truth` (laser at the base origin): 181 beams over
// 180 degrees, 8 m range.
inline LaserScan ScanFrom(const OccupancyGrid& world, const Pose2& truth) {
  LaserScan scan{-std::numbers::pi / 2, std::numbers::pi / 180.0, 0.05, 8.0, {}};
  scan.ranges.assign(181, kNoReturn);  // the fan takes its beam count from the ranges
  scan.ranges = MakeRayCaster("exact", world)->Scan(truth, FanOf(scan));
  return scan;
}

}  // namespace dsloc::testing_rooms
