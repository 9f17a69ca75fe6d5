#include "app/records/records.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numeric>
#include <set>

#include "app/formats/lab_table.h"
#include "app/io/csv.h"
#include "app/io/diagnostics.h"
#include "models/numbers.h"
#include "models/resilient.h"

namespace records {

namespace {

using models::StressUnit;

// The table with canonical column names and the units by column name (app/formats/lab_table.h).
using Columns = LabTable;

double StrainFactor(const Columns& c, const std::string& col, rio::DiagnosticList* d) {
  auto it = c.unit.find(col);
  if (it == c.unit.end()) return 1.0;
  const std::string& u = it->second;
  if (u.empty() || u == "1" || u == "-" || u == "mm/mm" || u == "in/in" || u == "m/m") return 1.0;
  if (u == "%") return 0.01;
  if (u == "microstrain" || u == "ue" || u == "µe" || u == "µε") return 1e-6;
  d->Add(c.table.file, c.table.header_line, 0, "column '" + col + "'",
         "unit '" + u + "' is not a strain unit (1, -, mm/mm, in/in, %, microstrain, ue)");
  return 1.0;
}

// The stress unit of the file: the labels of the stress columns (which must agree with each other
// and with --units) or --units; neither is an error saying how to give it (no unit is assumed).
StressUnit ResolveStressUnit(const Columns& c,
                             const std::vector<std::string>& stress_columns,
                             const RecordOptions& o,
                             rio::DiagnosticList* d) {
  const auto u = records::ResolveStressUnit(c, stress_columns, o.units, d);
  return u.value_or(StressUnit::kKPa);  // only read when d is empty, i.e. u is set
}

// Cell parser that records "file:LINE: column 'X': problem" and lets rows be skipped.
class RowReader {
 public:
  RowReader(const rio::CsvTable& t, bool skip) : t_(t), skip_(skip) {}

  // The number in row r of column `name`; NaN and a diagnostic when it is not a finite number or
  // violates `range`.
  double Get(std::size_t r, const std::string& name, rio::Range range = rio::Range::Any()) {
    const int c = t_.ColumnIndex(name);
    const std::string& s = t_.rows[r][static_cast<std::size_t>(c)];
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    std::string problem;
    if (s.empty()) {
      problem = "empty cell";
    } else if (end != s.c_str() + s.size()) {
      problem = "not a number, got '" + s + "'";
    } else if (!std::isfinite(x)) {
      problem = "not a finite number, got '" + s + "'";
    } else if (!range.Contains(x)) {
      problem = range.Describe() + ", got " + s;
    }
    if (problem.empty()) return x;
    row_bad_ = true;
    problems_.push_back({t_.file, t_.lines[r], 0, "column '" + name + "'", problem});
    return kNaN;
  }
  // Call after reading a row: true when the row is good.
  bool EndRow(std::vector<std::string>* skipped) {
    const bool ok = !row_bad_;
    row_bad_ = false;
    if (!ok && skip_) {
      for (std::size_t i = reported_; i < problems_.size(); ++i) {
        skipped->push_back(problems_[i].ToString() + " (row excluded)");
      }
      reported_ = problems_.size();
    }
    return ok;
  }
  void ThrowIfErrors() const {
    if (!skip_ && !problems_.empty()) throw rio::InputError(problems_);
  }

 private:
  const rio::CsvTable& t_;
  bool skip_;
  bool row_bad_ = false;
  std::vector<rio::Diagnostic> problems_;
  std::size_t reported_ = 0;
};

const rio::Range kWhole = rio::Range::Between(0.0, 1e9);  // sequence numbers (cast to int)

LabRecords PerCycle(const Columns& c, const RecordOptions& o) {
  const rio::CsvTable& t = c.table;
  LabRecords rec;
  rec.file = t.file;
  rec.kind = RecordKind::kPerCycle;
  rio::DiagnosticList d;
  // Two LVDTs (eps_r_1, eps_r_2) in place of eps_r: averaged, flagged when > 10 % apart.
  const bool two_lvdt = !t.HasColumn("eps_r") && t.HasColumn("eps_r_1") && t.HasColumn("eps_r_2");
  rio::RequireColumns(t, {"sequence", "cycle", "sigma3", "sigma_d", two_lvdt ? "eps_r_1" : "eps_r"}, &d);
  d.ThrowIfAny();
  rec.unit = ResolveStressUnit(c, {"sigma3", "sigma_d"}, o, &d);
  const double fr = StrainFactor(c, two_lvdt ? "eps_r_1" : "eps_r", &d);
  const double fr2 = two_lvdt ? StrainFactor(c, "eps_r_2", &d) : 1.0;
  int disagree = 0, first_disagree = 0;
  rec.has_eps_p = t.HasColumn("eps_p");
  const double fp = rec.has_eps_p ? StrainFactor(c, "eps_p", &d) : 1.0;
  d.ThrowIfAny();
  RowReader rr(t, o.skip_bad_rows);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    CycleRecord cy;
    const double seq = rr.Get(r, "sequence", kWhole);
    const double cyc = rr.Get(r, "cycle", rio::Range::Between(1.0, 1e12));
    cy.sigma3 = rr.Get(r, "sigma3", rio::Range::AtLeast(0.0));
    cy.sigma_d = rr.Get(r, "sigma_d", rio::Range::Positive());
    // The resilient strain need only be finite here: M_R is the mean over the last cycles of a
    // sequence (ReduceSequence), and a cycle outside that window may recover less than it
    // deformed after the peak (conditioning, or the first cycle after a stress change, as a
    // DEM protocol record's first cycles do). A non-positive eps_r inside the window refuses
    // that sequence's M_R, with the line, in ReduceSequence.
    const rio::Range eps_range = rio::Range::Any();
    if (two_lvdt) {
      const double e1 = fr * rr.Get(r, "eps_r_1", eps_range);
      const double e2 = fr2 * rr.Get(r, "eps_r_2", eps_range);
      cy.eps_r = 0.5 * (e1 + e2);
      if (std::fabs(e1 - e2) > 0.1 * cy.eps_r && disagree++ == 0) first_disagree = t.lines[r];
    } else {
      cy.eps_r = fr * rr.Get(r, "eps_r", eps_range);
    }
    if (rec.has_eps_p) cy.eps_p = fp * rr.Get(r, "eps_p");
    cy.line = t.lines[r];
    if (!rr.EndRow(&rec.skipped)) continue;
    cy.sequence = static_cast<int>(seq);  // finite and in range once the row is good
    cy.cycle = static_cast<long>(cyc);
    if (seq != std::floor(seq) || cyc != std::floor(cyc)) {
      d.Add(t.file, cy.line, 0, "column 'sequence'/'cycle'", "must be whole numbers");
      continue;
    }
    rec.cycles.push_back(cy);
  }
  rr.ThrowIfErrors();
  d.ThrowIfAny();
  if (rec.cycles.empty()) throw rio::InputError(t.file, "no cycle records");
  if (two_lvdt) {
    rec.notes.push_back("two LVDTs (eps_r_1, eps_r_2) averaged");
    if (disagree > 0) {
      rec.flags.push_back("LVDTs disagree: eps_r_1 and eps_r_2 differ by more than 10 % of their "
                          "mean in " + std::to_string(disagree) + " cycle(s), first at line " +
                          std::to_string(first_disagree) + " (a tilted specimen or a slipping clamp?)");
    }
  }
  return rec;
}

LabRecords DemCycles(const Columns& c, const RecordOptions& o) {
  const rio::CsvTable& t = c.table;
  LabRecords rec;
  rec.file = t.file;
  rec.kind = RecordKind::kDemCycles;
  rec.has_eps_p = true;
  RowReader rr(t, o.skip_bad_rows);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    CycleRecord cy;
    const double cyc = rr.Get(r, "cycle", rio::Range::Between(0.0, 1e12));
    cy.eps_p = rr.Get(r, "gamma_p");
    cy.sigma3 = cy.sigma_d = cy.eps_r = kNaN;
    cy.line = t.lines[r];
    if (!rr.EndRow(&rec.skipped)) continue;
    cy.cycle = static_cast<long>(cyc);
    rec.cycles.push_back(cy);
  }
  rr.ThrowIfErrors();
  rec.notes.push_back("DEM cycles table: gamma_p (permanent deviatoric strain of the 2D biaxial "
                      "test) used as the permanent strain for the shakedown range");
  return rec;
}

