// dem/contact_law.h
// The contact laws, one home each (paper Sec. II: Garcia-Rojo, Alonso-Marroquin & Herrmann,
// Phys. Rev. E 72, 041302 (2005)).
//
// A normal law is a struct of pure functions of the overlap of one touching pair (PairOverlap):
//
//   Force(k_n, o)      elastic normal force f_n^e [N]               the hot kernel, measurements
//   Energy(k_n, o)     stored energy U = int_0^delta f_n^e [J/m]    the energy ledger (Stored())
//   Stiffness(k_n, o)  tangent stiffness d f_n^e / d delta [N/m]    the stability limit
//
// with k_n [N/m] the normal stiffness of ContactModel. Damping (Eq. 8) and the no-tension clip
// are added by the kernel on top of f_n^e, whatever the law. Beside the pair laws: the linear
// disk-wall law of Eq. 9 (LinearSpring, used for walls whatever the pair law) and the
// Cundall-Strack tangential spring of Eqs. 4-5 (CundallStrack), which the kernels advance once
// per step by the step displacement of the integrator (integrator.h).
//
// Dispatch. The kernels are chosen once, when the World is built: WithNormalLaw(kind, f) calls
// f(Law{}) with the struct registered for `kind`, so that f can instantiate a template on it
// (world.cc: PairKernelImpl<Law, friction, damping>). No virtual call per contact; the law's
// functions inline into the loop. Callers outside the hot loop use the run-time forms
// ElasticForce / ElasticEnergy / TangentStiffness below, which dispatch the same way.
//
// Adding a normal law takes exactly:
//   1. an enumerator in `enum class NormalLaw`;
//   2. a struct like HookeLaw below: kKind (that enumerator), kName (its name in scene files and
//      messages), Force, Energy and Stiffness, each citing its equation;
//   3. its struct in the `NormalLaws` list (the registration).
// The kernel instantiations, the energy ledger, the measurements, the stability estimate, the
// string table (scene reader, writer, error messages) and the invariant tests of
// tests/dem/contact_law_test.cc (U' = f, f' = k, names round trip) then cover it; add its closed
// forms to that test. Two things are not automatic: a law that needs more than PairOverlap holds
// (a velocity, a history slot) must extend PairOverlap and the kernel (force_kernels.h), and
// biaxial::BiaxialDef::DtLimit assumes no contact is stiffer than k_n (true of both laws here:
// the area law's 2h/L_c < 1); revisit it for a stiffer law.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dem/contact_geometry.h"
#include "dem/enum_names.h"

namespace dem {

enum class NormalLaw {
  kOverlapArea,  // f_n = k_n A / L_c, L_c = R_i + R_j (Eq. 3): the paper's law, the default
  kHooke,        // f_n = k_n delta: linear spring, for comparison with other DEM codes
};

// What a normal law may read about one touching pair; all of it is at hand in the kernel.
// Sagittas as in contact_geometry.h: s_i = delta (2 R_j - delta) / (2 d), s_j = delta - s_i.
struct PairOverlap {
  double r_i, r_j;          // radii R_i, R_j [m]
  double inv_r_i, inv_r_j;  // 1 / R_i, 1 / R_j [1/m] (Particles::inv_radius)
  double inv_lc;            // 1 / L_c = 1 / (R_i + R_j) [1/m] (ContactList::inv_contact_length)
  double delta;             // overlap R_i + R_j - d [m], > 0
  double s_i, s_j;          // sagittas of the lens [m]
};

// The overlap of disks i, j whose centres are d = R_i + R_j - delta apart [m], with the
// reciprocals computed here (callers that hold the stored ones fill PairOverlap themselves).
inline PairOverlap MakePairOverlap(double r_i, double r_j, double delta, double d) {
  const LensSagittas s = ComputeSagittas(r_i, r_j, delta, d);
  return {r_i, r_j, 1.0 / r_i, 1.0 / r_j, 1.0 / (r_i + r_j), delta, s.s_i, s.s_j};
}

// A linear spring on the overlap: the disk-wall law of Eq. 9, f_b = k_n delta (the dashpot
// gamma_b m v_b is the kernel's), and the pair law HookeLaw.
struct LinearSpring {
  static double Force(double k_n, double delta) { return k_n * delta; }
  static double Energy(double k_n, double delta) { return 0.5 * k_n * delta * delta; }
  static double Stiffness(double k_n) { return k_n; }
};

// Paper Eq. 3: f_n^e = k_n A / L_c with A the lens area of the two disks (exact,
// contact_geometry.h) and L_c = R_i + R_j.
struct OverlapAreaLaw {
  static constexpr NormalLaw kKind = NormalLaw::kOverlapArea;
  static constexpr std::string_view kName = "area";

