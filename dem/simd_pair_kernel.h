// dem/simd_pair_kernel.h  (internal to dem/; included by force_kernels.h)
// The pair kernel of force_kernels.h (Eqs. 1-8) four candidates at a time in AVX2, or eight in
// AVX-512 (selected at run time, simd.h): one body, simd_pair_kernel.inc, compiled once per
// instruction set with the operations below. Bit-identical to the scalar kernel: each lane does
// exactly the scalar kernel's IEEE operations in the same order (+, -, *, /, sqrt are correctly
// rounded in AVX2 and AVX-512 as in SSE2 scalar code; this code is compiled with
// -ffp-contract=off, so no multiply-add is fused, and uses no FMA intrinsic). Branches become
// blends that compute both sides per lane and keep the side the scalar code takes (the
// no-tension clip, the Coulomb cap, open or touching); a NaN or inf in the side a lane does not
// take is discarded by the blend.
// The area law's series tier is chosen per lane (the 6-, 9- and 14-term Horner sums are each
// evaluated in vector form when a lane needs it, and blended), and a lane beyond the series
// (e >= 0.1: the closed form) gets the scalar NormalisedSegmentArea of its own e.
//
// The vector part computes, per lane, the force on the centres, the torques, the records, the
// new spring and the terms of the energy sums; a scalar pass over the lanes, in list order,
// then hands them to the sink and adds the terms to the running sums, addition for addition as
// the scalar kernel does (the per-disk sums and the energy sums keep their fixed order).
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "dem/contact_geometry.h"
#include "dem/contact_law.h"
#include "dem/contact_list.h"
#include "dem/kernel_input.h"
#include "dem/tangential_law.h"

#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
#define RATCHET_HAVE_AVX2_KERNEL 1
#include <immintrin.h>
#define RATCHET_AVX2 __attribute__((target("avx2")))
#define RATCHET_AVX512 __attribute__((target("avx512f,avx512dq")))
#else
#define RATCHET_HAVE_AVX2_KERNEL 0
#endif

