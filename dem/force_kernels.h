// dem/force_kernels.h  (internal to dem/)
// The hot loops: contact forces for pairs (Eqs. 1-8) and disk-wall contacts (Eq. 9), templated on
// the normal law (a struct of contact_law.h), the tangential law (tangential_law.h: the arms of
// the spring) and the configuration so that a scene pays only for
// what it uses: without friction the tangential history is neither stored nor touched, without
// damping no velocity is read, without rolling resistance (kRolling, rolling_law.h) the kernels
// are the ones before it was added. The World picks one instantiation at construction ("dispatch
// once": WithNormalLaw, WithTangentialLaw, then WithFlags below).
//
// Forces are accumulated in contact-list order (sorted keys): a fixed order, hence bit-for-bit
// deterministic, and independent of how many non-touching candidates the skin admits (adding
// nothing to a sum changes nothing). A kernel runs over a range [begin, end) of its list and
// hands each contact's force to a sink: ScatterForces adds it to the disks at once (a serial
// step, and a member's own contacts in a threaded one), SlotForces writes it to the contact's
// slot, for the contacts that a threaded step shares among its members (team_plan.h), which add
// them up in the same order. The energy terms of KernelOutput are
// summed over the range; world.cc runs the kernels over fixed blocks of contacts and adds the
// blocks' sums in order, so that they too do not depend on the number of threads.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "dem/contact_geometry.h"
#include "dem/contact_law.h"
#include "dem/contact_list.h"
#include "dem/contact_model.h"
#include "dem/kernel_input.h"
#include "dem/rolling_law.h"
#include "dem/simd.h"
#include "dem/simd_pair_kernel.h"
#include "dem/tangential_law.h"
#include "dem/team_plan.h"
#include "dem/walls.h"

