#include "estimator/features/feature_extractor.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "estimator/core/assert.h"
#include "estimator/features/depth_hole_fill.h"

namespace dve {

cv::Mat ToGray(const cv::Mat& color) {
  DVE_DEMAND(color.type() == CV_8UC3 || color.type() == CV_8UC1);
  if (color.type() == CV_8UC1) return color;
  cv::Mat gray;
  cv::cvtColor(color, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

FeatureExtractor::FeatureExtractor(const FeaturesConfig& config)
    : config_(config), visual_(config.visual), brand_(config.brand) {
  config_.Validate();
}

void FeatureExtractor::PrepareFrame(const RgbdFrame& frame) {
  DVE_DEMAND(frame.depth.type() == CV_32FC1);
  DVE_DEMAND(frame.color.size() == frame.depth.size());
  DVE_DEMAND(frame.color.type() == CV_8UC3 || frame.color.type() == CV_8UC1);
  if (frame.color.type() == CV_8UC3) {
    cv::cvtColor(frame.color, gray_, cv::COLOR_BGR2GRAY);  // reuses gray_ between frames
  } else {
    gray_ = frame.color;
  }
  if (config_.depth.fill_holes) {
    FillDepthHoles(frame.depth, config_.depth.fill_min_neighbours, filled_depth_);
    depth_ = filled_depth_;
  } else {
    depth_ = frame.depth;
  }
  brand_.SetFrame(gray_, depth_, frame.intrinsics);
}

FeatureList FeatureExtractor::Extract(const RgbdFrame& frame, FrontEndReport* report,
                                      bool keep_maps) {
  FeatureList features = Detect(frame, report, keep_maps);
  for (Feature& f : features) f = DescribeKeypoint(f);
  return features;
}

Feature FeatureExtractor::DescribeKeypoint(const Feature& keypoint) {
  Feature f = keypoint;
  Describe(brand_.Describe(f.uv_px), f);
  return f;
}

FeatureList FeatureExtractor::Detect(const RgbdFrame& frame, FrontEndReport* report,
                                     bool keep_maps) {
  PrepareFrame(frame);
  const SelectionConfig& sel = config_.selection;
  // A modality with zero weight contributes nothing to C_s, so its map is not computed.
  if (sel.gamma > 0.0) {
    visual_.Score(gray_, visual_points_);
  } else {
    visual_points_.clear();
  }
  if (sel.gamma < 1.0) {
    ComputeDepthScores(depth_, config_.depth, depth_scores_);
  } else {
    depth_scores_.points.clear();
  }
  const ScoredPixels& depth_points = depth_scores_.points;
  const Selection selection = SelectKeypoints(visual_points_, depth_points, gray_.size(), sel);

  FeatureList features;
  features.reserve(selection.keypoints.size());
  for (const SelectedKeypoint& k : selection.keypoints) {
    Feature f;
    f.uv_px = Eigen::Vector2d(k.u, k.v);
    f.score = k.score;
    f.modality = k.modality;
    features.push_back(f);
  }
  if (report != nullptr) {
    *report = FrontEndReport{};
    report->candidate_count = selection.candidate_count;
    report->spacing_px = selection.spacing_px;
    for (const Feature& f : features) {
      report->visual_count += f.modality == FeatureModality::kVisual;
      report->depth_count += f.modality == FeatureModality::kDepth;
      report->multimodal_count += f.modality == FeatureModality::kMultimodal;
    }
    if (keep_maps) {
      report->visual_score = ScoreMapOf(visual_points_, gray_.size());
      report->depth_score = ScoreMapOf(depth_points, gray_.size());
      report->combined_score =
          CombineScoreMaps(report->visual_score, report->depth_score, sel.gamma, sel.s_sat);
    }
  }
  return features;
}

FeatureList FeatureExtractor::DescribeAt(const RgbdFrame& frame,
                                         const std::vector<Eigen::Vector2d>& uv_px,
                                         std::optional<double> angle_rad) {
  PrepareFrame(frame);
  FeatureList features;
  features.reserve(uv_px.size());
  for (const Eigen::Vector2d& uv : uv_px) {
    Feature f;
    f.uv_px = uv;
    Describe(angle_rad ? brand_.DescribeOriented(uv, *angle_rad) : brand_.Describe(uv), f);
    features.push_back(f);
  }
  return features;
}

KeypointDepth FeatureExtractor::DepthAt(const Eigen::Vector2d& uv_px) const {
  const int u = static_cast<int>(std::lround(uv_px.x()));
  const int v = static_cast<int>(std::lround(uv_px.y()));
  const DepthScoreConfig& dc = config_.depth;
  if (dc.keypoint_depth == "foreground") {
    return ForegroundDepth(brand_.depth(), u, v, dc.keypoint_depth_radius_px, dc.stereo());
  }
  return PixelDepth(brand_.depth(), u, v);
}

void FeatureExtractor::Describe(const BrandResult& brand, Feature& f) const {
  const KeypointDepth depth = DepthAt(f.uv_px);
  f.depth_m = depth.depth_m;
  f.depth_edge_step_m = depth.edge_step_m;
  f.descriptor = brand.descriptor;
  f.angle_rad = brand.angle_rad;
  f.depth_template = TemplateAt(f.uv_px);
}

DepthTemplate FeatureExtractor::TemplateAt(const Eigen::Vector2d& uv_px) const {
  const MatchConfig& mc = config_.match;
  const cv::Mat& depth = brand_.depth();
  const int u = static_cast<int>(std::lround(uv_px.x()));
  const int v = static_cast<int>(std::lround(uv_px.y()));
  const auto at = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= depth.cols || y >= depth.rows) return 0.0f;
    return depth.at<float>(y, x);
  };
  DepthTemplate out;
  out.fill(std::numeric_limits<float>::quiet_NaN());
  // The reference depth: the keypoint's (DepthAt). With the pixel reading, where the D435
  // dropped it (depth features sit on edges, where it often does), the first valid one of its
  // 8 neighbours in raster order.
  float reference = static_cast<float>(DepthAt(uv_px).depth_m);
  for (int k = 0; k < 9 && !(reference > 0.0f); ++k) {
    if (k != 4) reference = at(u + k % 3 - 1, v + k / 3 - 1);
  }
  if (!(reference > 0.0f)) return out;
  const float clip = static_cast<float>(mc.template_clip_m);
  constexpr int kHalf = kDepthTemplateSide / 2;
  const int step = mc.template_step_px;
  for (int j = 0; j < kDepthTemplateSide; ++j) {
    for (int i = 0; i < kDepthTemplateSide; ++i) {
      const float z = at(u + (i - kHalf) * step, v + (j - kHalf) * step);
      if (z > 0.0f) out[j * kDepthTemplateSide + i] = std::clamp(z - reference, -clip, clip);
    }
  }
  return out;
}

double FeatureExtractor::DepthSigmaAt(const Eigen::Vector2d& uv_px) const {
  const cv::Mat& depth = brand_.depth();
  const int u = static_cast<int>(std::lround(uv_px.x()));
  const int v = static_cast<int>(std::lround(uv_px.y()));
  const float z = depth.at<float>(v, u);
  return z > 0.0f ? config_.depth.DepthError(z) : 0.0;
}

namespace {

// Mean absolute difference over the samples valid in both [m]; +inf with too few of them.
double TemplateCost(const DepthTemplate& a, const DepthTemplate& b, double min_valid_fraction) {
  double sum = 0.0;
  int valid = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (std::isnan(a[k]) || std::isnan(b[k])) continue;
    sum += std::fabs(a[k] - b[k]);
    ++valid;
  }
  if (valid == 0 || valid < min_valid_fraction * static_cast<double>(a.size())) {
    return std::numeric_limits<double>::infinity();
  }
  return sum / valid;
}

}  // namespace

