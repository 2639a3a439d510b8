#include "sim/mapping/map_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "sim/eval/gnuplot.h"
#include "sim/mapping/map_files.h"

namespace dve::mapping {
namespace {

// gnuplot takes under a second for four views of this many points; the default flight's
// estimated map has about 190 000 voxels, and all of them took 25 s. Every n-th is drawn.
constexpr std::size_t kMaxFigurePoints = 15000;

// gnuplot draws points in data order: the later point covers the earlier. So the top view by
// height draws low to high (what one sees from above), the error views small to large (so
// that errors show).
std::string DataBlock(const std::string& name, const std::vector<Eigen::Vector3d>& points_W,
                      const std::vector<double>& error_m, double max_height_m, bool by_error) {
  std::vector<std::size_t> order;
  const std::size_t stride = (points_W.size() + kMaxFigurePoints - 1) / kMaxFigurePoints;
  for (std::size_t i = 0; i < points_W.size(); i += std::max<std::size_t>(stride, 1)) {
    order.push_back(i);
  }
  const auto key = [&](std::size_t i) { return by_error ? error_m[i] : points_W[i].z(); };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  std::ostringstream block;
  block << name << " << EOD\n";
  char row[96];
  for (const std::size_t i : order) {
    if (points_W[i].z() > max_height_m) continue;
    const double error = std::isfinite(error_m[i]) ? error_m[i] : 1e9;
    std::snprintf(row, sizeof row, "%.3f %.3f %.3f %.4f\n", points_W[i].x(), points_W[i].y(),
                  points_W[i].z(), error);
    block << row;
  }
  block << "EOD\n";
  return block.str();
}

// gnuplot's single-quoted strings double their quotes.
std::string Quoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

void DrawMapViews(const std::vector<Eigen::Vector3d>& points_W,
                  const std::vector<double>& error_m, double voxel_m, double max_height_m,
                  const std::string& title, const std::string& png_path) {
  if (points_W.size() != error_m.size()) {
    throw std::runtime_error(png_path + ": " + std::to_string(points_W.size()) +
                             " points but " + std::to_string(error_m.size()) + " errors");
  }
  const bool any_shown = std::any_of(points_W.begin(), points_W.end(), [&](const auto& p) {
    return p.z() <= max_height_m;
  });
  if (!any_shown) {  // gnuplot refuses to autoscale an empty plot
    eval::RenderScriptPng("set label 1 " + Quoted(title + ": no voxels to show") +
                              " at screen 0.5, 0.5 center\nunset border\nunset tics\n"
                              "plot [0:1] [0:1] 1/0 notitle\n",
                          png_path, 1400, 1100);
    return;
  }
  const double full_scale_m = kErrorColourFullScaleVoxels * voxel_m;
  std::ostringstream s;
  s << DataBlock("$height", points_W, error_m, max_height_m, false)
    << DataBlock("$error", points_W, error_m, max_height_m, true);
  s << "set multiplot layout 2,2 title " << Quoted(title) << "\n"
    << "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset zlabel 'z [m]'\nset grid\n"
    << "set xyplane at 0\n";
  const char* top = "set view map\nset size ratio -1\n";
  const char* oblique = "set view 55, 35, 1, 1\nset size noratio\nset view equal xyz\n";
  const std::string height = "set cblabel 'height z [m]'\nset palette defined (0 '#30123b', 1 "
                             "'#1ae4b6', 2 '#faba39', 3 '#7a0403')\nset autoscale cb\n";
  char error_range[160];
  std::snprintf(error_range, sizeof error_range,
                "set cblabel 'error [m]'\nset palette rgb 33,13,10\nset cbrange [0:%.4f]\n",
                full_scale_m);
  const char* plot_height = "splot $height using 1:2:3:3 with points pt 5 ps 0.3 lc palette notitle\n";
  const char* plot_error = "splot $error using 1:2:3:4 with points pt 5 ps 0.3 lc palette notitle\n";
  s << "set title 'top view, by height'\n" << top << height << plot_height
    << "set title 'oblique view, by height'\n" << oblique << height << plot_height
    << "set title 'top view, by error'\n" << top << error_range << plot_error
    << "set title 'oblique view, by error'\n" << oblique << error_range << plot_error
    << "unset multiplot\n";
  eval::RenderScriptPng(s.str(), png_path, 1400, 1100);
}

}  // namespace dve::mapping