double LoadToNewton(const std::string& u, bool* ok) {
  *ok = true;
  if (u == "N") return 1.0;
  if (u == "kN") return 1000.0;
  if (u == "lbf") return 4.4482216152605;
  *ok = false;
  return 1.0;
}

double AreaToSquareMetre(const std::string& u, bool* ok) {
  *ok = true;
  if (u == "m2" || u == "m^2") return 1.0;
  if (u == "mm2" || u == "mm^2") return 1e-6;
  if (u == "in2" || u == "in^2") return 0.00064516;
  *ok = false;
  return 1.0;
}

// Which columns a time series gives its stress and strain by (docs/models.md).
struct SeriesLayout {
  bool by_load = false;         // axial stress from load / area (no axial_stress column)
  bool by_deformation = false;  // axial strain from deformation / length (no axial_strain)
  // Two LVDTs (deformation_1, deformation_2) are averaged; their resilient deformations are
  // compared per cycle (flag above 10 % apart, docs/models.md).
  bool two_lvdt = false;
  bool has_seq = false;  // a sequence column (else sequences are detected)
};

SeriesLayout LayoutOf(const rio::CsvTable& t) {
  SeriesLayout l;
  l.by_load = !t.HasColumn("axial_stress");
  l.by_deformation = !t.HasColumn("axial_strain");
  l.two_lvdt = l.by_deformation && !t.HasColumn("deformation") && t.HasColumn("deformation_1") &&
               t.HasColumn("deformation_2");
  l.has_seq = t.HasColumn("sequence");
  return l;
}

void RequireSeriesColumns(const rio::CsvTable& t, const SeriesLayout& l) {
  rio::DiagnosticList d;
  std::vector<std::string> need = {"time", "confining_pressure"};
  if (l.by_load) need.insert(need.end(), {"load", "area"});
  if (l.by_deformation) {
    if (l.two_lvdt) {
      need.insert(need.end(), {"deformation_1", "deformation_2", "length"});
    } else {
      need.insert(need.end(), {"deformation", "length"});
    }
  }
  rio::RequireColumns(t, need, &d);
  d.ThrowIfAny();
}

// The factors that turn the recorded columns into the file's stress unit and a dimensionless
// strain: load / area * load_to_unit is a stress in `unit`; strain_factor * axial_strain.
struct SeriesUnits {
  StressUnit unit = StressUnit::kKPa;
  double load_to_unit = 1.0;
  double strain_factor = 1.0;
};

SeriesUnits ResolveSeriesUnits(const Columns& c, const SeriesLayout& l, const RecordOptions& o) {
  const rio::CsvTable& t = c.table;
  rio::DiagnosticList d;
  SeriesUnits u;
  std::vector<std::string> stress_cols = {"confining_pressure"};
  if (!l.by_load) stress_cols.push_back("axial_stress");
  u.unit = ResolveStressUnit(c, stress_cols, o, &d);
  if (l.by_load) {
    bool ok1 = false, ok2 = false;
    const double fl = LoadToNewton(c.unit.at("load"), &ok1);
    const double fa = AreaToSquareMetre(c.unit.at("area"), &ok2);
    if (!ok1) {
      d.Add(t.file, t.header_line, 0, "column 'load'",
            "needs its unit in the header: load [N], load [kN] or load [lbf]");
    }
    if (!ok2) {
      d.Add(t.file, t.header_line, 0, "column 'area'",
            "needs its unit in the header: area [mm2], area [m2] or area [in2]");
    }
    u.load_to_unit = fl / fa / 1000.0 / models::KPaPer(u.unit);  // N/m^2 -> kPa -> unit
  }
  if (l.by_deformation) {
    for (const char* col : {"deformation", "deformation_1", "deformation_2"}) {
      if (!t.HasColumn(col)) continue;
      if (c.unit.at(col) != c.unit.at("length")) {
        d.Add(t.file, t.header_line, 0, std::string("column '") + col + "'",
              std::string(col) + " and length must be in the same unit, got '" + c.unit.at(col) +
                  "' and '" + c.unit.at("length") + "'");
      }
    }
  } else {
    u.strain_factor = StrainFactor(c, "axial_strain", &d);
  }
  d.ThrowIfAny();
  return u;
}

