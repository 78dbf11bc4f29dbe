// The cell-by-cell grid walk (DDA) shared by the ray casters (private header).
// Source: Amanatides & Woo (1987), "A Fast Voxel Traversal Algorithm for Ray Tracing".
#pragma once

#include <cmath>
#include <limits>

#include "core/common/pose2.h"

namespace dsloc::raycast_internal {

// A walk's whole state, to hand a walk to another loop (the batch kernels) and back.
struct GridWalkState {
  long ix, iy;
  double t;
  int step_x, step_y;
  double delta_x, delta_y;
  double next_x, next_y;
};

// The ray p + (t' - t) d (cell units) from parameter t in cell (ix, iy), which must contain p.
// Step() enters the next cell the ray crosses: the one across the nearer of the next vertical
// (x) and horizontal (y) cell boundaries, the y one on ties; t becomes the parameter of entry.
class GridWalk {
 public:
  GridWalk(Vec2 p, Vec2 d, double t, long ix, long iy)
      : ix_(ix),
        iy_(iy),
        t_(t),
        step_x_(d.x > 0 ? 1 : -1),
        step_y_(d.y > 0 ? 1 : -1),
        delta_x_(d.x != 0.0 ? std::abs(1.0 / d.x) : kInf),
        delta_y_(d.y != 0.0 ? std::abs(1.0 / d.y) : kInf),
        next_x_(d.x != 0.0 ? t + (d.x > 0 ? ix + 1 - p.x : p.x - ix) * delta_x_ : kInf),
        next_y_(d.y != 0.0 ? t + (d.y > 0 ? iy + 1 - p.y : p.y - iy) * delta_y_ : kInf) {}

  explicit GridWalk(const GridWalkState& s)
      : ix_(s.ix),
        iy_(s.iy),
        t_(s.t),
        step_x_(s.step_x),
        step_y_(s.step_y),
        delta_x_(s.delta_x),
        delta_y_(s.delta_y),
        next_x_(s.next_x),
        next_y_(s.next_y) {}
  GridWalkState State() const {
    return {ix_, iy_, t_, step_x_, step_y_, delta_x_, delta_y_, next_x_, next_y_};
  }

  // Returns true when an x boundary was crossed (ix changed), false for a y boundary.
  bool Step() {
    if (next_x_ < next_y_) {
      t_ = next_x_;
      next_x_ += delta_x_;
      ix_ += step_x_;
      return true;
    }
    t_ = next_y_;
    next_y_ += delta_y_;
    iy_ += step_y_;
    return false;
  }

  long ix() const { return ix_; }
  long iy() const { return iy_; }
  double t() const { return t_; }  // cells along the ray at the entry of the current cell
  int step_x() const { return step_x_; }
  int step_y() const { return step_y_; }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  long ix_, iy_;
  double t_;
  int step_x_, step_y_;
  double delta_x_, delta_y_;
  double next_x_, next_y_;
};

}  // namespace dsloc::raycast_internal
