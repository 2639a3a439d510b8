// SmoothValidDepth: the box mean of valid depths, 0 where the box touches an invalid pixel, bit
// for bit what OpenCV's boxFilter with a dilated invalid mask gives (the descriptor used that
// composition before, and its normals must not move).
#include "estimator/features/valid_depth_smoothing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <random>

namespace dve {
namespace {

/// The composition SmoothValidDepth replaces.
cv::Mat SmoothWithOpenCv(const cv::Mat& depth, int h) {
  const cv::Size box(2 * h + 1, 2 * h + 1);
  cv::Mat invalid, invalid_near, smooth;
  cv::compare(depth, 0.0, invalid, cv::CMP_LE);
  cv::dilate(invalid, invalid_near, cv::getStructuringElement(cv::MORPH_RECT, box));
  cv::boxFilter(depth, smooth, CV_32F, box, cv::Point(-1, -1), true, cv::BORDER_REPLICATE);
  smooth.setTo(0.0f, invalid_near);
  return smooth;
}

/// Depths of a D435 frame: 1 mm steps from 0.3 to 10 m, with scattered dropouts and a hole.
cv::Mat RandomDepth(int rows, int cols, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> millimetres(300, 10000);
  std::bernoulli_distribution dropout(0.05);
  cv::Mat depth(rows, cols, CV_32FC1);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      depth.at<float>(r, c) = dropout(rng) ? 0.0f : static_cast<float>(millimetres(rng) * 1e-3);
    }
  }
  depth(cv::Rect(cols / 3, rows / 3, cols / 4, rows / 5)).setTo(0.0f);  // empty when tiny
  return depth;
}

bool BitIdentical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

TEST(ValidDepthSmoothingTest, MatchesOpenCvsMaskedBoxFilterBitForBit) {
  for (const int h : {1, 2, 3, 7}) {
    // Images smaller than the box too: the border repeats over the whole box.
    for (const cv::Size size : {cv::Size(640, 480), cv::Size(37, 23), cv::Size(3, 2),
                                cv::Size(1, 5), cv::Size(1, 1)}) {
      const cv::Mat depth = RandomDepth(size.height, size.width, 17u + h);
      cv::Mat smooth;
      SmoothValidDepth(depth, h, smooth);
      EXPECT_TRUE(BitIdentical(smooth, SmoothWithOpenCv(depth, h)))
          << "h " << h << ", " << size.width << "x" << size.height;
    }
  }
}

TEST(ValidDepthSmoothingTest, AveragesTheBoxAndRepeatsTheBorder) {
  cv::Mat depth(4, 5, CV_32FC1, cv::Scalar(2.0f));
  depth.at<float>(0, 0) = 4.0f;  // the corner's 3x3 box holds it 4 times (border repeated)
  cv::Mat smooth;
  SmoothValidDepth(depth, 1, smooth);
  EXPECT_FLOAT_EQ(smooth.at<float>(0, 0), (4 * 4.0f + 5 * 2.0f) / 9.0f);
  EXPECT_FLOAT_EQ(smooth.at<float>(1, 1), (4.0f + 8 * 2.0f) / 9.0f);
  EXPECT_FLOAT_EQ(smooth.at<float>(2, 3), 2.0f);
}

TEST(ValidDepthSmoothingTest, ZeroesEveryBoxThatTouchesAnInvalidPixel) {
  cv::Mat depth(7, 7, CV_32FC1, cv::Scalar(3.0f));
  depth.at<float>(3, 3) = 0.0f;
  depth.at<float>(0, 6) = std::numeric_limits<float>::quiet_NaN();  // NaN counts as invalid
  cv::Mat smooth;
  SmoothValidDepth(depth, 1, smooth);
  for (int r = 0; r < 7; ++r) {
    for (int c = 0; c < 7; ++c) {
      const bool near_hole = std::abs(r - 3) <= 1 && std::abs(c - 3) <= 1;
      const bool near_nan = r <= 1 && c >= 5;
      EXPECT_EQ(smooth.at<float>(r, c), near_hole || near_nan ? 0.0f : 3.0f) << r << ", " << c;
    }
  }
}

}  // namespace
}  // namespace dve
