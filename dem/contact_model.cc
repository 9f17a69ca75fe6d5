// dem/contact_model.cc
#include "dem/contact_model.h"

#include <cmath>
#include <sstream>

namespace dem {

namespace {
void Check(bool ok,
           const char* field,
           double value,
           const char* constraint,
           std::vector<std::string>* out) {
  if (ok) return;
  std::ostringstream s;
  s << "ContactModel::" << field << " = " << value << ", violated constraint: " << constraint;
  out->push_back(s.str());
}
}  // namespace

void ContactModel::Validate(std::vector<std::string>* d) const {
  if (!IsRegistered(normal_law)) {
    std::string names;
    for (const std::string& n : NormalLawNames()) names += (names.empty() ? "" : ", ") + n;
    d->push_back("ContactModel::normal_law = " + std::to_string(static_cast<int>(normal_law)) +
                 ", violated constraint: one of: " + names);
  }
  if (ToString(tangential_law) == "?") {
    std::string names;
    for (const std::string& n : NamesOf(kTangentialLawNames)) {
      names += (names.empty() ? "" : ", ") + n;
    }
    d->push_back(
        "ContactModel::tangential_law = " + std::to_string(static_cast<int>(tangential_law)) +
        ", violated constraint: one of: " + names);
  }
  Check(std::isfinite(normal_stiffness) && normal_stiffness > 0,
        "normal_stiffness",
        normal_stiffness,
        "> 0",
        d);
  Check(friction_coefficient >= 0, "friction_coefficient", friction_coefficient, ">= 0", d);
  Check(wall_friction_coefficient >= 0,
        "wall_friction_coefficient",
        wall_friction_coefficient,
        ">= 0",
        d);
  if (HasFriction() || HasWallFriction()) {
    Check(std::isfinite(tangential_stiffness) && tangential_stiffness > 0,
          "tangential_stiffness",
          tangential_stiffness,
          "> 0 when friction is on",
          d);
  }
  Check(std::isfinite(rolling_friction) && rolling_friction >= 0,
        "rolling_friction",
        rolling_friction,
        ">= 0",
        d);
  if (rolling_friction > 0) {
    Check(HasFriction() || HasWallFriction(),
          "rolling_friction",
          rolling_friction,
          "0 unless friction is on (k_r = k_t R_r^2)",
          d);
  }
  Check(normal_damping >= 0, "normal_damping", normal_damping, ">= 0", d);
  Check(tangential_damping >= 0, "tangential_damping", tangential_damping, ">= 0", d);
  Check(wall_damping >= 0, "wall_damping", wall_damping, ">= 0", d);
}

double LinearContactTime(double k, double gamma, double m) {
  const double w2 = k / m - 0.25 * gamma * gamma;
  return w2 > 0 ? M_PI / std::sqrt(w2) : 0.0;
}

double LinearRestitution(double k, double gamma, double m) {
  const double tc = LinearContactTime(k, gamma, m);
  return tc > 0 ? std::exp(-0.5 * gamma * tc) : 0.0;
}

double LinearRestitutionClipped(double k, double gamma, double m) {
  const double w0 = std::sqrt(k / m);
  const double zeta = gamma / (2.0 * w0);
  if (zeta >= 1.0) return 0.0;
  if (zeta == 0.0) return 1.0;
  const double s = std::sqrt(1.0 - zeta * zeta);
  const double wd = w0 * s;
  // a = 0 <=> tan(wd t) = 2 zeta s / (2 zeta^2 - 1); the root in (pi/2, pi] for zeta < 1/sqrt 2.
  const double phase = std::atan2(2.0 * zeta * s, 1.0 - 2.0 * zeta * zeta);
  const double t_star = (M_PI - phase) / wd;
  // v(t) = v0 e^{-zeta w0 t} [cos(wd t) - zeta/s sin(wd t)]
  return std::abs(std::exp(-zeta * w0 * t_star) *
                  (std::cos(wd * t_star) - zeta / s * std::sin(wd * t_star)));
}

SpringDashpot LinearContactFromCollision(double tc, double e, double m) {
  const double gamma = -2.0 * std::log(e) / tc;
  return {m * (M_PI * M_PI / (tc * tc) + 0.25 * gamma * gamma), gamma};
}

}  // namespace dem
