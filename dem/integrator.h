// dem/integrator.h
// Time integration of Eq. 10 (translation and rotation of every disk) and of the mobile walls'
// equation of motion (walls.h), by one of two schemes. The integrator owns its extra state
// (Gear's higher derivatives, Verlet's half-step velocities); Particles does not know which is
// used.
//
// Gear-5 predictor-corrector (six values per degree of freedom; Allen & Tildesley, "Computer
// Simulation of Liquids", 1987, Sec. 3.2 and App. E, second-order equations):
//   predict  x, x', x'', x''', x'''', x''''' by the Taylor (Pascal-triangle) update;
//   evaluate forces at the predicted positions AND velocities -> a = F/m;
//   correct  r_k += c_k (dt^2/2) (a - a_pred) on the scaled values r_k = dt^k x^(k)/k!,
//            c = {c0, 251/360, 1, 11/18, 1/6, 1/60}, c0 = 3/16 (velocity-independent forces) or
//            3/20 (Gear's value for velocity-dependent forces; see docs/engine.md for which is
//            better on a damped oscillator).
// Velocity Verlet (kick-drift-kick): v_{1/2} = v + a dt/2, x += v_{1/2} dt, forces evaluated at
//   the new x with the velocity estimate v_{1/2} + a dt/2 (so viscous forces keep second order),
//   v = v_{1/2} + a_new dt/2.
//
// Both expose the displacement of every degree of freedom over the step (Gear: predicted
// x(t+dt) - x(t); Verlet: v_{1/2} dt). The tangential spring advances by the relative tangential
// displacement of the contact points computed from it, once per step (contact_law.h).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dem/enum_names.h"
#include "dem/particles.h"
#include "dem/walls.h"

namespace dem {

enum class IntegratorType { kGear5, kVelocityVerlet };

// The string table of IntegratorType (scene files, study tables, flags, messages).
inline constexpr std::array<EnumName<IntegratorType>, 2> kIntegratorTypeNames{{
    {IntegratorType::kGear5, "gear5"},
    {IntegratorType::kVelocityVerlet, "verlet"},
}};
constexpr std::string_view ToString(IntegratorType t) { return NameOf(kIntegratorTypeNames, t); }
constexpr std::optional<IntegratorType> IntegratorTypeFromString(std::string_view s) {
  return ValueOf(kIntegratorTypeNames, s);
}
inline std::vector<std::string> IntegratorTypeNames() { return NamesOf(kIntegratorTypeNames); }

inline constexpr double kGearC0Standard = 3.0 / 16.0;  // Allen & Tildesley Table E.1
inline constexpr double kGearC0VelocityDependent = 3.0 / 20.0;

class Integrator {
 public:
  void Init(IntegratorType type, double gear_c0, std::size_t n);

  // Advances x, v (and walls) to the predicted state at t + dt and fills the step displacement.
  void Predict(double dt, Particles* p, std::vector<Wall>* walls);
  // Uses p->fx, fy, torque and walls' particle_force / applied_force at the predicted state.
  void Correct(double dt, Particles* p, std::vector<Wall>* walls);
  // The same, split: disks [begin, end) only (disjoint ranges may run on different threads),
  // and the walls. Predict = PredictDisks over all disks + PredictWalls; Correct likewise.
  void PredictDisks(double dt, Particles* p, std::size_t begin, std::size_t end);
  void PredictWalls(double dt, std::vector<Wall>* walls);
  void CorrectDisks(double dt, Particles* p, std::size_t begin, std::size_t end);
  void CorrectWalls(double dt, std::vector<Wall>* walls);
  // Sets accelerations from the current forces (after the initial force evaluation).
  void InitialAccelerations(const Particles& p, std::vector<Wall>* walls);
  // Continues with the other scheme from the state after a step (a stage that cycles with
  // another integrator than it compressed with): positions, velocities and the accelerations
  // of the last force evaluation carry over; Gear's higher derivatives start at zero (as at the
  // start of a run) or are dropped. n disks; the walls' extra derivatives likewise.
  void SwitchTo(IntegratorType type, std::size_t n, std::vector<Wall>* walls);

  IntegratorType type() const { return type_; }

  // Step displacement of each DOF is disp_scale() * disp_*()[k].
  const double* disp_x() const { return type_ == IntegratorType::kGear5 ? dx_.data() : hx_.data(); }
  const double* disp_y() const { return type_ == IntegratorType::kGear5 ? dy_.data() : hy_.data(); }
  const double* disp_phi() const {
    return type_ == IntegratorType::kGear5 ? dphi_.data() : hphi_.data();
  }
  double disp_scale(double dt) const { return type_ == IntegratorType::kGear5 ? 1.0 : dt; }

  // All state arrays, in a fixed order (checkpoint and hash).
  std::vector<std::vector<double>*> StateArrays();
  std::vector<const std::vector<double>*> StateArrays() const;

 private:
  IntegratorType type_ = IntegratorType::kGear5;
  double c_[6] = {kGearC0Standard, 251.0 / 360.0, 1.0, 11.0 / 18.0, 1.0 / 6.0, 1.0 / 60.0};
  // Gear: a, x''', x'''', x''''' per DOF (x, y, phi), and the predicted step displacement.
  std::vector<double> ax_, ay_, aphi_, bx_, by_, bphi_, cx_, cy_, cphi_, ex_, ey_, ephi_;
  std::vector<double> dx_, dy_, dphi_;
  // Verlet: accelerations (ax_.. reused) and half-step velocities.
  std::vector<double> hx_, hy_, hphi_;
};

}  // namespace dem
