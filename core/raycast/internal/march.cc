// Distance-field ray marching of a batch of rays in scalar lanes, and the kernel dispatch.
// Source: range_libc RM (Walsh & Karaman, ICRA 2018), re-derived here.
#include "core/raycast/internal/march.h"

#include <cstdint>

namespace dsloc::raycast_internal {

void MarchScalar(const MarchField& f, const MarchRay* rays, const std::size_t* slots, std::size_t n,
                 double* out) {
  // Lanes of independent rays stepped in turn: each step of one ray waits for its load, the
  // others' steps fill that time. A lane whose ray ends takes the next ray of the batch.
  std::size_t next = 0;
  constexpr int kLanes = 16;
  MarchRay lane[kLanes];
  std::size_t slot[kLanes];
  int live = 0;
  for (; live < kLanes && next < n; ++live, ++next) {
    lane[live] = rays[next];
    slot[live] = slots[next];
  }
  while (live > 0) {
    for (int k = 0; k < live;) {
      if (const auto range = MarchStep(f, lane[k])) {
        out[slot[k]] = *range;
        if (next == n) {
          --live;
          lane[k] = lane[live];
          slot[k] = slot[live];
          continue;  // the moved lane has not stepped in this round yet
        }
        lane[k] = rays[next];
        slot[k] = slots[next];
        ++next;
      }
      ++k;
    }
  }
}

bool MarchAvx2Usable(const MarchField& f) {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  const bool fits = static_cast<std::int64_t>(f.width) * f.height < (std::int64_t{1} << 31);
  return fits && avx2;
}

void March(const MarchField& f, const MarchRay* rays, const std::size_t* slots, std::size_t n,
           double* out) {
  if (MarchAvx512Usable(f)) {
    MarchAvx512(f, rays, slots, n, out);
  } else if (MarchAvx2Usable(f)) {
    MarchAvx2(f, rays, slots, n, out);
  } else {
    MarchScalar(f, rays, slots, n, out);
  }
}

}  // namespace dsloc::raycast_internal