namespace dem::internal {

#if RATCHET_HAVE_AVX2_KERNEL

namespace avx2 {

using V = __m256d;
using M = __m256d;  // a lane mask: all ones or all zeros per lane
inline constexpr int kWidth = 4;
inline constexpr int kAllLanes = 0xF;

RATCHET_AVX2 inline V Set1(double a) { return _mm256_set1_pd(a); }
RATCHET_AVX2 inline V Add(V a, V b) { return _mm256_add_pd(a, b); }
RATCHET_AVX2 inline V Sub(V a, V b) { return _mm256_sub_pd(a, b); }
RATCHET_AVX2 inline V Mul(V a, V b) { return _mm256_mul_pd(a, b); }
RATCHET_AVX2 inline V Div(V a, V b) { return _mm256_div_pd(a, b); }
RATCHET_AVX2 inline V Neg(V a) { return _mm256_xor_pd(a, _mm256_set1_pd(-0.0)); }
RATCHET_AVX2 inline V Abs(V a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }
// std::copysign(m, s): the magnitude of m with the sign bit of s.
RATCHET_AVX2 inline V CopySign(V m, V s) {
  const V sign = _mm256_set1_pd(-0.0);
  return _mm256_or_pd(_mm256_andnot_pd(sign, m), _mm256_and_pd(sign, s));
}
RATCHET_AVX2 inline V Sqrt(V a) { return _mm256_sqrt_pd(a); }
RATCHET_AVX2 inline V Zero() { return _mm256_setzero_pd(); }
// The ordered, quiet comparisons of the scalar code (false for a NaN lane).
RATCHET_AVX2 inline M Lt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
RATCHET_AVX2 inline M Ge(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
RATCHET_AVX2 inline M Gt(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
// mask ? a : b, lane by lane.
RATCHET_AVX2 inline V Select(M mask, V a, V b) { return _mm256_blendv_pd(b, a, mask); }
// Bit k of the result is lane k of the mask.
RATCHET_AVX2 inline int Bits(M mask) { return _mm256_movemask_pd(mask); }
RATCHET_AVX2 inline V Load(const double* p) { return _mm256_load_pd(p); }  // p 32-byte aligned
RATCHET_AVX2 inline void Store(double* p, V a) { _mm256_store_pd(p, a); }
RATCHET_AVX2 inline V LoadU(const double* p) { return _mm256_loadu_pd(p); }
RATCHET_AVX2 inline void StoreU(double* p, V a) { _mm256_storeu_pd(p, a); }
// Lane k is base[idx[k]] (four scalar loads: on the earlier AMD EPYC faster than vgatherdpd).
RATCHET_AVX2 inline V LoadIdx(const double* base, const std::uint32_t* idx) {
  return _mm256_setr_pd(base[idx[0]], base[idx[1]], base[idx[2]], base[idx[3]]);
}

#define RATCHET_SIMD_TARGET RATCHET_AVX2
#include "dem/simd_pair_kernel.inc"
#undef RATCHET_SIMD_TARGET

}  // namespace avx2

// The same operations on eight lanes (AVX-512 F and DQ: DQ for the bitwise and/or/xor on doubles).
namespace avx512 {

using V = __m512d;
using M = __mmask8;  // bit k: lane k
inline constexpr int kWidth = 8;
inline constexpr int kAllLanes = 0xFF;

RATCHET_AVX512 inline V Set1(double a) { return _mm512_set1_pd(a); }
RATCHET_AVX512 inline V Add(V a, V b) { return _mm512_add_pd(a, b); }
RATCHET_AVX512 inline V Sub(V a, V b) { return _mm512_sub_pd(a, b); }
RATCHET_AVX512 inline V Mul(V a, V b) { return _mm512_mul_pd(a, b); }
RATCHET_AVX512 inline V Div(V a, V b) { return _mm512_div_pd(a, b); }
RATCHET_AVX512 inline V Neg(V a) { return _mm512_xor_pd(a, _mm512_set1_pd(-0.0)); }
RATCHET_AVX512 inline V Abs(V a) { return _mm512_andnot_pd(_mm512_set1_pd(-0.0), a); }
RATCHET_AVX512 inline V CopySign(V m, V s) {
  const V sign = _mm512_set1_pd(-0.0);
  return _mm512_or_pd(_mm512_andnot_pd(sign, m), _mm512_and_pd(sign, s));
}
// (maskz with every lane: the plain _mm512_sqrt_pd trips a false -Wmaybe-uninitialized in GCC 12)
RATCHET_AVX512 inline V Sqrt(V a) { return _mm512_maskz_sqrt_pd(kAllLanes, a); }
RATCHET_AVX512 inline V Zero() { return _mm512_setzero_pd(); }
RATCHET_AVX512 inline M Lt(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
RATCHET_AVX512 inline M Ge(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_GE_OQ); }
RATCHET_AVX512 inline M Gt(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
RATCHET_AVX512 inline V Select(M mask, V a, V b) { return _mm512_mask_blend_pd(mask, b, a); }
RATCHET_AVX512 inline int Bits(M mask) { return static_cast<int>(mask); }
RATCHET_AVX512 inline V Load(const double* p) { return _mm512_load_pd(p); }  // p 64-byte aligned
RATCHET_AVX512 inline void Store(double* p, V a) { _mm512_store_pd(p, a); }
RATCHET_AVX512 inline V LoadU(const double* p) { return _mm512_loadu_pd(p); }
RATCHET_AVX512 inline void StoreU(double* p, V a) { _mm512_storeu_pd(p, a); }
// Lane k is base[idx[k]] (eight scalar loads: on the Zen 5 host 20-25 % faster per step than
// vgatherdpd, bench/README.md).
RATCHET_AVX512 inline V LoadIdx(const double* base, const std::uint32_t* idx) {
  return _mm512_setr_pd(base[idx[0]], base[idx[1]], base[idx[2]], base[idx[3]], base[idx[4]],
                        base[idx[5]], base[idx[6]], base[idx[7]]);
}

#define RATCHET_SIMD_TARGET RATCHET_AVX512
#include "dem/simd_pair_kernel.inc"
#undef RATCHET_SIMD_TARGET

}  // namespace avx512

#endif  // RATCHET_HAVE_AVX2_KERNEL

}  // namespace dem::internal
