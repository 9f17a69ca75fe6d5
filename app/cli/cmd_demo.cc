// ratchet demo [--out DIR] [--jobs K] [--quiet]   (DESIGN §9; issue 6 "the main job")
//
// The whole workflow on the built-in sweep (data/sweeps/demo.yaml: 3 confining pressures x 3
// deviatoric amplitudes, N = 400), run through the same subcommands a user would type:
//   ratchet sweep DIR/demo-sweep.yaml --out DIR/sweep            virtual-lab runs, in parallel
//   ratchet fit DIR/sweep/members/<id>                            hysteresis of every run
//   ratchet calibrate DIR/sweep --model k-theta|uzan|mepdg|strain-rate --out DIR/material.yaml
//   ratchet export DIR/material.yaml --format <every format>      DIR/export/
// then a plot of M_R against theta with the fitted k-theta law (DIR/mr_theta.png) and a report
// on stdout. Running it again continues (the sweep resumes; fits and exports are redone).
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "app/cli/commands.h"
#include "app/calibrate/fit_tables.h"
#include "app/cli/flag_number.h"
#include "app/io/atomic_file.h"
#include "app/io/csv.h"
#include "app/io/diagnostics.h"
#include "app/io/plot.h"
#include "app/formats/material_file.h"
#include "app/cli/registry.h"

namespace app {

const char* DemoSweepYaml();  // generated from data/sweeps/demo.yaml

namespace {

namespace fs = std::filesystem;

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : " ") + x;
  return s;
}

// Runs one subcommand, echoing it; a failure is returned as text instead of thrown when
// `tolerate` (one refused fit must not stop the demo).
std::string Step(const std::vector<std::string>& args, bool quiet, bool tolerate) {
  if (!quiet) std::cout << "$ ratchet " << Join(args) << std::endl;
  try {
    RunCommand(args);
  } catch (const std::exception& e) {
    if (!tolerate) throw;
    const std::string msg = e.what();
    std::cout << "  (skipped: " << msg.substr(0, msg.find('\n')) << ")" << std::endl;
    return msg;
  }
  return "";
}

double Number(const std::string& s) {
  try {
    return std::stod(s);
  } catch (...) {
    return NAN;
  }
}

std::string Fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream o;
  o << std::setprecision(digits) << v;
  return o.str();
}

