// Distance-field ray marching of a batch of rays, sixteen lanes per AVX-512 register (two in
// flight), compiled for AVX-512 F alone. Source: range_libc RM (Walsh & Karaman, ICRA 2018).
#include <immintrin.h>

#include <cstdint>

#include "core/raycast/internal/march.h"
#include "core/raycast/internal/march_lanes.h"

// GCC 12's AVX-512 intrinsics start from an "undefined" register, which its flow analysis
// reports as maybe uninitialized (a compiler bug, fixed in GCC 13); silenced for this file.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace dsloc::raycast_internal {
namespace {

constexpr int kWidth = 16;  // floats per register
constexpr int kGroups = 2;  // registers stepped in turn, so that one's gather hides the other's

using Lanes = MarchLanes<kWidth, kGroups>;

}  // namespace

bool MarchAvx512Usable(const MarchField& f) {
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  const bool fits = static_cast<std::int64_t>(f.width) * f.height < (std::int64_t{1} << 31);
  return fits && avx512;
}

// Each lane does exactly MarchStep's float operations (t * d, then + o, truncation to int,
// max(d, 1) as std::max orders it), so its ranges equal MarchScalar's bit for bit.
__attribute__((target("avx512f"))) void MarchAvx512(const MarchField& f, const MarchRay* rays,
                                                    const std::size_t* slots, std::size_t n,
                                                    double* out) {
  Lanes l;
  std::size_t next = 0;
  int live = l.Fill(rays, slots, n, next);
  const __m512i width = _mm512_set1_epi32(f.width), height = _mm512_set1_epi32(f.height);
  const __m512 one = _mm512_set1_ps(1.0f), zero = _mm512_setzero_ps();
  alignas(64) float t_before[kWidth];
  while (live > 0) {
    for (int g = 0; g < kGroups; ++g) {
      const __m512 t = _mm512_load_ps(l.t[g]);
      const __m512 px =
          _mm512_add_ps(_mm512_load_ps(l.ox[g]), _mm512_mul_ps(t, _mm512_load_ps(l.dx[g])));
      const __m512 py =
          _mm512_add_ps(_mm512_load_ps(l.oy[g]), _mm512_mul_ps(t, _mm512_load_ps(l.dy[g])));
      const __m512i x = _mm512_cvttps_epi32(px), y = _mm512_cvttps_epi32(py);
      // Inside: 0 <= x < width and 0 <= y < height, as unsigned compares.
      const __mmask16 go = _mm512_mask_cmplt_epu32_mask(
          _mm512_mask_cmplt_epu32_mask(
              _mm512_cmp_ps_mask(t, _mm512_load_ps(l.t_end[g]), _CMP_LE_OQ), x, width),
          y, height);
      const __m512i index = _mm512_add_epi32(_mm512_mullo_epi32(y, width), x);
      // Lanes that do not step read 1 (no hit, no effect).
      const __m512 d = _mm512_mask_i32gather_ps(one, go, index, f.cells, 4);
      const __mmask16 hit = _mm512_mask_cmp_ps_mask(go, d, zero, _CMP_LE_OQ);
      // std::max(d, 1.0f) is (d < 1) ? 1 : d; _mm512_max_ps(1, d) is (1 > d) ? 1 : d.
      _mm512_store_ps(t_before, t);
      _mm512_store_ps(l.t[g], _mm512_add_ps(t, _mm512_max_ps(one, d)));
      // A lane ends when it does not step (kNoReturn) or hits (its range).
      unsigned ended = (~static_cast<unsigned>(go) | hit) & 0xffffu;
      while (ended != 0) {
        const int k = __builtin_ctz(ended);
        ended &= ended - 1;
        if (!l.live[g][k]) continue;
        out[l.slot[g][k]] =
            (hit >> k) & 1 ? static_cast<double>(t_before[k]) * f.resolution : kNoReturn;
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
