// The fan's rotated rays four beams per AVX2 register (the last few beams one at a time),
// compiled for AVX2 alone. Source: core/raycast/internal/fan_rays.h (the same operations lane by
// lane).
#include <immintrin.h>

#include "core/raycast/internal/fan_rays.h"

#define DSLOC_AVX2 __attribute__((target("avx2")))

namespace dsloc::raycast_internal {
namespace {

// std::min(a, b) and std::max(a, b) as the standard orders them ((b < a) ? b : a, and
// (a < b) ? b : a), so that equal values and signed zeros come out as in the scalar code.
DSLOC_AVX2 inline __m256d Min(__m256d a, __m256d b) {
  return _mm256_blendv_pd(a, b, _mm256_cmp_pd(b, a, _CMP_LT_OQ));
}
DSLOC_AVX2 inline __m256d Max(__m256d a, __m256d b) {
  return _mm256_blendv_pd(a, b, _mm256_cmp_pd(a, b, _CMP_LT_OQ));
}

// RoundsAlike per lane, as a 4-bit mask: the two float roundings compared as floats.
DSLOC_AVX2 inline int RoundsAlike4(__m256d v, __m256d guard) {
  const __m128 lo = _mm256_cvtpd_ps(_mm256_sub_pd(v, guard));
  const __m128 hi = _mm256_cvtpd_ps(_mm256_add_pd(v, guard));
  return _mm_movemask_ps(_mm_cmp_ps(lo, hi, _CMP_EQ_OQ));
}

DSLOC_AVX2 inline int Mask(__m256d m) { return _mm256_movemask_pd(m); }

}  // namespace

bool RotatedRaysAvx2Usable() {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2;
}

DSLOC_AVX2 void RotatedRaysAvx2(Vec2 o, Vec2 rot, const double* ux, const double* uy, std::size_t n,
                                const FanClip& c, const FanRays& out) {
  const __m256d rx = _mm256_set1_pd(rot.x), ry = _mm256_set1_pd(rot.y);
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  const __m256d sign = _mm256_set1_pd(-0.0);
  const __m256d min_component = _mm256_set1_pd(kMinComponent);
  const __m256d direction_guard = _mm256_set1_pd(kDirectionGuard);
  const __m256d span_guard = _mm256_set1_pd(kSpanGuard);
  const __m256d neg_ox = _mm256_set1_pd(-o.x), neg_oy = _mm256_set1_pd(-o.y);
  const __m256d far_x = _mm256_set1_pd(c.width - o.x), far_y = _mm256_set1_pd(c.height - o.y);
  const __m256d max_cells = _mm256_set1_pd(c.max_cells);
  for (std::size_t j = 0; j < n; j += 8) out.ok[j / 8] = 0;
  std::size_t j = 0;
  for (; j + 4 <= n; j += 4) {
    const __m256d u = _mm256_loadu_pd(ux + j), v = _mm256_loadu_pd(uy + j);
    const __m256d d_x = _mm256_sub_pd(_mm256_mul_pd(rx, u), _mm256_mul_pd(ry, v));
    const __m256d d_y = _mm256_add_pd(_mm256_mul_pd(ry, u), _mm256_mul_pd(rx, v));
    int good = Mask(_mm256_cmp_pd(_mm256_andnot_pd(sign, d_x), min_component, _CMP_GE_OQ));
    good &= Mask(_mm256_cmp_pd(_mm256_andnot_pd(sign, d_y), min_component, _CMP_GE_OQ));
    good &= RoundsAlike4(d_x, direction_guard) & RoundsAlike4(d_y, direction_guard);
    // Lanes that failed divide by a harmless 1 (their result is not used).
    const __m256d keep = _mm256_castsi256_pd(_mm256_cmpeq_epi64(
        _mm256_and_si256(_mm256_set1_epi64x(good), _mm256_setr_epi64x(1, 2, 4, 8)),
        _mm256_setr_epi64x(1, 2, 4, 8)));
    const __m256d ix = _mm256_div_pd(one, _mm256_blendv_pd(one, d_x, keep));
    const __m256d iy = _mm256_div_pd(one, _mm256_blendv_pd(one, d_y, keep));
    const __m256d xa = _mm256_mul_pd(neg_ox, ix), xb = _mm256_mul_pd(far_x, ix);
    const __m256d ya = _mm256_mul_pd(neg_oy, iy), yb = _mm256_mul_pd(far_y, iy);
    // std::max({0, ...}) and std::min({max_cells, ...}) keep the first of equal values.
    const __m256d s0 = Max(Max(zero, Min(xa, xb)), Min(ya, yb));
    const __m256d s1 = Min(Min(max_cells, Max(xa, xb)), Max(ya, yb));
    good &= Mask(_mm256_cmp_pd(_mm256_sub_pd(s1, s0), _mm256_mul_pd(span_guard, s1), _CMP_GT_OQ));
    good &= RoundsAlike4(s0, _mm256_mul_pd(span_guard, s0));
    good &= RoundsAlike4(s1, _mm256_mul_pd(span_guard, s1));
    out.ok[j / 8] = static_cast<std::uint8_t>(out.ok[j / 8] | (good << (j % 8)));
    _mm_storeu_ps(out.dx + j, _mm256_cvtpd_ps(d_x));
    _mm_storeu_ps(out.dy + j, _mm256_cvtpd_ps(d_y));
    _mm_storeu_ps(out.t0 + j, _mm256_cvtpd_ps(s0));
    _mm_storeu_ps(out.t1 + j, _mm256_cvtpd_ps(s1));
  }
  for (; j < n; ++j) {
    MarchRay r;
    if (!RotatedRay(o, rot, {ux[j], uy[j]}, c, r)) continue;
    out.ok[j / 8] = static_cast<std::uint8_t>(out.ok[j / 8] | (1u << (j % 8)));
    out.dx[j] = r.dx;
    out.dy[j] = r.dy;
    out.t0[j] = r.t;
    out.t1[j] = r.t_end;
  }
}

}  // namespace dsloc::raycast_internal