void RunDemo(const std::string& out, const std::string& sweep_source, int jobs, bool quiet) {
  fs::create_directories(out);
  const std::string sweep_file = (fs::path(out) / "demo-sweep.yaml").string();
  const std::string sweep_dir = (fs::path(out) / "sweep").string();
  const std::string material = (fs::path(out) / "material.yaml").string();
  const fs::path export_dir = fs::path(out) / "export";
  // The sweep is copied into DIR so the run can be repeated from DIR alone; a user's sweep must
  // have the demo's two axes (loading.P0_over_kn, loading.stages[1].dsigma) and a base scene
  // given as `default` (a relative base path would no longer resolve from DIR).
  rio::WriteFileAtomically(sweep_file,
                           sweep_source.empty() ? DemoSweepYaml() : rio::ReadWholeFile(sweep_source));

  // 1. Virtual-lab runs.
  std::vector<std::string> sweep = {"sweep", sweep_file, "--out", sweep_dir};
  if (fs::exists(fs::path(sweep_dir) / "index.csv")) sweep.push_back("--resume");
  if (jobs > 0) sweep.insert(sweep.end(), {"--jobs", std::to_string(jobs)});
  if (quiet) sweep.push_back("--quiet");
  Step(sweep, quiet, /*tolerate=*/true);  // failed members are listed in the index

  // 2. Hysteresis fits of every finished run.
  const rio::CsvTable index = rio::ReadCsv((fs::path(sweep_dir) / "index.csv").string());
  const int c_id = index.ColumnIndex("id"), c_status = index.ColumnIndex("status");
  for (const auto& row : index.rows) {
    if (row[static_cast<std::size_t>(c_status)] != "done") continue;
    Step({"fit", (fs::path(sweep_dir) / "members" / row[static_cast<std::size_t>(c_id)]).string(),
          "--quiet"},
         quiet, true);
  }

  // 3. Calibration over the sweep; 4. export.
  std::map<std::string, std::string> refused;
  for (const std::string model : {"k-theta", "uzan", "mepdg"}) {
    const std::string why = Step({"calibrate", sweep_dir, "--model", model, "--out", material,
                                  "--name", "ratchet-demo", "--quiet"},
                                 quiet, true);
    if (!why.empty()) refused[model] = why.substr(0, why.find('\n'));
  }
  // The strain-rate law (Eq. 27) describes ratcheting: it is fitted to the ratcheting runs only.
  {
    const rio::CsvTable t = rio::ReadCsv((fs::path(sweep_dir) / "index.csv").string());
    const int c_regime = t.ColumnIndex("regime");
    std::vector<std::string> args = {"calibrate"};
    int ratcheting = 0;
    std::map<std::string, int> regimes;
    for (const auto& row : t.rows) {
      if (row[static_cast<std::size_t>(c_status)] == "done") ++regimes[row[static_cast<std::size_t>(c_regime)]];
      if (row[static_cast<std::size_t>(c_status)] == "done" &&
          row[static_cast<std::size_t>(c_regime)] == "ratcheting") {
        args.push_back((fs::path(sweep_dir) / "members" / row[static_cast<std::size_t>(c_id)]).string());
        ++ratcheting;
      }
    }
    args.insert(args.end(), {"--model", "strain-rate", "--out", material, "--name", "ratchet-demo",
                             "--quiet"});
    if (ratcheting >= 2) {
      const std::string why = Step(args, quiet, true);
      if (!why.empty()) refused["strain-rate"] = why.substr(0, why.find('\n'));
    } else {
      // The demo's runs are short (20 cycles): a rate still falling is not a steady rate.
      std::string counts;
      for (const auto& [regime, n] : regimes) {
        counts += (counts.empty() ? "" : ", ") + std::to_string(n) + " " + regime;
      }
      refused["strain-rate"] = "fewer than two runs reached a steady rate (" + counts +
                               "; docs/scenes.md): a strain-rate law needs longer runs than the "
                               "demo's";
    }
  }
  if (!fs::exists(material)) throw CommandError("no model could be calibrated (see above)");
  fs::create_directories(export_dir);
  const rio::CsvTable fresh = rio::ReadCsv((fs::path(sweep_dir) / "index.csv").string());
  // The design Poisson ratio: the mean steady zeta of the runs (2D resilient Poisson ratio).
  double zeta_sum = 0;
  int zeta_n = 0;
  const int c_zeta = fresh.ColumnIndex("zeta");
  for (const auto& row : fresh.rows) {
    const double z = Number(row[static_cast<std::size_t>(c_zeta)]);
    if (std::isfinite(z)) {
      zeta_sum += z;
      ++zeta_n;
    }
  }
  const std::string poisson = zeta_n ? rio::FormatDouble(zeta_sum / zeta_n) : "0.35";
  const std::vector<std::pair<std::string, std::string>> formats = {
      {"card-yaml", "card.yaml"}, {"card-json", "card.json"}, {"kenlayer", "kenlayer.txt"},
      {"gt-pave", "gt-pave.txt"}, {"mepdg", "mepdg.txt"},     {"csv", "material.csv"},
      {"design-modulus", "design-modulus.txt"}};
  for (const auto& [format, file] : formats) {
    std::vector<std::string> args = {"export", material, "--format", format, "--out",
                                     (export_dir / file).string(), "--poisson", poisson};
    // A base-course design state: sigma3 = 35 kPa, sigma_d = 100 kPa.
    if (format == "design-modulus") args.insert(args.end(), {"--sigma3", "35", "--sigma-d", "100"});
    // The DEM laws are in 2D biaxial invariants; the design programs take triaxial ones: the
    // demo maps them with the parameter-free mean-stress assumption (docs/calibration.md).
    if (format != "card-yaml" && format != "card-json" && format != "csv") {
      args.insert(args.end(), {"--stress-mapping", "mean-stress"});
    } else {
      // The card and csv hold every model with its warnings (the strain-rate law's held
      // exponents, say): exported with them, not stopped by them.
      args.push_back("--force");
    }
    Step(args, quiet, true);
  }

  // 5. M_R against theta with the fitted k-theta law; 6. the report.
  const material::MaterialFile m = material::ReadMaterialFile(material);
  const int c_mr = fresh.ColumnIndex("M_R");
  // Each finished run's P0 [kPa] and Delta sigma, from its summary.yaml (DESIGN §8).
  std::vector<RunSummary> runs(fresh.rows.size());
  for (std::size_t r = 0; r < fresh.rows.size(); ++r) {
    if (fresh.rows[r][static_cast<std::size_t>(c_status)] != "done") continue;
    runs[r] = ReadRunSummary(
        (fs::path(sweep_dir) / "members" / fresh.rows[r][static_cast<std::size_t>(c_id)]).string(),
        {});
  }
  std::map<double, rio::PlotSeries> by_p0;
  double theta_min = INFINITY, theta_max = 0;
  for (std::size_t r = 0; r < fresh.rows.size(); ++r) {
    const double p0 = runs[r].P0, ds = runs[r].dsigma;
    const double mr = Number(fresh.rows[r][static_cast<std::size_t>(c_mr)]) * p0;
    if (!std::isfinite(mr) || !(p0 > 0)) continue;
    const double theta = (2.0 + ds) * p0;  // 2D trace at the peak (docs/calibration.md)
    auto& s = by_p0[p0];
    s.title = "P0 = " + Fixed(p0, 3) + " " + runs[r].stress_unit;
    s.x.push_back(theta);
    s.y.push_back(mr / 1000.0);
    theta_min = std::min(theta_min, theta);
    theta_max = std::max(theta_max, theta);
  }
  rio::PlotSpec plot;
  plot.title = "Resilient modulus of the virtual lab and the fitted k-theta law (cf. Fig. 12)";
  plot.x_label = "theta [kPa]";
  plot.y_label = "M_R [MPa]";
  plot.log_x = plot.log_y = true;
  for (auto& [k, s] : by_p0) plot.series.push_back(s);
  for (const material::ModelEntry& e : m.models) {
    if (e.model != "k-theta" || !(theta_max > 0)) continue;
    rio::PlotSeries fit;
    fit.title = "k-theta fit";
    fit.style = "lines";
    const double k = e.Coefficient("k").value, n = e.Coefficient("n").value;
    const double eta = e.Constant("eta");
    for (int i = 0; i <= 40; ++i) {
      const double t = theta_min * std::pow(theta_max / theta_min, i / 40.0);
      fit.x.push_back(t);
      fit.y.push_back(k * std::pow(t / eta, n) / 1000.0);
    }
    plot.series.push_back(fit);
  }
  const std::string png = (fs::path(out) / "mr_theta.png").string();
  try {
    rio::WritePlot(plot, png);
  } catch (const std::exception& e) {
    std::cerr << "ratchet: warning: " << e.what() << '\n';
  }

  std::cout << "\nratchet demo: virtual-lab runs (" << sweep_dir << "/index.csv; M_R in MPa with P0 in "
            << "kPa: M_R[P0] x P0)\n";
  std::cout << std::left << std::setw(7) << "run" << std::setw(9) << "P0[kPa]" << std::setw(7)
            << "dsigma" << std::setw(10) << "M_R[MPa]" << std::setw(7) << "zeta" << std::setw(11)
            << "rate[1/N]" << std::setw(9) << "B_L" << std::setw(9) << "B_U" << "regime\n";
  const int c_rate = fresh.ColumnIndex("strain_rate"), c_bl = fresh.ColumnIndex("B_L"),
            c_bu = fresh.ColumnIndex("B_U"), c_reg = fresh.ColumnIndex("regime");
  for (std::size_t r = 0; r < fresh.rows.size(); ++r) {
    const auto& row = fresh.rows[r];
    auto cell = [&](int c) { return row[static_cast<std::size_t>(c)]; };
    const double p0 = runs[r].P0;  // 0 for a member that did not finish
    std::cout << std::setw(7) << cell(c_id) << std::setw(9) << Fixed(p0 > 0 ? p0 : NAN, 3)
              << std::setw(7) << Fixed(p0 > 0 ? runs[r].dsigma : NAN, 3) << std::setw(10)
              << Fixed(Number(cell(c_mr)) * p0 / 1000.0, 4)
              << std::setw(7) << Fixed(Number(cell(c_zeta)), 3) << std::setw(11)
              << Fixed(Number(cell(c_rate)), 3) << std::setw(9) << Fixed(Number(cell(c_bl)), 3)
              << std::setw(9) << Fixed(Number(cell(c_bu)), 3)
              << (cell(c_status) == "done" ? cell(c_reg) : cell(c_status)) << '\n';
  }
  std::cout << "\ncalibrated models (" << material << "):\n";
  for (const material::ModelEntry& e : m.models) {
    std::cout << "  " << e.model << " (" << e.form << (e.units ? ", " + e.units->ToString() : "")
              << "), r2 = " << Fixed(e.r2.value_or(NAN), 4) << ", " << e.n_points.value_or(0)
              << " runs\n";
    for (const auto& [name, est] : e.coefficients) {
      std::cout << "    " << std::setw(12) << name << Fixed(est.value, 5) << " +- "
                << Fixed(est.std_error, 3) << '\n';
    }
    for (const auto& w : e.warnings) std::cout << "    warning: " << w << '\n';
  }
  for (const auto& [model, why] : refused) std::cout << "  " << model << ": refused: " << why << '\n';
  std::cout << "\nexports in " << export_dir.string() << "/, plot " << png << '\n';
}

}  // namespace

void RegisterDemo(CLI::App& cli) {
  auto* cmd = cli.add_subcommand(
      "demo", "The main job on the built-in sweep: runs, fits, calibration, export, report");
  struct Args {
    std::string out = "demo-out", sweep;
    int jobs = 0;
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--out", a->out, "output directory (default: demo-out)");
  cmd->add_option("--jobs", a->jobs, "parallel runs (default: all cores)")
      ->check(FlagNumber<int>(rio::Range::AtLeast(0)));
  cmd->add_option("--sweep", a->sweep,
                  "run this sweep instead of the built-in data/sweeps/demo.yaml (same two axes, "
                  "base: default)");
  cmd->add_flag("--quiet", a->quiet, "only the report");
  cmd->callback([a]() { RunDemo(a->out, a->sweep, a->jobs, a->quiet); });
}

}  // namespace app
