// `ratchet fit` (docs/design.md §9; docs/calibration.md): the hysteresis fit (paper Sec. V,
// Eqs. 16-20) of a run directory or a loops CSV. Writes the hysteresis block as YAML (FILE), the
// per-cycle table (FILE stem + "_cycles.csv"), the loop in scaled variables with both fitted
// branches (stem + "_loop.png", Fig. 8) and, for a run directory, the `hysteresis:` block of its
// summary.yaml (replaced in place, atomically). `ratchet simulate` calls it on its own run.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/io/atomic_file.h"
#include "app/io/command_error.h"
#include "app/io/diagnostics.h"
#include "app/io/output_path.h"
#include "app/run/fit_loops.h"
#include "app/run/run_lock.h"

namespace app {

namespace {

namespace fs = std::filesystem;

// FILE without its extension: the stem the table and the plot are named after.
std::string Stem(const std::string& out) {
  fs::path p(out);
  return (p.parent_path() / p.stem()).string();
}

}  // namespace

void RunFit(const FitArgs& args) {
    std::optional<double> p0;
    if (args.p0 != 0.0) p0 = args.p0;
    const LoopInput in = ReadLoopInput(args.input, p0);

    calib::HysteresisOptions options;
    std::string dsigma_source = "inferred";
    if (args.dsigma != 0.0) {
      if (!(args.dsigma > 0.0)) throw CommandError("--dsigma must be > 0");
      options.dsigma = args.dsigma;
      dsigma_source = "option";
    } else if (in.dsigma) {
      options.dsigma = *in.dsigma;
      dsigma_source = "summary.yaml loading.dsigma";
    }
    if (args.first_cycle > 0) options.first_cycle = args.first_cycle;
    else if (in.steady_first) options.first_cycle = in.steady_first;
    if (args.last_cycle > 0) options.last_cycle = args.last_cycle;
    else if (in.steady_last) options.last_cycle = in.steady_last;
    options.centre = *calib::LoopCentreFromString(args.centre);
    options.fit.force = args.force;

    calib::HysteresisResult r;
    try {
      r = calib::FitHysteresis(in.series, options);
    } catch (const std::invalid_argument& e) {
      throw rio::InputError(in.data_path, e.what());
    }
    for (const calib::HysteresisVariant* v : {&r.shared, &r.fixed_mr}) {
      if (!v->fit.accepted) {
        throw CommandError("hysteresis fit refused: " + v->fit.refusal,
                           "use --force to write it anyway, with the reason as a warning");
      }
    }

    std::string out = args.out;
    if (out.empty()) {
      out = in.run_directory ? (fs::path(in.run_dir) / "hysteresis.yaml").string()
                             : Stem(args.input) + "_hysteresis.yaml";
    }
    const std::string cycles_csv = Stem(out) + "_cycles.csv";
    const std::string png = Stem(out) + "_loop.png";
    // Nothing is written over an input, and nothing at all when the summary to update is broken.
    std::vector<std::string> inputs = {args.input, in.data_path};
    if (in.run_directory) inputs.push_back(in.summary_path);
    for (const std::string& o : {out, cycles_csv, png}) {
      rio::RefuseOutputOverInput(o, inputs, args.out.empty() ? "the default output" : "--out");
    }
    std::optional<DirLock> lock;
    if (in.run_directory) {
      lock.emplace(in.run_dir);
      try {
        const YAML::Node summary = YAML::Load(rio::ReadWholeFile(in.summary_path));
        if (!summary.IsMap()) throw rio::InputError(in.summary_path, "not a run summary (a map of keys)");
      } catch (const YAML::Exception& e) {
        throw rio::InputError({{in.summary_path, e.mark.is_null() ? 0 : e.mark.line + 1,
                                e.mark.is_null() ? 0 : e.mark.column + 1, "",
                                "YAML syntax error: " + e.msg + "; nothing was written"}});
      }
    }
    const std::string block = HysteresisBlockYaml(
        r, dsigma_source, fs::path(cycles_csv).filename().string(), fs::path(png).filename().string());

    // Tables first, then the block, then the summary: each file is written whole (atomically).
    rio::WriteFileAtomically(cycles_csv, HysteresisCyclesCsv(r));
    std::string doc = "source: \"" + args.input + "\"\nhysteresis:\n";
    {
      std::istringstream lines(block);
      std::string line;
      while (std::getline(lines, line)) doc += "  " + line + "\n";
    }
    rio::WriteFileAtomically(out, doc);
    if (in.run_directory) UpdateSummaryHysteresis(in.summary_path, block);
    try {
      WriteHysteresisPlot(r, png);
    } catch (const std::exception& e) {
      std::cerr << "ratchet: warning: plot not written: " << e.what() << '\n';
    }
    if (!args.quiet) {
      std::cout << "hysteresis (cycles " << r.first_cycle << "-" << r.last_cycle << ", "
                << r.window_cycles << " cycles, dsigma " << r.dsigma << "): B_L = " << r.shared.B_L
                << " +- " << r.shared.B_L_stderr << ", B_U = " << r.shared.B_U << " +- "
                << r.shared.B_U_stderr << ", M_R = " << r.shared.M_R << " +- "
                << r.shared.M_R_stderr << "\n  A_H_fit = " << r.shared.A_H_fit
                << ", A_H_paper_eq20 = " << r.shared.A_H_paper_eq20 << ", A_H_loop = " << r.A_H_loop
                << "\nwrote " << out << ", " << cycles_csv << ", " << png
                << (in.run_directory ? ", " + in.summary_path : std::string()) << '\n';
      for (const std::string& w : r.warnings) std::cout << "warning: " << w << '\n';
      for (const std::string& w : r.shared.fit.warnings) std::cout << "warning: " << w << '\n';
    }
}

}  // namespace app