namespace dem::internal {

// Turns two run-time flags into template arguments, once: returns
// f(std::bool_constant<a>{}, std::bool_constant<b>{}) (all four instantiations of f must return
// the same type).
template <typename F>
auto WithFlags(bool a, bool b, F&& f) {
  const auto with_a = [&](auto fa) {
    return b ? f(fa, std::true_type{}) : f(fa, std::false_type{});
  };
  return a ? with_a(std::true_type{}) : with_a(std::false_type{});
}

// The sinks. Pair(c, i, j, f_x, f_y, t_i, t_j, torque): contact c pushes disk i by (f_x, f_y)
// and disk j by minus that, and subtracts t_i, t_j from their torques (when `torque`: friction
// or tangential damping). Wall(c, i, f_x, f_y, t, torque): contact c pushes disk i by (f_x, f_y)
// and subtracts t from its torque. Open(c) / OpenWall(c): contact c does not touch.
// kDeferWallSums: the wall kernel adds nothing up itself but hands each disk-wall contact's normal
// force and energy terms to WallSums(c, f_n, visc, fric_a, fric_b), to be added in list order
// later (AddWallSums), so that a member of a threaded step can compute its own disks' wall
// contacts.
struct ScatterForces {
  static constexpr bool kDeferWallSums = false;
  double* __restrict fx;
  double* __restrict fy;
  double* __restrict torque;
  void Pair(std::size_t, std::uint32_t i, std::uint32_t j, double f_x, double f_y, double t_i,
            double t_j, bool with_torque) const {
    fx[i] += f_x;
    fy[i] += f_y;
    fx[j] -= f_x;
    fy[j] -= f_y;
    if (with_torque) {
      torque[i] -= t_i;
      torque[j] -= t_j;
    }
  }
  void Open(std::size_t) const {}
  void Wall(std::size_t, std::uint32_t i, double f_x, double f_y, double t, bool with_torque) const {
    if (with_torque) torque[i] -= t;
    fx[i] += f_x;
    fy[i] += f_y;
  }
  void OpenWall(std::size_t) const {}
  void WallSums(std::size_t, double, double, double, double) const {}
};

// Pair contact c goes to slot c + shift (modulo 2^64: the shift of a block whose slots begin
// below its contacts' index wraps), a disk-wall contact c to wall slot c.
struct SlotForces {
  static constexpr bool kDeferWallSums = true;
  ForceSlots* slots;
  std::size_t shift = 0;
  void Pair(std::size_t c, std::uint32_t, std::uint32_t, double f_x, double f_y, double t_i,
            double t_j, bool) const {
    slots->pair[c + shift] = PairSlot{f_x, f_y, t_i, t_j};
  }
  void Open(std::size_t c) const { Pair(c, 0, 0, 0.0, 0.0, 0.0, 0.0, false); }
  void Wall(std::size_t c, std::uint32_t, double f_x, double f_y, double t, bool) const {
    WallSlot& w = slots->wall[c];
    w.fx = f_x;
    w.fy = f_y;
    w.torque = t;
  }
  void OpenWall(std::size_t c) const { Wall(c, 0, 0.0, 0.0, 0.0, false); }
  void WallSums(std::size_t c, double f_n, double visc, double fric_a, double fric_b) const {
    WallSlot& w = slots->wall[c];
    w.normal = f_n;
    w.viscous = visc;
    w.friction_a = fric_a;
    w.friction_b = fric_b;
  }
};

// alpha x for a law that scales the relative translation (tangential_law.h), x otherwise.
template <typename TLaw>
inline double Scaled(double alpha, double x) {
  if constexpr (TLaw::kScaled) {
    return alpha * x;
  } else {
    return x;
  }
}

// Candidates per pass of PairForces (the index buffer on the stack).
inline constexpr std::size_t kPairChunk = 256;

// Whether the scalar PairForces lists the touching candidates first (TouchingCandidates) for a
// law: it pays where a touching contact is dear (the area law: +5 % per CPU second at N = 4000),
// not for Hooke (-8 %: the extra pass costs more than the mispredicted jumps it saves). The AVX2
// kernel never lists (simd_pair_kernel.h). bench/README.md.
template <typename Law>
inline constexpr bool kListTouchingFirst = Law::kKind != NormalLaw::kHooke;

// The first pass over candidates [begin, end), end - begin <= kPairChunk: writes the record of
// every candidate as open (0, and the sink's Open) and lists in todo[] those that the second pass
// must visit: the touching ones, and those whose spring must be reset (xi != 0, or with rolling
// resistance theta_r != 0). The list is
// built without a branch (the index is stored, the count advances by the test), so that the
// ~30 % of candidates inside the skin that do not touch cost no mispredicted jump. Returns the
// count. A skipped candidate is open with xi = 0: the second pass would add nothing to any sum
// (SpringEnergy(k_t, 0) = +0), so the sums are those of one pass, addition for addition.
template <bool kFriction, bool kRolling, typename Sink>
std::size_t TouchingCandidates(const KernelInput& in,
                               ContactList* cl,
                               std::size_t begin,
                               std::size_t end,
                               const Sink& sink,
                               std::uint32_t* __restrict todo) {
  const std::uint32_t* __restrict ci = cl->i.data();
  const std::uint32_t* __restrict cj = cl->j.data();
  const double* __restrict xi = kFriction ? cl->xi.data() : nullptr;
  const double* __restrict theta = kRolling ? cl->rolling.data() : nullptr;
  double* __restrict fn_out = cl->normal_force.data();
  double* __restrict ft_out = cl->tangential_force.data();
  std::uint8_t* __restrict sl_out = cl->sliding.data();
  const double* __restrict x = in.x;
  const double* __restrict y = in.y;
  const double* __restrict radius = in.radius;
  std::size_t m = 0;
  for (std::size_t c = begin; c < end; ++c) {
    const std::uint32_t i = ci[c], j = cj[c];
    const double dx = x[i] - x[j], dy = y[i] - y[j];
    const double r_sum = radius[i] + radius[j];
    bool visit = !(dx * dx + dy * dy >= r_sum * r_sum);  // the second pass's test (NaN: visit)
    if constexpr (kFriction) visit |= std::bit_cast<std::uint64_t>(xi[c]) != 0;  // also -0
    if constexpr (kRolling) visit |= std::bit_cast<std::uint64_t>(theta[c]) != 0;  // so too
    todo[m] = static_cast<std::uint32_t>(c);
    m += visit ? 1 : 0;
    fn_out[c] = 0.0;
    ft_out[c] = 0.0;
    sl_out[c] = 0;
    sink.Open(c);
  }
  return m;
}

// The forces of the candidates TouchingCandidates lists; *visc and *fric are running sums.
// kSimd (not kScalar): one pass, the candidates four (AVX2) or eight (AVX-512) at a time through
// PairForcesSimd (simd_pair_kernel.h; the caller has checked the CPU, simd.h), the rest of the
// chunk through the loop below; without the list of touching candidates, which the vector
// kernel does not need (bench/README.md).
template <typename Law, typename TLaw, bool kFriction, bool kDamping, bool kRolling,
          SimdPath kSimd, typename Sink>
void PairForcesChunk(const KernelInput& in,
                     ContactList* cl,
                     std::size_t begin,
                     std::size_t end,
                     const Sink& sink,
                     double* visc_sum,
                     double* fric_sum) {
  constexpr bool kList = kListTouchingFirst<Law> && kSimd == SimdPath::kScalar;
  std::uint32_t todo[kList ? kPairChunk : 1];
  const std::size_t n_todo =
      kList ? TouchingCandidates<kFriction, kRolling>(in, cl, begin, end, sink, todo)
            : end - begin;
  std::size_t q_first = 0;  // the candidates [0, q_first) are done by the vector kernel
#if RATCHET_HAVE_AVX2_KERNEL
  if constexpr (kSimd == SimdPath::kAvx2 && !kRolling) {
    q_first = avx2::PairForcesSimd<Law, TLaw, kFriction, kDamping>(in, cl, begin, n_todo, sink,
                                                                    visc_sum, fric_sum);
  } else if constexpr (kSimd == SimdPath::kAvx512 && !kRolling) {
    q_first = avx512::PairForcesSimd<Law, TLaw, kFriction, kDamping>(in, cl, begin, n_todo, sink,
                                                                      visc_sum, fric_sum);
  }
#else
  static_assert(kSimd == SimdPath::kScalar, "the vector kernels are not built for this target");
#endif
  // Everything in locals so that the compiler keeps pointers in registers (stores of doubles
  // through fx could otherwise be assumed to alias the KernelInput fields).
  const std::uint32_t* __restrict ci = cl->i.data();
  const std::uint32_t* __restrict cj = cl->j.data();
  double* __restrict xi = kFriction ? cl->xi.data() : nullptr;
  double* __restrict theta = kRolling ? cl->rolling.data() : nullptr;
  double* __restrict fn_out = cl->normal_force.data();
  double* __restrict ft_out = cl->tangential_force.data();
  std::uint8_t* __restrict sl_out = cl->sliding.data();
  const double* __restrict reduced_mass = cl->reduced_mass.data();
  const double* __restrict inv_lc = cl->inv_contact_length.data();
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
  const double u_scale = in.u_scale;
  const double k_n = in.k_n, k_t = in.k_t, mu = in.mu, g_n = in.gamma_n, g_t = in.gamma_t;
  const bool tangential_damping = kDamping && g_t > 0.0;
  double visc = *visc_sum, fric = *fric_sum;
  for (std::size_t q = q_first; q < n_todo; ++q) {
    const std::size_t c = kList ? todo[q] : begin + q;
    const std::uint32_t i = ci[c], j = cj[c];
    const double dx = x[i] - x[j], dy = y[i] - y[j];
    const double r_i = radius[i], r_j = radius[j], r_sum = r_i + r_j;
    const double d2 = dx * dx + dy * dy;
    if (d2 >= r_sum * r_sum) {  // open: Cundall-Strack resets the spring
      if constexpr (kFriction) {
        fric += SpringEnergy(k_t, xi[c]);
        xi[c] = 0.0;
      }
      if constexpr (kRolling) {  // so does the rolling spring (rolling_law.h)
        fric += RollingResistance::Energy(
            RollingResistance::Stiffness(k_t, RollingResistance::Radius(r_i, r_j)), theta[c]);
        theta[c] = 0.0;
      }
      fn_out[c] = 0.0;
      ft_out[c] = 0.0;
      sl_out[c] = 0;
      sink.Open(c);
      continue;
    }
    const double d = std::sqrt(d2), inv_d = 1.0 / d;
    const double nx = dx * inv_d, ny = dy * inv_d;  // from j to i
    const double delta = r_sum - d;
    // Chord midpoint (contact_geometry.h): sagittas and branch lengths l_i + l_j = d.
    const double s_i = delta * (2.0 * r_j - delta) * 0.5 * inv_d, s_j = delta - s_i;
    const double l_i = r_i - s_i, l_j = r_j - s_j;
    const PairOverlap o{r_i, r_j, inv_radius[i], inv_radius[j], inv_lc[c], delta, s_i, s_j};
    const double f_el = Law::Force(k_n, o);  // Eq. 3 or Hooke (contact_law.h)
    double f_n = f_el, f_t = 0.0, m_eff = 0.0, rvx = 0.0, rvy = 0.0;
    if constexpr (kDamping) {  // Eq. 8, normal part; no tension
      m_eff = reduced_mass[c];
      rvx = vx[i] - vx[j];
      rvy = vy[i] - vy[j];
      const double v_n = rvx * nx + rvy * ny;
      f_n = f_el - m_eff * g_n * v_n;
      if (f_n < 0.0) f_n = 0.0;
      visc -= (f_n - f_el) * v_n;
    }
    const double tx = -ny, ty = nx;
    // The spring's arms (tangential_law.h): Cundall-Strack l_i, l_j and alpha = 1.
    const TangentialArms arm = TLaw::Pair(r_i, r_j, l_i, l_j, inv_d);
    std::uint8_t sliding = 0;
    if constexpr (kFriction) {  // Eqs. 4-6 in displacement form
      const double du =
          u_scale * (Scaled<TLaw>(arm.alpha, (ux[i] - ux[j]) * tx + (uy[i] - uy[j]) * ty) -
                     (arm.a_i * uphi[i] + arm.a_j * uphi[j]));
      // Eq. 5 on the force the contact transmits, alpha f_t.
      const double cap = TLaw::kScaled ? mu * f_el / arm.alpha : mu * f_el;
      f_t = CundallStrack(du, cap, k_t, &xi[c], &fric, &sliding);
    }
    if (tangential_damping) {  // Eq. 8, tangential part (not capped: Eq. 5 caps f_t^e only)
      const double v_t =
          Scaled<TLaw>(arm.alpha, rvx * tx + rvy * ty) - (arm.a_i * omega[i] + arm.a_j * omega[j]);
      f_t -= m_eff * g_t * v_t;
      visc += m_eff * g_t * v_t * v_t;
    }
    const double f_tc = Scaled<TLaw>(arm.alpha, f_t);  // along t on the centres
    const double fcx = f_n * nx + f_tc * tx, fcy = f_n * ny + f_tc * ty;
    // Eq. 10: R_i x f = -a_i f_t, R_j x (-f) = -a_j f_t (a = l for Cundall-Strack).
    if constexpr (kRolling) {  // + M_r on i, - M_r on j (rolling_law.h), capped at mu_r R_r f_n^e
      const double r_r = RollingResistance::Radius(r_i, r_j);
      std::uint8_t at_limit = 0;
      const double m_r = RollingResistance::Torque(u_scale * (uphi[i] - uphi[j]),
                                                   RollingResistance::Limit(in.mu_r, r_r, f_el),
                                                   RollingResistance::Stiffness(k_t, r_r),
                                                   &theta[c], &fric, &at_limit);
      sink.Pair(c, i, j, fcx, fcy, arm.a_i * f_t - m_r, arm.a_j * f_t + m_r, true);
    } else {
      sink.Pair(c, i, j, fcx, fcy, arm.a_i * f_t, arm.a_j * f_t, kFriction || tangential_damping);
    }
    fn_out[c] = f_n;
    ft_out[c] = f_tc;
    sl_out[c] = sliding;
  }
  *visc_sum = visc;
  *fric_sum = fric;
}

// Contact forces of pair candidates [begin, end) into the sink (Eqs. 1-8), in list order, by
// chunks of kPairChunk candidates (PairForcesChunk: for a law with kListTouchingFirst two passes,
// TouchingCandidates then the force of each listed one; else one). The energy terms are one running sum over the range, in list order,
// then added to *out: the same additions as a single pass.
template <typename Law, typename TLaw, bool kFriction, bool kDamping, bool kRolling = false,
          SimdPath kSimd = SimdPath::kScalar, typename Sink>
void PairForces(const KernelInput& in,
                ContactList* cl,
                std::size_t begin,
                std::size_t end,
                const Sink& sink,
                KernelOutput* out) {
  double visc = 0.0, fric = 0.0;
  for (std::size_t c = begin; c < end; c += kPairChunk) {
    PairForcesChunk<Law, TLaw, kFriction, kDamping, kRolling, kSimd>(
        in, cl, c, std::min(end, c + kPairChunk), sink, &visc, &fric);
  }
  out->viscous_power += visc;
  out->friction += fric;
}

// Disk-wall contacts [begin, end) of the list, Eq. 9 (+ optional wall friction). Sets each
// wall's F_particles (over the whole list), unless the sink defers the sums (then each contact's
// terms go to the sink, and AddWallSums adds them up in the same order).
template <typename TLaw, bool kFriction, bool kDamping, bool kRolling = false, typename Sink>
void WallForces(const KernelInput& in,
                std::vector<Wall>* walls,
                ContactList* cl,
                std::size_t begin,
                std::size_t end,
                const Sink& sink,
                KernelOutput* out) {
  constexpr bool kDefer = Sink::kDeferWallSums;
  double visc = 0.0, fric = 0.0;
  if constexpr (!kDefer) {
    for (Wall& w : *walls) w.particle_force = 0.0;
  }
  for (std::size_t c = begin; c < end; ++c) {
    // The contact's energy terms: into the running sums, or (deferred) into its own, the
    // spring's and the rolling spring's apart, so that they can be added later in this order.
    double visc_c = 0.0, fric_a = 0.0, fric_b = 0.0;
    double& visc_to = kDefer ? visc_c : visc;
    double& fric_spring = kDefer ? fric_a : fric;
    double& fric_rolling = kDefer ? fric_b : fric;
    const std::uint32_t i = cl->i[c];
    Wall& w = (*walls)[cl->j[c]];
    const double nx = w.normal.x, ny = w.normal.y;
    const double gap = in.x[i] * nx + in.y[i] * ny - w.s;
    const double delta = in.radius[i] - gap;
    if (delta <= 0.0) {
      if constexpr (kFriction) {
        fric_spring += SpringEnergy(in.k_t, cl->xi[c]);
        cl->xi[c] = 0.0;
      }
      if constexpr (kRolling) {  // R_r = R_i on a wall (rolling_law.h)
        fric_rolling += RollingResistance::Energy(
            RollingResistance::Stiffness(in.k_t, in.radius[i]), cl->rolling[c]);
        cl->rolling[c] = 0.0;
      }
      cl->normal_force[c] = 0.0;
      cl->tangential_force[c] = 0.0;
      cl->sliding[c] = 0;
      sink.OpenWall(c);
      if constexpr (kDefer) sink.WallSums(c, 0.0, 0.0, fric_a, fric_b);
      continue;
    }
    const double f_el = LinearSpring::Force(in.k_n, delta);  // Eq. 9
    double f_n = f_el, f_t = 0.0;
    if constexpr (kDamping) {
      const double ddelta = w.v - (in.vx[i] * nx + in.vy[i] * ny);  // penetration rate
      f_n = f_el + in.gamma_wall * in.mass[i] * ddelta;
      if (f_n < 0.0) f_n = 0.0;
      visc_to += (f_n - f_el) * ddelta;
    }
    std::uint8_t sliding = 0;
    const double tx = -ny, ty = nx;
    double wall_torque = 0.0;  // R x f = -arm f_t
    if constexpr (kFriction) {  // walls move along n only: no tangential wall displacement
      const double arm = TLaw::WallArm(in.radius[i], gap);  // tangential_law.h
      const double du = in.u_scale * (in.ux[i] * tx + in.uy[i] * ty - arm * in.uphi[i]);
      f_t = CundallStrack(du, in.mu_wall * f_el, in.k_t, &cl->xi[c], &fric_spring, &sliding);
      wall_torque = arm * f_t;
    }
    if constexpr (kRolling) {  // the wall does not turn: d theta_r = d phi_i, R_r = R_i
      static_assert(kFriction, "rolling resistance at walls needs wall friction");
      const double r_r = in.radius[i];
      std::uint8_t at_limit = 0;
      wall_torque -= RollingResistance::Torque(in.u_scale * in.uphi[i],
                                               RollingResistance::Limit(in.mu_r, r_r, f_el),
                                               RollingResistance::Stiffness(in.k_t, r_r),
                                               &cl->rolling[c], &fric_rolling, &at_limit);
    }
    sink.Wall(c, i, f_n * nx + f_t * tx, f_n * ny + f_t * ty, wall_torque, kFriction);
    if constexpr (kDefer) {
      sink.WallSums(c, f_n, visc_c, fric_a, fric_b);
    } else {
      w.particle_force += f_n;
    }
    cl->normal_force[c] = f_n;
    cl->tangential_force[c] = f_t;
    cl->sliding[c] = sliding;
  }
  out->viscous_power += visc;
  out->friction += fric;
}

}  // namespace dem::internal
