// Exact cell walks one ray at a time, and the kernel dispatch.
// Source: Amanatides & Woo (1987), "A Fast Voxel Traversal Algorithm for Ray Tracing".
#include "core/raycast/internal/walk_batch.h"

#include "core/common/laser_scan.h"

namespace dsloc::raycast_internal {

double WalkOne(const WalkGrid& g, const WalkRay& ray) {
  GridWalk walk(ray.walk);
  const auto inside = [&g](long x, long y) {
    return static_cast<unsigned long>(x) < static_cast<unsigned long>(g.width) &&
           static_cast<unsigned long>(y) < static_cast<unsigned long>(g.height);
  };
  while (walk.t() <= ray.t_end) {
    if (g.occupied[static_cast<std::size_t>(walk.iy()) * static_cast<std::size_t>(g.width) +
                   static_cast<std::size_t>(walk.ix())] != 0) {
      return walk.t() * g.resolution;
    }
    walk.Step();
    if (!inside(walk.ix(), walk.iy())) break;
  }
  return kNoReturn;
}

void WalkScalar(const WalkGrid& g, const WalkRay* rays, const std::size_t* slots, std::size_t n,
                double* out) {
  for (std::size_t k = 0; k < n; ++k) out[slots[k]] = WalkOne(g, rays[k]);
}

bool WalkAvx512Usable(const WalkGrid& g) {
  static const bool avx512 =
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  const bool fits = static_cast<std::int64_t>(g.width) * g.height < (std::int64_t{1} << 31);
  return fits && avx512;
}

void Walk(const WalkGrid& g, const WalkRay* rays, const std::size_t* slots, std::size_t n,
          double* out) {
  if (WalkAvx512Usable(g)) {
    WalkAvx512(g, rays, slots, n, out);
  } else {
    WalkScalar(g, rays, slots, n, out);
  }
}

}  // namespace dsloc::raycast_internal