// The samples of a time series, in time order: time [s], axial (deviator) stress q and
// confining stress s3 in the file's unit, axial strain eps (dimensionless; eps1, eps2 the two
// LVDTs' strains, 0 with one), sequence number (0 without the column), CSV line.
struct Samples {
  std::vector<double> time, q, eps, s3, eps1, eps2;
  std::vector<int> seq, line;
  std::size_t size() const { return time.size(); }
};

Samples ReadSamples(const rio::CsvTable& t,
                    const SeriesLayout& l,
                    const SeriesUnits& u,
                    const RecordOptions& o,
                    LabRecords* rec) {
  rio::DiagnosticList d;
  Samples s;
  RowReader rr(t, o.skip_bad_rows);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double ti = rr.Get(r, "time");
    const double conf = rr.Get(r, "confining_pressure", rio::Range::AtLeast(0.0));
    const double qi =
        l.by_load ? rr.Get(r, "load") * u.load_to_unit / rr.Get(r, "area", rio::Range::Positive())
                  : rr.Get(r, "axial_stress");
    double e1 = 0.0, e2 = 0.0;
    if (l.two_lvdt) {
      const double len = rr.Get(r, "length", rio::Range::Positive());
      e1 = rr.Get(r, "deformation_1") / len;
      e2 = rr.Get(r, "deformation_2") / len;
    }
    const double ei = l.two_lvdt ? 0.5 * (e1 + e2)
                      : l.by_deformation
                          ? rr.Get(r, "deformation") / rr.Get(r, "length", rio::Range::Positive())
                          : u.strain_factor * rr.Get(r, "axial_strain");
    const double si = l.has_seq ? rr.Get(r, "sequence", kWhole) : 0.0;
    if (!rr.EndRow(&rec->skipped)) continue;
    if (!s.time.empty() && ti <= s.time.back()) {
      d.Add(t.file,
            t.lines[r],
            0,
            "column 'time'",
            "must increase, got " + models::FormatSignificant(ti, 4) + " after " +
                models::FormatSignificant(s.time.back(), 4));
      continue;
    }
    s.time.push_back(ti);
    s.q.push_back(qi);
    s.eps.push_back(ei);
    s.eps1.push_back(e1);
    s.eps2.push_back(e2);
    s.s3.push_back(conf);
    s.seq.push_back(static_cast<int>(si));
    s.line.push_back(t.lines[r]);
  }
  rr.ThrowIfErrors();
  d.ThrowIfAny();
  return s;
}

// The median of `v` (the upper one for an even count); reorders v.
double UpperMedian(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// The first sample of each load pulse: a pulse is a run of samples above
// rest + threshold (peak - rest), rest and peak the extremes of q over a window of `window`
// seconds centred on the sample, and only where peak - rest exceeds the noise floor.
std::vector<std::size_t> PulseStarts(const Samples& s,
                                     double window,
                                     double threshold,
                                     double floor_q) {
  const std::size_t n = s.size();
  const std::vector<double>& q = s.q;
  std::vector<char> high(n, 0);
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (s.time[lo] < s.time[i] - 0.5 * window) ++lo;
    while (hi + 1 < n && s.time[hi + 1] <= s.time[i] + 0.5 * window) ++hi;
    double mn = q[lo], mx = q[lo];
    for (std::size_t j = lo; j <= hi; ++j) {
      mn = std::min(mn, q[j]);
      mx = std::max(mx, q[j]);
    }
    high[i] = (mx - mn) > floor_q && q[i] > mn + threshold * (mx - mn);
  }
  std::vector<std::size_t> st;
  for (std::size_t i = 0; i < n; ++i) {
    if (high[i] && (i == 0 || !high[i - 1])) st.push_back(i);
  }
  return st;
}

// The median time between successive pulse starts (at least two starts).
double MedianPeriod(const Samples& s, const std::vector<std::size_t>& st) {
  std::vector<double> periods;
  for (std::size_t k = 0; k + 1 < st.size(); ++k)
    periods.push_back(s.time[st[k + 1]] - s.time[st[k]]);
  return UpperMedian(periods);
}

// Load pulses and the cycle period. A first pass with window_s finds the cycle period P; the
// second uses a window of 1.1 P, which holds one rest and one peak but never the neighbouring
// pulse, so that a step in amplitude between sequences cannot hide the last pulse of the
// smaller one. Noise floor: pulses smaller than 20 x the median sample-to-sample change (the
// rest noise, as pulses cover a small part of each cycle) or 0.1 % of the largest stress are
// noise. Fewer than two pulses throw rio::InputError.
struct Pulses {
  std::vector<std::size_t> starts;  // first sample above the threshold, per pulse
  std::vector<std::size_t> onset;   // where each cycle begins (see CycleOnsets)
  double period = 0.0;              // median cycle period [s]
};

Pulses DetectPulses(const Samples& s, const RecordOptions& o, const std::string& file) {
  const std::size_t n = s.size();
  double qmax = 0.0;
  for (double x : s.q) qmax = std::max(qmax, std::fabs(x));
  std::vector<double> steps;
  for (std::size_t i = 1; i < n; ++i) steps.push_back(std::fabs(s.q[i] - s.q[i - 1]));
  const double floor_q = std::max(1e-3 * qmax, 20.0 * UpperMedian(steps));
  Pulses p;
  p.starts = PulseStarts(s, o.window_s, o.pulse_threshold, floor_q);
  if (p.starts.size() >= 2) {
    p.starts = PulseStarts(s, 1.1 * MedianPeriod(s, p.starts), o.pulse_threshold, floor_q);
  }
  if (p.starts.size() < 2) {
    throw rio::InputError(file,
                          "found " + std::to_string(p.starts.size()) +
                              " load pulse(s) in the time series: cannot detect cycles");
  }
  p.period = MedianPeriod(s, p.starts);
  // A cycle runs from the onset of its pulse (walking back from the first sample above the
  // threshold while the stress falls, i.e. to the rest level) to the sample before the next
  // onset.
  p.onset.resize(p.starts.size());
  for (std::size_t k = 0; k < p.starts.size(); ++k) {
    std::size_t j = p.starts[k];
    const std::size_t limit = k > 0 ? p.starts[k - 1] + 1 : 0;
    while (j > limit && s.q[j - 1] < s.q[j]) --j;
    p.onset[k] = j;
  }
  return p;
}

