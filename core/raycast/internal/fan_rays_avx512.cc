// The fan's rotated rays eight beams per AVX-512 register, compiled for AVX-512 F and VL.
// Source: core/raycast/internal/fan_rays.h (the same operations lane by lane).
#include <immintrin.h>

#include "core/raycast/internal/fan_rays.h"

// GCC 12's AVX-512 intrinsics start from an "undefined" register, which its flow analysis
// reports as maybe uninitialized (a compiler bug, fixed in GCC 13); silenced for this file.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#define DSLOC_AVX512 __attribute__((target("avx512f,avx512vl")))

namespace dsloc::raycast_internal {
namespace {

// std::min(a, b) and std::max(a, b) as the standard orders them ((b < a) ? b : a, and
// (a < b) ? b : a), so that equal values and signed zeros come out as in the scalar code.
DSLOC_AVX512 inline __m512d Min(__m512d a, __m512d b) {
  return _mm512_mask_blend_pd(_mm512_cmp_pd_mask(b, a, _CMP_LT_OQ), a, b);
}
DSLOC_AVX512 inline __m512d Max(__m512d a, __m512d b) {
  return _mm512_mask_blend_pd(_mm512_cmp_pd_mask(a, b, _CMP_LT_OQ), a, b);
}

// RoundsAlike per lane: the two float roundings compared as floats (AVX's compare).
DSLOC_AVX512 inline __mmask8 RoundsAlike8(__m512d v, __m512d guard) {
  const __m256 lo = _mm512_cvtpd_ps(_mm512_sub_pd(v, guard));
  const __m256 hi = _mm512_cvtpd_ps(_mm512_add_pd(v, guard));
  return static_cast<__mmask8>(_mm256_movemask_ps(_mm256_cmp_ps(lo, hi, _CMP_EQ_OQ)));
}

}  // namespace

bool RotatedRaysAvx512Usable() {
  static const bool avx512 =
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  return avx512;
}

DSLOC_AVX512 void RotatedRaysAvx512(Vec2 o, Vec2 rot, const double* ux, const double* uy,
                                    std::size_t n, const FanClip& c, const FanRays& out) {
  const __m512d rx = _mm512_set1_pd(rot.x), ry = _mm512_set1_pd(rot.y);
  const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  const __m512d min_component = _mm512_set1_pd(kMinComponent);
  const __m512d direction_guard = _mm512_set1_pd(kDirectionGuard);
  const __m512d span_guard = _mm512_set1_pd(kSpanGuard);
  const __m512d neg_ox = _mm512_set1_pd(-o.x), neg_oy = _mm512_set1_pd(-o.y);
  const __m512d far_x = _mm512_set1_pd(c.width - o.x), far_y = _mm512_set1_pd(c.height - o.y);
  const __m512d max_cells = _mm512_set1_pd(c.max_cells);
  for (std::size_t j = 0; j < n; j += 8) {
    const std::size_t left = n - j;
    const __mmask8 lanes = left >= 8 ? __mmask8{0xFF} : static_cast<__mmask8>((1u << left) - 1u);
    const __m512d u = _mm512_maskz_loadu_pd(lanes, ux + j);
    const __m512d v = _mm512_maskz_loadu_pd(lanes, uy + j);
    const __m512d d_x = _mm512_sub_pd(_mm512_mul_pd(rx, u), _mm512_mul_pd(ry, v));
    const __m512d d_y = _mm512_add_pd(_mm512_mul_pd(ry, u), _mm512_mul_pd(rx, v));
    __mmask8 good = lanes;
    good &= _mm512_cmp_pd_mask(_mm512_abs_pd(d_x), min_component, _CMP_GE_OQ);
    good &= _mm512_cmp_pd_mask(_mm512_abs_pd(d_y), min_component, _CMP_GE_OQ);
    good &= RoundsAlike8(d_x, direction_guard) & RoundsAlike8(d_y, direction_guard);
    // Lanes that failed divide by a harmless 1 (their result is not used).
    const __m512d ix = _mm512_div_pd(one, _mm512_mask_blend_pd(good, one, d_x));
    const __m512d iy = _mm512_div_pd(one, _mm512_mask_blend_pd(good, one, d_y));
    const __m512d xa = _mm512_mul_pd(neg_ox, ix), xb = _mm512_mul_pd(far_x, ix);
    const __m512d ya = _mm512_mul_pd(neg_oy, iy), yb = _mm512_mul_pd(far_y, iy);
    // std::max({0, ...}) and std::min({max_cells, ...}) keep the first of equal values.
    const __m512d s0 = Max(Max(zero, Min(xa, xb)), Min(ya, yb));
    const __m512d s1 = Min(Min(max_cells, Max(xa, xb)), Max(ya, yb));
    good &= _mm512_cmp_pd_mask(_mm512_sub_pd(s1, s0), _mm512_mul_pd(span_guard, s1), _CMP_GT_OQ);
    good &= RoundsAlike8(s0, _mm512_mul_pd(span_guard, s0));
    good &= RoundsAlike8(s1, _mm512_mul_pd(span_guard, s1));
    out.ok[j / 8] = good;
    _mm256_mask_storeu_ps(out.dx + j, lanes, _mm512_cvtpd_ps(d_x));
    _mm256_mask_storeu_ps(out.dy + j, lanes, _mm512_cvtpd_ps(d_y));
    _mm256_mask_storeu_ps(out.t0 + j, lanes, _mm512_cvtpd_ps(s0));
    _mm256_mask_storeu_ps(out.t1 + j, lanes, _mm512_cvtpd_ps(s1));
  }
}

}  // namespace dsloc::raycast_internal
