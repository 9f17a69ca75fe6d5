// dem/simd_pair_kernel.inc  (internal to dem/; included by simd_pair_kernel.h, once per width)
// The vector pair kernel's body, written once for any lane width: simd_pair_kernel.h includes it
// inside namespace avx2 (kWidth = 4) and inside namespace avx512 (kWidth = 8), each of which
// defines V (a vector of doubles), M (a lane mask), kWidth, kAllLanes, the operations (Set1, Add,
// Sub, Mul, Div, Sqrt, Neg, Abs, CopySign, Lt, Ge, Gt, Select, Bits, Zero, Load, Store, LoadU,
// StoreU, LoadIdx) and RATCHET_SIMD_TARGET, the function attribute of that instruction set. No
// include guard: it is meant to be included twice.

// Horner over the first kTerms series coefficients, from the top term, as SegmentSeries
// (contact_geometry.h).
template <int kTerms>
RATCHET_SIMD_TARGET inline V SeriesPolynomial(V e) {
  V p = Set1(kSegmentSeries[kTerms - 1]);
  for (int k = kTerms - 2; k >= 0; --k) p = Add(Mul(p, e), Set1(kSegmentSeries[k]));
  return p;
}

// NormalisedSegmentArea (contact_geometry.h) per lane. Each lane takes its own tier, as the
// scalar code: e < 2e-3 the 6-term series, e < 2e-2 the 9-term one, e < 0.1 the 14-term one,
// each (e sqrt(e)) p; a tier is evaluated only if a lane needs it. A lane beyond (the closed
// form, or NaN) gets the scalar function of its e.
RATCHET_SIMD_TARGET __attribute__((always_inline)) inline V SegmentArea(V e) {
  const M t6 = Lt(e, Set1(2e-3));
  const M t9 = Lt(e, Set1(2e-2));
  const M t14 = Lt(e, Set1(kSegmentSeriesLimit));
  const int m6 = Bits(t6), m9 = Bits(t9), m14 = Bits(t14);
  V p = SeriesPolynomial<6>(e);
  if (m6 != kAllLanes) {
    if (m9 & ~m6) p = Select(t6, p, SeriesPolynomial<9>(e));
    if (m14 & ~m9) p = Select(t9, p, SeriesPolynomial<kSegmentSeriesTerms>(e));
  }
  V s = Mul(Mul(e, Sqrt(e)), p);
  if (m14 != kAllLanes) {
    alignas(64) double el[kWidth], sl[kWidth];
    Store(el, e);
    Store(sl, s);
    for (int k = 0; k < kWidth; ++k) {
      if (!(m14 & (1 << k))) sl[k] = NormalisedSegmentArea(el[k]);
    }
    s = Load(sl);
  }
  return s;
}

