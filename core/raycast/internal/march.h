// Distance-field ray marching of clipped rays, one ray (the reference step) and whole batches in
// lanes: scalar, and AVX2 chosen at run time (private header). Source: range_libc RM (Walsh &
// Karaman, ICRA 2018), sphere tracing (Hart 1996).
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"

namespace dsloc::raycast_internal {

// One ray clipped to the grid, in float cell units: t runs from its start to t_end.
struct MarchRay {
  float ox, oy, dx, dy, t, t_end;
};

// The ray o + t d, t in [t0, t1], clipped in double precision and rounded to float for the
// march: the one rounding that Range() and the batches share (so their ranges agree bit for bit).
inline MarchRay ToMarchRay(Vec2 o, Vec2 d, double t0, double t1) {
  return {static_cast<float>(o.x), static_cast<float>(o.y), static_cast<float>(d.x),
          static_cast<float>(d.y), static_cast<float>(t0),  static_cast<float>(t1)};
}

// The distance field the rays march on: row-major cells (distance in cells, 0 = occupied).
struct MarchField {
  const float* cells;
  int width, height;
  double resolution;  // m per cell
};

// One march step: the range (m) when the ray is in an occupied cell, kNoReturn when it left the
// grid or its span, nullopt while it goes on (t advanced by the cell's distance, at least 1).
inline std::optional<double> MarchStep(const MarchField& f, MarchRay& ray) {
  if (!(ray.t <= ray.t_end)) return kNoReturn;
  const int x = static_cast<int>(ray.ox + ray.t * ray.dx);
  const int y = static_cast<int>(ray.oy + ray.t * ray.dy);
  if (x < 0 || y < 0 || x >= f.width || y >= f.height) return kNoReturn;
  const float d = f.cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(f.width) +
                          static_cast<std::size_t>(x)];
  if (d <= 0.0f) return static_cast<double>(ray.t) * f.resolution;
  ray.t += std::max(d, 1.0f);
  return std::nullopt;
}

// out[slots[k]] = the range of rays[k] (MarchStep until it ends) for k < n; every kernel gives
// the same ranges bit for bit.
void MarchScalar(const MarchField& f, const MarchRay* rays, const std::size_t* slots, std::size_t n,
                 double* out);
void MarchAvx2(const MarchField& f, const MarchRay* rays, const std::size_t* slots, std::size_t n,
               double* out);
void MarchAvx512(const MarchField& f, const MarchRay* rays, const std::size_t* slots, std::size_t n,
                 double* out);
// True when this CPU runs AVX2 and the field's cell indices fit the 32-bit gather.
bool MarchAvx2Usable(const MarchField& f);
// True when this CPU runs AVX-512 F and the field's cell indices fit the 32-bit gather.
bool MarchAvx512Usable(const MarchField& f);
// MarchAvx512 where usable, else MarchAvx2 where usable, else MarchScalar.
void March(const MarchField& f, const MarchRay* rays, const std::size_t* slots, std::size_t n,
           double* out);

}  // namespace dsloc::raycast_internal
