// Distance-field ray marching of a batch of rays, eight lanes per AVX2 register (two registers
// in flight), compiled for AVX2 alone and called only where the CPU has it.
// Source: range_libc RM (Walsh & Karaman, ICRA 2018); Intel intrinsics guide (gather, compares).
#include <immintrin.h>

#include "core/raycast/internal/march.h"
#include "core/raycast/internal/march_lanes.h"

namespace dsloc::raycast_internal {
namespace {

constexpr int kWidth = 8;   // floats per register
constexpr int kGroups = 2;  // registers stepped in turn, so that one's gather hides the other's

using Lanes = MarchLanes<kWidth, kGroups>;

}  // namespace

// Each lane does exactly MarchStep's float operations (t * d, then + o, truncation to int,
// max(d, 1) as std::max orders it), so its ranges equal MarchScalar's bit for bit.
__attribute__((target("avx2"))) void MarchAvx2(const MarchField& f, const MarchRay* rays,
                                               const std::size_t* slots, std::size_t n,
                                               double* out) {
  Lanes l;
  std::size_t next = 0;
  int live = l.Fill(rays, slots, n, next);
  const __m256i width = _mm256_set1_epi32(f.width), height = _mm256_set1_epi32(f.height);
  const __m256i minus_one = _mm256_set1_epi32(-1);
  const __m256 one = _mm256_set1_ps(1.0f), zero = _mm256_setzero_ps();
  alignas(32) float t_before[kWidth];
  while (live > 0) {
    for (int g = 0; g < kGroups; ++g) {
      const __m256 t = _mm256_load_ps(l.t[g]);
      const __m256 px =
          _mm256_add_ps(_mm256_load_ps(l.ox[g]), _mm256_mul_ps(t, _mm256_load_ps(l.dx[g])));
      const __m256 py =
          _mm256_add_ps(_mm256_load_ps(l.oy[g]), _mm256_mul_ps(t, _mm256_load_ps(l.dy[g])));
      const __m256i x = _mm256_cvttps_epi32(px), y = _mm256_cvttps_epi32(py);
      const __m256 within = _mm256_cmp_ps(t, _mm256_load_ps(l.t_end[g]), _CMP_LE_OQ);
      const __m256i inside = _mm256_and_si256(
          _mm256_and_si256(_mm256_cmpgt_epi32(x, minus_one), _mm256_cmpgt_epi32(y, minus_one)),
          _mm256_and_si256(_mm256_cmpgt_epi32(width, x), _mm256_cmpgt_epi32(height, y)));
      const __m256 go = _mm256_and_ps(within, _mm256_castsi256_ps(inside));
      const __m256i index = _mm256_add_epi32(_mm256_mullo_epi32(y, width), x);
      // Lanes that do not step read 1 (no hit, no effect).
      const __m256 d = _mm256_mask_i32gather_ps(one, f.cells, index, go, 4);
      const __m256 hit = _mm256_and_ps(go, _mm256_cmp_ps(d, zero, _CMP_LE_OQ));
      // std::max(d, 1.0f) is (d < 1) ? 1 : d; _mm256_max_ps(1, d) is (1 > d) ? 1 : d.
      _mm256_store_ps(t_before, t);
      _mm256_store_ps(l.t[g], _mm256_add_ps(t, _mm256_max_ps(one, d)));
      // A lane ends when it does not step (kNoReturn) or hits (its range).
      int ended = (~_mm256_movemask_ps(go) | _mm256_movemask_ps(hit)) & 0xff;
      const int hits = _mm256_movemask_ps(hit);
      while (ended != 0) {
        const int k = __builtin_ctz(static_cast<unsigned>(ended));
        ended &= ended - 1;
        if (!l.live[g][k]) continue;
        out[l.slot[g][k]] =
            (hits >> k) & 1 ? static_cast<double>(t_before[k]) * f.resolution : kNoReturn;
        if (next < n) {
          l.Load(g, k, &rays[next], slots[next]);
          ++next;
        } else {
          l.Load(g, k, nullptr, 0);
          --live;
        }
      }
    }
  }
}

}  // namespace dsloc::raycast_internal
