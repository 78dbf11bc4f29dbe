// The range image's common case in AVX-512 (F, VL; called only where the CPU has it): 8 beams.
// Source: core/raycast/ray_cast_range_image.h (candidate faces); Intel intrinsics guide.
#include <immintrin.h>

#include <limits>

#include "core/raycast/internal/range_image_common.h"

#define DSLOC_AVX512 __attribute__((target("avx512f,avx512vl")))

// GCC 12's AVX-512 intrinsics start from an "undefined" register, which its flow analysis
// reports as maybe uninitialized (a compiler bug, fixed in GCC 13); silenced for this file.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

namespace dsloc::raycast_internal {
namespace {

struct Beams {
  __m512d ox, oy, dx, dy;
};

// One candidate face per lane: t to its line (the scalar query's operations in its order),
// whether the real ray ahead enters an occupied cell from a free one there (`entry`), or crosses
// the line ahead elsewhere (`rejected`). A crossing whose cell lies outside the grid counts as
// rejected: that can only send a beam to the scalar query, never accept a wrong range.
struct Faces {
  __m512d t;
  __mmask8 entry, rejected;
  __mmask8 outside;  // crossed ahead in a cell outside the grid
};

DSLOC_AVX512 inline Faces Check(const FaceRowView& v, const Beams& b, __m256i code,
                                __mmask8 lanes) {
  const __m512d zero = _mm512_setzero_pd();
  const __m256i one = _mm256_set1_epi32(1);
  const __mmask8 valid = _mm256_mask_cmplt_epi32_mask(lanes, code, _mm256_set1_epi32(0xfffe));
  const __m256i line = _mm256_and_si256(code, _mm256_set1_epi32(0x7fff));
  const __mmask8 y_axis = _mm256_test_epi32_mask(code, _mm256_set1_epi32(0x8000));
  const __m512d o_axis = _mm512_mask_blend_pd(y_axis, b.ox, b.oy);
  const __m512d d_axis = _mm512_mask_blend_pd(y_axis, b.dx, b.dy);
  const __m512d o_other = _mm512_mask_blend_pd(y_axis, b.oy, b.ox);
  const __m512d d_other = _mm512_mask_blend_pd(y_axis, b.dy, b.dx);
  const __m512d inv = _mm512_div_pd(_mm512_set1_pd(1.0), d_axis);
  const __m512d t = _mm512_mul_pd(_mm512_sub_pd(_mm512_cvtepi32_pd(line), o_axis), inv);
  const __mmask8 ahead =
      _mm512_mask_cmp_pd_mask(_mm512_mask_cmp_pd_mask(valid, t, zero, _CMP_GE_OQ), t,
                              _mm512_set1_pd(v.t_limit), _CMP_LE_OQ);
  // The crossing's cell (x, y): the line's own cell, whose low neighbour lies across the face.
  const __m256i along = _mm512_maskz_cvttpd_epi32(
      0xff, _mm512_roundscale_pd(_mm512_add_pd(o_other, _mm512_mul_pd(t, d_other)),
                                 _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
  const __m256i x = _mm256_mask_blend_epi32(y_axis, line, along);
  const __m256i y = _mm256_mask_blend_epi32(y_axis, along, line);
  const __mmask8 inside =
      _mm256_mask_cmplt_epu32_mask(_mm256_cmplt_epu32_mask(x, _mm256_set1_epi32(v.width)), y,
                                   _mm256_set1_epi32(v.height)) &
      ahead;
  const __m256i index = _mm256_add_epi32(_mm256_mullo_epi32(y, _mm256_set1_epi32(v.width)), x);
  const __m256i bits =
      _mm256_mmask_i32gather_epi32(_mm256_setzero_si256(), inside, index, v.entry_bits, 1);
  // Going up (d > 0 along the axis) the ray enters the line's own cell from its low neighbour:
  // an entry if that cell is occupied and the neighbour free; going down, the reverse. The low
  // neighbour's bit is 1 (x - 1) for an x face, 2 (y - 1) for a y face.
  const __mmask8 self = _mm256_test_epi32_mask(bits, one);
  const __m256i shift = _mm256_mask_blend_epi32(y_axis, one, _mm256_set1_epi32(2));
  const __mmask8 low = _mm256_test_epi32_mask(_mm256_srlv_epi32(bits, shift), one);
  const __mmask8 up = _mm512_cmp_pd_mask(d_axis, zero, _CMP_GT_OQ);
  const __mmask8 entry_here = (up & self & ~low) | (~up & low & ~self);
  const __mmask8 entry = entry_here & inside;
  return {t, entry, static_cast<__mmask8>(ahead & ~entry), static_cast<__mmask8>(ahead & ~inside)};
}

// Beams j..j+7's bin positions: FanBinPosition's operations per lane.
DSLOC_AVX512 inline __m512d BinPositions(const FanView& fan, int bins_count, std::size_t j) {
  const __m512d bins = _mm512_set1_pd(bins_count), zero = _mm512_setzero_pd();
  const __m512d index =
      _mm512_add_pd(_mm512_set1_pd(static_cast<double>(j)), _mm512_setr_pd(0, 1, 2, 3, 4, 5, 6, 7));
  __m512d q = _mm512_add_pd(_mm512_set1_pd(fan.first_bin),
                            _mm512_mul_pd(index, _mm512_set1_pd(fan.bin_step)));
  for (__mmask8 m; (m = _mm512_cmp_pd_mask(q, bins, _CMP_GE_OQ)) != 0;) {
    q = _mm512_mask_sub_pd(q, m, q, bins);
  }
  for (__mmask8 m; (m = _mm512_cmp_pd_mask(q, zero, _CMP_LT_OQ)) != 0;) {
    q = _mm512_mask_add_pd(q, m, q, bins);
  }
  return q;
}

}  // namespace

bool CommonFacesAvx512Usable() {
  static const bool usable =
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
  return usable;
}

// Each lane does the scalar query's double operations in its order (d = c u - s u', t = (line -
// o) * (1 / d), along = o + t d, floor), without contraction, so accepted ranges are bit-equal.
DSLOC_AVX512 std::size_t CommonFacesAvx512(const FaceRowView& row, const FanView& fan, double* out,
                                           RestBeam* rest) {
  const __m512d c = _mm512_set1_pd(fan.c), s = _mm512_set1_pd(fan.s);
  const __m512d no_return = _mm512_set1_pd(std::numeric_limits<double>::infinity());
  const __m512d resolution = _mm512_set1_pd(fan.resolution);
  const __m512d max_range = _mm512_set1_pd(fan.max_range);
  const __m256i one = _mm256_set1_epi32(1), bins = _mm256_set1_epi32(row.bins);
  const __m256i last_bin = _mm256_set1_epi32(row.bins - 1), low16 = _mm256_set1_epi32(0xffff);
  Beams b{_mm512_set1_pd(fan.ox), _mm512_set1_pd(fan.oy), {}, {}};
  std::size_t n_rest = 0;
  for (std::size_t j = 0; j < fan.n; j += 8) {
    const std::size_t left = fan.n - j;
    const __mmask8 lanes = left >= 8 ? 0xff : static_cast<__mmask8>((1u << left) - 1);
    const __m512d ux = _mm512_maskz_loadu_pd(lanes, fan.ux + j);
    const __m512d uy = _mm512_maskz_loadu_pd(lanes, fan.uy + j);
    b.dx = _mm512_sub_pd(_mm512_mul_pd(c, ux), _mm512_mul_pd(s, uy));
    b.dy = _mm512_add_pd(_mm512_mul_pd(s, ux), _mm512_mul_pd(c, uy));
    // The bracketing bins k0 = floor(pos) (at most bins - 1) and k1 = k0 + 1 (0 after the last).
    const __m256i k0 =
        _mm256_min_epi32(_mm512_cvttpd_epi32(BinPositions(fan, row.bins, j)), last_bin);
    const __m256i k1_raw = _mm256_add_epi32(k0, one);
    const __m256i k1 = _mm256_mask_mov_epi32(k1_raw, _mm256_cmpeq_epi32_mask(k1_raw, bins),
                                             _mm256_setzero_si256());
    const __m256i zero = _mm256_setzero_si256();
    const __m256i e0 =
        _mm256_and_si256(_mm256_mmask_i32gather_epi32(zero, lanes, k0, row.faces, 2), low16);
    const __m256i e1 =
        _mm256_and_si256(_mm256_mmask_i32gather_epi32(zero, lanes, k1, row.faces, 2), low16);
    // Far from edges both stored rays saw the same face in every lane: check it once.
    const Faces f0 = Check(row, b, e0, lanes);
    const Faces f1 =
        _mm256_mask_cmpneq_epi32_mask(lanes, e0, e1) == 0 ? f0 : Check(row, b, e1, lanes);
    // The nearest entry, accepted when no rejected crossing lies before it.
    const __m512d best = _mm512_min_pd(_mm512_mask_blend_pd(f0.entry, no_return, f0.t),
                                       _mm512_mask_blend_pd(f1.entry, no_return, f1.t));
    const __m512d rejected = _mm512_min_pd(_mm512_mask_blend_pd(f0.rejected, no_return, f0.t),
                                           _mm512_mask_blend_pd(f1.rejected, no_return, f1.t));
    const __mmask8 ok = _mm512_mask_cmp_pd_mask(
        _mm512_mask_cmp_pd_mask(lanes, best, no_return, _CMP_LT_OQ), rejected, best, _CMP_GE_OQ);
    const __m512d range = _mm512_mul_pd(best, resolution);
    const __m512d value =
        _mm512_mask_blend_pd(_mm512_cmp_pd_mask(range, max_range, _CMP_LE_OQ), no_return, range);
    _mm512_mask_storeu_pd(out + j, ok, value);
    const unsigned left_over = lanes & ~ok & 0xffu;
    if (left_over == 0) continue;
    // The verdict holds unless a crossing outside the grid was counted as rejected.
    alignas(64) double best_t[8], rejected_t[8];
    _mm512_store_pd(best_t, best);
    _mm512_store_pd(rejected_t, rejected);
    const unsigned outside = f0.outside | f1.outside;
    for (unsigned m = left_over; m != 0; m &= m - 1) {
      const int k = __builtin_ctz(m);
      rest[n_rest++] = {static_cast<std::uint32_t>(j + static_cast<std::size_t>(k)),
                        ((outside >> k) & 1u) == 0, best_t[k], rejected_t[k]};
    }
  }
  return n_rest;
}

}  // namespace dsloc::raycast_internal
