// The clipped rays of a beam fan from one origin by rotating the beams' unit vectors, each kept
// only where it rounds like the ray of its own cos/sin (private header). Source: the angle-sum
// rotation of the marching caster's batch; the clip is ClipRayToBox (slab method).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/common/pose2.h"
#include "core/raycast/internal/march.h"

namespace dsloc::raycast_internal {

// The grid box and the longest ray, in cells.
struct FanClip {
  double max_cells = 0.0;
  double width = 0.0, height = 0.0;
};

// The guards: a rotated direction differs from cos/sin of the summed angle by under 1e-14, and
// the span it clips by under 1e-11 relative where both components exceed 1e-3; a value whose
// float rounding is the same at +-guard rounds like the exact one's.
inline constexpr double kDirectionGuard = 1e-13, kSpanGuard = 1e-10, kMinComponent = 1e-3;

inline bool RoundsAlike(double v, double guard) {
  return static_cast<float>(v - guard) == static_cast<float>(v + guard);
}

// The ray o + t d with d = rot * u, clipped to the box (both components of d nonzero; two
// reciprocals for ClipRayToBox's four divisions: within a few ulp, inside the span guard) and
// rounded to float; false when d or the span is too close to a float rounding boundary, to an
// axis, or the span is empty (the caller then clips the ray of the angle's own cos/sin).
inline bool RotatedRay(Vec2 o, Vec2 rot, Vec2 u, const FanClip& c, MarchRay& out) {
  const Vec2 d{rot.x * u.x - rot.y * u.y, rot.y * u.x + rot.x * u.y};
  if (!(std::abs(d.x) >= kMinComponent && std::abs(d.y) >= kMinComponent &&
        RoundsAlike(d.x, kDirectionGuard) && RoundsAlike(d.y, kDirectionGuard))) {
    return false;
  }
  const double ix = 1.0 / d.x, iy = 1.0 / d.y;
  const double xa = -o.x * ix, xb = (c.width - o.x) * ix;
  const double ya = -o.y * iy, yb = (c.height - o.y) * iy;
  const double t0 = std::max({0.0, std::min(xa, xb), std::min(ya, yb)});
  const double t1 = std::min({c.max_cells, std::max(xa, xb), std::max(ya, yb)});
  if (!(t1 - t0 > kSpanGuard * t1 && RoundsAlike(t0, kSpanGuard * t0) &&
        RoundsAlike(t1, kSpanGuard * t1))) {
    return false;
  }
  out = ToMarchRay(o, d, t0, t1);
  return true;
}

// The rays of beams [0, n) in structure-of-arrays form: bit j % 8 of ok[j / 8] is
// RotatedRay(o, rot, {ux[j], uy[j]}, c, ray); where it is set, ray's direction and span are
// (dx[j], dy[j]) and [t0[j], t1[j]] (unspecified elsewhere; the origin is o rounded to float).
// Every kernel gives the same bits and values bit for bit.
struct FanRays {
  float* dx;
  float* dy;
  float* t0;
  float* t1;
  std::uint8_t* ok;  // (n + 7) / 8 bytes
};
void RotatedRaysScalar(Vec2 o, Vec2 rot, const double* ux, const double* uy, std::size_t n,
                       const FanClip& c, const FanRays& out);
void RotatedRaysAvx2(Vec2 o, Vec2 rot, const double* ux, const double* uy, std::size_t n,
                     const FanClip& c, const FanRays& out);
void RotatedRaysAvx512(Vec2 o, Vec2 rot, const double* ux, const double* uy, std::size_t n,
                       const FanClip& c, const FanRays& out);
// True when this CPU runs AVX2.
bool RotatedRaysAvx2Usable();
// True when this CPU runs AVX-512 F and VL.
bool RotatedRaysAvx512Usable();
// RotatedRaysAvx512 where usable, else RotatedRaysAvx2 where usable, else RotatedRaysScalar.
void RotatedRays(Vec2 o, Vec2 rot, const double* ux, const double* uy, std::size_t n,
                 const FanClip& c, const FanRays& out);

}  // namespace dsloc::raycast_internal
