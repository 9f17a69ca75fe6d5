#include "app/io/plot.h"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "app/io/atomic_file.h"
#include "app/io/csv.h"

namespace rio {

namespace {
std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}
}  // namespace

bool GnuplotAvailable() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

void WritePlot(const PlotSpec& spec, const std::string& png_path) {
  // One data block per series, separated by two blank lines (gnuplot's `index`).
  std::ostringstream data;
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const PlotSeries& s = spec.series[k];
    static const std::vector<double> kNone;
    const std::vector<double>& yerr = k < spec.y_errors.size() ? spec.y_errors[k] : kNone;
    data << "# " << s.title << '\n';
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      data << FormatDouble(s.x[i]) << ' ' << FormatDouble(s.y[i]);
      if (i < yerr.size()) data << ' ' << FormatDouble(yerr[i]);
      data << '\n';
    }
    if (s.x.empty()) data << "nan nan\n";
    data << "\n\n";
  }
  const std::string data_path = png_path + ".dat";
  WriteFileAtomically(data_path, data.str());

  std::ostringstream gp;
  gp << "set terminal pngcairo size " << spec.width << ',' << spec.height
     << " enhanced font 'sans,11'\n";
  gp << "set output \"" << Escape(png_path) << "\"\n";
  gp << "set title \"" << Escape(spec.title) << "\"\n";
  gp << "set xlabel \"" << Escape(spec.x_label) << "\"\n";
  gp << "set ylabel \"" << Escape(spec.y_label) << "\"\n";
  gp << "set grid\n" << (spec.key_below ? "set key below\n" : "set key top left\n");
  if (spec.log_x) gp << "set logscale x\nset format x '10^{%T}'\n";
  if (spec.log_y) gp << "set logscale y\nset format y '10^{%T}'\n";
  bool any_right = false;
  for (const auto& s : spec.series) any_right = any_right || s.right_axis;
  if (any_right) gp << "set y2label \"" << Escape(spec.y2_label) << "\"\nset y2tics\nset ytics nomirror\n";
  if (spec.x_margin > 0) {
    gp << "set offsets graph " << FormatDouble(spec.x_margin) << ", graph "
       << FormatDouble(spec.x_margin) << ", 0, 0\n";
  }
  gp << "plot ";
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    const PlotSeries& s = spec.series[i];
    if (i) gp << ", \\\n     ";
    gp << '"' << Escape(data_path) << "\" index " << i << " using "
       << (i < spec.y_errors.size() && !spec.y_errors[i].empty() ? "1:2:3" : "1:2") << " with "
       << s.style
       << (s.right_axis ? " axes x1y2" : "") << " title \"" << Escape(s.title) << '"';
  }
  gp << '\n';
  const std::string script_path = png_path + ".gp";
  WriteFileAtomically(script_path, gp.str());
  const std::string cmd = "gnuplot \"" + Escape(script_path) + "\" > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    throw std::runtime_error(png_path + ": gnuplot failed (script kept in " + script_path + ")");
  }
}

}  // namespace rio
