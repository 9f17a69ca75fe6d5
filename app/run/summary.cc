#include "app/run/summary.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "app/io/version.h"
#include "app/io/csv.h"
#include "app/run/monotonic_summary.h"
#include "app/run/protocol_record.h"

namespace app {

biaxial::SteadyState AnalyseLastCyclicStage(const biaxial::BiaxialDef& def,
                                        const std::vector<biaxial::CycleRecord>& cycles,
                                        std::vector<biaxial::CycleRecord>* stage_cycles) {
  stage_cycles->clear();
  if (cycles.empty()) return biaxial::SteadyState{};
  const int last = cycles.back().stage;
  for (const auto& c : cycles) {
    if (c.stage == last) stage_cycles->push_back(c);
  }
  return biaxial::AnalyseSteadyState(*stage_cycles, def.analysis);
}

YAML::Node SummaryNode(const YAML::Node& root, std::initializer_list<const char*> path) {
  YAML::Node n = root;  // (reset, not assignment: assigning a YAML::Node writes through)
  for (const char* key : path) {
    if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    n.reset(n[key]);
    if (!n.IsDefined()) return n;
  }
  return n;
}

namespace {

// summary.yaml holds no NaN or inf: a quantity that cannot be measured is written as null with
// the reason beside it, and recorded in `unmeasured` (which makes the run incomplete).
class Emit {
 public:
  Emit(YAML::Emitter& e, std::string why_unmeasured, std::vector<std::string>* unmeasured)
      : e_(e), why_(std::move(why_unmeasured)), unmeasured_(unmeasured) {}

  // {value: x, stderr: s}; {value: ~, stderr: ~, reason: ...} when the value is not finite,
  // {value: x, stderr: ~, reason: ...} when only its error is not.
  void Estimate(const std::string& key, const biaxial::Estimate& v) {
    e_ << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
    const bool value_ok = std::isfinite(v.value);
    const bool error_ok = value_ok && std::isfinite(v.stderr_);
    e_ << YAML::Key << "value" << YAML::Value;
    if (value_ok) e_ << rio::FormatDouble(v.value); else e_ << YAML::Null;
    e_ << YAML::Key << "stderr" << YAML::Value;
    if (error_ok) e_ << rio::FormatDouble(v.stderr_); else e_ << YAML::Null;
    if (!error_ok) {
      const std::string why = value_ok ? "its standard error is not measurable: " + why_ : why_;
      e_ << YAML::Key << "reason" << YAML::Value << why;
      Record(key, why);
    }
    e_ << YAML::EndMap;
  }

  // key: x, or key: ~ with key_reason beside it when x is not finite.
  void Number(const std::string& key, double x) {
    if (std::isfinite(x)) {
      e_ << YAML::Key << key << YAML::Value << rio::FormatDouble(x);
      return;
    }
    e_ << YAML::Key << key << YAML::Value << YAML::Null;
    e_ << YAML::Key << key + "_reason" << YAML::Value << why_;
    Record(key, why_);
  }

