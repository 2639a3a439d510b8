// TrackAudit: tracked features against the true projection of the landmark they started on.
#include "sim/loop/track_audit.h"

#include <gtest/gtest.h>

namespace dve {
namespace {

// A tracked feature whose bearing projects to pixel uv.
TrackedFeature FeatureAt(std::int64_t id, const Eigen::Vector2d& uv) {
  const CameraIntrinsics k;
  TrackedFeature f;
  f.id = id;
  f.bearing_C = k.Unproject(uv.x(), uv.y(), 1.0).normalized();
  f.depth_m = 2.0;
  return f;
}

TEST(TrackAuditTest, MeasuresTracksAgainstTheirTrueLandmarks) {
  const CameraIntrinsics k;
  const cv::Mat wall(k.height_px, k.width_px, CV_32FC1, cv::Scalar(2.0f));  // z = 2 m
  TrackAudit audit(3.0);
  // First frame at the origin: two features are tied to the wall; nothing is audited yet.
  TrackedFeatureList tracked = {FeatureAt(7, {300, 200}), FeatureAt(9, {400, 260})};
  EXPECT_EQ(audit.Update(tracked, k, wall, Eigen::Isometry3d::Identity()).audited, 0);

  // The camera moves 0.1 m along x: the wall points shift by -fx * 0.1 / 2 = -30.75 px.
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.translation() = Eigen::Vector3d(0.1, 0.0, 0.0);
  // Feature 9 slid 5 px.
  tracked = {FeatureAt(7, {300 - 30.75, 200}), FeatureAt(9, {400 - 30.75 + 5.0, 260})};
  const TrackAuditStats stats = audit.Update(tracked, k, wall, moved);
  EXPECT_EQ(stats.audited, 2);
  EXPECT_EQ(stats.off, 1);
  EXPECT_NEAR(stats.max_px, 5.0, 1e-6);
  EXPECT_NEAR(stats.median_px, 5.0, 1e-6);  // the upper of two

  // A feature that is dropped is forgotten; its id seen again starts a new landmark.
  EXPECT_EQ(audit.Update({FeatureAt(9, {100, 100})}, k, wall, moved).audited, 1);
  EXPECT_EQ(audit.Update({}, k, wall, moved).audited, 0);
  EXPECT_EQ(audit.Update({FeatureAt(9, {100, 100})}, k, wall, moved).audited, 0);
}

TEST(TrackAuditTest, TiesAFeatureOnAnOccludingEdgeToTheNearerSurface) {
  // A box 1 m away left of column 300, a wall 3 m away from it on: a feature detected at
  // column 300 sits on the box's edge, though its own pixel shows the wall behind.
  const CameraIntrinsics k;
  cv::Mat depth(k.height_px, k.width_px, CV_32FC1, cv::Scalar(3.0f));
  depth.colRange(0, 300).setTo(1.0f);
  TrackAudit audit(3.0);
  audit.Update({FeatureAt(4, {300, 240})}, k, depth, Eigen::Isometry3d::Identity());
  // The camera moves 0.1 m along x: the box edge shifts by -fx * 0.1 / 1 = -61.5 px (the wall
  // by -20.5 px). A feature that follows the edge is on its landmark.
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.translation() = Eigen::Vector3d(0.1, 0.0, 0.0);
  const TrackAuditStats stats = audit.Update({FeatureAt(4, {300 - 61.5, 240})}, k, depth, moved);
  EXPECT_EQ(stats.audited, 1);
  EXPECT_EQ(stats.off, 0);
  EXPECT_NEAR(stats.max_px, 0.0, 1e-6);
}

TEST(TrackAuditTest, SkipsPixelsWithoutTrueDepth) {
  const CameraIntrinsics k;
  const cv::Mat nothing = cv::Mat::zeros(k.height_px, k.width_px, CV_32FC1);
  TrackAudit audit;
  const TrackedFeatureList tracked = {FeatureAt(1, {320, 240})};
  audit.Update(tracked, k, nothing, Eigen::Isometry3d::Identity());
  EXPECT_EQ(audit.Update(tracked, k, nothing, Eigen::Isometry3d::Identity()).audited, 0);
}

}  // namespace
}  // namespace dve
