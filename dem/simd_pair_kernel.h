// dem/simd_pair_kernel.h  (internal to dem/; included by force_kernels.h)
// The pair kernel of force_kernels.h (Eqs. 1-8) four candidates at a time, in AVX2 (selected at
// run time, simd.h). Bit-identical to the scalar kernel: each lane does exactly the scalar
// kernel's IEEE operations in the same order (+, -, *, /, sqrt are correctly rounded in AVX2 as
// in SSE2 scalar code; the target is "avx2" without "fma", and this code is compiled with
// -ffp-contract=off, so no multiply-add is fused). Branches become blends that compute both
// sides per lane and keep the side the scalar code takes (the no-tension clip, the Coulomb cap,
// open or touching); a NaN or inf in the side a lane does not take is discarded by the blend.
// The area law's series tier is chosen per lane (the 6-, 9- and 14-term Horner sums are each
// evaluated in vector form when a lane needs it, and blended), and a lane beyond the series
// (e >= 0.1: the closed form) gets the scalar NormalisedSegmentArea of its own e.
//
// The vector part computes, per lane, the force on the centres, the torques, the records, the
// new spring and the terms of the energy sums; a scalar pass over the four lanes, in list order,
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
#else
#define RATCHET_HAVE_AVX2_KERNEL 0
#endif