 private:
  void Record(const std::string& key, const std::string& why) {
    if (unmeasured_) unmeasured_->push_back(key + ": " + why);
  }
  YAML::Emitter& e_;
  std::string why_;
  std::vector<std::string>* unmeasured_;
};

// Why the results of the steady window are not measurable, in words.
std::string WhyUnmeasured(const biaxial::SteadyState& ss, bool has_cyclic_stage) {
  if (!has_cyclic_stage) return "no cyclic stage ran";
  if (!ss.found) return ss.note.empty() ? "no steady window was found" : ss.note;
  return "not finite over the steady window (cycles " + std::to_string(ss.first_cycle) + " to " +
         std::to_string(ss.last_cycle) + "; see cycles.csv)";
}

void Window(YAML::Emitter& e, const char* key, int first, int last) {
  e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "first_cycle" << YAML::Value << first;
  e << YAML::Key << "last_cycle" << YAML::Value << last;
  e << YAML::EndMap;
}

}  // namespace

namespace {

using rio::FormatDouble;

// run: how the run went (steps, cycles, wall time, particles, scene, program).
void RunBlock(YAML::Emitter& e, const biaxial::BiaxialDef& def, std::size_t cycles,
              const RunFacts& facts) {
  e << YAML::Key << "run" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "steps" << YAML::Value << facts.steps;
  e << YAML::Key << "cycles" << YAML::Value << static_cast<int>(cycles);
  e << YAML::Key << "wall_time_s" << YAML::Value << FormatDouble(facts.wall_time_s);
  e << YAML::Key << "particles" << YAML::Value << facts.particles;
  e << YAML::Key << "scene" << YAML::Value << def.name;
  e << YAML::Key << "program" << YAML::Value << std::string("ratchet ") + Version();
  e << YAML::EndMap;

}

// loading (and preparation): what calibration needs to place this run in stress space.
void LoadingBlock(YAML::Emitter& e, Emit& emit, const biaxial::BiaxialDef& def,
                  const biaxial::StageDef* cyclic, const RunFacts& facts) {
  const double p0_kpa = def.P0Pascal() / 1000.0;
  // (docs/calibration.md)
  e << YAML::Key << "loading" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "P0" << YAML::Value << FormatDouble(p0_kpa);
  e << YAML::Key << "stress_unit" << YAML::Value << "kPa";
  e << YAML::Key << "P0_over_kn" << YAML::Value << FormatDouble(def.p0_over_kn);
  e << YAML::Key << "P0_2d" << YAML::Value << FormatDouble(def.P0());
  e << YAML::Key << "dsigma" << YAML::Value << FormatDouble(cyclic ? cyclic->dsigma : 0.0);
  e << YAML::Key << "period_ts" << YAML::Value << FormatDouble(cyclic ? cyclic->period : 0.0);
  e << YAML::Key << "mu" << YAML::Value << FormatDouble(def.material.friction);
  e << YAML::Key << "kt_over_kn" << YAML::Value << FormatDouble(def.material.kt_over_kn);
  if (def.material.rolling_friction > 0) {  // only with rolling resistance (docs/contact_laws.md)
    e << YAML::Key << "mu_r" << YAML::Value << FormatDouble(def.material.rolling_friction);
  }
  e << YAML::Key << "kn" << YAML::Value << FormatDouble(def.material.kn);
  e << YAML::Key << "thickness" << YAML::Value << FormatDouble(def.sample.thickness);
  // The packing cycled (paper Sec. VI: the rate depends strongly on the density).
  emit.Number("solid_fraction_start", facts.solid_fraction_start);
  e << YAML::EndMap;


  if (facts.preparation_friction > 0) {  // a compression with a preparation (docs/scenes.md)
    e << YAML::Key << "preparation" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "friction" << YAML::Value << FormatDouble(facts.preparation_friction);
    e << YAML::Key << "trials" << YAML::Value << facts.preparation_trials;
    e << YAML::EndMap;
  }

}

// steady, resilient, permanent: the results of the steady window (Secs. IV-VI).
void ResultBlocks(YAML::Emitter& e, Emit& emit, const biaxial::SteadyState& ss, double p0_kpa) {
  e << YAML::Key << "steady" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "first_cycle" << YAML::Value << ss.first_cycle;
  e << YAML::Key << "last_cycle" << YAML::Value << ss.last_cycle;
  e << YAML::Key << "found" << YAML::Value << ss.found;
  e << YAML::EndMap;

  e << YAML::Key << "resilient" << YAML::Value << YAML::BeginMap;
  emit.Estimate("M_R", ss.M_R);
  emit.Estimate("zeta", ss.zeta);
  // M_R in physical units: M_R [P0] x P0 [kPa].
  emit.Estimate("M_R_kPa", biaxial::Estimate{ss.M_R.value * p0_kpa, ss.M_R.stderr_ * p0_kpa});
  e << YAML::EndMap;

  e << YAML::Key << "permanent" << YAML::Value << YAML::BeginMap;
  emit.Estimate("strain_rate", ss.strain_rate);
  Window(e, "rate_window", ss.rate_first_cycle, ss.rate_last_cycle);
  // Trend of the increments, d gamma/dN ~ N^-alpha (dem/biaxial/rate_trend.h).
  emit.Estimate("decay_exponent", ss.trend.decay_exponent);
  Window(e, "trend_window", ss.trend.first_cycle, ss.trend.last_cycle);
  e << YAML::Key << "regime" << YAML::Value << biaxial::ToString(ss.regime);
  e << YAML::Key << "note" << YAML::Value << ss.note;
  e << YAML::EndMap;

}

// checks and energy: the run's own checks (energy balance, stress control) and the loop energy.
void CheckBlocks(YAML::Emitter& e, Emit& emit, const biaxial::SteadyState& ss,
                 const std::vector<biaxial::CycleRecord>& sc) {
  // Checks of the run itself.
  double balance_max = 0, sigma1_max = 0, sigma1_rms_max = 0, diss = 0;
  for (const auto& c : sc) {
    balance_max = std::max(balance_max, std::fabs(c.energy_balance_error));
    sigma1_max = std::max(sigma1_max, c.sigma1_error);
    sigma1_rms_max = std::max(sigma1_rms_max, c.sigma1_rms_error);
  }
  if (!sc.empty()) {
    std::vector<double> d;
    for (int k = ss.first_cycle; k <= ss.last_cycle && k >= 1; ++k) {
      d.push_back(sc[static_cast<std::size_t>(k - 1)].dissipated_energy);
    }
    diss = biaxial::MeanWithError(d).value;
  }
  e << YAML::Key << "checks" << YAML::Value << YAML::BeginMap;
  emit.Number("energy_balance_error_max", balance_max);
  emit.Number("sigma1_error_max", sigma1_max);
  emit.Number("sigma1_rms_error_max", sigma1_rms_max);
  e << YAML::EndMap;
  e << YAML::Key << "energy" << YAML::Value << YAML::BeginMap;
  emit.Estimate("A_H_loop", ss.A_H_loop);
  emit.Number("dissipated_energy_steady", diss);
  e << YAML::EndMap;

}

}  // namespace

std::string SummaryYaml(const biaxial::BiaxialDef& def,
                        const std::vector<biaxial::CycleRecord>& cycles,
                        const RunFacts& facts,
                        std::vector<std::string>* unmeasured) {
  std::vector<biaxial::CycleRecord> sc;
  const biaxial::SteadyState ss = AnalyseLastCyclicStage(def, cycles, &sc);
  const biaxial::StageDef* cyclic = nullptr;
  if (!sc.empty()) cyclic = &def.stages[static_cast<std::size_t>(sc.front().stage)];

  // The cyclic results of a scene without a cyclic stage are null with their reason, but the run
  // is not incomplete for them: it was not asked to cycle.
  const bool asked_to_cycle =
      std::any_of(def.stages.begin(), def.stages.end(),
                  [](const biaxial::StageDef& s) { return s.kind == biaxial::StageKind::kCyclic; });
  YAML::Emitter e;
  Emit emit(e, WhyUnmeasured(ss, cyclic != nullptr), asked_to_cycle ? unmeasured : nullptr);
  e << YAML::BeginMap;
  RunBlock(e, def, cycles.size(), facts);
  LoadingBlock(e, emit, def, cyclic, facts);
  ResultBlocks(e, emit, ss, def.P0Pascal() / 1000.0);
  e << YAML::Key << "hysteresis" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::EndMap;
  CheckBlocks(e, emit, ss, sc);
  if (facts.monotonic.stage >= 0) WriteMonotonicBlock(e, def, facts.monotonic, unmeasured);
  if (facts.protocol_stage >= 0) {
    WriteProtocolBlock(e, def, facts.protocol_stage, facts.protocol, facts.protocol_ended,
                       unmeasured);
  }
  e << YAML::Key << "stages" << YAML::Value << YAML::BeginSeq;
  for (const auto& s : facts.stage_lines) e << s;
  e << YAML::EndSeq;
  e << YAML::Key << "warnings" << YAML::Value << YAML::BeginSeq;
  for (const auto& w : facts.warnings) e << w;
  e << YAML::EndSeq;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace app