// The elastic normal force f_n^e of Law per lane (contact_law.h), the same expression as
// Law::Force on PairOverlap.
template <typename Law>
RATCHET_SIMD_TARGET __attribute__((always_inline)) inline V ElasticForce(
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

// The candidates [begin, begin + n) of one chunk of PairForcesChunk (one pass: no list of the
// touching ones, which did not pay here, bench/README.md), kWidth at a time: every full group;
// returns how many were done (a multiple of kWidth), the rest is the scalar loop's.
// *visc_sum and *fric_sum are running sums, as in PairForcesChunk.
template <typename Law, typename TLaw, bool kFriction, bool kDamping, typename Sink>
RATCHET_SIMD_TARGET std::size_t PairForcesSimd(const KernelInput& in,
                                        ContactList* cl,
                                        std::size_t begin,
                                        std::size_t n,
                                        const Sink& sink,
                                        double* visc_sum,
                                        double* fric_sum) {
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
  const V zero = Zero(), one = Set1(1.0), two = Set1(2.0), half = Set1(0.5);
  double visc = *visc_sum, fric = *fric_sum;
  const std::size_t n_vec = n - n % kWidth;
  for (std::size_t q = 0; q < n_vec; q += kWidth) {
    // The group's contacts and disks (scalar loads: faster than vgatherdpd here, bench/README.md).
    const std::size_t c0 = begin + q;
    const std::uint32_t* i_l = ci + c0;
    const std::uint32_t* j_l = cj + c0;
    const V dx = Sub(LoadIdx(x, i_l), LoadIdx(x, j_l));
    const V dy = Sub(LoadIdx(y, i_l), LoadIdx(y, j_l));
    const V r_i = LoadIdx(radius, i_l), r_j = LoadIdx(radius, j_l);
    const V r_sum = Add(r_i, r_j);
    const V d2 = Add(Mul(dx, dx), Mul(dy, dy));
    const M open = Ge(d2, Mul(r_sum, r_sum));  // the scalar test
    const int open_bits = Bits(open);
    V xi_old = zero;
    if constexpr (kFriction) xi_old = LoadU(xi + c0);
    alignas(64) double fcx_l[kWidth], fcy_l[kWidth], ti_l[kWidth], tj_l[kWidth],
        vn_l[kWidth], vt_l[kWidth], work_l[kWidth], open_l[kWidth];
    int slide_bits = 0;
    V fn_v = zero, ftc_v = zero, xi_v = zero;  // the records of the touching lanes
    if (open_bits != kAllLanes) {  // at least one lane touches: the forces of every lane
      const V d = Sqrt(d2), inv_d = Div(one, d);
      const V nx = Mul(dx, inv_d), ny = Mul(dy, inv_d);  // from j to i
      const V delta = Sub(r_sum, d);
      const V s_i = Mul(Mul(Mul(delta, Sub(Mul(two, r_j), delta)), half), inv_d);
      const V s_j = Sub(delta, s_i);
      const V l_i = Sub(r_i, s_i), l_j = Sub(r_j, s_j);
      const V f_el = ElasticForce<Law>(k_n, r_i, r_j, LoadIdx(inv_radius, i_l),
                                       LoadIdx(inv_radius, j_l), LoadU(inv_lc + c0), delta,
                                       s_i, s_j);
      V f_n = f_el, f_t = zero, m_eff = zero, rvx = zero, rvy = zero;
      if constexpr (kDamping) {  // Eq. 8, normal part; no tension
        m_eff = LoadU(reduced_mass + c0);
        rvx = Sub(LoadIdx(vx, i_l), LoadIdx(vx, j_l));
        rvy = Sub(LoadIdx(vy, i_l), LoadIdx(vy, j_l));
        const V v_n = Add(Mul(rvx, nx), Mul(rvy, ny));
        f_n = Sub(f_el, Mul(Mul(m_eff, g_n), v_n));
        f_n = Select(Lt(f_n, zero), zero, f_n);
        Store(vn_l, Mul(Sub(f_n, f_el), v_n));
      }
      const V tx = Neg(ny), ty = nx;
      // The arms (tangential_law.h): Cundall-Strack l_i, l_j, alpha = 1; path-independent
      // R_i, R_j, alpha = (R_i + R_j) / d.
      constexpr bool kScaled = TLaw::kScaled;
      const V a_i = kScaled ? r_i : l_i, a_j = kScaled ? r_j : l_j;
      const V alpha = kScaled ? Mul(r_sum, inv_d) : one;
      (void)alpha;
      if constexpr (kFriction) {  // Eqs. 4-6 in displacement form; CundallStrack, contact_law.h
        const V dux = Sub(LoadIdx(ux, i_l), LoadIdx(ux, j_l));
        const V duy = Sub(LoadIdx(uy, i_l), LoadIdx(uy, j_l));
        V du_t = Add(Mul(dux, tx), Mul(duy, ty));
        if constexpr (kScaled) du_t = Mul(alpha, du_t);
        const V du = Mul(u_scale, Sub(du_t, Add(Mul(a_i, LoadIdx(uphi, i_l)),
                                                 Mul(a_j, LoadIdx(uphi, j_l)))));
        const V cap = kScaled ? Div(Mul(mu, f_el), alpha) : Mul(mu, f_el);
        const V xi_trial = Add(xi_old, du);
        const M slide = Gt(Mul(k_t, Abs(xi_trial)), cap);
        const V xi_new = Select(slide, CopySign(Div(cap, k_t), xi_trial), xi_trial);
        Store(work_l, Mul(Mul(Mul(k_t, half), Add(xi_old, xi_new)), Sub(xi_trial, xi_new)));
        xi_v = xi_new;
        slide_bits = Bits(slide);
        f_t = Mul(Neg(k_t), xi_new);  // Eq. 4
      }
      if (tangential_damping) {  // Eq. 8, tangential part (not capped)
        V v_t = Add(Mul(rvx, tx), Mul(rvy, ty));
        if constexpr (kScaled) v_t = Mul(alpha, v_t);
        v_t = Sub(v_t, Add(Mul(a_i, LoadIdx(omega, i_l)), Mul(a_j, LoadIdx(omega, j_l))));
        const V mg = Mul(m_eff, g_t);
        f_t = Sub(f_t, Mul(mg, v_t));
        Store(vt_l, Mul(Mul(mg, v_t), v_t));
      }
      const V f_tc = kScaled ? Mul(alpha, f_t) : f_t;  // along t on the centres
      Store(fcx_l, Add(Mul(f_n, nx), Mul(f_tc, tx)));
      Store(fcy_l, Add(Mul(f_n, ny), Mul(f_tc, ty)));
      Store(ti_l, Mul(a_i, f_t));  // Eq. 10
      Store(tj_l, Mul(a_j, f_t));
      fn_v = f_n;
      ftc_v = f_tc;
    }
    // The records (an open lane: 0, and its spring reset), a group at a time.
    StoreU(fn_out + c0, Select(open, zero, fn_v));
    StoreU(ft_out + c0, Select(open, zero, ftc_v));
    if constexpr (kFriction) StoreU(xi + c0, Select(open, zero, xi_v));
    slide_bits &= ~open_bits;
    for (int k = 0; k < kWidth; ++k) sl_out[c0 + k] = (slide_bits >> k) & 1;
    if constexpr (kFriction) {  // an open contact: Cundall-Strack resets the spring
      if (open_bits) Store(open_l, Mul(Mul(Mul(half, k_t), xi_old), xi_old));  // SpringEnergy
    }
    // The sums and the sink, in list order, as the scalar kernel.
    for (int k = 0; k < kWidth; ++k) {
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
  return n_vec;
}

