#include "app/run/monotonic_summary.h"

#include <cmath>
#include <sstream>

#include "app/io/csv.h"

namespace app {

namespace {

using rio::FormatDouble;

class MonotonicEmit {
 public:
  MonotonicEmit(YAML::Emitter& e, std::vector<std::string>* unmeasured)
      : e_(e), unmeasured_(unmeasured) {}

  // key: x, or key: ~ with key_reason beside it.
  void Number(const std::string& key, double x, const std::string& why) {
    if (std::isfinite(x)) {
      e_ << YAML::Key << key << YAML::Value << FormatDouble(x);
      return;
    }
    e_ << YAML::Key << key << YAML::Value << YAML::Null;
    e_ << YAML::Key << key + "_reason" << YAML::Value << Why(why);
    Record(key, why);
  }

  // key: {value, stderr}, or {value: ~, stderr: ~, reason}.
  void Estimate(const std::string& key, const biaxial::Estimate& v, const std::string& why) {
    const bool value_ok = std::isfinite(v.value);
    const bool error_ok = value_ok && std::isfinite(v.stderr_);
    e_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
    e_ << YAML::Key << "value" << YAML::Value;
    if (value_ok) e_ << FormatDouble(v.value); else e_ << YAML::Null;
    e_ << YAML::Key << "stderr" << YAML::Value;
    if (error_ok) e_ << FormatDouble(v.stderr_); else e_ << YAML::Null;
    if (!error_ok) {
      const std::string reason = value_ok ? "its standard error is not measurable" : Why(why);
      e_ << YAML::Key << "reason" << YAML::Value << reason;
      Record(key, reason);
    }
    e_ << YAML::EndMap;
  }

 private:
  static std::string Why(const std::string& why) { return why.empty() ? "not finite" : why; }
  void Record(const std::string& key, const std::string& why) {
    if (unmeasured_) unmeasured_->push_back("monotonic." + key + ": " + Why(why));
  }
  YAML::Emitter& e_;
  std::vector<std::string>* unmeasured_;
};

}  // namespace

void WriteMonotonicBlock(YAML::Emitter& e, const biaxial::BiaxialDef& def,
                         const biaxial::MonotonicResult& r, std::vector<std::string>* unmeasured) {
  const double p0_kpa = def.P0Pascal() / 1000.0;
  const biaxial::StageDef& s = def.stages[static_cast<std::size_t>(r.stage)];
  MonotonicEmit emit(e, unmeasured);
  e << YAML::Key << "monotonic" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "stage" << YAML::Value << s.name;
  e << YAML::Key << "strain_rate" << YAML::Value << FormatDouble(s.strain_rate);
  e << YAML::Key << "samples" << YAML::Value << r.points;
  emit.Number("axial_strain", r.axial_strain, "no samples");
  emit.Number("friction_angle_peak", r.friction_angle_peak, r.peak_reason);
  emit.Number("axial_strain_at_peak", r.axial_strain_at_peak, r.peak_reason);
  emit.Number("q_peak", r.q_peak, r.peak_reason);
  emit.Estimate("friction_angle_residual", r.friction_angle_residual, r.residual_reason);
  e << YAML::Key << "final_window" << YAML::Value << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "from_axial_strain" << YAML::Value << FormatDouble(r.final_window_from);
  e << YAML::Key << "steady" << YAML::Value << r.final_window_steady;
  e << YAML::EndMap;
  emit.Number("E50", r.E50, r.E50_reason);
  emit.Number("E50_kPa", r.E50 * p0_kpa, r.E50_reason);
  emit.Estimate("initial_modulus", r.initial_modulus, r.initial_modulus_reason);
  emit.Estimate("initial_modulus_kPa",
                {r.initial_modulus.value * p0_kpa, r.initial_modulus.stderr_ * p0_kpa},
                r.initial_modulus_reason);
  emit.Estimate("dilatancy_angle_peak", r.dilatancy_angle_peak, r.dilatancy_peak_reason);
  emit.Estimate("dilatancy_angle_residual", r.dilatancy_angle_residual,
                r.dilatancy_residual_reason);
  emit.Number("inertial_number_max", r.inertial_number_max, "no samples");
  e << YAML::Key << "max_inertial_number" << YAML::Value << FormatDouble(s.max_inertial_number);
  emit.Number("sigma1_error_max", r.sigma1_error_max, "no samples");
  if (def.output.plots) e << YAML::Key << "plot" << YAML::Value << "monotonic.png";
  e << YAML::EndMap;
}

std::string InertialWarning(const biaxial::BiaxialDef& def, const biaxial::MonotonicResult& r) {
  if (r.stage < 0) return "";
  const biaxial::StageDef& s = def.stages[static_cast<std::size_t>(r.stage)];
  if (!(r.inertial_number_max > s.max_inertial_number)) return "";
  std::ostringstream w;
  w << "stage " << s.name << ": the inertial number reached " << r.inertial_number_max
    << ", above max_inertial_number " << s.max_inertial_number
    << " (the mean stress fell below P0): its results are not quasi-static";
  return w.str();
}

}  // namespace app
