// Procedural test maps: the paper's 10 m x 35 m hall with partitions, pillars, boxes and repeats.
// Source: Lee & Chung (2006) Sec. IV (test environment 10 m x 35 m); layout is dsloc's own.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "core/common/random.h"
#include "core/map/occupancy_grid.h"

namespace dsloc {

// Marks every cell whose centre lies in the axis-aligned box [x0, x1] x [y0, y1] (map frame).
inline void FillBox(OccupancyGrid& g, double x0, double y0, double x1, double y1, Cell v) {
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const Vec2 c = g.CellCenter({x, y});
      if (c.x >= x0 && c.x <= x1 && c.y >= y0 && c.y <= y1) g.Set({x, y}, v);
    }
  }
}

inline void FillDisc(OccupancyGrid& g, Vec2 centre, double radius) {
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if ((g.CellCenter({x, y}) - centre).Norm() <= radius) g.Set({x, y}, Cell::kOccupied);
    }
  }
}

// A rectangular room [0, w] x [0, h] (interior) with 0.1 m walls, unknown outside.
inline OccupancyGrid EmptyRoom(double w, double h, double res) {
  const double m = 0.2;
  OccupancyGrid g(static_cast<int>(std::lround((w + 2 * m) / res)),
                  static_cast<int>(std::lround((h + 2 * m) / res)), res, Pose2{-m, -m, 0.0},
                  Cell::kUnknown);
  FillBox(g, -0.1, -0.1, w + 0.1, h + 0.1, Cell::kOccupied);
  FillBox(g, 0.0, 0.0, w, h, Cell::kFree);
  return g;
}

// The benchmark hall: 10 m x 35 m at `res`, outer walls, interior partitions, round pillars,
// scattered boxes (seeded), and two bays that look alike (similar-looking areas).
inline OccupancyGrid SyntheticHall(double res = 0.05, std::uint64_t seed = 7) {
  OccupancyGrid g = EmptyRoom(10.0, 35.0, res);
  // Partitions: walls sticking out from the sides, leaving a corridor.
  FillBox(g, 0.0, 8.0, 4.0, 8.1, Cell::kOccupied);
  FillBox(g, 6.0, 16.0, 10.0, 16.1, Cell::kOccupied);
  FillBox(g, 0.0, 24.0, 3.5, 24.1, Cell::kOccupied);
  FillBox(g, 3.0, 30.0, 7.0, 30.1, Cell::kOccupied);
  // Two alike bays with a pillar pair each (repeated geometry).
  for (double y0 : {2.0, 18.0}) {
    FillDisc(g, {2.5, y0 + 1.5}, 0.3);
    FillDisc(g, {7.5, y0 + 1.5}, 0.3);
    FillDisc(g, {5.0, y0 + 3.5}, 0.25);
  }
  FillDisc(g, {8.0, 11.0}, 0.4);
  FillDisc(g, {2.0, 27.0}, 0.35);
  // Scattered boxes.
  Rng rng = Rng::Stream(seed, "synthetic_hall.boxes");
  for (int i = 0; i < 12; ++i) {
    const double x = rng.Uniform(0.5, 9.0), y = rng.Uniform(0.5, 34.0);
    const double sx = rng.Uniform(0.3, 0.9), sy = rng.Uniform(0.3, 0.9);
    FillBox(g, x, y, x + sx, y + sy, Cell::kOccupied);
  }
  return g;
}

// A square map of side `side` m at `res` (origin at 0): the benchmark hall repeated in tiles,
// so that clutter per square metre stays the same at every size.
inline OccupancyGrid TiledHalls(double side, double res = 0.05) {
  const OccupancyGrid hall = SyntheticHall(res);
  const int n = static_cast<int>(std::lround(side / res));
  OccupancyGrid g(n, n, res, Pose2{0.0, 0.0, 0.0}, Cell::kUnknown);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) g.Set({x, y}, hall.At({x % hall.width(), y % hall.height()}));
  }
  return g;
}

// n poses uniform over free cells (uniform position inside the cell, uniform heading).
inline std::vector<Pose2> RandomFreePoses(const OccupancyGrid& g, int n, std::uint64_t seed) {
  std::vector<CellIndex> free;
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (g.At({x, y}) == Cell::kFree) free.push_back({x, y});
    }
  }
  Rng rng = Rng::Stream(seed, "synthetic_hall.poses");
  std::vector<Pose2> out;
  for (int i = 0; i < n; ++i) {
    const CellIndex c = free[rng.UniformIndex(free.size())];
    const Vec2 p = g.LocalToWorld(
        {(c.x + rng.Uniform()) * g.resolution(), (c.y + rng.Uniform()) * g.resolution()});
    out.push_back({p.x, p.y, rng.Uniform(-std::numbers::pi, std::numbers::pi)});
  }
  return out;
}

}  // namespace dsloc
