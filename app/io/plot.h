// PNG plots through gnuplot (Debian's gnuplot-nox). The script and the data are kept beside the
// picture (`<png>.gp`, `<png>.dat`) so that a user can restyle a figure without rerunning.
#pragma once

#include <string>
#include <vector>

namespace rio {

struct PlotSeries {
  std::string title;
  std::vector<double> x;
  std::vector<double> y;
  std::string style = "points";  // gnuplot style: points, lines, linespoints, yerrorbars
  bool right_axis = false;       // plot against the y2 axis
};

struct PlotSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::string y2_label;  // used when a series has right_axis
  bool log_x = false;
  bool log_y = false;
  // Space beside the data at the left and right ends of the x axis, as a fraction of the axis
  // (gnuplot `set offsets graph`): points at the axis range's ends are not drawn on the border.
  double x_margin = 0.0;
  // Where the key goes (gnuplot `set key`): inside at the top left, or below the graph, where it
  // hides no point.
  bool key_below = false;
  int width = 900;   // [px]
  int height = 600;  // [px]
  std::vector<PlotSeries> series;
  // Error bars of series k (style yerrorbars), written as its data's third column; series
  // without an entry (or with an empty one) have none.
  std::vector<std::vector<double>> y_errors;
};

// Writes png_path. Throws std::runtime_error naming the file when gnuplot is missing or fails.
void WritePlot(const PlotSpec& spec, const std::string& png_path);

// True when a gnuplot executable is on PATH.
bool GnuplotAvailable();

}  // namespace rio