std::optional<Feature> FeatureExtractor::Search(const SearchQuery& query) {
  DVE_DEMAND(!gray_.empty());
  const MatchConfig& mc = config_.match;
  // A descriptor with almost no bits set matches every flat, dark pixel equally well: such a
  // feature is searched by its depth shape instead.
  const bool by_descriptor = !query.by_depth_shape &&
                             static_cast<int>(query.descriptor.count()) >= mc.search_min_bits;
  const double max_cost = by_descriptor ? query.max_distance : mc.template_max_cost_m;
  const int cols = gray_.cols, rows = gray_.rows;
  using Candidate = SearchCandidate;
  std::vector<Candidate>& candidates = search_candidates_;
  candidates.clear();
  const auto consider = [&](const Eigen::Vector2d& uv) {
    if (uv.x() < 0 || uv.y() < 0 || uv.x() > cols - 1 || uv.y() > rows - 1) return;
    if (!query.Contains(uv)) return;
    if (by_descriptor) {
      BrandResult brand = brand_.DescribeOriented(uv, query.angle_rad);
      const double distance = HammingDistance(query.descriptor, brand.descriptor);
      candidates.push_back({uv, distance, std::move(brand)});
    } else {
      const double cost = TemplateCost(query.depth_template, TemplateAt(uv),
                                       mc.template_min_valid_fraction);
      if (std::isfinite(cost)) candidates.push_back({uv, cost, BrandResult{}});
    }
  };
  // Smallest cost; the pixel nearest the prediction breaks a tie.
  const auto best_of = [&]() {
    std::size_t best = 0;
    for (std::size_t k = 1; k < candidates.size(); ++k) {
      const Candidate& c = candidates[k];
      const Candidate& b = candidates[best];
      if (c.cost < b.cost ||
          (c.cost == b.cost && (c.uv - query.center_px).squaredNorm() <
                                   (b.uv - query.center_px).squaredNorm())) {
        best = k;
      }
    }
    return best;
  };
  // The window's bounding box: |y_k| <= sqrt(max_chi2 * S_kk) (or min_radius), clipped to max.
  const Eigen::Matrix2d S = query.S_inv.inverse();
  const int step = mc.search_grid_step_px;
  const auto half_extent = [&](int k) {
    const double extent = std::max(std::sqrt(query.max_chi2 * S(k, k)), query.min_radius_px);
    return static_cast<int>(std::floor(std::min(extent, query.max_radius_px) / step)) * step;
  };
  const int hu = half_extent(0), hv = half_extent(1);
  const Eigen::Vector2d centre = query.center_px.array().round();
  const auto grid = [&](int spacing) {
    const int su = hu / spacing * spacing, sv = hv / spacing * spacing;
    for (int dv = -sv; dv <= sv; dv += spacing) {
      for (int du = -su; du <= su; du += spacing) consider(centre + Eigen::Vector2d(du, dv));
    }
  };
  if (by_descriptor && std::max(hu, hv) > mc.search_coarse_beyond_px) {
    // A wide window is first described at twice the step; then the step grid around the best
    // pixel and around the best one beyond search_exclusion_px from it, the runner-up that the
    // distinctness test compares with.
    grid(2 * step);
    if (candidates.empty()) return std::nullopt;
    const Eigen::Vector2d first = candidates[best_of()].uv;
    // The runner-up's pixel by value: the rings below add candidates, which may move them.
    const SearchCandidate* runner_up = RunnerUp(first, candidates.size());
    const std::optional<Eigen::Vector2d> second =
        runner_up ? std::make_optional(runner_up->uv) : std::nullopt;
    const auto ring = [&](const Eigen::Vector2d& around) {
      for (int dv = -step; dv <= step; dv += step) {
        for (int du = -step; du <= step; du += step) {
          const Eigen::Vector2d uv = around + Eigen::Vector2d(du, dv);
          if ((du != 0 || dv != 0) && !Considered(uv)) consider(uv);
        }
      }
    };
    ring(first);
    if (second) ring(*second);
  } else {
    grid(step);
  }
  if (candidates.empty()) return std::nullopt;
  const std::size_t grid_count = candidates.size();
  const Eigen::Vector2d coarse = candidates[best_of()].uv;
  for (int dv = -step + 1; dv < step; ++dv) {
    for (int du = -step + 1; du < step; ++du) {
      if (du != 0 || dv != 0) consider(coarse + Eigen::Vector2d(du, dv));
    }
  }
  const Candidate best = candidates[best_of()];
  const double sigma_z = by_descriptor ? 0.0 : DepthSigmaAt(best.uv);
  if (best.cost > max_cost + mc.template_noise_factor * sigma_z) return std::nullopt;
  // How far a depth-shape candidate may fall short of the best and still count as nearly as
  // good; descriptor matches keep the ratio test.
  const double margin = by_descriptor ? 0.0 : mc.spread_margin_sigma * sigma_z;
  const bool spread = margin > 0.0;
  if (!spread && !Distinct(best, grid_count)) return std::nullopt;
  Feature match;
  match.uv_px = best.uv;
  Describe(by_descriptor ? best.brand : brand_.DescribeOriented(best.uv, query.angle_rad), match);
  if (spread) match.match_spread_px2 = CandidateSpread(best, margin);
  return match;
}

