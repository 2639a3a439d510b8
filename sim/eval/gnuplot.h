#pragma once

#include <string>
#include <utility>
#include <vector>

/// Line and point charts rendered to PNG by gnuplot (Debian package gnuplot-nox), for run
/// figures and reports. The data travel inside the script, so nothing is left beside the PNG.
namespace dve::eval {

struct PlotSeries {
  std::string title;
  std::vector<double> x;
  std::vector<double> y;
  std::string style = "lines";  ///< a gnuplot "with" clause: lines, points, linespoints, ...
};

struct PlotPanel {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
  bool equal_axes = false;  ///< same scale on x and y (top views)
  /// Labelled x tics (position, label) instead of numbers, the x axis spanning them with half
  /// a unit to spare (categories, as in box plots); empty for gnuplot's own tics and range.
  std::vector<std::pair<double, std::string>> x_tics = {};
  bool log_y = false;  ///< logarithmic y axis
};

/// Renders panels stacked top to bottom into one PNG of width_px x (height_px per panel).
/// Writes through a temporary file, so a failed run leaves no PNG. Throws std::runtime_error
/// when gnuplot is missing or fails (with its message), or a series' x and y differ in length.
void RenderPng(const std::vector<PlotPanel>& panels, const std::string& png_path,
               int width_px = 900, int panel_height_px = 600);

/// Runs gnuplot `commands` (everything after the terminal and output settings, each line ending
/// in a newline) into a width_px x height_px PNG, through a temporary file, with the errors of
/// RenderPng. For figures the panels above cannot draw (3-D point clouds).
void RenderScriptPng(const std::string& commands, const std::string& png_path, int width_px,
                     int height_px);

}  // namespace dve::eval
