#include "app/run/fit_run.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <vector>

#include "app/io/atomic_file.h"
#include "app/io/command_error.h"
#include "app/io/diagnostics.h"
#include "app/io/output_path.h"
#include "app/io/yaml_reader.h"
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

// The fit's options: a flag, else what the run's summary says, else the fit's own default.
// `*dsigma_source` records where the amplitude came from.
calib::HysteresisOptions FitOptions(const FitArgs& a, const LoopInput& in,
                                    std::string* dsigma_source) {
  calib::HysteresisOptions options;
  *dsigma_source = "inferred";
  if (a.dsigma != 0.0) {
    if (!(a.dsigma > 0.0)) throw CommandError("--dsigma must be > 0");
    options.dsigma = a.dsigma;
    *dsigma_source = "option";
  } else if (in.dsigma) {
    options.dsigma = *in.dsigma;
    *dsigma_source = "summary.yaml loading.dsigma";
  }
  if (a.first_cycle > 0) options.first_cycle = a.first_cycle;
  else if (in.steady_first) options.first_cycle = in.steady_first;
  if (a.last_cycle > 0) options.last_cycle = a.last_cycle;
  else if (in.steady_last) options.last_cycle = in.steady_last;
  options.centre = *calib::LoopCentreFromString(a.centre);
  options.fit.force = a.force;
  return options;
}

// The fit, or a refusal: bad loops are bad input (naming the data file), a fit the
// identifiability guard refuses is a CommandError.
calib::HysteresisResult FitOrRefuse(const LoopInput& in, const calib::HysteresisOptions& options) {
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
  return r;
}

// The three files a fit writes beside its input.
struct FitFiles {
  std::string yaml, cycles_csv, png;
};

FitFiles OutputFiles(const FitArgs& a, const LoopInput& in) {
  FitFiles f;
  f.yaml = a.out;
  if (f.yaml.empty()) {
    f.yaml = in.run_directory ? (fs::path(in.run_dir) / "hysteresis.yaml").string()
                              : Stem(a.input) + "_hysteresis.yaml";
  }
  f.cycles_csv = Stem(f.yaml) + "_cycles.csv";
  f.png = Stem(f.yaml) + "_loop.png";
  return f;
}

// The hysteresis block, written with the per-cycle table (tables first, then the block, each
// file whole); the plot last, a warning when it cannot be drawn. Returns the block.
std::string WriteFitFiles(const calib::HysteresisResult& r, const std::string& dsigma_source,
                          const std::string& source, const FitFiles& files) {
  const std::string block =
      HysteresisBlockYaml(r, dsigma_source, fs::path(files.cycles_csv).filename().string(),
                          fs::path(files.png).filename().string());
  rio::WriteFileAtomically(files.cycles_csv, HysteresisCyclesCsv(r));
  std::string doc = "source: \"" + source + "\"\nhysteresis:\n";
  std::istringstream lines(block);
  for (std::string line; std::getline(lines, line);) doc += "  " + line + "\n";
  rio::WriteFileAtomically(files.yaml, doc);
  return block;
}

void WritePlotOrWarn(const calib::HysteresisResult& r, const std::string& png) {
  try {
    WriteHysteresisPlot(r, png);
  } catch (const std::exception& e) {
    std::cerr << "ratchet: warning: plot not written: " << e.what() << '\n';
  }
}

// The summary of a run directory, parsed: the update needs every key of it, and nothing at all
// is written when it is broken.
rio::YamlFile LoadSummaryOrRefuse(const std::string& path) {
  try {
    const YAML::Node summary = YAML::Load(rio::ReadWholeFile(path));
    if (!summary.IsMap()) throw rio::InputError(path, "not a run summary (a map of keys)");
  } catch (const YAML::Exception& e) {
    throw rio::InputError({{path, e.mark.is_null() ? 0 : e.mark.line + 1,
                            e.mark.is_null() ? 0 : e.mark.column + 1, "",
                            "YAML syntax error: " + e.msg + "; nothing was written"}});
  }
  return rio::YamlFile::Load(path);
}

void Report(const calib::HysteresisResult& r, const LoopInput& in, const FitFiles& f) {
  std::cout << "hysteresis (cycles " << r.first_cycle << "-" << r.last_cycle << ", "
            << r.window_cycles << " cycles, dsigma " << r.dsigma << "): B_L = " << r.shared.B_L
            << " +- " << r.shared.B_L_stderr << ", B_U = " << r.shared.B_U << " +- "
            << r.shared.B_U_stderr << ", M_R = " << r.shared.M_R << " +- " << r.shared.M_R_stderr
            << "\n  A_H_fit = " << r.shared.A_H_fit
            << ", A_H_paper_eq20 = " << r.shared.A_H_paper_eq20 << ", A_H_loop = " << r.A_H_loop
            << "\nwrote " << f.yaml << ", " << f.cycles_csv << ", " << f.png
            << (in.run_directory ? ", " + in.summary_path : std::string()) << '\n';
  for (const std::string& w : r.warnings) std::cout << "warning: " << w << '\n';
  for (const std::string& w : r.shared.fit.warnings) std::cout << "warning: " << w << '\n';
}

}  // namespace

void RunFit(const FitArgs& args) {
  std::optional<double> p0;
  if (args.p0 != 0.0) p0 = args.p0;
  const LoopInput in = ReadLoopInput(args.input, p0);
  std::string dsigma_source;
  const calib::HysteresisOptions options = FitOptions(args, in, &dsigma_source);
  const calib::HysteresisResult r = FitOrRefuse(in, options);

  const FitFiles files = OutputFiles(args, in);
  std::vector<std::string> inputs = {args.input, in.data_path};
  if (in.run_directory) inputs.push_back(in.summary_path);
  for (const std::string& o : {files.yaml, files.cycles_csv, files.png}) {
    rio::RefuseOutputOverInput(o, inputs, args.out.empty() ? "the default output" : "--out");
  }
  std::optional<DirLock> lock;
  std::optional<rio::YamlFile> summary;
  if (in.run_directory) {
    lock.emplace(in.run_dir);
    summary.emplace(LoadSummaryOrRefuse(in.summary_path));
  }
  const std::string block = WriteFitFiles(r, dsigma_source, args.input, files);
  if (summary) rio::WriteFileAtomically(in.summary_path, SummaryWithHysteresis(*summary, block));
  WritePlotOrWarn(r, files.png);
  if (!args.quiet) Report(r, in, files);
}

std::string FitOwnRun(const std::string& run_dir, const std::string& summary_text,
                      std::string* failure) {
  rio::YamlFile summary = rio::YamlFile::FromString(
      summary_text, (fs::path(run_dir) / "summary.yaml").string());
  try {
    FitArgs args;
    args.input = run_dir;
    const LoopInput in = ReadRunLoops(run_dir, summary);
    std::string dsigma_source;
    const calib::HysteresisResult r = FitOrRefuse(in, FitOptions(args, in, &dsigma_source));
    const FitFiles files = OutputFiles(args, in);
    const std::string block = WriteFitFiles(r, dsigma_source, args.input, files);
    WritePlotOrWarn(r, files.png);
    return SummaryWithHysteresis(summary, block);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    *failure = what.substr(0, what.find('\n'));
    return SummaryWithHysteresisFailure(summary, *failure);
  }
}

}  // namespace app
