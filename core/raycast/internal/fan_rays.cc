// The fan's rotated rays one beam at a time, and the kernel dispatch.
// Source: core/raycast/internal/fan_rays.h.
#include "core/raycast/internal/fan_rays.h"

namespace dsloc::raycast_internal {

void RotatedRaysScalar(Vec2 o, Vec2 rot, const double* ux, const double* uy, std::size_t n,
                       const FanClip& c, const FanRays& out) {
  for (std::size_t j = 0; j < n; ++j) {
    if (j % 8 == 0) out.ok[j / 8] = 0;
    MarchRay r;
    if (!RotatedRay(o, rot, {ux[j], uy[j]}, c, r)) continue;
    out.ok[j / 8] |= static_cast<std::uint8_t>(1u << (j % 8));
    out.dx[j] = r.dx;
    out.dy[j] = r.dy;
    out.t0[j] = r.t;
    out.t1[j] = r.t_end;
  }
}

void RotatedRays(Vec2 o, Vec2 rot, const double* ux, const double* uy, std::size_t n,
                 const FanClip& c, const FanRays& out) {
  if (RotatedRaysAvx512Usable()) {
    RotatedRaysAvx512(o, rot, ux, uy, n, c, out);
  } else if (RotatedRaysAvx2Usable()) {
    RotatedRaysAvx2(o, rot, ux, uy, n, c, out);
  } else {
    RotatedRaysScalar(o, rot, ux, uy, n, c, out);
  }
}

}  // namespace dsloc::raycast_internal