// The cycle of samples [a, b] (inclusive), its peak at `peak`. Rest after unloading: the last
// 10 % of the cycle. Its mean stress is the contact stress (sigma_d = peak - contact, the
// cyclic stress of T 307) and its mean strain the strain after recovery (eps_r = peak strain -
// that, eps_p = that - the first sample's strain). sigma3 is the mean over the cycle.
CycleRecord ReduceCycle(const Samples& s, std::size_t a, std::size_t b, std::size_t peak) {
  const std::size_t tail = std::max<std::size_t>(1, (b - a + 1) / 10);
  double eps_end = 0.0, q_rest = 0.0, conf = 0.0;
  for (std::size_t j = b + 1 - tail; j <= b; ++j) {
    eps_end += s.eps[j];
    q_rest += s.q[j];
  }
  eps_end /= static_cast<double>(tail);
  q_rest /= static_cast<double>(tail);
  for (std::size_t j = a; j <= b; ++j) conf += s.s3[j];
  conf /= static_cast<double>(b - a + 1);
  CycleRecord cy;
  cy.sigma3 = conf;
  cy.sigma_d = s.q[peak] - q_rest;
  cy.eps_r = s.eps[peak] - eps_end;
  cy.eps_p = eps_end - s.eps[0];
  cy.line = s.line[a];
  return cy;
}

// Two LVDTs: true when their resilient deformations over cycle [a, b] (peak at `peak`) differ
// by more than 10 % of their mean.
bool LvdtsDisagree(const Samples& s, std::size_t a, std::size_t b, std::size_t peak) {
  const std::size_t tail = std::max<std::size_t>(1, (b - a + 1) / 10);
  double end1 = 0.0, end2 = 0.0;
  for (std::size_t j = b + 1 - tail; j <= b; ++j) {
    end1 += s.eps1[j];
    end2 += s.eps2[j];
  }
  const double r1 = s.eps1[peak] - end1 / static_cast<double>(tail);
  const double r2 = s.eps2[peak] - end2 / static_cast<double>(tail);
  const double mean = 0.5 * (r1 + r2);
  return mean > 0.0 && std::fabs(r1 - r2) > 0.1 * mean;
}

// Numbers cycles within sequences. With a sequence column a cycle's sequence is the column's
// value at its peak; without, a new sequence starts when sigma3 or sigma_d of a cycle differs
// from the running mean of the current sequence by more than `change` (a fraction).
class SequenceCounter {
 public:
  SequenceCounter(bool has_seq, double change) : has_seq_(has_seq), change_(change) {}

  // Sets cy->sequence and cy->cycle; `column` is the sequence column's value at the peak.
  void Assign(int column, CycleRecord* cy) {
    int s = column;
    if (!has_seq_) {
      const bool change =
          in_seq_ > 0 &&
          (std::fabs(cy->sigma3 - sum3_ / in_seq_) > change_ * std::max(sum3_ / in_seq_, 1e-12) ||
           std::fabs(cy->sigma_d - sumd_ / in_seq_) > change_ * (sumd_ / in_seq_));
      s = current_ < 0 ? 0 : (change ? current_ + 1 : current_);
    }
    if (s != current_) {
      current_ = s;
      sum3_ = sumd_ = 0.0;
      in_seq_ = 0;
      cycle_no_ = 0;
    }
    sum3_ += cy->sigma3;
    sumd_ += cy->sigma_d;
    ++in_seq_;
    cy->sequence = s;
    cy->cycle = ++cycle_no_;
  }

 private:
  bool has_seq_;
  double change_;
  int current_ = -1;
  double sum3_ = 0.0, sumd_ = 0.0;
  int in_seq_ = 0;
  long cycle_no_ = 0;
};

// The cycles of the detected pulses into rec->cycles; an incomplete last cycle and cycles
// with eps_r <= 0 are excluded and listed in rec->skipped. Returns the count of cycles whose
// two LVDTs disagree and, in *first, the line of the first (-1 when none).
int CollectCycles(const Samples& s,
                  const Pulses& p,
                  const SeriesLayout& l,
                  const RecordOptions& o,
                  const std::string& file,
                  LabRecords* rec,
                  int* first) {
  const std::size_t n = s.size();
  int disagree = 0;
  *first = -1;
  SequenceCounter counter(l.has_seq, o.sequence_change);
  for (std::size_t k = 0; k < p.starts.size(); ++k) {
    const std::size_t a = p.onset[k];
    const std::size_t b = k + 1 < p.starts.size() ? p.onset[k + 1] - 1 : n - 1;  // inclusive
    if (k + 1 == p.starts.size() && s.time[b] - s.time[a] < 0.8 * p.period) {
      rec->skipped.push_back(
          file + ":" + std::to_string(s.line[a]) + ": last load cycle incomplete (" +
          models::FormatSignificant(s.time[b] - s.time[a], 4) + " s of " +
          models::FormatSignificant(p.period, 4) + " s recorded) (cycle excluded)");
      break;
    }
    std::size_t peak = a;
    for (std::size_t j = a; j <= b; ++j) {
      if (s.q[j] > s.q[peak]) peak = j;
    }
    CycleRecord cy = ReduceCycle(s, a, b, peak);
    if (l.two_lvdt && LvdtsDisagree(s, a, b, peak)) {
      if (disagree++ == 0) *first = s.line[a];
    }
    counter.Assign(s.seq[peak], &cy);
    if (!(cy.eps_r > 0.0)) {
      rec->skipped.push_back(file + ":" + std::to_string(cy.line) +
                             ": detected cycle with resilient strain " +
                             models::FormatSignificant(cy.eps_r, 4) + " <= 0 (cycle excluded)");
      continue;
    }
    rec->cycles.push_back(cy);
  }
  return disagree;
}

