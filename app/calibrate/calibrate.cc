#include "app/calibrate/calibrate.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <map>
#include <string_view>

#include "app/calibrate/fitted.h"
#include "app/calibrate/polynomial.h"
#include "app/calibrate/resilient.h"
#include "app/calibrate/run_law_model.h"
#include "app/calibrate/strain_rate.h"
#include "app/io/command_error.h"
#include "app/io/csv.h"
#include "app/io/diagnostics.h"
#include "app/io/output_path.h"
#include "app/io/version.h"
#include "app/run/run_lock.h"
#include "calibration/resilient_fit.h"

namespace app {

namespace {

namespace fs = std::filesystem;

std::string UtcNow() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// A sweep directory (DIR/index.csv + DIR/members/) stands for its finished members, in index
// order; failed or pending members are left out with a note on stderr.
std::vector<std::string> ExpandSweeps(const std::vector<std::string>& inputs) {
  std::vector<std::string> out;
  for (const std::string& in : inputs) {
    const fs::path index = fs::path(in) / "index.csv";
    if (!fs::is_directory(in) || !fs::exists(index) ||
        !fs::is_directory(fs::path(in) / "members")) {
      out.push_back(in);
      continue;
    }
    const rio::CsvTable t = rio::ReadCsv(index.string());
    rio::DiagnosticList d;
    rio::RequireColumns(t, {"id", "status"}, &d);
    d.ThrowIfAny();
    const auto id = static_cast<std::size_t>(t.ColumnIndex("id"));
    const auto status = static_cast<std::size_t>(t.ColumnIndex("status"));
    for (const auto& row : t.rows) {
      if (row[status] == "done") {
        out.push_back((fs::path(in) / "members" / row[id]).string());
      } else {
        std::cerr << "ratchet calibrate: " << in << ": member " << row[id] << " left out ("
                  << row[status] << ")\n";
      }
    }
  }
  return out;
}

// Refuses missing inputs, an input given twice (its points would count twice) and a mix of
// tables and run directories; true when the inputs are run directories.
bool CheckInputs(const std::vector<std::string>& inputs) {
  if (inputs.empty()) throw CommandError("no finished runs to calibrate");
  int dirs = 0;
  for (const std::string& in : inputs) {
    if (!fs::exists(in)) throw rio::InputError(in, "no such file or directory");
    dirs += fs::is_directory(in) ? 1 : 0;
  }
  std::map<std::string, std::string> seen;
  for (const std::string& in : inputs) {
    std::error_code ec;
    const std::string key = fs::weakly_canonical(in, ec).string();
    auto [it, fresh] = seen.emplace(ec ? in : key, in);
    if (!fresh) {
      throw CommandError("input " + in + " is given twice" +
                         (it->second != in ? " (also as " + it->second + ")" : std::string()) +
                         ": each file or run counts once; give it once");
    }
  }
  if (dirs != 0 && dirs != static_cast<int>(inputs.size())) {
    throw CommandError("inputs mix table CSVs and run directories; calibrate one kind at a time",
                       "their stress states are defined differently (docs/calibration.md)");
  }
  return dirs > 0;
}

// The fit of --model; a refused fit throws CommandError with the reason.
Fitted Fit(const CalibrateOptions& a, bool runs) {
  Fitted f;
  const models::Model model = CalibrateModel(a.model);
  if (models::IsResilient(model)) {
    f = FitResilient(a, runs);
  } else if (models::FamilyOf(model) == models::Family::kPolynomial) {
    f = FitPolynomial(a, runs);
  } else if (model == models::Model::kRunLaw) {
    f = FitRunLawModel(a, runs);
  } else {
    f = FitStrainRate(a, runs);
  }
  if (!f.fit.accepted) {
    throw CommandError(a.model + " fit refused: " + WithOrigin(f.fit.refusal, f.origins),
                       a.force ? std::string()
                               : "--force writes a fit the identifiability guard refuses, with "
                                 "the reason in warnings (invalid data and too few points cannot "
                                 "be forced)");
  }
  return f;
}

material::Provenance ProvenanceOf(const CalibrateOptions& a) {
  material::Provenance prov;
  prov.version = Version();
  prov.command = CalibrateCommandLine(a);
  prov.inputs = a.inputs;
  prov.created = UtcNow();
  return prov;
}

// --out with the entry of `f` added, or replacing the entry of the same model (the others are
// kept); returns the entry. The file's provenance becomes this fit's; an entry kept from before
// without a provenance of its own first takes the file's old one, and in a file of several
// models the new entry carries its own too, so that no model loses the command that made it (a
// file of one model says it once, at the top).
material::ModelEntry WriteEntry(const CalibrateOptions& a, const Fitted& f) {
  material::MaterialFile m;
  if (fs::exists(a.out)) {
    m = material::ReadMaterialFile(a.out);
  } else {
    m.name = a.name.empty() ? fs::path(a.inputs.front()).stem().string() : a.name;
    std::string source;
    for (const std::string& in : a.inputs) source += (source.empty() ? "" : ", ") + in;
    m.source = source;
  }
  if (!a.name.empty()) m.name = a.name;
  if (m.provenance) {
    for (material::ModelEntry& e : m.models) {
      if (!e.provenance) e.provenance = m.provenance;
    }
  }
  m.provenance = ProvenanceOf(a);
  material::ModelEntry entry = MaterialEntry(f);
  const bool others = std::any_of(m.models.begin(), m.models.end(), [&](const auto& e) {
    return e.model() != entry.model();
  });
  if (others) entry.provenance = m.provenance;
  bool replaced = false;
  for (material::ModelEntry& e : m.models) {
    if (e.model() == entry.model()) {
      e = entry;
      replaced = true;
    }
  }
  if (!replaced) m.models.push_back(entry);
  material::WriteMaterialFile(a.out, m);
  return entry;
}

// The data and the fitted law, beside the material file: MATERIAL_<model>.png, and for the
// resilient models MATERIAL_<model>_predicted.png. The files written, ", "-separated.
std::string WritePlots(const CalibrateOptions& a, const Fitted& f) {
  std::string png;
  for (const auto& [spec, suffix] :
       {std::pair{&f.plot, ""}, std::pair{&f.predicted, "_predicted"}}) {
    if (spec->series.empty()) continue;
    const fs::path out(a.out);
    const std::string file =
        (out.parent_path() / (out.stem().string() + "_" + a.model + suffix + ".png")).string();
    if (!rio::GnuplotAvailable()) {
      std::cerr << "ratchet: warning: gnuplot not found; no plot written\n";
      break;
    }
    try {
      rio::WritePlot(*spec, file);
      png += (png.empty() ? "" : ", ") + file;
    } catch (const std::exception& e) {
      std::cerr << "ratchet: warning: plot not written: " << e.what() << '\n';
    }
  }
  return png;
}

void Report(const CalibrateOptions& a,
            const Fitted& f,
            const material::ModelEntry& entry,
            const std::string& png) {
  std::cout << models::Phrase(entry.Info()) << ", " << f.fit.num_residuals
            << " points, r2 = " << f.fit.r2 << ", " << entry.residual_space << " space";
  if (entry.r2_arithmetic) std::cout << "; arithmetic R2 = " << *entry.r2_arithmetic;
  if (entry.se_over_sy) std::cout << ", Se/Sy = " << *entry.se_over_sy;
  std::cout << '\n';
  for (std::size_t i = 0; i < entry.coefficients.size(); ++i) {
    const auto& [name, est] = entry.coefficients[i];
    std::cout << "  " << name << " = " << est.value << " +- " << est.std_error;
    if (const auto ci = entry.Confidence95(i)) {
      std::cout << "  (95 % CI " << ci->min << " to " << ci->max << ")";
    }
    std::cout << '\n';
  }
  for (const std::string& w : entry.warnings) std::cout << "warning: " << w << '\n';
  std::cout << "wrote " << a.out << (png.empty() ? "" : ", " + png) << '\n';
}

}  // namespace

void Calibrate(const CalibrateOptions& given) {
  rio::RefuseOutputOverInput(given.out, given.inputs, "--out");
  // The material file is read, given this model and written back: one calibrate at a time.
  const DirLock lock = DirLock::ForFile(given.out);
  CalibrateOptions a = given;
  a.inputs = ExpandSweeps(given.inputs);
  const bool runs = CheckInputs(a.inputs);
  const Fitted f = Fit(a, runs);
  const material::ModelEntry entry = WriteEntry(a, f);
  const std::string png = WritePlots(a, f);
  if (!a.quiet) Report(a, f, entry, png);
}

namespace {
// One shell word: as it is when it needs no quoting, else in single quotes.
std::string ShellWord(const std::string& w) {
  const bool plain = !w.empty() && std::all_of(w.begin(), w.end(), [](unsigned char c) {
    return std::isalnum(c) || std::string_view("_./:=,+-").find(static_cast<char>(c)) !=
                                  std::string_view::npos;
  });
  if (plain) return w;
  std::string q = "'";
  for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::string CalibrateCommandLine(const CalibrateOptions& a) {
  const CalibrateOptions d;  // the defaults
  std::string c = "ratchet calibrate";
  const auto word = [&c](const std::string& w) { c += " " + ShellWord(w); };
  const auto option = [&](const char* flag, const std::string& v) {
    c += std::string(" ") + flag;
    word(v);
  };
  const auto list = [](const auto& items, const auto& text) {
    std::string s;
    for (const auto& x : items) s += (s.empty() ? "" : ",") + text(x);
    return s;
  };
  for (const std::string& in : a.inputs) word(in);
  option("--model", a.model);
  if (!a.space.empty()) option("--space", a.space);
  if (!a.units.empty()) option("--units", a.units);
  if (!a.delimiter.empty()) option("--delimiter", a.delimiter);
  if (!a.decimal.empty()) option("--decimal", a.decimal);
  if (a.loss != d.loss) option("--loss", a.loss);
  if (a.loss_scale != d.loss_scale) option("--loss-scale", rio::FormatDouble(a.loss_scale));
  if (!a.name.empty()) option("--name", a.name);
  if (!a.include_regimes.empty()) {
    option("--include-regimes", list(a.include_regimes, [](const std::string& r) { return r; }));
  }
  if (a.pool_trend) c += " --pool-trend";
  if (a.shakedown_rate) option("--shakedown-rate", rio::FormatDouble(*a.shakedown_rate));
  if (!a.result.empty()) option("--result", a.result);
  if (!a.factor.empty()) option("--factor", a.factor);
  if (!a.factor_range.empty()) {
    option("--factor-range", list(a.factor_range, [](double x) { return rio::FormatDouble(x); }));
  }
  if (a.force) c += " --force";
  option("--out", a.out);
  return c;
}

}  // namespace app
