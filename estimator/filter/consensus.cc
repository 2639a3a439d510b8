#include "estimator/filter/consensus.h"

#include <Eigen/Cholesky>

namespace dve::filter {

std::vector<int> AgreeingMatches(const FilterState& state, const std::vector<SlotMatch>& matches,
                                 double inlier_chi2, double gate_chi2) {
  const Eigen::MatrixXd& P = state.covariance;
  const int n = static_cast<int>(matches.size());
  // Each match's own noise: S less the predicted bearing's share.
  std::vector<Eigen::Matrix2d> noise_inv(n);
  for (int j = 0; j < n; ++j) {
    const FeaturePrediction& p = matches[j].prediction;
    const int b = FeatureIndex(matches[j].slot);
    const Eigen::Matrix2d noise =
        p.S - p.d_bearing * P.block<2, 2>(b, b) * p.d_bearing.transpose();
    noise_inv[j] = noise.inverse();
  }
  std::vector<int> best;
  double best_chi2_sum = 0.0;
  std::vector<int> agreeing;
  for (int h = 0; h < n; ++h) {
    const FeaturePrediction& ph = matches[h].prediction;
    const Eigen::Vector2d y_h = matches[h].measured_px - ph.uv_px;
    const Eigen::Vector2d weighted = ph.S.ldlt().solve(y_h);
    if (!(y_h.dot(weighted) <= gate_chi2)) continue;
    // The update's gain applied to y_h, up to the covariance column: dx = P H_h^T S_h^-1 y_h.
    const Eigen::Vector2d g = ph.d_bearing.transpose() * weighted;
    const int b_h = FeatureIndex(matches[h].slot);
    agreeing.clear();
    double chi2_sum = 0.0;
    for (int j = 0; j < n; ++j) {
      const FeaturePrediction& pj = matches[j].prediction;
      const Eigen::Vector2d dx_j = P.block<2, 2>(FeatureIndex(matches[j].slot), b_h) * g;
      const Eigen::Vector2d r = matches[j].measured_px - (pj.uv_px + pj.d_bearing * dx_j);
      const double chi2 = r.dot(noise_inv[j] * r);
      if (chi2 <= inlier_chi2) {
        agreeing.push_back(j);
        chi2_sum += chi2;
      }
    }
    if (agreeing.size() > best.size() ||
        (agreeing.size() == best.size() && chi2_sum < best_chi2_sum)) {
      best = agreeing;
      best_chi2_sum = chi2_sum;
    }
  }
  return best;
}

}  // namespace dve::filter
