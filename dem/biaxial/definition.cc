#include "dem/biaxial/definition.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dem/biaxial/monotonic_analysis.h"
#include "dem/stability.h"

namespace biaxial {

std::string ToString(StageKind k) {
  switch (k) {
    case StageKind::kCompression: return "compression";
    case StageKind::kCyclic: return "cyclic";
    case StageKind::kHold: return "hold";
    case StageKind::kMonotonic: return "monotonic";
    case StageKind::kProtocol: return "protocol";
  }
  return "compression";
}

double BiaxialDef::MeanDiskMass() const {
  return sample.density * sample.thickness * M_PI * sample.mean_radius * sample.mean_radius;
}

double BiaxialDef::CharacteristicTime() const { return std::sqrt(MeanDiskMass() / material.kn); }

namespace {
template <typename T>
std::string Got(const std::string& key, const std::string& rule, T value) {
  std::ostringstream s;
  s << key << ": " << rule << ", got " << value;
  return s.str();
}
}  // namespace

namespace {

// The checks of a compression stage's preparation (dem/biaxial/definition.h, PreparationDef).
template <typename Require>
void ValidatePreparation(const PreparationDef& pr,
                         const std::string& key,
                         const MaterialDef& material,
                         const Require& require,
                         std::vector<std::string>* problems) {
  if (!pr.active()) return;
  if (!(material.friction > 0 && material.kt_over_kn > 0)) {
    problems->push_back(key + ": a preparation friction needs a frictional material "
                              "(material.friction > 0 and material.kt_over_kn > 0)");
  }
  if (pr.friction > 0 && pr.solid_fraction > 0) {
    problems->push_back(key + ": give either friction or solid_fraction, not both");
  }
  require(pr.friction >= 0 && pr.friction <= 100, key + ".friction", "must be in (0, 100]",
          pr.friction);
  require(pr.solid_fraction >= 0 && pr.solid_fraction < 1, key + ".solid_fraction",
          "must be in (0, 1)", pr.solid_fraction);
  if (pr.solid_fraction > 0) {
    require(pr.tolerance > 0 && pr.tolerance < 0.1, key + ".tolerance", "must be in (0, 0.1)",
            pr.tolerance);
    require(pr.friction_min > 0, key + ".friction_min", "must be > 0", pr.friction_min);
    require(pr.friction_max > pr.friction_min && pr.friction_max <= 100, key + ".friction_max",
            "must be above friction_min and <= 100", pr.friction_max);
    require(pr.max_trials >= 3 && pr.max_trials <= 100, key + ".max_trials",
            "must be in [3, 100]", pr.max_trials);
  }
}

// The checks of a monotonic stage (docs/scenes.md, "Monotonic loading"): a compression to a
// positive strain below 1, at least one step per sample, and a quasi-static rate. The inertial
// number is largest where the mean stress is lowest, at the start (p = P0), and does not depend
// on the radius or the density there (monotonic_analysis.h), so it is checked here, before
// the sample exists.
template <typename Require>
void ValidateMonotonic(const StageDef& s,
                       const std::string& key,
                       double p0_over_kn,
                       double dt,
                       const Require& require,
                       std::vector<std::string>* problems) {
  require(s.strain_rate > 0 && std::isfinite(s.strain_rate), key + ".strain_rate",
          "must be > 0 [1/t_s]", s.strain_rate);
  require(s.axial_strain > 0 && s.axial_strain < 1, key + ".axial_strain", "must be in (0, 1)",
          s.axial_strain);
  require(s.samples >= 20, key + ".samples", "must be >= 20", s.samples);
  require(s.max_inertial_number > 0 && s.max_inertial_number <= 1, key + ".max_inertial_number",
          "must be in (0, 1]", s.max_inertial_number);
  if (!(s.strain_rate > 0 && s.axial_strain > 0 && dt > 0 && p0_over_kn > 0)) return;
  if (s.samples >= 20 && !(s.axial_strain / (s.strain_rate * dt) >= s.samples)) {
    std::ostringstream rule;
    rule << "gives " << s.axial_strain / (s.strain_rate * dt) << " time steps, fewer than the "
         << s.samples << " samples: lower strain_rate or samples";
    problems->push_back(Got(key + ".samples", rule.str(), s.samples));
  }
  const double i0 = InertialNumber(s.strain_rate, p0_over_kn);
  if (s.max_inertial_number > 0 && !(i0 <= s.max_inertial_number)) {
    std::ostringstream rule;
    rule << "is not quasi-static: its inertial number at P0 is " << i0 << ", above "
         << "max_inertial_number " << s.max_inertial_number << "; at most "
         << s.strain_rate * s.max_inertial_number / i0 << " [1/t_s] at this P0_over_kn";
    problems->push_back(Got(key + ".strain_rate", rule.str(), s.strain_rate));
  }
}

// The checks of a protocol stage (docs/scenes.md, "Protocol replay"): a mapping of the table's
// stresses to P0, a pulse of at least 100 steps, enough cycles per sequence for the table's
// M_R (its last cycles), a positive confinement and a peak axial stress within the range of
// loading.P0_over_kn.
template <typename Require>
void ValidateProtocol(const ProtocolStageDef& pr,
                      const std::string& key,
                      double p0_over_kn,
                      double dt,
                      const Require& require,
                      std::vector<std::string>* problems) {
  require(pr.stress_scale > 0 && std::isfinite(pr.stress_scale), key + ".stress_scale",
          "must be > 0 [" + pr.unit + "]: the table stress that is P0", pr.stress_scale);
  require(pr.pulse >= 100.0 * dt && std::isfinite(pr.pulse), key + ".pulse",
          "must be >= 100 time steps [t_s]", pr.pulse);
  require(pr.rest >= 0 && std::isfinite(pr.rest), key + ".rest",
          "must be >= 0 [t_s] (0: a quarter of the pulse)", pr.rest);
  require(pr.Rest() >= dt, key + ".rest", "must be at least one time step [t_s]", pr.Rest());
  require(pr.cycles_per_sequence == 0 || pr.cycles_per_sequence >= pr.last_cycles_averaged,
          key + ".cycles_per_sequence",
          "must be 0 (the table's) or at least the " + std::to_string(pr.last_cycles_averaged) +
              " last cycles the table's M_R averages",
          pr.cycles_per_sequence);
  require(pr.max_permanent_strain > 0 && pr.max_permanent_strain < 1,
          key + ".max_permanent_strain", "must be in (0, 1)", pr.max_permanent_strain);
  if (pr.rows.empty()) problems->push_back(key + ".protocol: the table has no sequences");
  if (!(pr.stress_scale > 0)) return;
  double peak = 0;
  for (const ProtocolRowDef& r : pr.rows) {
    if (!(r.sigma3 > 0)) {
      problems->push_back(Got(key + ".protocol",
                              "sequence " + std::to_string(r.sequence) +
                                  " has no confining stress (the lab's servo needs sigma3 > 0)",
                              r.sigma3));
    }
    if (!(r.sigma_cyclic > 0) || r.sigma_contact < 0) {
      problems->push_back(Got(key + ".protocol",
                              "sequence " + std::to_string(r.sequence) +
                                  " needs sigma_cyclic > 0 and sigma_contact >= 0",
                              r.sigma_cyclic));
    }
    peak = std::max(peak, (r.sigma3 + r.sigma_contact + r.sigma_cyclic) / pr.stress_scale);
  }
  if (!(peak * p0_over_kn <= 0.1)) {
    std::ostringstream rule;
    rule << "maps the table's largest axial stress to " << peak << " P0 = " << peak * p0_over_kn
         << " k_n, above the 0.1 k_n loading.P0_over_kn allows: raise stress_scale";
    problems->push_back(Got(key + ".stress_scale", rule.str(), pr.stress_scale));
  }
}

}  // namespace

std::vector<std::string> BiaxialDef::Validate() const {
  std::vector<std::string> p;
  auto require = [&](bool ok, const std::string& key, const std::string& rule, double v) {
    if (!ok || std::isnan(v)) p.push_back(Got(key, rule, v));
  };
  if (sample.particle_file.empty()) {
    require(sample.particles >= 2, "sample.particles", "must be >= 2", sample.particles);
    require(sample.mean_radius > 0, "sample.mean_radius", "must be > 0", sample.mean_radius);
    require(sample.radius_relative_std >= 0, "sample.radius_relative_std", "must be >= 0",
            sample.radius_relative_std);
    require(sample.radius_min > 0 && sample.radius_min <= 1.0, "sample.radius_min",
            "must be in (0, 1] mean radii", sample.radius_min);
    require(sample.radius_max >= 1.0, "sample.radius_max", "must be >= 1 mean radius",
            sample.radius_max);
    require(sample.initial_solid_fraction > 0 && sample.initial_solid_fraction <= 0.55,
            "sample.initial_solid_fraction",
            "must be in (0, 0.55] (random placement jams above)", sample.initial_solid_fraction);
    require(sample.aspect_ratio > 0, "sample.aspect_ratio", "must be > 0", sample.aspect_ratio);
    // Parameters that cannot produce a sample are refused here, before any sampling.
    // The radii are a Gaussian of relative std s truncated to [radius_min, radius_max] mean
    // radii: the draw keeps the fraction Phi((max-1)/s) - Phi((min-1)/s) of it, redrawing the
    // rest; below kMinRadiusAcceptance the bounds leave (almost) nothing to draw.
    const double s_rel = sample.radius_relative_std;
    if (s_rel > 0 && sample.radius_min <= sample.radius_max) {
      auto phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
      const double kept = phi((sample.radius_max - 1.0) / s_rel) -
                          phi((sample.radius_min - 1.0) / s_rel);
      if (!(kept >= kMinRadiusAcceptance)) {
        std::ostringstream rule;
        rule << "with radius_min = " << sample.radius_min << " and radius_max = "
             << sample.radius_max << " the bounds keep a fraction " << kept
             << " of the Gaussian radii (at least " << kMinRadiusAcceptance
             << " is needed); widen the bounds or lower the std";
        p.push_back(Got("sample.radius_relative_std", rule.str(), s_rel));
      }
    }
    require(sample.radius_min <= sample.radius_max, "sample.radius_min",
            "must be <= sample.radius_max", sample.radius_min);
    // The box holds N disks of mean area at the initial solid fraction; its shorter side must
    // hold a disk (the exact check, with the largest radius drawn, is in GenerateSample).
    if (sample.particles >= 1 && sample.initial_solid_fraction > 0 && sample.aspect_ratio > 0 &&
        sample.mean_radius > 0) {
      const double area = sample.particles * M_PI * sample.mean_radius * sample.mean_radius /
                          sample.initial_solid_fraction;
      const double height = std::sqrt(area / sample.aspect_ratio);
      const double width = sample.aspect_ratio * height;
      if (!(std::min(width, height) >= 2.0 * sample.mean_radius)) {
        std::ostringstream rule;
        rule << "gives a box of about " << width / sample.mean_radius << " x "
             << height / sample.mean_radius << " mean radii for " << sample.particles
             << " disks, narrower than one disk; use an aspect ratio closer to 1 or more "
                "particles";
        p.push_back(Got("sample.aspect_ratio", rule.str(), sample.aspect_ratio));
      }
    }
  }
  require(sample.density > 0, "sample.density", "must be > 0", sample.density);
  require(sample.thickness > 0, "sample.thickness", "must be > 0", sample.thickness);
  require(material.kn > 0, "material.kn", "must be > 0", material.kn);
  require(material.kt_over_kn >= 0, "material.kt_over_kn", "must be >= 0", material.kt_over_kn);
  require(material.friction >= 0, "material.friction", "must be >= 0", material.friction);
  require(material.rolling_friction >= 0, "material.rolling_friction", "must be >= 0",
          material.rolling_friction);
  if (material.rolling_friction > 0 && !(material.friction > 0 && material.kt_over_kn > 0)) {
    p.push_back(Got("material.rolling_friction",
                    "needs a frictional material (material.friction > 0 and "
                    "material.kt_over_kn > 0: the rolling stiffness is k_t R_r^2)",
                    material.rolling_friction));
  }
  require(material.normal_damping_time >= 0, "material.normal_damping_time", "must be >= 0",
          material.normal_damping_time);
  require(material.tangential_damping_time >= 0, "material.tangential_damping_time",
          "must be >= 0", material.tangential_damping_time);
  require(material.wall_damping_time >= 0, "material.wall_damping_time", "must be >= 0",
          material.wall_damping_time);
  require(p0_over_kn > 0 && p0_over_kn <= 0.1, "loading.P0_over_kn", "must be in (0, 0.1]",
          p0_over_kn);
  require(numerics.dt > 0, "numerics.dt", "must be > 0", numerics.dt);
  require(numerics.skin > 0, "numerics.skin", "must be > 0", numerics.skin);
  require(numerics.threads >= 0 && numerics.threads <= NumericsDef::kMaxThreads,
          "numerics.threads", "must be auto (0) or 1 .. 1024", numerics.threads);
  // A wall with a damping time shorter than a few steps would be integrated wrongly (its
  // stiffness against the packing enters the time-step check below).
  require(walls.mass > 0, "walls.mass", "must be > 0", walls.mass);
  double dt_max = numerics.dt;
  for (const StageDef& st : stages) dt_max = std::max(dt_max, st.dt);
  require(walls.damping_time >= 10.0 * dt_max, "walls.damping_time",
          "must be >= 10 time steps", walls.damping_time);
  // Time step against the integrator's stability limit (DtLimit).
  if (sample.particle_file.empty() && material.kn > 0 && sample.density > 0 && numerics.dt > 0 &&
      walls.mass > 0) {
    const double limit = DtLimit();
    std::ostringstream rule;
    rule << "must be below the " << ToString(numerics.integrator) << " stability limit "
         << limit << " t_s for the stiffest expected contact";
    if (numerics.dt > limit) p.push_back(Got("numerics.dt", rule.str(), numerics.dt));
    for (std::size_t i = 0; i < stages.size(); ++i) {
      // A stage with its own integrator is held to that scheme's limit, whichever dt it runs.
      const dem::IntegratorType in = StageIntegrator(i);
      const double stage_limit = DtLimit(in);
      const bool own = stages[i].dt > 0 || stages[i].integrator.has_value();
      if (own && StageDt(i) > stage_limit) {
        std::ostringstream r;
        r << "must be below the " << ToString(in) << " stability limit " << stage_limit
          << " t_s for the stiffest expected contact";
        const std::string key = "loading.stages[" + std::to_string(i) + "]." +
                                (stages[i].dt > 0 ? "dt" : "integrator");
        if (stages[i].dt > 0) {
          p.push_back(Got(key, r.str(), StageDt(i)));
        } else {
          std::ostringstream m;
          m << key << ": " << ToString(in) << " runs at numerics.dt = " << StageDt(i)
            << " t_s, which " << r.str() << " (give the stage its own dt)";
          p.push_back(m.str());
        }
      }
    }
  }
  if (stages.empty()) p.push_back("loading.stages: at least one stage is needed");
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const StageDef& s = stages[i];
    const std::string key = "loading.stages[" + std::to_string(i) + "]";
    require(s.dt >= 0 && std::isfinite(s.dt), key + ".dt", "must be >= 0 (0: numerics.dt)",
            s.dt);
    const double dt = StageDt(i);
    // Every duration becomes a step count (duration / dt, an int64): a duration beyond the
    // step budget would overflow the count, so it is refused rather than cast.
    auto budget = [&](double duration, const std::string& k, const std::string& what,
                      double value) {
      if (dt > 0 && std::isfinite(duration) && !(duration / dt <= kMaxStageSteps)) {
        std::ostringstream rule;
        rule << what << " must be at most " << kMaxStageSteps << " time steps ("
             << kMaxStageSteps * dt << " t_s at dt = " << dt << ")";
        p.push_back(Got(k, rule.str(), value));
      }
    };
    if (s.kind == StageKind::kCyclic) {
      budget(s.period * std::max(1, s.cycles), key + ".period", "period x cycles", s.period);
    } else if (s.kind == StageKind::kHold) {
      budget(s.duration, key + ".duration", "the duration", s.duration);
    } else if (s.kind == StageKind::kProtocol) {
      double total = 0;
      for (const ProtocolRowDef& r : s.protocol.rows) {
        total += s.protocol.Rest() +
                 static_cast<double>(s.protocol.CyclesRun(r)) * (s.protocol.pulse + s.protocol.Rest());
      }
      budget(total, key + ".pulse", "the whole replay", s.protocol.pulse);
    } else if (s.kind == StageKind::kMonotonic) {
      if (s.strain_rate > 0) {
        budget(s.axial_strain / s.strain_rate, key + ".strain_rate",
               "axial_strain / strain_rate", s.strain_rate);
      }
    } else {
      budget(s.until.max_time, key + ".until.max_time", "max_time", s.until.max_time);
      budget(s.until.check_every, key + ".until.check_every", "check_every", s.until.check_every);
    }
    if (s.kind == StageKind::kCyclic) {
      require(s.dsigma > 0 && s.dsigma < 10, key + ".dsigma", "must be in (0, 10)", s.dsigma);
      require(s.period >= 100.0 * dt, key + ".period", "must be >= 100 time steps [t_s]",
              s.period);
      require(s.cycles >= 1, key + ".cycles", "must be >= 1", s.cycles);
    } else if (s.kind == StageKind::kHold) {
      require(s.duration > 0, key + ".duration", "must be > 0", s.duration);
    } else if (s.kind == StageKind::kMonotonic) {
      ValidateMonotonic(s, key, p0_over_kn, dt, require, &p);
    } else if (s.kind == StageKind::kProtocol) {
      ValidateProtocol(s.protocol, key, p0_over_kn, dt, require, &p);
    } else {
      require(s.until.max_time > 0, key + ".until.max_time", "must be > 0", s.until.max_time);
      require(s.until.check_every >= dt, key + ".until.check_every",
              "must be >= one time step", s.until.check_every);
      ValidatePreparation(s.preparation, key + ".preparation", material, require, &p);
      require(s.ramp_time >= 0 && s.ramp_time < s.until.max_time, key + ".ramp_time",
              "must be >= 0 and below until.max_time [t_s]", s.ramp_time);
    }
    if (s.kind != StageKind::kCompression && s.ramp_time != 0.0) {
      p.push_back(key + ".ramp_time: only a compression stage ramps the pressure");
    }
    if (s.kind != StageKind::kCompression && s.preparation.active()) {
      p.push_back(key + ".preparation: only a compression stage prepares the sample");
    }
  }
  require(output.samples_per_cycle >= 8, "output.samples_per_cycle", "must be >= 8",
          output.samples_per_cycle);
  require(output.sample_interval > 0, "output.sample_interval", "must be > 0",
          output.sample_interval);
  require(output.checkpoint_every_cycles >= 0, "output.checkpoint_every_cycles", "must be >= 0",
          output.checkpoint_every_cycles);
  return p;
}

