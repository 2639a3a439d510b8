#include "sim/eval/gnuplot.h"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/output/shell_quote.h"

namespace dve::eval {
namespace {

// gnuplot reads single-quoted strings literally except for doubled quotes.
std::string Quoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) {
    quoted += c;
    if (c == '\'') quoted += '\'';
  }
  return quoted + "'";
}

void AppendPanel(const PlotPanel& panel, int panel_index, std::ostringstream& script) {
  for (std::size_t s = 0; s < panel.series.size(); ++s) {
    const PlotSeries& series = panel.series[s];
    if (series.x.size() != series.y.size()) {
      throw std::runtime_error("plot '" + panel.title + "': series '" + series.title +
                               "' has " + std::to_string(series.x.size()) + " x and " +
                               std::to_string(series.y.size()) + " y values");
    }
    script << "$p" << panel_index << "s" << s << " << EOD\n";
    char row[64];
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      std::snprintf(row, sizeof row, "%.9g %.9g\n", series.x[i], series.y[i]);
      script << row;
    }
    script << "EOD\n";
  }
  script << "set title " << Quoted(panel.title) << "\n"
         << "set xlabel " << Quoted(panel.x_label) << "\n"
         << "set ylabel " << Quoted(panel.y_label) << "\n"
         << (panel.equal_axes ? "set size ratio -1\n" : "set size noratio\n")
         << (panel.log_y ? "set logscale y\n" : "unset logscale y\n");
  if (panel.x_tics.empty()) {
    script << "set xtics autofreq\nset autoscale x\n";
  } else {
    // Labelled tics are categories: the axis spans them with half a category to spare (a box
    // plot at a constant x has no x range of its own).
    double low = panel.x_tics.front().first, high = low;
    for (const auto& tic : panel.x_tics) {
      low = std::min(low, tic.first);
      high = std::max(high, tic.first);
    }
    script << "set xrange [" << low - 0.5 << ":" << high + 0.5 << "]\n";
    // Box plots share each category: as wide as their number per category allows.
    std::size_t boxes = 0;
    for (const PlotSeries& series : panel.series) boxes += series.style.rfind("boxplot", 0) == 0;
    const std::size_t per_tic = std::max<std::size_t>(
        1, (boxes + panel.x_tics.size() - 1) / panel.x_tics.size());
    script << "set boxwidth " << 0.7 / static_cast<double>(per_tic) << " absolute\n"
           << "set style fill solid 0.25 border -1\n";
    script << "set xtics (";
    for (std::size_t t = 0; t < panel.x_tics.size(); ++t) {
      script << (t ? ", " : "") << Quoted(panel.x_tics[t].second) << " " << panel.x_tics[t].first;
    }
    script << ")\n";
  }
  if (panel.series.empty()) {
    script << "set label 1 'no data' at graph 0.5, graph 0.5 center\n"
           << "plot [0:1] [0:1] 1/0 notitle\nunset label 1\n";
    return;
  }
  script << "plot ";
  for (std::size_t s = 0; s < panel.series.size(); ++s) {
    script << (s ? ", " : "") << "$p" << panel_index << "s" << s << " using 1:2 with "
           << panel.series[s].style << " title " << Quoted(panel.series[s].title);
  }
  script << "\n";
}

// A PNG ends with its IEND chunk: length 0, "IEND", CRC AE 42 60 82. gnuplot exits 0 even when
// cairo could not write the whole file (a full disk), so the file itself is checked.
bool IsCompletePng(const std::string& path) {
  static const char kTrailer[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', '\xAE', '\x42', '\x60', '\x82'};
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file || file.tellg() < static_cast<std::streamoff>(sizeof kTrailer)) return false;
  char tail[sizeof kTrailer];
  file.seekg(-static_cast<std::streamoff>(sizeof kTrailer), std::ios::end);
  file.read(tail, sizeof tail);
  return file && std::equal(tail, tail + sizeof tail, kTrailer);
}

}  // namespace

void RenderPng(const std::vector<PlotPanel>& panels, const std::string& png_path, int width_px,
               int panel_height_px) {
  std::ostringstream script;
  script << "set grid\nset key outside right top noenhanced\nset termoption noenhanced\n";
  if (panels.size() > 1) script << "set multiplot layout " << panels.size() << ",1\n";
  for (std::size_t p = 0; p < panels.size(); ++p) AppendPanel(panels[p], int(p), script);
  if (panels.size() > 1) script << "unset multiplot\n";
  RenderScriptPng(script.str(), png_path, width_px, panel_height_px * int(panels.size()));
}

void RenderScriptPng(const std::string& commands, const std::string& png_path, int width_px,
                     int height_px) {
  const std::string temporary = png_path + ".partial.png";
  std::ostringstream script;
  script << "set terminal pngcairo size " << width_px << "," << height_px << " font 'sans,10'\n"
         << "set output " << Quoted(temporary) << "\n"
         << commands << "set output\n";

  // gnuplot's complaints go to a file beside the figure, so the error can quote them.
  const std::string log_path = png_path + ".gnuplot.log";
  const std::string command = "gnuplot 2> " + ShellQuoted(log_path) + " > /dev/null";
  FILE* pipe = popen(command.c_str(), "w");
  if (pipe == nullptr) throw std::runtime_error("cannot start gnuplot");
  const std::string text = script.str();
  std::fwrite(text.data(), 1, text.size(), pipe);
  const int status = pclose(pipe);
  std::ostringstream log;
  log << std::ifstream(log_path).rdbuf();
  std::remove(log_path.c_str());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error(
        WIFEXITED(status) && WEXITSTATUS(status) == 127
            ? "gnuplot not found: install the Debian package gnuplot-nox (tools/setup does)"
            : "gnuplot failed while drawing " + png_path + ": " + log.str());
  }
  if (!IsCompletePng(temporary)) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write '" + png_path +
                             "': gnuplot wrote an incomplete PNG (full disk or file-size limit?)");
  }
  if (std::rename(temporary.c_str(), png_path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error(png_path + ": cannot write the figure");
  }
}

}  // namespace dve::eval
