// FillDepthHoles: isolated D435 dropouts take the median of their valid neighbours; large
// invalid areas (out of range) stay invalid.
#include "estimator/features/depth_hole_fill.h"

#include <gtest/gtest.h>

namespace dve {
namespace {

TEST(DepthHoleFillTest, FillsADropoutWithTheMedianOfItsNeighbours) {
  cv::Mat depth(5, 5, CV_32FC1, cv::Scalar(2.0f));
  depth.at<float>(1, 1) = 1.0f;  // one nearer neighbour does not move the median
  depth.at<float>(2, 2) = 0.0f;
  cv::Mat filled;
  FillDepthHoles(depth, 3, filled);
  EXPECT_FLOAT_EQ(filled.at<float>(2, 2), 2.0f);
  EXPECT_FLOAT_EQ(filled.at<float>(1, 1), 1.0f);  // valid pixels are copied unchanged
}

TEST(DepthHoleFillTest, KeepsAnEdgeWhereItIs) {
  // Foreground 1 m on the left three columns, background 3 m on the right, a dropout on the
  // foreground's edge column: 5 of its valid neighbours are foreground, so it stays foreground.
  cv::Mat depth(5, 6, CV_32FC1, cv::Scalar(3.0f));
  depth.colRange(0, 3).setTo(1.0f);
  depth.at<float>(2, 2) = 0.0f;
  cv::Mat filled;
  FillDepthHoles(depth, 3, filled);
  EXPECT_FLOAT_EQ(filled.at<float>(2, 2), 1.0f);
}

TEST(DepthHoleFillTest, LeavesHolesWithTooFewValidNeighbours) {
  cv::Mat depth(5, 5, CV_32FC1, cv::Scalar(0.0f));
  depth.at<float>(1, 1) = 2.0f;
  depth.at<float>(1, 2) = 2.0f;  // (2, 2) sees 2 valid neighbours, (2, 1) sees 2 as well
  cv::Mat filled;
  FillDepthHoles(depth, 3, filled);
  EXPECT_FLOAT_EQ(filled.at<float>(2, 2), 0.0f);
  FillDepthHoles(depth, 2, filled);
  EXPECT_FLOAT_EQ(filled.at<float>(2, 2), 2.0f);
  EXPECT_FLOAT_EQ(filled.at<float>(3, 3), 0.0f);  // no valid neighbour at all
  // The one-pixel border is never filled (it lacks a full neighbourhood).
  EXPECT_FLOAT_EQ(filled.at<float>(0, 0), 0.0f);
}

}  // namespace
}  // namespace dve