LabRecords TimeSeries(const Columns& c, const RecordOptions& o) {
  const rio::CsvTable& t = c.table;
  LabRecords rec;
  rec.file = t.file;
  rec.kind = RecordKind::kTimeSeries;
  rec.has_eps_p = true;
  const SeriesLayout l = LayoutOf(t);
  RequireSeriesColumns(t, l);
  const SeriesUnits u = ResolveSeriesUnits(c, l, o);
  rec.unit = u.unit;
  const Samples s = ReadSamples(t, l, u, o, &rec);
  if (s.size() < 10) throw rio::InputError(t.file, "too few samples to detect load cycles");
  const Pulses p = DetectPulses(s, o, t.file);
  int lvdt_first = -1;
  const int lvdt_disagree = CollectCycles(s, p, l, o, t.file, &rec, &lvdt_first);
  if (l.two_lvdt) {
    rec.notes.push_back("two LVDTs (deformation_1, deformation_2) averaged");
    if (lvdt_disagree > 0) {
      rec.flags.push_back("LVDTs disagree: the resilient deformations of deformation_1 and "
                          "deformation_2 differ by more than 10 % of their mean in " +
                          std::to_string(lvdt_disagree) + " cycle(s), first at line " +
                          std::to_string(lvdt_first) + " (a tilted specimen or a slipping clamp?)");
    }
  }
  rec.sequences_detected = !l.has_seq;
  std::set<int> seqs;
  for (const auto& cy : rec.cycles) seqs.insert(cy.sequence);
  rec.notes.push_back(
      "time series: detected " + std::to_string(rec.cycles.size()) + " load cycles in " +
      std::to_string(seqs.size()) + " sequences (" +
      (l.has_seq ? "from the sequence column" : "numbered from 0 in order of appearance") +
      "); cycle period " + models::FormatSignificant(p.period, 4) + " s");
  return rec;
}

// sequence, sigma3, sigma_d, M_R [, M_R_sd, cycles]: one row per sequence.
LabRecords PerSequence(const Columns& c, const RecordOptions& o) {
  const rio::CsvTable& t = c.table;
  LabRecords rec;
  rec.file = t.file;
  rec.kind = RecordKind::kPerSequence;
  rio::DiagnosticList d;
  rio::RequireColumns(t, {"sequence", "sigma3", "sigma_d", "M_R"}, &d);
  d.ThrowIfAny();
  std::vector<std::string> stress = {"sigma3", "sigma_d", "M_R"};
  if (t.HasColumn("M_R_sd")) stress.push_back("M_R_sd");
  rec.unit = ResolveStressUnit(c, stress, o, &d);
  d.ThrowIfAny();
  RowReader rr(t, o.skip_bad_rows);
  std::set<int> seen;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    SequenceSummary q;
    q.sequence = static_cast<int>(rr.Get(r, "sequence", kWhole));
    q.sigma3 = rr.Get(r, "sigma3", rio::Range::AtLeast(0.0));
    q.sigma_d = rr.Get(r, "sigma_d", rio::Range::Positive());
    q.M_R = rr.Get(r, "M_R", rio::Range::Positive());
    if (t.HasColumn("M_R_sd")) q.M_R_sd = rr.Get(r, "M_R_sd", rio::Range::AtLeast(0.0));
    if (t.HasColumn("cycles")) q.cycles = static_cast<long>(rr.Get(r, "cycles", kWhole));
    q.line = t.lines[r];
    if (!rr.EndRow(&rec.skipped)) continue;
    if (!seen.insert(q.sequence).second) {
      d.Add(t.file, q.line, 0, "column 'sequence'",
            "sequence " + std::to_string(q.sequence) + " appears twice in a per-sequence summary");
      continue;
    }
    rec.summaries.push_back(q);
  }
  rr.ThrowIfErrors();
  d.ThrowIfAny();
  rec.notes.push_back("per-sequence summary: " + std::to_string(rec.summaries.size()) +
                      " sequences, M_R as given (the mean of each sequence's last cycles)");
  return rec;
}

LabRecords FromKind(const Columns& c, const RecordOptions& o) {
  const rio::CsvTable& t = c.table;
  if (t.HasColumn("time")) return TimeSeries(c, o);
  if (t.HasColumn("M_R") && !t.HasColumn("cycle") && !t.HasColumn("eps_r")) return PerSequence(c, o);
  if (t.HasColumn("gamma_p") && !t.HasColumn("sigma_d")) return DemCycles(c, o);
  return PerCycle(c, o);  // reports its missing columns
}

// The stress basis a metadata line `stress_basis: NAME[; ...]` declares (triaxial without one);
// an unknown NAME is an error.
models::StressBasis BasisOf(const Columns& c) {
  const std::string key = "stress_basis:";
  for (const std::string& line : c.metadata) {
    if (line.rfind(key, 0) != 0) continue;
    std::string name = rio::Trim(line.substr(key.size()));
    name = rio::Trim(name.substr(0, name.find_first_of("; ")));
    if (const auto b = models::ParseStressBasis(name)) return *b;
    throw rio::InputError(c.table.file, "metadata line '" + line +
                                            "': the stress basis must be triaxial or biaxial-2d");
  }
  return models::StressBasis::kTriaxial;
}

LabRecords FromTable(const Columns& c, const RecordOptions& o) {
  LabRecords rec = FromKind(c, o);
  rec.notes.insert(rec.notes.begin(), c.notes.begin(), c.notes.end());
  rec.metadata = c.metadata;
  rec.basis = BasisOf(c);
  if (rec.basis == models::StressBasis::kBiaxial2d) {
    rec.notes.push_back("stress basis biaxial-2d (from the metadata): theta = 2 sigma3 + sigma_d, "
                        "tau_oct = sqrt(2)/3 sigma_d");
  }
  return rec;
}

}  // namespace

LabRecords ReadRecords(const std::string& path, const RecordOptions& options) {
  return FromTable(ReadLabTable(path, options.format), options);
}

LabRecords ParseRecords(const std::string& text, const std::string& name, const RecordOptions& options) {
  return FromTable(ParseLabTable(text, name, options.format), options);
}

