#include "app/study/stability.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

#include "app/io/atomic_file.h"
#include "app/io/command_error.h"
#include "dem/input_error.h"
#include "dem/biaxial/driver.h"
#include "models/numbers.h"

namespace app {

namespace {

using models::kNaN;

// Collects what the pass checks need from the samples.
class Watch : public biaxial::BiaxialObserver {
 public:
  void OnSample(const biaxial::SampleRow& r) override {
    for (double v : {r.sigma1, r.sigma2, r.eps1, r.eps2, r.kinetic_energy, r.solid_fraction}) {
      if (!std::isfinite(v) && bad.empty()) {
        std::ostringstream s;
        s << "non-finite sample at t = " << r.t << " t_s";
        bad = s.str();
      }
    }
  }
  std::string bad;
};

std::string Num(double v) { return models::FormatSignificant(v, 4); }

// The base of every case: N = 64, a short compression and three short cycles.
biaxial::BiaxialDef Base(const std::string& name) {
  biaxial::BiaxialDef d = biaxial::DefaultBiaxial();
  d.name = name;
  d.sample.particles = 64;
  d.stages[0].until.max_time = 2.0e4;  // [t_s]; a warning, not a failure, when reached
  d.stages[1].period = 200.0;          // [t_s]
  d.stages[1].cycles = 3;
  d.output.samples_per_cycle = 20;
  d.output.plots = false;
  return d;
}

}  // namespace

std::string ToString(StabilityExpect e) {
  switch (e) {
    case StabilityExpect::kPass: return "pass";
    case StabilityExpect::kRefuse: return "refuse";
    case StabilityExpect::kEither: return "either";
  }
  return "pass";
}

StabilityRun RunStabilityDef(const biaxial::BiaxialDef& def, const StabilityChecks& checks,
                             bool validate) {
  StabilityRun r;
  r.M_R = r.zeta = kNaN;
  const auto start = std::chrono::steady_clock::now();
  auto finish = [&]() {
    r.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  if (validate) {
    const std::vector<std::string> problems = def.Validate();
    if (!problems.empty()) {
      r.refused = true;
      r.reason = "Validate: " + problems.front();
      return finish();
    }
  }
  Watch watch;
  try {
    biaxial::BiaxialTest test(def);
    try {
      test.Run(&watch);
    } catch (const biaxial::RunError& e) {
      r.steps = test.steps_done();
      r.refused = true;
      r.reason = std::string("RunError: ") + e.what();
      return finish();
    }
    r.steps = test.steps_done();
    // The checks of a pass.
    std::string fail = watch.bad;
    for (const biaxial::CycleRecord& c : test.cycles()) {
      r.max_sigma1_error = std::max(r.max_sigma1_error, c.sigma1_error);
      r.max_sigma1_rms = std::max(r.max_sigma1_rms, c.sigma1_rms_error);
      if (std::isfinite(c.energy_balance_error)) {
        r.max_balance_error = std::max(r.max_balance_error, std::fabs(c.energy_balance_error));
      } else if (fail.empty()) {
        fail = "non-finite energy balance in cycle " + std::to_string(c.cycle);
      }
    }
    if (!test.cycles().empty()) {
      r.M_R = test.cycles().back().M_R;
      r.zeta = test.cycles().back().zeta;
    }
    if (fail.empty() && checks.need_cycles &&
        (test.cycles().empty() || !std::isfinite(r.M_R) || !std::isfinite(r.zeta))) {
      // (Not the sign: in the first cycles of a loose sample the permanent compaction during
      // unloading can exceed the resilient recovery, which makes M_R negative; that is physics.)
      fail = "no finite M_R and zeta in the last cycle (M_R = " + Num(r.M_R) +
             ", zeta = " + Num(r.zeta) + ")";
    }
    if (fail.empty() && r.max_balance_error > checks.max_energy_balance_error) {
      fail = "energy balance error " + Num(r.max_balance_error) + " > " +
             Num(checks.max_energy_balance_error);
    }
    double dsigma = 0;
    for (const biaxial::StageDef& st : def.stages) {
      if (st.kind == biaxial::StageKind::kCyclic) dsigma = std::max(dsigma, st.dsigma);
    }
    const double rms_limit = std::max(checks.max_sigma1_rms, checks.sigma1_rms_per_dsigma * dsigma);
    if (fail.empty() && r.max_sigma1_rms > rms_limit) {
      fail = "stress control: rms |sigma1/P0 - 1| = " + Num(r.max_sigma1_rms) + " > " +
             Num(rms_limit);
    }
    if (fail.empty() && !(r.max_sigma1_error < 1.0)) {
      fail = "stress control: max |sigma1/P0 - 1| = " + Num(r.max_sigma1_error) + " >= 1";
    }
    r.reason = fail;
  } catch (const biaxial::RunError& e) {
    r.refused = true;
    r.reason = std::string("RunError: ") + e.what();
  } catch (const std::exception& e) {  // sample builder or engine definition (dem::InputError)
    r.refused = true;
    r.reason = std::string("build: ") + e.what();
  }
  return finish();
}

namespace {

using E = StabilityExpect;

// The suite as it is built: one Add per case, in the order of the table.
struct CaseList {
  std::vector<StabilityCase> cases;
  void Add(const std::string& name, const std::string& what, StabilityExpect expect,
           const biaxial::BiaxialDef& d, StabilityChecks checks = {}) {
    StabilityCase c;
    c.name = name;
    c.what = what;
    c.expect = expect;
    c.def = d;
    c.def.name = name;
    c.checks = checks;
    cases.push_back(c);
  }
};

// Contact and loading extremes: k_t/k_n, P0/k_n, mu, Delta sigma.
void AddContactCases(const biaxial::BiaxialDef& base, CaseList* l) {
  {
    biaxial::BiaxialDef d = base;
    d.material.kt_over_kn = 1e-3;
    l->Add("kt/kn=1e-3", "soft tangential springs", E::kPass, d);
    d.material.kt_over_kn = 10;  // 3 k_t > k_n: the limit drops; run at 0.7 of it
    d.numerics.dt = 0.7 * d.DtLimit();
    l->Add("kt/kn=10", "stiff tangential springs, dt = 0.7 x limit", E::kPass, d);
  }
  {
    biaxial::BiaxialDef d = base;
    d.p0_over_kn = 1e-6;
    // The area law's tangent stiffness ~ k_n sqrt(delta / R) is 10x softer than at 1e-4: the
    // packing responds ~3x slower in t_s, so the cycles are made 10x longer to stay quasi-static.
    d.stages[1].period = 2000.0;
    d.stages[1].cycles = 2;
    l->Add("P0/kn=1e-6", "very stiff grains (tiny overlaps)", E::kPass, d);
    d.p0_over_kn = 1e-1;
    d.stages[1] = base.stages[1];
    l->Add("P0/kn=1e-1", "very soft grains: overlaps beyond the area law's range", E::kRefuse, d);
  }
  {
    biaxial::BiaxialDef d = base;
    d.material.friction = 0;
    l->Add("mu=0", "frictionless", E::kPass, d);
    d.material.friction = 10;
    l->Add("mu=10", "no sliding (friction far above any force ratio)", E::kPass, d);
  }
  {
    biaxial::BiaxialDef d = base;
    d.stages[1].dsigma = 0.01;
    l->Add("dsigma=0.01", "tiny load amplitude (strains near round-off of the box)", E::kPass, d);
    d.stages[1].dsigma = 0.6;
    l->Add("dsigma=0.6", "close to failure (mu = 0.1): passes or a diagnosed runaway wall",
        E::kEither, d);
  }
}

// Sample extremes: the size distribution and the number of disks.
void AddSampleCases(const biaxial::BiaxialDef& base, bool quick, CaseList* l) {
  {
    biaxial::BiaxialDef d = base;
    d.sample.radius_relative_std = 0;
    l->Add("monodisperse", "radius_relative_std = 0 (crystallises)", E::kPass, d);
    d.sample.radius_relative_std = 1.0;
    d.sample.radius_min = 0.2;
    d.sample.radius_max = 3.0;
    d.numerics.dt = 0.7 * d.DtLimit();  // lighter smallest disk: the limit drops
    l->Add("wide-sizes", "std = 1, radii 0.2 ... 3 mean radii, dt = 0.7 x limit", E::kPass, d);
  }
  {
    biaxial::BiaxialDef d = base;
    d.sample.particles = 2;
    d.sample.initial_solid_fraction = 0.3;  // two disks do not fit a 0.5 box by random placement
    // The per-cycle energy balance is relative to a cycle's work, which is near zero for two
    // disks: not a meaningful check here (the kinetic-growth guard still runs).
    l->Add("N=2", "two disks, solid fraction 0.3: passes or a diagnosed refusal", E::kEither, d,
        StabilityChecks{INFINITY, 0.10, 1.0, false});
    d.sample.particles = 1;
    l->Add("N=1", "below the lab's minimum", E::kRefuse, d);
  }
  if (!quick) {
    biaxial::BiaxialDef d = base;
    d.sample.particles = 20000;
    d.stages.resize(1);
    d.stages[0].until.max_time = 5.0;  // 100 steps: the engine runs a large sample
    d.stages[0].until.check_every = 1.0;
    d.output.sample_interval = 1.0;
    l->Add("N=20000", "large sample, 100 steps only", E::kPass, d,
        StabilityChecks{0.05, 0.10, 1.0, false});
  }
}

// Scales: k_n over nine decades (t_s scale invariance) and dt at the stability limit.
void AddScaleCases(const biaxial::BiaxialDef& base, CaseList* l) {
  {
    biaxial::BiaxialDef d = base;
    // Compression for a fixed time (criteria that never hold), so both end on the same step, and
    // a small amplitude (little rearrangement in the cycles).
    d.stages[0].until.kinetic_energy_ratio = 0;
    d.stages[0].until.max_time = 4000;
    d.stages[1].dsigma = 0.02;
    d.material.kn = 1e3;
    l->Add("kn=1e3", "k_n = 1e3 N/m, P0/kn = 1e-4, fixed-time compression, dsigma = 0.02",
           E::kPass, d);
    d.material.kn = 1e12;
    l->Add("kn=1e12", "k_n = 1e12 N/m, otherwise as kn=1e3", E::kPass, d);
    d.material.kn = 1e3 * std::pow(4.0, 15);
    l->Add("kn=1e3x4^15", "k_n = 1.07e12 N/m (t_s ratio 2^15), otherwise as kn=1e3", E::kPass, d);
  }
  {
    biaxial::BiaxialDef d = base;
    const double limit = d.DtLimit();
    d.numerics.dt = 0.99 * limit;
    l->Add("dt=0.99xlimit", "dt just below Validate's limit " + Num(limit) + " t_s", E::kPass, d);
    d.numerics.dt = 1.01 * limit;
    l->Add("dt=1.01xlimit", "dt just above the limit: refused before the run", E::kRefuse, d);
  }
}

}  // namespace

std::vector<StabilityCase> StabilityCases(bool quick) {
  CaseList l;
  const biaxial::BiaxialDef base = Base("base");
  l.Add("base", "N = 64, Fig. 1 parameters, dt = 0.05 t_s", StabilityExpect::kPass, base);
  AddContactCases(base, &l);
  AddSampleCases(base, quick, &l);
  AddScaleCases(base, &l);
  return l.cases;
}

StabilityRow RunStabilityCase(const StabilityCase& c) {
  StabilityRow row;
  row.name = c.name;
  row.what = c.what;
  row.expected = ToString(c.expect);
  row.run = RunStabilityDef(c.def, c.checks);
  const StabilityRun& r = row.run;
  if (r.refused) {
    row.result = c.expect == StabilityExpect::kPass ? "failed: refused although it should pass: " + r.reason
                                                     : "refused: " + r.reason;
  } else if (!r.reason.empty()) {
    row.result = "failed: " + r.reason;
  } else if (c.expect == StabilityExpect::kRefuse) {
    row.result = "failed: ran and passed its checks although it should be refused";
  } else {
    row.result = "passed";
  }
  return row;
}

std::vector<StabilityRow> RunStabilitySuite(bool quick, std::ostream* progress) {
  std::vector<StabilityRow> rows;
  const std::vector<StabilityCase> cases = StabilityCases(quick);
  rows.reserve(cases.size() + 2);
  for (const StabilityCase& c : cases) {
    rows.push_back(RunStabilityCase(c));
    if (progress) *progress << "  " << c.name << ": " << rows.back().result << "\n" << std::flush;
  }
  // Scale invariance: the same dimensionless scene (P0/kn, dt and damping in t_s) at k_n nine
  // decades apart must give the same dimensionless results.
  // * kn=1e3 vs kn=1e3x4^15: every quantity scales by a power of two, so the runs are
  //   bit-identical unless the code hides a dimensional constant: tolerance 1e-12 (relative).
  // * kn=1e3 vs kn=1e12: the products differ in the last bit, and the packing's chaotic dynamics
  //   amplify that into another realisation of the same statistics. The seed-to-seed spread of
  //   M_R at N = 64 and 3 cycles is larger than its mean (docs/numerics.md), so 0.5 (relative,
  //   M_R) and 0.1 (absolute, zeta, which is O(0.1) and crosses 0) only catch a gross error
  //   (overflow, a lost scale); they are not a precision claim.
  auto compare = [&](const std::string& a_name, const std::string& b_name, double tol,
                     double zeta_abs_tol) {
    const StabilityRow* a = nullptr;
    const StabilityRow* b = nullptr;
    for (const StabilityRow& r : rows) {
      if (r.name == a_name) a = &r;
      if (r.name == b_name) b = &r;
    }
    StabilityRow s;
    s.name = a_name + "~" + b_name.substr(3);
    s.what = "|dM_R|/|M_R| <= " + Num(tol) + " and |dzeta| <= " + Num(zeta_abs_tol) +
             " (columns M_R/P0 and zeta show the differences)";
    s.expected = "pass";
    s.run.M_R = s.run.zeta = kNaN;
    if (a && b && a->result == "passed" && b->result == "passed") {
      s.run.M_R = std::fabs(a->run.M_R - b->run.M_R) / std::fabs(a->run.M_R);
      s.run.zeta = std::fabs(a->run.zeta - b->run.zeta);
      s.result = s.run.M_R <= tol && s.run.zeta <= zeta_abs_tol
                     ? "passed"
                     : "failed: differences M_R " + Num(s.run.M_R) + " (relative), zeta " +
                           Num(s.run.zeta) + " (absolute) above " + Num(tol) + ", " +
                           Num(zeta_abs_tol);
    } else {
      s.result = "failed: " + a_name + " or " + b_name + " did not pass";
    }
    return s;
  };
  for (const StabilityRow& s : {compare("kn=1e3", "kn=1e3x4^15", kExactScaleTolerance,
                                        kExactScaleTolerance),
                                compare("kn=1e3", "kn=1e12", kRoundoffScaleTolerance,
                                        kRoundoffZetaTolerance)}) {
    rows.push_back(s);
    if (progress) *progress << "  " << s.name << ": " << s.result << "\n" << std::flush;
  }
  return rows;
}

std::string StabilityTable(const std::vector<StabilityRow>& rows) {
  std::ostringstream o;
  o << std::left << std::setw(17) << "case" << std::setw(8) << "expect" << std::right
    << std::setw(8) << "wall_s" << std::setw(10) << "steps" << std::setw(11) << "M_R/P0"
    << std::setw(10) << "zeta" << std::setw(10) << "s1_max" << std::setw(10) << "s1_rms" << std::setw(10) << "E_bal"
    << "  result\n";
  for (const StabilityRow& r : rows) {
    o << std::left << std::setw(17) << r.name << std::setw(8) << r.expected << std::right
      << std::setw(8) << std::fixed << std::setprecision(2) << r.run.wall_seconds
      << std::setw(10) << r.run.steps << std::defaultfloat << std::setprecision(4)
      << std::setw(11) << r.run.M_R << std::setw(10) << r.run.zeta << std::setw(10)
      << r.run.max_sigma1_error << std::setw(10) << r.run.max_sigma1_rms << std::setw(10)
      << r.run.max_balance_error << "  " << r.result
      << "\n";
  }
  return o.str();
}

namespace {
std::string Quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += (c == '\n') ? ' ' : c;
  }
  return q + "\"";
}
}  // namespace

