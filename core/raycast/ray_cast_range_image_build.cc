// The range image's build: the first wall face of every stored ray at every lattice position.
// Source: Amanatides & Woo (1987) grid traversal with distance-field skipping (exact EDT).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "core/common/laser_scan.h"
#include "core/map/distance_field.h"
#include "core/raycast/internal/grid_walk.h"
#include "core/raycast/internal/range_image_common.h"
#include "core/raycast/internal/range_image_lattice.h"
#include "core/raycast/ray_cast_range_image.h"

namespace dsloc {
namespace {

using raycast_internal::FloorToLong;
using raycast_internal::kMiss;
using raycast_internal::kSelf;
using raycast_internal::kTwoPi;
using raycast_internal::kYAxis;

// The face through which the ray o + t d (o inside the grid, |d| = 1) first enters an occupied
// cell. Far from walls it skips by the distance field: a point in a cell whose centre is D cells
// from the nearest occupied centre is at least D - sqrt(2) from every occupied cell, so a step of
// D - 1.5 (>= 1 cell when D >= 2.5) cannot jump over one; near walls it walks cell by cell (DDA),
// which is exact.
std::uint16_t FirstFace(const OccupancyMask& occ, const DistanceField& field, Vec2 o, Vec2 d) {
  const int w = occ.width(), h = occ.height();
  int ix = static_cast<int>(FloorToLong(o.x)), iy = static_cast<int>(FloorToLong(o.y));
  if (occ.At(ix, iy)) return kSelf;
  double t = 0.0;
  for (;;) {
    // Skip phase.
    float dist = field.AtCells(ix, iy);
    if (!std::isfinite(dist)) return kMiss;
    while (dist >= 2.5f) {
      t += static_cast<double>(dist) - 1.5;
      const Vec2 p = o + t * d;
      ix = static_cast<int>(FloorToLong(p.x));
      iy = static_cast<int>(FloorToLong(p.y));
      if (ix < 0 || iy < 0 || ix >= w || iy >= h) return kMiss;
      dist = field.AtCells(ix, iy);
    }
    // Grid-walk phase from the point at t (its cell is free: the skips keep a margin to every
    // wall).
    raycast_internal::GridWalk walk(o + t * d, d, t, ix, iy);
    while (dist < 2.5f) {
      const bool x_face = walk.Step();
      ix = static_cast<int>(walk.ix());
      iy = static_cast<int>(walk.iy());
      t = walk.t();
      if (!occ.Inside(ix, iy)) return kMiss;
      const std::uint16_t face =
          x_face ? static_cast<std::uint16_t>(walk.step_x() > 0 ? ix : ix + 1)
                 : static_cast<std::uint16_t>(kYAxis | (walk.step_y() > 0 ? iy : iy + 1));
      if (occ.At(ix, iy)) return face;
      dist = field.AtCells(ix, iy);
    }
  }
}

}  // namespace

namespace raycast_internal {

std::vector<std::uint8_t> FaceEntryBits(const OccupancyMask& mask) {
  const int w = mask.width(), h = mask.height();
  std::vector<std::uint8_t> bits(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) + 3, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      bits[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
           static_cast<std::size_t>(x)] =
          static_cast<std::uint8_t>((mask.At(x, y) ? 1 : 0) | (mask.Occupied(x - 1, y) ? 2 : 0) |
                                    (mask.Occupied(x, y - 1) ? 4 : 0));
    }
  }
  return bits;
}

}  // namespace raycast_internal

RangeImageRayCaster::RangeImageRayCaster(const OccupancyGrid& grid, RangeImageParams params)
    : params_(params),
      width_(grid.width()),
      height_(grid.height()),
      lattice_w_(0),
      lattice_h_(0),
      resolution_(grid.resolution()),
      bin_scale_(params.bins / kTwoPi),
      frame_(grid),
      exact_(grid),
      t_limit_(2.0 * (grid.width() + grid.height())),
      mask_(grid),
      entry_bits_(raycast_internal::FaceEntryBits(mask_)) {
  if (params.lattice_stride < 1 || params.bins < 2 || grid.width() >= 0x7ffe ||
      grid.height() >= 0x7ffe) {
    throw std::invalid_argument(
        "RangeImageRayCaster: lattice_stride >= 1, bins >= 2 and grid sides < 32766 cells");
  }
  const int s = params.lattice_stride;
  lattice_w_ = (width_ + s - 1) / s;
  lattice_h_ = (height_ + s - 1) / s;
  const DistanceField field(grid);
  const auto bins = static_cast<std::size_t>(params.bins);
  std::vector<Vec2> dirs(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    const double a = static_cast<double>(k) / bin_scale_;
    dirs[k] = {std::cos(a), std::sin(a)};
  }
  faces_.resize(
      static_cast<std::size_t>(lattice_w_) * static_cast<std::size_t>(lattice_h_) * bins + 1,
      kMiss);
  std::size_t e = 0;
  for (int v = 0; v < lattice_h_; ++v) {
    for (int u = 0; u < lattice_w_; ++u) {
      // The block centre (clamped into the grid for a partial last block), or if its cell is
      // occupied the centre of the block's first free cell; no free cell: kSelf.
      std::optional<Vec2> o = Vec2{std::min(0.5 * s * (2 * u + 1), width_ - 0.5),
                                   std::min(0.5 * s * (2 * v + 1), height_ - 0.5)};
      if (Occupied(FloorToLong(o->x), FloorToLong(o->y))) {
        o.reset();
        for (int y = v * s; !o && y < std::min((v + 1) * s, height_); ++y) {
          for (int x = u * s; !o && x < std::min((u + 1) * s, width_); ++x) {
            if (!Occupied(x, y)) o = Vec2{x + 0.5, y + 0.5};
          }
        }
      }
      for (std::size_t k = 0; k < bins; ++k) {
        faces_[e++] = o ? FirstFace(mask_, field, *o, dirs[k]) : kSelf;
      }
    }
  }
}

}  // namespace dsloc