int AlignSequences(LabRecords* records, const Protocol& protocol) {
  if (!records->sequences_detected || records->cycles.empty() || protocol.sequences.empty()) return -1;
  // Mean stresses of each detected block (blocks are numbered 0, 1, ... contiguously).
  std::vector<double> s3, sd;
  std::vector<int> count;
  for (const CycleRecord& c : records->cycles) {
    const std::size_t b = static_cast<std::size_t>(c.sequence);
    if (b >= s3.size()) {
      s3.resize(b + 1, 0.0);
      sd.resize(b + 1, 0.0);
      count.resize(b + 1, 0);
    }
    s3[b] += c.sigma3;
    sd[b] += c.sigma_d;
    ++count[b];
  }
  const double f = models::StressFactor(protocol.unit, records->unit);
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_start = 0;
  for (std::size_t start = 0; start < protocol.sequences.size(); ++start) {
    double cost = 0.0;
    for (std::size_t b = 0; b < s3.size(); ++b) {
      if (count[b] == 0) continue;
      if (start + b >= protocol.sequences.size()) {
        cost += 100.0;  // a block beyond the protocol's last row
        continue;
      }
      const ProtocolSequence& p = protocol.sequences[start + b];
      cost += std::fabs(std::log(std::max(s3[b] / count[b], 1e-12) / std::max(f * p.sigma3, 1e-12))) +
              std::fabs(std::log(sd[b] / count[b] / (f * p.sigma_cyclic)));
    }
    if (cost < best) {
      best = cost;
      best_start = start;
    }
  }
  for (CycleRecord& c : records->cycles) {
    const std::size_t row = best_start + static_cast<std::size_t>(c.sequence);
    c.sequence = row < protocol.sequences.size()
                     ? protocol.sequences[row].sequence
                     : protocol.sequences.back().sequence + static_cast<int>(row - protocol.sequences.size()) + 1;
  }
  const int s0 = protocol.sequences[best_start].sequence;
  records->notes.push_back("detected sequences aligned with " + protocol.name + ": the first is sequence " +
                           std::to_string(s0));
  records->sequences_detected = false;
  return s0;
}

// ---------------------------------------------------------------------------------------------

std::string DescribeCriteria(const models::ShakedownCriteria& c) {
  return "Werkmeister et al. 2001 / EN 13286-7 (thresholds from secondary sources, to be checked "
         "against the standard): eps_p(" +
         models::FormatSignificant(c.last_cycle, 4) + ") - eps_p(" +
         models::FormatSignificant(c.first_cycle, 4) + ") < " +
         models::FormatSignificant(c.a_b_limit, 4) +
         " range A, <= " + models::FormatSignificant(c.b_c_limit, 4) + " range B, above range C";
}

namespace {

double Interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  auto it = std::lower_bound(x.begin(), x.end(), at);
  const std::size_t i = static_cast<std::size_t>(it - x.begin());
  if (x[i] == at || i == 0) return y[i];
  const double w = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + w * (y[i] - y[i - 1]);
}

}  // namespace

std::optional<ShakedownResult> ShakedownFromSeries(const std::vector<double>& cycles,
                                                   const std::vector<double>& eps_p,
                                                   const models::ShakedownCriteria& criteria,
                                                   std::string* why) {
  if (cycles.empty() || cycles.back() < criteria.last_cycle) {
    if (why) {
      *why = "the permanent strain is recorded up to cycle " +
             (cycles.empty() ? std::string("0") : models::FormatSignificant(cycles.back(), 4)) +
             "; the shakedown range needs cycle " +
             models::FormatSignificant(criteria.last_cycle, 4) +
             " (a single-stage test of at least " +
             models::FormatSignificant(criteria.last_cycle, 4) + " cycles)";
    }
    return std::nullopt;
  }
  if (cycles.front() > criteria.first_cycle) {
    if (why)
      *why = "the permanent strain is not recorded at cycle " +
             models::FormatSignificant(criteria.first_cycle, 4);
    return std::nullopt;
  }
  for (std::size_t i = 1; i < cycles.size(); ++i) {
    if (!(cycles[i] > cycles[i - 1])) {
      if (why) *why = "cycle numbers do not increase";
      return std::nullopt;
    }
  }
  ShakedownResult r;
  r.eps_p_first = Interpolate(cycles, eps_p, criteria.first_cycle);
  r.eps_p_last = Interpolate(cycles, eps_p, criteria.last_cycle);
  r.range = models::ClassifyShakedown(r.eps_p_first, r.eps_p_last, criteria);
  r.criterion = DescribeCriteria(criteria);
  return r;
}

namespace {

// The bulk stress of a sequence in the records' basis (docs/design.md §5): triaxial
// sigma_d + 3 sigma3, biaxial-2d (the 2D trace) sigma_d + 2 sigma3; sigma_d the cyclic deviator.
double Theta(models::StressBasis b, double sigma3, double sigma_d) {
  return b == models::StressBasis::kBiaxial2d ? 2.0 * sigma3 + sigma_d
                                              : models::BulkStressTriaxial(sigma3, sigma_d);
}

// "off by" text with the psi/kPa and MPa/kPa factors recognised.
std::string Deviation(const std::string& what, double got, double want, const std::string& unit) {
  std::string s = what + " " + models::FormatSignificant(got, 4) + " " + unit + " vs protocol " +
                  models::FormatSignificant(want, 4) + " " + unit + " (" +
                  (got >= want ? "+" : "") +
                  models::FormatSignificant(100.0 * (got / want - 1.0), 4) + " %)";
  const double ratio = got / want;
  for (double f : {models::kKPaPerPsi, 1000.0}) {
    if (std::fabs(ratio / f - 1.0) < 0.05 || std::fabs(ratio * f - 1.0) < 0.05) {
      s += ": a factor of " + models::FormatSignificant(f, 4) + " - " +
           (f == 1000.0 ? "MPa and kPa" : "psi and kPa") + " mixed up?";
    }
  }
  return s;
}

}  // namespace