const FeatureExtractor::SearchCandidate* FeatureExtractor::RunnerUp(
    const Eigen::Vector2d& uv, std::size_t count) const {
  const double exclusion2 = config_.match.search_exclusion_px * config_.match.search_exclusion_px;
  const SearchCandidate* runner_up = nullptr;
  for (std::size_t k = 0; k < count; ++k) {
    const SearchCandidate& c = search_candidates_[k];
    if ((c.uv - uv).squaredNorm() > exclusion2 &&
        (runner_up == nullptr || c.cost < runner_up->cost)) {
      runner_up = &c;
    }
  }
  return runner_up;
}

bool FeatureExtractor::Considered(const Eigen::Vector2d& uv) const {
  for (const SearchCandidate& c : search_candidates_) {
    if (c.uv == uv) return true;
  }
  return false;
}

bool FeatureExtractor::Distinct(const SearchCandidate& best, std::size_t grid_count) const {
  const SearchCandidate* runner_up = RunnerUp(best.uv, grid_count);
  return runner_up == nullptr || !std::isfinite(runner_up->cost) ||
         best.cost < config_.match.search_ratio * runner_up->cost;
}

Eigen::Matrix2d FeatureExtractor::CandidateSpread(const SearchCandidate& best,
                                                  double margin) const {
  Eigen::Matrix2d moment = Eigen::Matrix2d::Zero();
  double weight_sum = 0.0;
  for (const SearchCandidate& c : search_candidates_) {
    const double excess = (c.cost - best.cost) / margin;
    const double w = std::exp(-0.5 * excess * excess);
    const Eigen::Vector2d d = c.uv - best.uv;
    moment += w * d * d.transpose();
    weight_sum += w;
  }
  return moment / weight_sum;
}

}  // namespace dve
