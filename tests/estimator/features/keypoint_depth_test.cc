// KeypointDepth: the keypoint's own pixel, or the foreground cluster around it at an edge.
#include "estimator/features/keypoint_depth.h"

#include <gtest/gtest.h>

namespace dve {
namespace {

// A 20 x 20 depth image: columns < 10 at `near_m`, the rest at `far_m`.
cv::Mat Edge(float near_m, float far_m) {
  cv::Mat depth(20, 20, CV_32FC1, cv::Scalar(far_m));
  depth.colRange(0, 10).setTo(near_m);
  return depth;
}

TEST(KeypointDepthTest, PixelReadingIsThePixel) {
  const cv::Mat depth = Edge(2.0f, 4.0f);
  EXPECT_DOUBLE_EQ(PixelDepth(depth, 10, 5).depth_m, 4.0);
  EXPECT_DOUBLE_EQ(PixelDepth(depth, 10, 5).edge_step_m, 0.0);
  EXPECT_DOUBLE_EQ(PixelDepth(depth, 25, 5).depth_m, 0.0);  // outside the image
}

TEST(KeypointDepthTest, FlatSurfaceHasNoEdge) {
  cv::Mat depth(20, 20, CV_32FC1, cv::Scalar(3.0f));
  // D435 noise at 3 m is 9 * 0.08 / 19.21 = 3.7 cm: a 2 cm ripple stays one surface.
  depth.at<float>(5, 6) = 3.02f;
  const KeypointDepth d = ForegroundDepth(depth, 5, 5, 2, StereoDepthSpec{});
  EXPECT_DOUBLE_EQ(d.depth_m, 3.0);
  EXPECT_DOUBLE_EQ(d.edge_step_m, 0.0);
}

TEST(KeypointDepthTest, ForegroundAtAnEdgeWithItsStep) {
  cv::Mat depth = Edge(2.0f, 4.0f);
  // On the background side of the edge, next to it: the foreground wins, the step is reported.
  KeypointDepth d = ForegroundDepth(depth, 10, 5, 2, StereoDepthSpec{});
  EXPECT_DOUBLE_EQ(d.depth_m, 2.0);
  EXPECT_DOUBLE_EQ(d.edge_step_m, 2.0);
  // A flying pixel (3 m) at the keypoint and a dropout beside it change neither.
  depth.at<float>(5, 10) = 3.0f;
  depth.at<float>(5, 9) = 0.0f;
  d = ForegroundDepth(depth, 10, 5, 2, StereoDepthSpec{});
  EXPECT_DOUBLE_EQ(d.depth_m, 2.0);
  EXPECT_DOUBLE_EQ(d.edge_step_m, 2.0);
  // Away from the edge (more than the radius), only the background is seen.
  d = ForegroundDepth(depth, 15, 5, 2, StereoDepthSpec{});
  EXPECT_DOUBLE_EQ(d.depth_m, 4.0);
  EXPECT_DOUBLE_EQ(d.edge_step_m, 0.0);
}

TEST(KeypointDepthTest, DropoutAtTheKeypointTakesItsNeighbours) {
  cv::Mat depth(20, 20, CV_32FC1, cv::Scalar(2.5f));
  depth.at<float>(8, 8) = 0.0f;
  EXPECT_DOUBLE_EQ(PixelDepth(depth, 8, 8).depth_m, 0.0);
  EXPECT_DOUBLE_EQ(ForegroundDepth(depth, 8, 8, 1, StereoDepthSpec{}).depth_m, 2.5);
  // Nothing valid in the window: no depth.
  cv::Mat none = cv::Mat::zeros(20, 20, CV_32FC1);
  EXPECT_DOUBLE_EQ(ForegroundDepth(none, 8, 8, 2, StereoDepthSpec{}).depth_m, 0.0);
  // At the image corner the window is clipped.
  EXPECT_DOUBLE_EQ(ForegroundDepth(depth, 0, 0, 2, StereoDepthSpec{}).depth_m, 2.5);
}

}  // namespace
}  // namespace dve
