// Exact cell walks of a batch of rays, eight lanes per AVX-512 register (eight in flight),
// compiled for AVX-512 (F, VL) alone. Source: Amanatides & Woo (1987); Intel intrinsics guide.
#include <immintrin.h>

#include <cstdint>

#include "core/common/laser_scan.h"
#include "core/raycast/internal/walk_batch.h"

// GCC 12's AVX-512 intrinsics start from an "undefined" register, which its flow analysis
// reports as maybe uninitialized (a compiler bug, fixed in GCC 13); silenced for this file.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace dsloc::raycast_internal {
namespace {

constexpr int kWidth = 8;   // doubles per register
constexpr int kGroups = 8;  // registers stepped in turn, so that one's gather hides the other's

// Lanes in structure-of-arrays form; a dead lane has t_end < t and no slot.
struct Lanes {
  alignas(64) double t[kGroups][kWidth];
  alignas(64) double t_end[kGroups][kWidth];
  alignas(64) double next_x[kGroups][kWidth];
  alignas(64) double next_y[kGroups][kWidth];
  alignas(64) double delta_x[kGroups][kWidth];
  alignas(64) double delta_y[kGroups][kWidth];
  alignas(32) std::int32_t ix[kGroups][kWidth];
  alignas(32) std::int32_t iy[kGroups][kWidth];
  alignas(32) std::int32_t step_x[kGroups][kWidth];
  alignas(32) std::int32_t step_y[kGroups][kWidth];
  std::size_t slot[kGroups][kWidth];
  unsigned alive[kGroups];  // bit k: lane k holds a ray
};

void Load(Lanes& l, int g, int k, const WalkRay* ray, std::size_t slot) {
  if (ray == nullptr) {
    l.t[g][k] = 0.0;
    l.t_end[g][k] = -1.0;
    l.next_x[g][k] = l.next_y[g][k] = l.delta_x[g][k] = l.delta_y[g][k] = 0.0;
    l.ix[g][k] = l.iy[g][k] = l.step_x[g][k] = l.step_y[g][k] = 0;
    l.alive[g] &= ~(1u << k);
    return;
  }
  const GridWalkState& w = ray->walk;
  l.t[g][k] = w.t;
  l.t_end[g][k] = ray->t_end;
  l.next_x[g][k] = w.next_x;
  l.next_y[g][k] = w.next_y;
  l.delta_x[g][k] = w.delta_x;
  l.delta_y[g][k] = w.delta_y;
  l.ix[g][k] = static_cast<std::int32_t>(w.ix);
  l.iy[g][k] = static_cast<std::int32_t>(w.iy);
  l.step_x[g][k] = w.step_x;
  l.step_y[g][k] = w.step_y;
  l.slot[g][k] = slot;
  l.alive[g] |= 1u << k;
}

}  // namespace

// Each lane does exactly WalkOne's operations: the parameter test, the cell's occupancy, then
// GridWalk::Step (the x boundary when next_x < next_y, else the y one) and the grid test. The
// groups take turns one step at a time, so that one's gather hides the others'.
__attribute__((target("avx512f,avx512vl"))) void WalkAvx512(const WalkGrid& g, const WalkRay* rays,
                                                            const std::size_t* slots, std::size_t n,
                                                            double* out) {
  Lanes l;
  for (unsigned& a : l.alive) a = 0;
  std::size_t next = 0;
  int live = 0;
  for (int q = 0; q < kGroups; ++q) {
    for (int k = 0; k < kWidth; ++k) {
      if (next < n) {
        Load(l, q, k, &rays[next], slots[next]);
        ++next;
        ++live;
      } else {
        Load(l, q, k, nullptr, 0);
      }
    }
  }
  const __m256i width = _mm256_set1_epi32(g.width), height = _mm256_set1_epi32(g.height);
  const __m256i low_byte = _mm256_set1_epi32(0xff);
  alignas(64) double t_at[kWidth];
  while (live > 0) {
    for (int q = 0; q < kGroups; ++q) {
      if (l.alive[q] == 0) continue;  // a small batch's last rays: skip the emptied groups
      const __m512d t = _mm512_load_pd(l.t[q]);
      const __mmask8 within = _mm512_cmp_pd_mask(t, _mm512_load_pd(l.t_end[q]), _CMP_LE_OQ);
      const __m256i ix0 = _mm256_load_si256(reinterpret_cast<const __m256i*>(l.ix[q]));
      const __m256i iy0 = _mm256_load_si256(reinterpret_cast<const __m256i*>(l.iy[q]));
      const __m256i index = _mm256_add_epi32(_mm256_mullo_epi32(iy0, width), ix0);
      const __m256i cell =
          _mm256_mmask_i32gather_epi32(_mm256_setzero_si256(), within, index, g.occupied, 1);
      const __mmask8 hit = _mm256_mask_test_epi32_mask(within, cell, low_byte);
      const __mmask8 go = within & ~hit;
      // Step: the x boundary where next_x < next_y, else the y one.
      const __m512d next_x = _mm512_load_pd(l.next_x[q]), next_y = _mm512_load_pd(l.next_y[q]);
      const __mmask8 x = _mm512_mask_cmp_pd_mask(go, next_x, next_y, _CMP_LT_OQ);
      const __mmask8 y = go & ~x;
      _mm512_store_pd(t_at, t);
      _mm512_store_pd(l.t[q], _mm512_mask_mov_pd(_mm512_mask_mov_pd(t, y, next_y), x, next_x));
      _mm512_store_pd(l.next_x[q],
                      _mm512_mask_add_pd(next_x, x, next_x, _mm512_load_pd(l.delta_x[q])));
      _mm512_store_pd(l.next_y[q],
                      _mm512_mask_add_pd(next_y, y, next_y, _mm512_load_pd(l.delta_y[q])));
      const __m256i step_x = _mm256_load_si256(reinterpret_cast<const __m256i*>(l.step_x[q]));
      const __m256i step_y = _mm256_load_si256(reinterpret_cast<const __m256i*>(l.step_y[q]));
      const __m256i ix = _mm256_mask_add_epi32(ix0, x, ix0, step_x);
      const __m256i iy = _mm256_mask_add_epi32(iy0, y, iy0, step_y);
      _mm256_store_si256(reinterpret_cast<__m256i*>(l.ix[q]), ix);
      _mm256_store_si256(reinterpret_cast<__m256i*>(l.iy[q]), iy);
      const __mmask8 inside =
          _mm256_mask_cmplt_epu32_mask(_mm256_cmplt_epu32_mask(ix, width), iy, height);
      // A lane ends past its span, in an occupied cell (its range) or out of the grid.
      for (unsigned ended = (~static_cast<unsigned>(within) | hit | (go & ~inside)) & l.alive[q];
           ended != 0; ended &= ended - 1) {
        const int k = __builtin_ctz(ended);
        out[l.slot[q][k]] = (hit >> k) & 1 ? t_at[k] * g.resolution : kNoReturn;
        if (next < n) {
          Load(l, q, k, &rays[next], slots[next]);
          ++next;
        } else {
          Load(l, q, k, nullptr, 0);
          --live;
        }
      }
    }
  }
}

}  // namespace dsloc::raycast_internal