double BiaxialDef::DtLimit(dem::IntegratorType integrator) const {
  // A mobile wall carries about one linear k_n contact per mean diameter, so it acts like a
  // body of `walls.mass` mean-disk masses on one k_n; a tangential spring acts on translation
  // and rotation, about 3 k_t on the translational mass of a disk. The rolling spring
  // k_r = k_t R_r^2 (dem/rolling_law.h) adds at most 2 k_t on the same disk (k_r / I =
  // 2 k_t (R_r / R)^2 / m, R_r <= R), so 5 k_t with rolling resistance.
  const double m_min =
      MeanDiskMass() * std::min(sample.radius_min * sample.radius_min, walls.mass);
  const double k_tan = material.rolling_friction > 0 ? 5.0 : 3.0;
  const double k_max = std::max(material.kn, k_tan * material.kt_over_kn * material.kn);
  return dem::StableTimeStepBound(integrator, k_max, m_min) / CharacteristicTime();
}

BiaxialDef DefaultBiaxial() {
  BiaxialDef d;
  d.name = "default";
  StageDef compress;
  compress.kind = StageKind::kCompression;
  compress.name = "compression";
  StageDef cyclic;
  cyclic.kind = StageKind::kCyclic;
  cyclic.name = "cyclic";
  d.stages = {compress, cyclic};
  return d;
}

}  // namespace biaxial
