#include "sim/eval/figures.h"

#include "sim/eval/gnuplot.h"

namespace dve::eval {

void DrawTopView(const MatchedTrajectories& matched, const SimilarityTransform& transform,
                 const std::string& png_path) {
  PlotSeries truth{"ground truth", {}, {}, "lines lw 2"};
  PlotSeries estimate{"estimate (aligned)", {}, {}, "lines lw 1.5"};
  for (std::size_t i = 0; i < matched.gt.size(); ++i) {
    truth.x.push_back(matched.gt[i].p_WB.x());
    truth.y.push_back(matched.gt[i].p_WB.y());
    const Eigen::Vector3d p = transform.Apply(matched.est[i].p_WB);
    estimate.x.push_back(p.x());
    estimate.y.push_back(p.y());
  }
  RenderPng({{"Top view", "x [m]", "y [m]", {truth, estimate}, true}}, png_path);
}

void DrawAxisErrors(const AbsoluteError& ate, const std::string& png_path) {
  const char* axes[] = {"x", "y", "z"};
  std::vector<PlotPanel> panels;
  for (int axis = 0; axis < 3; ++axis) {
    PlotSeries series{std::string("error ") + axes[axis], {}, {}, "lines"};
    const TimeNs t0 = ate.per_axis.empty() ? 0 : ate.per_axis.front().t;
    for (const AxisError& e : ate.per_axis) {
      series.x.push_back(ToSeconds(e.t - t0));
      series.y.push_back(e.error_W[axis]);
    }
    panels.push_back({std::string("Position error along ") + axes[axis], "time [s]",
                      std::string("e_") + axes[axis] + " [m]", {series}, false});
  }
  RenderPng(panels, png_path, 900, 300);
}

}  // namespace dve::eval
