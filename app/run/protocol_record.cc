#include "app/run/protocol_record.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/io/csv.h"

namespace app {

namespace {

using rio::FormatDouble;

// The 2D invariants the record's reduction uses (docs/design.md §5, basis biaxial-2d).
constexpr const char* kStressDefinitions =
    "theta = 2 sigma3 + sigma_d (the 2D trace sigma1 + sigma2 at the peak without the contact "
    "stress as the triaxial theta = 3 sigma3 + sigma_d leaves it out); tau_oct = sqrt(2)/3 "
    "sigma_d; sigma_d the cyclic deviator";

// A metadata line without commas: the lab-table reader takes the first line with two known
// column names for the header, and a comma would make cells of a line (app/formats/lab_table.h).
std::string MetadataLine(std::string s) {
  std::replace(s.begin(), s.end(), ',', ';');
  return s + "\n";
}

const biaxial::ProtocolStageDef& TableOf(const biaxial::BiaxialDef& def, int stage) {
  return def.stages[static_cast<std::size_t>(stage)].protocol;
}

// Per row of the table: the cycles run of stage `cycles`.
long CyclesRunOf(const std::vector<biaxial::ProtocolCycle>& cycles, int sequence) {
  long n = 0;
  for (const biaxial::ProtocolCycle& c : cycles) n += c.sequence == sequence ? 1 : 0;
  return n;
}

long Sum(const biaxial::ProtocolStageDef& p, bool run) {
  long n = 0;
  for (const biaxial::ProtocolRowDef& r : p.rows) n += run ? p.CyclesRun(r) : r.cycles;
  return n;
}

// How the stage ended: "" when every sequence ran, else the termination in words (`ended` is
// the stage's line of stages.csv; the driver ends a stage "terminated: ..." beyond the limit).
std::string Termination(const std::string& ended) {
  if (ended.rfind("terminated", 0) != 0) return "";
  return ended + " (AASHTO T 307 stops the test beyond a permanent strain of 5 %)";
}

// The deviations of the run from the standard, in words.
std::vector<std::string> Deviations(const biaxial::ProtocolStageDef& p) {
  std::vector<std::string> d;
  if (p.cycles_per_sequence > 0 && Sum(p, true) < Sum(p, false)) {
    d.push_back("cycles capped at " + std::to_string(p.cycles_per_sequence) +
                " per sequence (cycles_per_sequence): " + std::to_string(Sum(p, true)) + " of the " +
                std::to_string(Sum(p, false)) + " cycles the table asks for");
  }
  if (p.standard_load_s > 0) {
    const double asked = p.standard_rest_s / p.standard_load_s;
    const double run = p.Rest() / p.pulse;
    if (std::fabs(run - asked) > 1e-9 * asked) {
      d.push_back("rest / pulse = " + FormatDouble(run) + " (the standard's " +
                  FormatDouble(p.standard_rest_s) + " s / " + FormatDouble(p.standard_load_s) +
                  " s = " + FormatDouble(asked) + ")");
    }
  }
  d.push_back("a 2D biaxial sample: sigma3 is the lateral stress of a plane test, not a cell "
              "pressure on a cylinder (stress_basis biaxial-2d)");
  return d;
}

}  // namespace

std::vector<biaxial::ProtocolCycle> ProtocolStageCycles(
    const std::vector<biaxial::ProtocolCycle>& cycles, int stage) {
  std::vector<biaxial::ProtocolCycle> out;
  for (const biaxial::ProtocolCycle& c : cycles) {
    if (c.stage == stage) out.push_back(c);
  }
  return out;
}

std::string ProtocolRecordCsv(const biaxial::BiaxialDef& def, int stage,
                              const std::vector<biaxial::ProtocolCycle>& cycles,
                              const std::string& ended, const std::string& version) {
  const biaxial::StageDef& st = def.stages[static_cast<std::size_t>(stage)];
  const biaxial::ProtocolStageDef& p = st.protocol;
  const double k = p.stress_scale;  // [unit per P0]
  const std::string u = p.unit;
  std::ostringstream o;
  // A metadata block (lines before the header, kept by the lab-table reader as provenance; no
  // commas, which the header search would read as cells).
  o << "# ratchet " << version << " protocol record (docs/models.md: DEM protocol records)\n";
  o << MetadataLine("ratchet protocol record: stage '" + st.name + "' of scene '" + def.name +
                    "'; table " + p.name + " (" + p.source + ")");
  o << MetadataLine(std::string("stress_basis: biaxial-2d; ") + kStressDefinitions);
  o << MetadataLine("stress_scale: 1 P0 = " + FormatDouble(k) + " " + u + " (P0 = " +
                    FormatDouble(def.p0_over_kn) + " k_n); stresses in " + u +
                    "; axial strains from the height at the stage start");
  o << MetadataLine("loading: haversine pulse " + FormatDouble(p.pulse) + " t_s and rest " +
                    FormatDouble(p.Rest()) + " t_s (standard: " + FormatDouble(p.standard_load_s) +
                    " s and " + FormatDouble(p.standard_rest_s) + " s)");
  o << MetadataLine("cycles run: " + std::to_string(Sum(p, true)) + " of the table's " +
                    std::to_string(Sum(p, false)) +
                    (p.cycles_per_sequence > 0
                         ? " (at most " + std::to_string(p.cycles_per_sequence) + " per sequence)"
                         : std::string()));
  const std::string why = Termination(ended);
  o << MetadataLine("status: " + (why.empty() ? std::string("every sequence ran") : why));
  o << rio::CsvLine({"sequence", "cycle", "sigma3 [" + u + "]", "sigma_d [" + u + "]", "eps_r",
                     "eps_p", "sigma3_target [" + u + "]", "sigma_d_target [" + u + "]",
                     "sigma_contact [" + u + "]", "sigma1_error", "t_end [t_s]"})
    << '\n';
  for (const biaxial::ProtocolCycle& c : cycles) {
    o << rio::CsvLine({std::to_string(c.sequence), std::to_string(c.cycle),
                       FormatDouble(c.sigma3 * k), FormatDouble(c.sigma_d * k),
                       FormatDouble(c.eps_r), FormatDouble(c.eps_p),
                       FormatDouble(c.sigma3_target * k), FormatDouble(c.sigma_d_target * k),
                       FormatDouble(c.sigma_contact_target * k), FormatDouble(c.sigma1_error),
                       FormatDouble(c.t_end)})
      << '\n';
  }
  return o.str();
}

std::string ProtocolRunYaml(const biaxial::BiaxialDef& def, int stage) {
  const biaxial::ProtocolStageDef& p = TableOf(def, stage);
  YAML::Emitter e;
  e << YAML::Comment("The protocol table as ratchet ran it (docs/scenes.md, Protocol replay): "
                     "reduce the run's protocol_record.csv against it with ratchet lab --protocol");
  e << YAML::BeginMap << YAML::Key << "protocol" << YAML::Value << YAML::BeginMap;
  std::string name = p.name + ", as run by ratchet";
  if (p.cycles_per_sequence > 0) {
    name += " (at most " + std::to_string(p.cycles_per_sequence) + " cycles per sequence)";
  }
  e << YAML::Key << "name" << YAML::Value << name;
  e << YAML::Key << "standard" << YAML::Value << p.standard;
  e << YAML::Key << "units" << YAML::Value << p.unit;
  e << YAML::Key << "last_cycles_averaged" << YAML::Value << p.last_cycles_averaged;
  std::string check = "the table as run by the DEM lab";
  for (const std::string& d : Deviations(p)) check += "; " + d;
  if (!p.check.empty()) check += "; the table: " + p.check;
  e << YAML::Key << "check" << YAML::Value << check;
  e << YAML::Key << "tolerance" << YAML::Value << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "relative" << YAML::Value << FormatDouble(p.relative_tolerance);
  e << YAML::Key << "absolute" << YAML::Value << FormatDouble(p.absolute_tolerance);
  e << YAML::EndMap;
  e << YAML::Key << "sequences" << YAML::Value << YAML::BeginSeq;
  for (const biaxial::ProtocolRowDef& r : p.rows) {
    e << YAML::Flow << YAML::BeginSeq << r.sequence << FormatDouble(r.sigma3)
      << FormatDouble(r.sigma_max) << FormatDouble(r.sigma_cyclic) << FormatDouble(r.sigma_contact)
      << p.CyclesRun(r) << YAML::EndSeq;
  }
  e << YAML::EndSeq << YAML::EndMap << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

void WriteProtocolBlock(YAML::Emitter& e, const biaxial::BiaxialDef& def, int stage,
                        const std::vector<biaxial::ProtocolCycle>& cycles,
                        const std::string& ended, std::vector<std::string>* unmeasured) {
  const biaxial::StageDef& st = def.stages[static_cast<std::size_t>(stage)];
  const biaxial::ProtocolStageDef& p = st.protocol;
  const double k = p.stress_scale;
  e << YAML::Key << "protocol" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "stage" << YAML::Value << st.name;
  e << YAML::Key << "table" << YAML::Value << p.name;
  e << YAML::Key << "source" << YAML::Value << p.source;
  e << YAML::Key << "standard" << YAML::Value << p.standard;
  if (!p.check.empty()) e << YAML::Key << "table_check" << YAML::Value << p.check;
  e << YAML::Key << "units" << YAML::Value << p.unit;
  e << YAML::Key << "stress_scale" << YAML::Value << FormatDouble(k);
  e << YAML::Key << "stress_mapping" << YAML::Value
    << "a table stress s is s / stress_scale in units of P0 (P0 = " +
           FormatDouble(def.p0_over_kn) + " k_n); M_R in " + p.unit + " = M_R [P0] x stress_scale";
  e << YAML::Key << "stress_basis" << YAML::Value << "biaxial-2d";
  e << YAML::Key << "stress_definitions" << YAML::Value << kStressDefinitions;
  e << YAML::Key << "pulse_ts" << YAML::Value << FormatDouble(p.pulse);
  e << YAML::Key << "rest_ts" << YAML::Value << FormatDouble(p.Rest());
  e << YAML::Key << "standard_pulse" << YAML::Value << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "load_s" << YAML::Value << FormatDouble(p.standard_load_s);
  e << YAML::Key << "rest_s" << YAML::Value << FormatDouble(p.standard_rest_s);
  e << YAML::EndMap;
  if (p.standard_load_s > 0) {
    e << YAML::Key << "time_mapping" << YAML::Value
      << "the standard's " + FormatDouble(p.standard_load_s) + " s pulse is " +
             FormatDouble(p.pulse) + " t_s (1 s of load = " +
             FormatDouble(p.pulse / p.standard_load_s) + " t_s); its rest " +
             FormatDouble(p.standard_rest_s) + " s is " + FormatDouble(p.Rest()) + " t_s";
  }
  e << YAML::Key << "cycles_asked" << YAML::Value << Sum(p, false);
  e << YAML::Key << "cycles_planned" << YAML::Value << Sum(p, true);
  e << YAML::Key << "cycles_run" << YAML::Value << cycles.size();
  e << YAML::Key << "deviations" << YAML::Value << YAML::BeginSeq;
  for (const std::string& d : Deviations(p)) e << d;
  e << YAML::EndSeq;
  const std::string why = Termination(ended);
  e << YAML::Key << "terminated" << YAML::Value << !why.empty();
  if (!why.empty()) e << YAML::Key << "termination" << YAML::Value << why;
  // Per sequence: asked, run, completed, the stresses and M_R (T 307: the mean of sigma_d/eps_r
  // over the last cycles).
  const std::vector<biaxial::ProtocolSequenceResult> red =
      biaxial::ReduceProtocolCycles(cycles, p.last_cycles_averaged);
  // The servo's errors over the test sequences: conditioning (sequence 0) seats the sample, and
  // its first cycle is off while the packing settles (docs/scenes.md, "Protocol replay").
  double s3_err = 0, sd_err = 0, s1_err = 0;
  for (const biaxial::ProtocolCycle& c : cycles) {
    if (c.sequence == 0) continue;
    s3_err = std::max(s3_err, std::fabs(c.sigma3 / c.sigma3_target - 1.0));
    sd_err = std::max(sd_err, std::fabs(c.sigma_d / c.sigma_d_target - 1.0));
    s1_err = std::max(s1_err, c.sigma1_error);
  }
  std::string completed;
  e << YAML::Key << "sequences" << YAML::Value << YAML::BeginSeq;
  for (const biaxial::ProtocolRowDef& r : p.rows) {
    const long run = CyclesRunOf(cycles, r.sequence);
    const bool done = run == p.CyclesRun(r);
    if (done) {
      if (!completed.empty()) completed += ' ';
      completed += std::to_string(r.sequence);
    }
    e << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "sequence" << YAML::Value << r.sequence;
    e << YAML::Key << "cycles_asked" << YAML::Value << r.cycles;
    e << YAML::Key << "cycles_run" << YAML::Value << run;
    e << YAML::Key << "completed" << YAML::Value << (done ? "true" : "false");
    e << YAML::Key << "sigma3_target" << YAML::Value << FormatDouble(r.sigma3 / k);
    e << YAML::Key << "sigma_d_target" << YAML::Value << FormatDouble(r.sigma_cyclic / k);
    const auto it = std::find_if(red.begin(), red.end(), [&](const auto& q) {
      return q.sequence == r.sequence;
    });
    if (it != red.end()) {
      e << YAML::Key << "sigma3" << YAML::Value << FormatDouble(it->sigma3);
      e << YAML::Key << "sigma_d" << YAML::Value << FormatDouble(it->sigma_d);
      e << YAML::Key << "cycles_used" << YAML::Value << it->cycles_used;
      if (std::isfinite(it->M_R) && it->M_R > 0) {
        e << YAML::Key << "M_R" << YAML::Value << FormatDouble(it->M_R);
        e << YAML::Key << "M_R_" + p.unit << YAML::Value << FormatDouble(it->M_R * k);
      } else {
        const std::string reason = "a recoverable strain <= 0 among the cycles averaged";
        e << YAML::Key << "M_R" << YAML::Value << YAML::Null;
        e << YAML::Key << "M_R_reason" << YAML::Value << reason;
        if (unmeasured) {
          unmeasured->push_back("protocol.sequences[" + std::to_string(r.sequence) +
                                "].M_R: " + reason);
        }
      }
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "sequences_completed" << YAML::Value << completed;
  e << YAML::Key << "sigma3_error_max" << YAML::Value << FormatDouble(s3_err);
  e << YAML::Key << "sigma1_error_max" << YAML::Value << FormatDouble(s1_err);
  e << YAML::Key << "sigma_d_error_max" << YAML::Value << FormatDouble(sd_err);
  e << YAML::Key << "record" << YAML::Value << "protocol_record.csv";
  e << YAML::Key << "protocol_file" << YAML::Value << "protocol_run.yaml";
  e << YAML::Key << "lab_command" << YAML::Value
    << "ratchet lab DIR/protocol_record.csv --protocol DIR/protocol_run.yaml --out DIR/lab";
  e << YAML::EndMap;
}

}  // namespace app