std::string StabilityCsv(const std::vector<StabilityRow>& rows) {
  std::ostringstream o;
  o << "case,what,expected,wall_seconds,steps,M_R,zeta,max_sigma1_error,max_sigma1_rms,"
       "max_energy_balance_error,"
       "result\n";
  o << std::setprecision(10);
  for (const StabilityRow& r : rows) {
    o << Quote(r.name) << "," << Quote(r.what) << "," << r.expected << "," << r.run.wall_seconds
      << "," << r.run.steps << "," << r.run.M_R << "," << r.run.zeta << ","
      << r.run.max_sigma1_error << "," << r.run.max_sigma1_rms << "," << r.run.max_balance_error << "," << Quote(r.result)
      << "\n";
  }
  return o.str();
}

bool AnyFailed(const std::vector<StabilityRow>& rows) {
  return std::any_of(rows.begin(), rows.end(),
                     [](const StabilityRow& r) { return r.result.rfind("failed", 0) == 0; });
}

double MeasureBlowUpDt(biaxial::BiaxialDef def, double lo, double hi, int iterations) {
  StabilityChecks none;
  none.need_cycles = false;
  none.max_energy_balance_error = INFINITY;
  none.max_sigma1_rms = INFINITY;
  none.sigma1_rms_per_dsigma = 0;
  auto blows_up = [&](double dt) {
    def.numerics.dt = dt;
    const StabilityRun r = RunStabilityDef(def, none, /*validate=*/false);
    return r.refused || !r.reason.empty();
  };
  if (blows_up(lo) || !blows_up(hi)) return kNaN;
  for (int k = 0; k < iterations; ++k) {
    const double mid = std::sqrt(lo * hi);
    (blows_up(mid) ? hi : lo) = mid;
  }
  return hi;
}

void RunStabilityStudy(bool quick, const std::string& out_dir, std::ostream& out) {
  out << "ratchet study stability" << (quick ? " --quick" : "") << "\n";
  const std::vector<StabilityRow> rows = RunStabilitySuite(quick, &out);
  out << "\n" << StabilityTable(rows);
  std::filesystem::create_directories(out_dir);
  const std::string csv = (std::filesystem::path(out_dir) / "stability.csv").string();
  rio::WriteFileAtomically(csv, StabilityCsv(rows));
  out << "wrote " << csv << "\n";
  if (AnyFailed(rows)) {
    throw CommandError("study stability: a case that should have passed did not",
                       "see the rows marked failed in " + csv);
  }
}

}  // namespace app