namespace {

// Flags of a reduced sequence against its protocol row (stresses of the row times `f`, in the
// records' `unit`): conditioning, truncated, longer, off the row (with the unit-factor and
// sigma_max hints of Deviation), or not in the protocol.
void CompareWithProtocol(SequenceResult* r, const Protocol& protocol, double f, const std::string& unit) {
  if (const ProtocolSequence* p = protocol.Find(r->sequence)) {
    ProtocolSequence pu = *p;
    pu.sigma3 *= f;
    pu.sigma_max *= f;
    pu.sigma_cyclic *= f;
    pu.sigma_contact *= f;
    r->protocol = pu;
    r->conditioning = p->conditioning();
    if (r->conditioning) {
      r->usable = false;
      if (r->cycles < p->cycles) {
        r->flags.push_back("conditioning: " + std::to_string(r->cycles) + " cycles, the protocol asks for " +
                          std::to_string(p->cycles));
      }
    } else if (r->cycles < p->cycles) {
      r->usable = false;
      r->flags.push_back("truncated: " + std::to_string(r->cycles) + " of " + std::to_string(p->cycles) +
                        " cycles (excluded from fits)");
    } else if (r->cycles > p->cycles) {
      r->flags.push_back(std::to_string(r->cycles) + " cycles, more than the protocol's " +
                        std::to_string(p->cycles));
    }
    const auto tol = [&](double want) {
      return std::max(protocol.relative_tolerance * want, protocol.absolute_tolerance * f);
    };
    if (std::fabs(r->sigma3 - pu.sigma3) > tol(pu.sigma3)) {
      r->flags.push_back("deviates from protocol: " + Deviation("sigma3", r->sigma3, pu.sigma3, unit));
    }
    if (std::fabs(r->sigma_d - pu.sigma_cyclic) > tol(pu.sigma_cyclic)) {
      std::string dev = Deviation("sigma_d", r->sigma_d, pu.sigma_cyclic, unit);
      // T 307: sigma_cyclic = 0.9 sigma_max (contact stress 0.1 sigma_max); NCHRP 1-28A:
      // sigma_max = sigma_cyclic + contact stress. A deviator at the protocol's sigma_max is the
      // maximum axial stress given in place of the cyclic one.
      if (pu.sigma_max > 0.0 && std::fabs(r->sigma_d - pu.sigma_max) <= tol(pu.sigma_max)) {
        dev += ": sigma_d equals the protocol's sigma_max = " +
               models::FormatSignificant(pu.sigma_max, 4) + " " + unit +
               " - the maximum axial stress given as the cyclic deviator? (the protocol's "
               "sigma_cyclic is " + models::FormatSignificant(pu.sigma_cyclic, 4) + " " + unit + ")";
      }
      r->flags.push_back("deviates from protocol: " + dev);
    }
  } else {
    r->flags.push_back("sequence " + std::to_string(r->sequence) + " is not in protocol " + protocol.name);
  }
}

}  // namespace

namespace {

// The cycle records grouped by sequence, in order of first appearance.
struct Groups {
  std::vector<int> order;
  std::map<int, std::vector<const CycleRecord*>> by_seq;
};

// Groups the cycles; a sequence that appears again after other sequences is flagged in *flags.
Groups GroupBySequence(const std::vector<CycleRecord>& cycles, std::vector<std::string>* flags) {
  Groups g;
  int previous = -1;
  std::set<int> closed;
  for (const CycleRecord& c : cycles) {
    if (c.sequence != previous) {
      if (closed.count(c.sequence)) {
        flags->push_back("sequence " + std::to_string(c.sequence) + " appears again at line " +
                         std::to_string(c.line) + " after other sequences");
      }
      if (previous >= 0) closed.insert(previous);
      previous = c.sequence;
    }
    if (!g.by_seq.count(c.sequence)) g.order.push_back(c.sequence);
    g.by_seq[c.sequence].push_back(&c);
  }
  return g;
}

// A DEM cycles table: one permanent-strain series, the shakedown range only.
void ReduceDemCycles(const LabRecords& records,
                     const models::ShakedownCriteria& criteria,
                     Reduction* red) {
  std::vector<double> n, e;
  for (const auto& c : records.cycles) {
    n.push_back(static_cast<double>(c.cycle));
    e.push_back(c.eps_p);
  }
  std::string why;
  if (auto s = ShakedownFromSeries(n, e, criteria, &why)) {
    red->shakedown.push_back(*s);
  } else {
    red->shakedown_note = why;
  }
}

// A per-sequence summary: the rows are the reduction, M_R as given, standing for the
// protocol's last cycles. `f` and `unit` as for CompareWithProtocol.
void ReducePerSequence(const LabRecords& records,
                       const Protocol& protocol,
                       double f,
                       const std::string& unit,
                       Reduction* red) {
  for (const SequenceSummary& q : records.summaries) {
    SequenceResult r;
    r.sequence = q.sequence;
    const ProtocolSequence* p = protocol.Find(q.sequence);
    r.cycles = q.cycles > 0 ? q.cycles : (p ? p->cycles : 0);
    r.cycles_used = protocol.last_cycles_averaged;
    r.sigma3 = q.sigma3;
    r.sigma_d = q.sigma_d;
    r.theta = Theta(records.basis, r.sigma3, r.sigma_d);
    r.tau_oct = models::OctahedralShearTriaxial(r.sigma_d);
    r.M_R = q.M_R;
    r.M_R_sd = std::isnan(q.M_R_sd) ? 0.0 : q.M_R_sd;
    CompareWithProtocol(&r, protocol, f, unit);
    red->sequences.push_back(std::move(r));
  }
  std::string missing;
  for (const ProtocolSequence& p : protocol.sequences) {
    bool have = false;
    for (const auto& q : records.summaries) have = have || q.sequence == p.sequence;
    if (!have && !p.conditioning())
      missing += (missing.empty() ? "" : ", ") + std::to_string(p.sequence);
  }
  if (!missing.empty())
    red->flags.push_back("protocol sequences missing from the records: " + missing);
  red->shakedown_note = "a per-sequence summary has no permanent strain per cycle";
}

// Duplicate cycle numbers and gaps in the numbering of one sequence's rows, as flags.
void FlagCycleNumbering(const std::vector<const CycleRecord*>& rows, SequenceResult* r) {
  std::set<long> seen;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!seen.insert(rows[i]->cycle).second) {
      r->flags.push_back("duplicate cycle " + std::to_string(rows[i]->cycle) + " (line " +
                         std::to_string(rows[i]->line) + ")");
    } else if (i > 0 && rows[i]->cycle != rows[i - 1]->cycle + 1) {
      r->flags.push_back("cycle " + std::to_string(rows[i]->cycle) + " follows cycle " +
                         std::to_string(rows[i - 1]->cycle) + " (line " +
                         std::to_string(rows[i]->line) + ")");
    }
  }
}