namespace dem::internal {

#if RATCHET_HAVE_AVX2_KERNEL

namespace avx2 {

using V = __m256d;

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
// mask ? a : b, lane by lane (mask: all ones or all zeros per lane).
RATCHET_AVX2 inline V Select(V mask, V a, V b) { return _mm256_blendv_pd(b, a, mask); }
// Lane k is base[idx[k]] (four scalar loads: on this AMD EPYC faster than vgatherdpd).
RATCHET_AVX2 inline V Load4(const double* base, const std::uint32_t* idx) {
  return _mm256_setr_pd(base[idx[0]], base[idx[1]], base[idx[2]], base[idx[3]]);
}

// Horner over the first kTerms series coefficients, from the top term, as SegmentSeries
// (contact_geometry.h).
template <int kTerms>
RATCHET_AVX2 inline V SeriesPolynomial(V e) {
  V p = Set1(kSegmentSeries[kTerms - 1]);
  for (int k = kTerms - 2; k >= 0; --k) p = Add(Mul(p, e), Set1(kSegmentSeries[k]));
  return p;
}

// NormalisedSegmentArea (contact_geometry.h) per lane. Each lane takes its own tier, as the
// scalar code: e < 2e-3 the 6-term series, e < 2e-2 the 9-term one, e < 0.1 the 14-term one,
// each (e sqrt(e)) p; a tier is evaluated only if a lane needs it. A lane beyond (the closed
// form, or NaN) gets the scalar function of its e.
RATCHET_AVX2 __attribute__((always_inline)) inline V SegmentArea(V e) {
  const V t6 = _mm256_cmp_pd(e, Set1(2e-3), _CMP_LT_OQ);
  const V t9 = _mm256_cmp_pd(e, Set1(2e-2), _CMP_LT_OQ);
  const V t14 = _mm256_cmp_pd(e, Set1(kSegmentSeriesLimit), _CMP_LT_OQ);
  const int m6 = _mm256_movemask_pd(t6), m9 = _mm256_movemask_pd(t9),
            m14 = _mm256_movemask_pd(t14);
  V p = SeriesPolynomial<6>(e);
  if (m6 != 0xF) {
    if (m9 & ~m6) p = Select(t6, p, SeriesPolynomial<9>(e));
    if (m14 & ~m9) p = Select(t9, p, SeriesPolynomial<kSegmentSeriesTerms>(e));
  }
  V s = Mul(Mul(e, _mm256_sqrt_pd(e)), p);
  if (m14 != 0xF) {
    alignas(32) double el[4], sl[4];
    _mm256_store_pd(el, e);
    _mm256_store_pd(sl, s);
    for (int k = 0; k < 4; ++k) {
      if (!(m14 & (1 << k))) sl[k] = NormalisedSegmentArea(el[k]);
    }
    s = _mm256_load_pd(sl);
  }
  return s;
}

// The elastic normal force f_n^e of Law per lane (contact_law.h), the same expression as
// Law::Force on PairOverlap.
template <typename Law>
RATCHET_AVX2 __attribute__((always_inline)) inline V ElasticForce(
    V k_n, V r_i, V r_j, V inv_r_i, V inv_r_j, V inv_lc, V delta, V s_i, V s_j) {
  if constexpr (Law::kKind == NormalLaw::kHooke) {
    (void)r_i, (void)r_j, (void)inv_r_i, (void)inv_r_j, (void)inv_lc, (void)s_i, (void)s_j;
    return Mul(k_n, delta);  // LinearSpring::Force
  } else {
    static_assert(Law::kKind == NormalLaw::kOverlapArea, "a new law needs its vector form here");
    const V area = Add(Mul(Mul(r_i, r_i), SegmentArea(Mul(s_i, inv_r_i))),
                       Mul(Mul(r_j, r_j), SegmentArea(Mul(s_j, inv_r_j))));
    return Mul(Mul(k_n, area), inv_lc);  // OverlapAreaLaw::Force, Eq. 3
  }
}

}  // namespace avx2

// The candidates [begin, begin + n) of one chunk of PairForcesChunk (one pass: no list of the
// touching ones, which did not pay here, bench/README.md), four at a time: every full group of
// four; returns how many were done (a multiple of 4), the rest is the scalar loop's.
// *visc_sum and *fric_sum are running sums, as in PairForcesChunk.
template <typename Law, typename TLaw, bool kFriction, bool kDamping, typename Sink>
RATCHET_AVX2 std::size_t PairForcesAvx2(const KernelInput& in,
                                        ContactList* cl,
                                        std::size_t begin,
                                        std::size_t n,
                                        const Sink& sink,
                                        double* visc_sum,
                                        double* fric_sum) {
  using namespace avx2;
  static_assert(std::is_same_v<TLaw, CundallStrackLaw> || std::is_same_v<TLaw, PathIndependentLaw>,
                "a new tangential law needs its vector form here");
  const std::uint32_t* __restrict ci = cl->i.data();
  const std::uint32_t* __restrict cj = cl->j.data();
  double* __restrict xi = kFriction ? cl->xi.data() : nullptr;
  double* __restrict fn_out = cl->normal_force.data();
  double* __restrict ft_out = cl->tangential_force.data();
  std::uint8_t* __restrict sl_out = cl->sliding.data();
  const double* __restrict reduced_mass = cl->reduced_mass.data();
  const double* __restrict inv_lc = cl->inv_contact_length.data();
  // The disks' arrays in locals (the sink's stores could otherwise be assumed to alias them).
  const double* __restrict x = in.x;
  const double* __restrict y = in.y;
  const double* __restrict vx = in.vx;
  const double* __restrict vy = in.vy;
  const double* __restrict omega = in.omega;
  const double* __restrict radius = in.radius;
  const double* __restrict inv_radius = in.inv_radius;
  const double* __restrict ux = in.ux;
  const double* __restrict uy = in.uy;
  const double* __restrict uphi = in.uphi;
  const double k_n_s = in.k_n, k_t_s = in.k_t, g_t_s = in.gamma_t;
  const bool tangential_damping = kDamping && g_t_s > 0.0;
  const V k_n = Set1(k_n_s), k_t = Set1(k_t_s), mu = Set1(in.mu), g_n = Set1(in.gamma_n),
          g_t = Set1(g_t_s), u_scale = Set1(in.u_scale);
  const V zero = _mm256_setzero_pd(), one = Set1(1.0), two = Set1(2.0), half = Set1(0.5);
  double visc = *visc_sum, fric = *fric_sum;
  const std::size_t n4 = n - n % 4;
  for (std::size_t q = 0; q < n4; q += 4) {
    // The group's contacts and disks (scalar loads: faster than vgatherdpd here, bench/README.md).
    const std::size_t c0 = begin + q;
    const std::uint32_t* i_l = ci + c0;
    const std::uint32_t* j_l = cj + c0;
    const V dx = Sub(Load4(x, i_l), Load4(x, j_l));
    const V dy = Sub(Load4(y, i_l), Load4(y, j_l));
    const V r_i = Load4(radius, i_l), r_j = Load4(radius, j_l);
    const V r_sum = Add(r_i, r_j);
    const V d2 = Add(Mul(dx, dx), Mul(dy, dy));
    const V open = _mm256_cmp_pd(d2, Mul(r_sum, r_sum), _CMP_GE_OQ);  // the scalar test
    const int open_bits = _mm256_movemask_pd(open);
    V xi_old = zero;
    if constexpr (kFriction) xi_old = _mm256_loadu_pd(xi + c0);
    alignas(32) double fcx_l[4], fcy_l[4], ti_l[4], tj_l[4], vn_l[4], vt_l[4], work_l[4],
        open_l[4];
    int slide_bits = 0;
    V fn_v = zero, ftc_v = zero, xi_v = zero;  // the records of the touching lanes
    if (open_bits != 0xF) {  // at least one lane touches: the forces of every lane
      const V d = _mm256_sqrt_pd(d2), inv_d = Div(one, d);
      const V nx = Mul(dx, inv_d), ny = Mul(dy, inv_d);  // from j to i
      const V delta = Sub(r_sum, d);
      const V s_i = Mul(Mul(Mul(delta, Sub(Mul(two, r_j), delta)), half), inv_d);
      const V s_j = Sub(delta, s_i);
      const V l_i = Sub(r_i, s_i), l_j = Sub(r_j, s_j);
      const V f_el = ElasticForce<Law>(k_n, r_i, r_j, Load4(inv_radius, i_l),
                                       Load4(inv_radius, j_l), _mm256_loadu_pd(inv_lc + c0), delta,
                                       s_i, s_j);
      V f_n = f_el, f_t = zero, m_eff = zero, rvx = zero, rvy = zero;
      if constexpr (kDamping) {  // Eq. 8, normal part; no tension
        m_eff = _mm256_loadu_pd(reduced_mass + c0);
        rvx = Sub(Load4(vx, i_l), Load4(vx, j_l));
        rvy = Sub(Load4(vy, i_l), Load4(vy, j_l));
        const V v_n = Add(Mul(rvx, nx), Mul(rvy, ny));
        f_n = Sub(f_el, Mul(Mul(m_eff, g_n), v_n));
        f_n = Select(_mm256_cmp_pd(f_n, zero, _CMP_LT_OQ), zero, f_n);
        _mm256_store_pd(vn_l, Mul(Sub(f_n, f_el), v_n));
      }
      const V tx = Neg(ny), ty = nx;
      // The arms (tangential_law.h): Cundall-Strack l_i, l_j, alpha = 1; path-independent
      // R_i, R_j, alpha = (R_i + R_j) / d.
      constexpr bool kScaled = TLaw::kScaled;
      const V a_i = kScaled ? r_i : l_i, a_j = kScaled ? r_j : l_j;
      const V alpha = kScaled ? Mul(r_sum, inv_d) : one;
      (void)alpha;
      if constexpr (kFriction) {  // Eqs. 4-6 in displacement form; CundallStrack, contact_law.h
        const V dux = Sub(Load4(ux, i_l), Load4(ux, j_l));
        const V duy = Sub(Load4(uy, i_l), Load4(uy, j_l));
        V du_t = Add(Mul(dux, tx), Mul(duy, ty));
        if constexpr (kScaled) du_t = Mul(alpha, du_t);
        const V du = Mul(u_scale, Sub(du_t, Add(Mul(a_i, Load4(uphi, i_l)),
                                                 Mul(a_j, Load4(uphi, j_l)))));
        const V cap = kScaled ? Div(Mul(mu, f_el), alpha) : Mul(mu, f_el);
        const V xi_trial = Add(xi_old, du);
        const V slide = _mm256_cmp_pd(Mul(k_t, Abs(xi_trial)), cap, _CMP_GT_OQ);
        const V xi_new = Select(slide, CopySign(Div(cap, k_t), xi_trial), xi_trial);
        _mm256_store_pd(work_l, Mul(Mul(Mul(k_t, half), Add(xi_old, xi_new)), Sub(xi_trial, xi_new)));
        xi_v = xi_new;
        slide_bits = _mm256_movemask_pd(slide);
        f_t = Mul(Neg(k_t), xi_new);  // Eq. 4
      }
      if (tangential_damping) {  // Eq. 8, tangential part (not capped)
        V v_t = Add(Mul(rvx, tx), Mul(rvy, ty));
        if constexpr (kScaled) v_t = Mul(alpha, v_t);
        v_t = Sub(v_t, Add(Mul(a_i, Load4(omega, i_l)), Mul(a_j, Load4(omega, j_l))));
        const V mg = Mul(m_eff, g_t);
        f_t = Sub(f_t, Mul(mg, v_t));
        _mm256_store_pd(vt_l, Mul(Mul(mg, v_t), v_t));
      }
      const V f_tc = kScaled ? Mul(alpha, f_t) : f_t;  // along t on the centres
      _mm256_store_pd(fcx_l, Add(Mul(f_n, nx), Mul(f_tc, tx)));
      _mm256_store_pd(fcy_l, Add(Mul(f_n, ny), Mul(f_tc, ty)));
      _mm256_store_pd(ti_l, Mul(a_i, f_t));  // Eq. 10
      _mm256_store_pd(tj_l, Mul(a_j, f_t));
      fn_v = f_n;
      ftc_v = f_tc;
    }
    // The records (an open lane: 0, and its spring reset), four at a time.
    _mm256_storeu_pd(fn_out + c0, Select(open, zero, fn_v));
    _mm256_storeu_pd(ft_out + c0, Select(open, zero, ftc_v));
    if constexpr (kFriction) _mm256_storeu_pd(xi + c0, Select(open, zero, xi_v));
    slide_bits &= ~open_bits;
    for (int k = 0; k < 4; ++k) sl_out[c0 + k] = (slide_bits >> k) & 1;
    if constexpr (kFriction) {  // an open contact: Cundall-Strack resets the spring
      if (open_bits) _mm256_store_pd(open_l, Mul(Mul(Mul(half, k_t), xi_old), xi_old));  // SpringEnergy
    }
    // The sums and the sink, in list order, as the scalar kernel.
    for (int k = 0; k < 4; ++k) {
      const std::size_t c = c0 + k;
      if (open_bits & (1 << k)) {
        if constexpr (kFriction) fric += open_l[k];
        sink.Open(c);
        continue;
      }
      if constexpr (kDamping) visc -= vn_l[k];
      if constexpr (kFriction) {
        if (slide_bits & (1 << k)) fric += work_l[k];
      }
      if (tangential_damping) visc += vt_l[k];
      sink.Pair(c, i_l[k], j_l[k], fcx_l[k], fcy_l[k], ti_l[k], tj_l[k],
                kFriction || tangential_damping);
    }
  }
  *visc_sum = visc;
  *fric_sum = fric;
  return n4;
}

#endif  // RATCHET_HAVE_AVX2_KERNEL

}  // namespace dem::internal
