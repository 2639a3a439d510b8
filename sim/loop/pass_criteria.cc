#include "sim/loop/pass_criteria.h"

#include <cmath>
#include <cstdio>

namespace dve {
namespace {

std::string Format(double value, const char* unit) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4f %s", value, unit);
  return buffer;
}

}  // namespace

std::vector<CriterionResult> CheckPassCriteria(const Scenario& scenario,
                                               const LoopSummary& summary,
                                               const EstimateScore* estimate) {
  const PassCriteriaConfig& c = scenario.pass_criteria;
  std::vector<CriterionResult> results;
  if (c.tracking_rms_max_m > 0.0) {
    results.push_back({"tracking_rms_max_m", Format(summary.tracking_rms_m, "m"),
                       Format(c.tracking_rms_max_m, "m"),
                       summary.tracking_rms_m <= c.tracking_rms_max_m});
  }
  if (c.tracking_error_max_m > 0.0) {
    results.push_back({"tracking_error_max_m", Format(summary.tracking_max_m, "m"),
                       Format(c.tracking_error_max_m, "m"),
                       summary.tracking_max_m <= c.tracking_error_max_m});
  }
  if (c.tilt_within_limits) {
    const double to_deg = 180.0 / M_PI;
    const MpcConfig& mpc = scenario.control.mpc;
    const double roll = summary.max_abs_roll_rad * to_deg;
    const double pitch = summary.max_abs_pitch_rad * to_deg;
    results.push_back({"tilt_within_limits (roll)", Format(roll, "deg"),
                       Format(mpc.roll_max_deg, "deg"), roll <= mpc.roll_max_deg});
    results.push_back({"tilt_within_limits (pitch)", Format(pitch, "deg"),
                       Format(mpc.pitch_max_deg, "deg"), pitch <= mpc.pitch_max_deg});
  }
  if (c.ate_rmse_max_m > 0.0) {
    results.push_back({"ate_rmse_max_m",
                       estimate ? Format(estimate->ate_rmse_m, "m") : "no estimate",
                       Format(c.ate_rmse_max_m, "m"),
                       estimate && estimate->ate_rmse_m <= c.ate_rmse_max_m});
  }
  if (c.final_drift_max_percent > 0.0) {
    results.push_back({"final_drift_max_percent",
                       estimate ? Format(estimate->final_drift_percent, "%") : "no estimate",
                       Format(c.final_drift_max_percent, "%"),
                       estimate && estimate->final_drift_percent <= c.final_drift_max_percent});
  }
  if (c.map_accuracy_p90_max_m > 0.0) {
    const bool has_map = estimate && estimate->has_map;
    results.push_back({"map_accuracy_p90_max_m",
                       has_map ? Format(estimate->map_accuracy_p90_m, "m") : "no map",
                       Format(c.map_accuracy_p90_max_m, "m"),
                       has_map && estimate->map_accuracy_p90_m <= c.map_accuracy_p90_max_m});
  }
  if (c.no_divergence) {
    results.push_back({"no_divergence",
                       !estimate        ? "no estimate"
                       : summary.diverged ? "diverged at " + Format(summary.divergence_t_s, "s") +
                                                ": " + summary.divergence_reason
                                          : "never diverged",
                       "never diverged", estimate && !summary.diverged});
  }
  return results;
}

}  // namespace dve
