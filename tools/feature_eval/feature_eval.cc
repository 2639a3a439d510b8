#include "tools/feature_eval/feature_eval.h"

#include <cmath>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "estimator/features/matching.h"

namespace dve {
namespace {

float DepthAt(const cv::Mat& depth, const Eigen::Vector2d& uv) {
  const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
  if (u < 0 || v < 0 || u >= depth.cols || v >= depth.rows) return 0.0f;
  return depth.at<float>(v, u);
}

double Ratio(int numerator, int denominator) {
  return denominator > 0 ? static_cast<double>(numerator) / denominator : 0.0;
}

}  // namespace

std::optional<Eigen::Vector2d> TransferPixel(const PosedFrame& a, const PosedFrame& b,
                                             const Eigen::Vector2d& uv_a,
                                             double occlusion_tolerance) {
  const float z_a = DepthAt(a.frame->depth, uv_a);
  if (!(z_a > 0.0f)) return std::nullopt;
  const Eigen::Vector3d p_Ca = a.frame->intrinsics.Unproject(std::round(uv_a.x()),
                                                             std::round(uv_a.y()), z_a);
  const Eigen::Vector3d p_Cb = b.X_WC.inverse() * (a.X_WC * p_Ca);
  if (!(p_Cb.z() > 0.0)) return std::nullopt;
  const Eigen::Vector2d uv_b = b.frame->intrinsics.Project(p_Cb);
  const CameraIntrinsics& K = b.frame->intrinsics;
  if (uv_b.x() < -0.5 || uv_b.y() < -0.5 || uv_b.x() >= K.width_px - 0.5 ||
      uv_b.y() >= K.height_px - 0.5) {
    return std::nullopt;
  }
  const float z_b = DepthAt(b.frame->depth, uv_b);
  if (z_b > 0.0f && z_b < p_Cb.z() * (1.0 - occlusion_tolerance)) return std::nullopt;
  return uv_b;
}

PairScore ScorePair(const PosedFrame& a, const PosedFrame& b, const FeatureList& features_a,
                    const FeatureList& features_b, const DescriptorMatchConfig& match,
                    double tolerance_px) {
  PairScore s;
  s.features_a = static_cast<int>(features_a.size());
  s.features_b = static_cast<int>(features_b.size());
  std::vector<std::optional<Eigen::Vector2d>> truth(features_a.size());
  for (std::size_t i = 0; i < features_a.size(); ++i) {
    truth[i] = TransferPixel(a, b, features_a[i].uv_px);
    if (!truth[i]) continue;
    ++s.transferable;
    for (const Feature& f : features_b) {
      if ((f.uv_px - *truth[i]).norm() <= tolerance_px) {
        ++s.repeated;
        break;
      }
    }
  }
  for (const FeatureMatch& m : MatchFeatures(features_a, features_b, match)) {
    ++s.matches;
    const auto& t = truth[m.query];
    if (t && (features_b[m.train].uv_px - *t).norm() <= tolerance_px) ++s.correct;
  }
  return s;
}

void ScoreTotals::Add(const PairScore& s) {
  ++pairs;
  sum.features_a += s.features_a;
  sum.features_b += s.features_b;
  sum.transferable += s.transferable;
  sum.repeated += s.repeated;
  sum.matches += s.matches;
  sum.correct += s.correct;
}

double ScoreTotals::Repeatability() const { return Ratio(sum.repeated, sum.transferable); }
double ScoreTotals::Precision() const { return Ratio(sum.correct, sum.matches); }
double ScoreTotals::Recall() const { return Ratio(sum.correct, sum.repeated); }

double TrueGravityAngle(const Eigen::Isometry3d& X_WC) {
  const Eigen::Vector3d down_C = X_WC.rotation().transpose() * -Eigen::Vector3d::UnitZ();
  if (down_C.head<2>().norm() < 1e-9) return 0.0;
  return std::atan2(down_C.y(), down_C.x());
}

FeatureList OrbFeatures(const RgbdFrame& frame, int nfeatures) {
  cv::Mat gray;
  cv::cvtColor(frame.color, gray, cv::COLOR_BGR2GRAY);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  cv::ORB::create(nfeatures)->detectAndCompute(gray, cv::noArray(), keypoints, descriptors);
  FeatureList features;
  for (int i = 0; i < static_cast<int>(keypoints.size()); ++i) {
    Feature f;
    f.uv_px = Eigen::Vector2d(keypoints[i].pt.x, keypoints[i].pt.y);
    f.score = keypoints[i].response;
    f.modality = FeatureModality::kVisual;
    f.depth_m = DepthAt(frame.depth, f.uv_px);
    const std::uint8_t* bytes = descriptors.ptr<std::uint8_t>(i);
    for (int bit = 0; bit < 256; ++bit) {
      if (bytes[bit / 8] & (1u << (bit % 8))) f.descriptor.set(bit);
    }
    features.push_back(f);
  }
  return features;
}

}  // namespace dve
