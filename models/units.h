// Stress units of pavement practice and conversions between them (docs/design.md §6).
//
// Resilient moduli and stresses are quoted in kPa, MPa or psi. A coefficient of a normalised
// model (k1 of the MEPDG form, k of k-theta with eta = p_a) is dimensionless or carries the unit
// of M_R only; a coefficient of an unnormalised form (K1 of K1 theta^K2) carries
// [stress]^(1 - K2) and is valid only in the unit it was fitted in (see models/coefficients.h).
//
// Conversion factors are exact by definition:
//   1 MPa = 1000 kPa
//   1 psi = 1 lbf/in^2 = 4.4482216152605 N / (0.0254 m)^2 = 6.894757293168361 kPa
//           (lbf = 0.45359237 kg x 9.80665 m/s^2, international inch 0.0254 m; NIST SP 811 B.8)
//   p_a   = 101.325 kPa (standard atmosphere, NCHRP 1-37A)
//         = 0.101325 MPa = 14.695948775513449 psi
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace models {

enum class StressUnit { kKPa, kMPa, kPsi };

inline constexpr std::array<StressUnit, 3> kAllStressUnits = {StressUnit::kKPa, StressUnit::kMPa,
                                                               StressUnit::kPsi};

// kPa per psi, exact: 4.4482216152605 N / 0.00064516 m^2 / 1000.
inline constexpr double kKPaPerPsi = 4.4482216152605 / 0.00064516 / 1000.0;
inline constexpr double kKPaPerMPa = 1000.0;
// Standard atmospheric pressure [kPa] (NCHRP 1-37A normalising stress).
inline constexpr double kAtmosphericPressureKPa = 101.325;

// The spelling used in files and on the command line: "kPa", "MPa", "psi".
inline constexpr std::string_view ToString(StressUnit u) {
  switch (u) {
    case StressUnit::kKPa: return "kPa";
    case StressUnit::kMPa: return "MPa";
    case StressUnit::kPsi: return "psi";
  }
  return "?";
}

// Inverse of ToString; exact, case-sensitive spelling ("kpa" is not accepted, so that a file is
// never read with a guessed unit). std::nullopt for anything else.
inline std::optional<StressUnit> ParseStressUnit(std::string_view s) {
  for (StressUnit u : kAllStressUnits) {
    if (s == ToString(u)) return u;
  }
  return std::nullopt;
}

// "kPa, MPa, psi", for error messages and --help.
inline std::string StressUnitChoices() { return "kPa, MPa, psi"; }

// How many kPa one unit of `u` is.
inline constexpr double KPaPer(StressUnit u) {
  switch (u) {
    case StressUnit::kKPa: return 1.0;
    case StressUnit::kMPa: return kKPaPerMPa;
    case StressUnit::kPsi: return kKPaPerPsi;
  }
  return 0.0;
}

// Factor f such that a stress x expressed in `from` equals f * x expressed in `to`.
inline constexpr double StressFactor(StressUnit from, StressUnit to) {
  if (from == to) return 1.0;
  return KPaPer(from) / KPaPer(to);
}

// A stress (or modulus) value converted from one unit to another.
template <typename T>
T ConvertStress(const T& x, StressUnit from, StressUnit to) {
  return x * StressFactor(from, to);
}

// p_a = 101.325 kPa expressed in `u`.
inline constexpr double AtmosphericPressure(StressUnit u) {
  return kAtmosphericPressureKPa / KPaPer(u);
}

}  // namespace models