// One sequence of per-cycle records (AASHTO T 307): M_R the mean of sigma_d / eps_r over the
// last `last_n` cycles, its sample standard deviation, the mean stresses over those cycles;
// a sequence with fewer cycles is flagged and not usable.
SequenceResult ReduceSequence(int sequence,
                              const std::vector<const CycleRecord*>& rows,
                              int last_n,
                              models::StressBasis basis) {
  SequenceResult r;
  r.sequence = sequence;
  r.cycles = static_cast<long>(rows.size());
  FlagCycleNumbering(rows, &r);
  r.cycles_used = static_cast<int>(std::min<long>(last_n, r.cycles));
  const std::size_t first_used = rows.size() - static_cast<std::size_t>(r.cycles_used);
  // eps_r <= 0 gives no modulus: inside the window the sequence has no M_R (flagged, not
  // usable, reported as nan); before it the cycle is not used, and the flag says so.
  const CycleRecord* bad_in = nullptr;
  const CycleRecord* bad_before = nullptr;
  int before = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i]->eps_r > 0.0) continue;
    if (i >= first_used) {
      if (!bad_in) bad_in = rows[i];
    } else if (before++ == 0) {
      bad_before = rows[i];
    }
  }
  if (bad_before) {
    r.flags.push_back(std::to_string(before) + " cycle(s) before the last " +
                      std::to_string(last_n) + " with eps_r <= 0 (first: cycle " +
                      std::to_string(bad_before->cycle) + ", line " +
                      std::to_string(bad_before->line) + ", eps_r " +
                      models::FormatSignificant(bad_before->eps_r, 4) + "); not used for M_R");
  }
  if (bad_in) {
    r.usable = false;
    r.M_R = r.M_R_sd = kNaN;
    r.flags.push_back("cycle " + std::to_string(bad_in->cycle) + " (line " +
                      std::to_string(bad_in->line) + ") has eps_r " +
                      models::FormatSignificant(bad_in->eps_r, 4) + " <= 0 within the last " +
                      std::to_string(last_n) +
                      " cycles: no M_R (excluded from fits; a flipped sign convention?)");
  }
  std::vector<double> mr;
  double s3 = 0.0, sd = 0.0;
  for (std::size_t i = first_used; i < rows.size(); ++i) {
    mr.push_back(rows[i]->sigma_d / rows[i]->eps_r);
    s3 += rows[i]->sigma3;
    sd += rows[i]->sigma_d;
  }
  const double k = static_cast<double>(r.cycles_used);
  r.sigma3 = s3 / k;
  r.sigma_d = sd / k;
  r.theta = Theta(basis, r.sigma3, r.sigma_d);
  r.tau_oct = models::OctahedralShearTriaxial(r.sigma_d);
  r.eps_p_end = rows.back()->eps_p;
  if (!bad_in) {
    r.M_R = std::accumulate(mr.begin(), mr.end(), 0.0) / k;
    double ss = 0.0;
    for (double x : mr) ss += (x - r.M_R) * (x - r.M_R);
    r.M_R_sd = mr.size() > 1 ? std::sqrt(ss / (k - 1.0)) : 0.0;
  }
  if (r.cycles_used < last_n) {
    r.usable = false;
    r.flags.push_back("only " + std::to_string(r.cycles) + " cycle(s): M_R needs the last " +
                      std::to_string(last_n) + " (excluded from fits)");
  }
  return r;
}

// The shakedown range of each sequence long enough (permanent strain recorded), or the note
// why there is none; `longest` is the longest sequence's cycle count.
void ShakedownOfSequences(const LabRecords& records,
                          const Groups& g,
                          long longest,
                          const models::ShakedownCriteria& criteria,
                          Reduction* red) {
  if (!records.has_eps_p) {
    red->shakedown_note = "no permanent strain (eps_p) in the records";
    return;
  }
  std::string why;
  for (int s : g.order) {
    std::vector<double> n, e;
    for (const CycleRecord* c : g.by_seq.at(s)) {
      n.push_back(static_cast<double>(c->cycle));
      e.push_back(c->eps_p);
    }
    if (auto sh = ShakedownFromSeries(n, e, criteria, &why)) {
      sh->sequence = s;
      red->shakedown.push_back(*sh);
    }
  }
  if (red->shakedown.empty()) {
    red->shakedown_note = "no sequence reaches cycle " +
                          models::FormatSignificant(criteria.last_cycle, 4) +
                          " (longest: " + std::to_string(longest) +
                          " cycles); the shakedown range needs a single-stage test of at least " +
                          models::FormatSignificant(criteria.last_cycle, 4) + " cycles";
  }
}

}  // namespace

Reduction Reduce(const LabRecords& records, const Protocol& protocol) {
  Reduction red;
  const models::ShakedownCriteria criteria;
  const Groups g = GroupBySequence(records.cycles, &red.flags);
  if (records.kind == RecordKind::kDemCycles) {
    ReduceDemCycles(records, criteria, &red);
    return red;
  }
  const double f = models::StressFactor(protocol.unit, records.unit);
  const std::string unit(models::ToString(records.unit));
  if (records.kind == RecordKind::kPerSequence) {
    ReducePerSequence(records, protocol, f, unit, &red);
    return red;
  }
  long longest = 0;
  for (int s : g.order) {
    SequenceResult r =
        ReduceSequence(s, g.by_seq.at(s), protocol.last_cycles_averaged, records.basis);
    longest = std::max(longest, r.cycles);
    CompareWithProtocol(&r, protocol, f, unit);
    red.sequences.push_back(std::move(r));
  }
  // Protocol sequences absent from the records.
  std::string missing;
  for (const ProtocolSequence& p : protocol.sequences) {
    if (g.by_seq.count(p.sequence)) continue;
    if (!missing.empty()) missing += ", ";
    missing += std::to_string(p.sequence);
  }
  if (!missing.empty()) {
    red.flags.push_back("protocol sequences missing from the records: " + missing);
  }
  ShakedownOfSequences(records, g, longest, criteria, &red);
  return red;
}

}  // namespace records