  // Eq. 3, with A = R_i^2 S(s_i / R_i) + R_j^2 S(s_j / R_j) (contact_geometry.h).
  static double Force(double k_n, const PairOverlap& o) {
    const double area = o.r_i * o.r_i * NormalisedSegmentArea(o.s_i * o.inv_r_i) +
                        o.r_j * o.r_j * NormalisedSegmentArea(o.s_j * o.inv_r_j);
    return k_n * area * o.inv_lc;
  }
  // U = (k_n / L_c) int_0^delta A(delta') d delta' (Eq. 3 is conservative; LensAreaIntegral).
  static double Energy(double k_n, const PairOverlap& o) {
    return k_n / (o.r_i + o.r_j) * LensAreaIntegral(o.r_i, o.r_j, o.delta);
  }
  // d f / d delta = (k_n / L_c) dA / d delta = k_n 2h / L_c: dA/d delta is the chord length 2h,
  // h = sqrt(s_i (2 R_i - s_i)); it grows like sqrt(delta).
  static double Stiffness(double k_n, const PairOverlap& o) {
    const double half_chord = std::sqrt(o.s_i * (2.0 * o.r_i - o.s_i));
    return k_n * 2.0 * half_chord / (o.r_i + o.r_j);
  }
};

// f_n^e = k_n delta: the linear spring of most DEM codes (LAMMPS gran/hooke), for comparison.
struct HookeLaw {
  static constexpr NormalLaw kKind = NormalLaw::kHooke;
  static constexpr std::string_view kName = "hooke";

  static double Force(double k_n, const PairOverlap& o) {
    return LinearSpring::Force(k_n, o.delta);
  }
  static double Energy(double k_n, const PairOverlap& o) {
    return LinearSpring::Energy(k_n, o.delta);
  }
  static double Stiffness(double k_n, const PairOverlap& /*o*/) {
    return LinearSpring::Stiffness(k_n);
  }
};

// --- The registration: every normal law, once. The first is the default of ContactModel.
template <typename... Laws>
struct LawList {};
using NormalLaws = LawList<OverlapAreaLaw, HookeLaw>;

namespace internal {
template <typename F, typename Law, typename... Rest>
decltype(auto) DispatchNormalLaw(NormalLaw kind, F& f, LawList<Law, Rest...>) {
  if constexpr (sizeof...(Rest) == 0) {
    return f(Law{});  // ContactModel::Validate refuses a kind that is not registered
  } else {
    if (kind == Law::kKind) return f(Law{});
    return DispatchNormalLaw(kind, f, LawList<Rest...>{});
  }
}
template <typename... Laws>
constexpr std::array<EnumName<NormalLaw>, sizeof...(Laws)> NamesOfLaws(LawList<Laws...>) {
  return {{{Laws::kKind, Laws::kName}...}};
}
}  // namespace internal

// Calls f(Law{}) with the law registered for `kind` and returns what it returns (every
// instantiation of f must return the same type).
template <typename F>
decltype(auto) WithNormalLaw(NormalLaw kind, F&& f) {
  return internal::DispatchNormalLaw(kind, f, NormalLaws{});
}

// Calls f(Law{}) once for every registered law, in registration order (tests, listings).
template <typename F>
void ForEachNormalLaw(F&& f) {
  [&]<typename... Laws>(LawList<Laws...>) { (f(Laws{}), ...); }(NormalLaws{});
}

// The string table of NormalLaw, in registration order: "area", "hooke".
inline constexpr auto kNormalLawNames = internal::NamesOfLaws(NormalLaws{});
constexpr std::string_view ToString(NormalLaw law) { return NameOf(kNormalLawNames, law); }
constexpr std::optional<NormalLaw> NormalLawFromString(std::string_view s) {
  return ValueOf(kNormalLawNames, s);
}
inline std::vector<std::string> NormalLawNames() { return NamesOf(kNormalLawNames); }
constexpr bool IsRegistered(NormalLaw law) { return ToString(law) != "?"; }

// Run-time forms for callers outside the hot loop (one dispatch per call).
inline double ElasticForce(NormalLaw law, double k_n, const PairOverlap& o) {
  return WithNormalLaw(law, [&](auto l) { return decltype(l)::Force(k_n, o); });
}
inline double ElasticEnergy(NormalLaw law, double k_n, const PairOverlap& o) {
  return WithNormalLaw(law, [&](auto l) { return decltype(l)::Energy(k_n, o); });
}
inline double TangentStiffness(NormalLaw law, double k_n, const PairOverlap& o) {
  return WithNormalLaw(law, [&](auto l) { return decltype(l)::Stiffness(k_n, o); });
}

// --- The tangential law: Cundall-Strack scalar spring with the Coulomb cap (Eqs. 4-5).
// Advanced once per step by the relative tangential displacement du [m] of the contact points;
// cap = mu f_n^e [N], k_t [N/m]. Returns the elastic tangential force f_t^e = -k_t xi along t
// (Eq. 4); updates the spring *xi [m], adds the sliding work to *friction [J/m] (energy.h) and
// sets *sliding when |f_t^e| = mu f_n^e.
inline double CundallStrack(
    double du, double cap, double k_t, double* xi, double* friction, std::uint8_t* sliding) {
  const double xi_old = *xi;
  const double xi_trial = xi_old + du;  // Eq. 5 while |f_t| < mu f_n
  double xi_new = xi_trial;
  *sliding = 0;
  if (k_t * std::abs(xi_trial) > cap) {  // sliding: the spring holds the cap, |f_t| = mu f_n
    xi_new = std::copysign(cap / k_t, xi_trial);
    *sliding = 1;
    *friction += k_t * 0.5 * (xi_old + xi_new) * (xi_trial - xi_new);
  }
  *xi = xi_new;
  return -k_t * xi_new;  // Eq. 4
}

// Energy k_t xi^2 / 2 [J/m] of a tangential spring xi [m]: stored while the contact lasts, and
// counted as friction when it opens (Cundall-Strack resets the spring).
inline double SpringEnergy(double k_t, double xi) { return 0.5 * k_t * xi * xi; }

}  // namespace dem
