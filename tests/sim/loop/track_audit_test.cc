// TrackAudit: tracked features against the true projection of the landmark they started on.
#include "sim/loop/track_audit.h"

#include <gtest/gtest.h>

#include "estimator/filter/bearing.h"

namespace dve {
namespace {

// A slot whose bearing projects to pixel uv.
filter::FeatureSlot SlotAt(std::int64_t id, const Eigen::Vector2d& uv) {
  const filter::BearingFromPixel b = filter::UnprojectPixel(CameraIntrinsics{}, uv);
  filter::FeatureSlot slot;
  slot.active = true;
  slot.id = id;
  slot.x = {b.angles[0], b.angles[1], 0.5};
  return slot;
}

TEST(TrackAuditTest, MeasuresTracksAgainstTheirTrueLandmarks) {
  const CameraIntrinsics k;
  const cv::Mat wall(k.height_px, k.width_px, CV_32FC1, cv::Scalar(2.0f));  // z = 2 m
  TrackAudit audit(3.0);
  // First frame at the origin: two features are tied to the wall; nothing is audited yet.
  std::vector<filter::FeatureSlot> slots = {SlotAt(7, {300, 200}), SlotAt(9, {400, 260})};
  EXPECT_EQ(audit.Update(slots, k, wall, Eigen::Isometry3d::Identity()).audited, 0);

  // The camera moves 0.1 m along x: the wall points shift by -fx * 0.1 / 2 = -30.75 px.
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.translation() = Eigen::Vector3d(0.1, 0.0, 0.0);
  slots = {SlotAt(7, {300 - 30.75, 200}), SlotAt(9, {400 - 30.75 + 5.0, 260})};  // 9 slid 5 px
  const TrackAuditStats stats = audit.Update(slots, k, wall, moved);
  EXPECT_EQ(stats.audited, 2);
  EXPECT_EQ(stats.off, 1);
  EXPECT_NEAR(stats.max_px, 5.0, 1e-6);
  EXPECT_NEAR(stats.median_px, 5.0, 1e-6);  // the upper of two

  // A feature that is dropped is forgotten; its id seen again starts a new landmark.
  EXPECT_EQ(audit.Update({SlotAt(9, {100, 100})}, k, wall, moved).audited, 1);
  EXPECT_EQ(audit.Update({}, k, wall, moved).audited, 0);
  EXPECT_EQ(audit.Update({SlotAt(9, {100, 100})}, k, wall, moved).audited, 0);
}

TEST(TrackAuditTest, SkipsPixelsWithoutTrueDepth) {
  const CameraIntrinsics k;
  const cv::Mat nothing = cv::Mat::zeros(k.height_px, k.width_px, CV_32FC1);
  TrackAudit audit;
  const std::vector<filter::FeatureSlot> slots = {SlotAt(1, {320, 240})};
  audit.Update(slots, k, nothing, Eigen::Isometry3d::Identity());
  EXPECT_EQ(audit.Update(slots, k, nothing, Eigen::Isometry3d::Identity()).audited, 0);
}

}  // namespace
}  // namespace dve
