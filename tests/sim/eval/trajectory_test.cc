#include "sim/eval/trajectory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sim/eval/association.h"

namespace dve::eval {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(TrajectoryTest, ReadsTumWithCommentsAndExactNanoseconds) {
  const std::string path =
      WriteFile("a.tum", "# t x y z qx qy qz qw\n1311868164.363181 1 2 3 0 0 0 1\n\n"
                         "1311868164.399026 1.5 2 3 0 0 0.7071068 0.7071068\n");
  const Trajectory t = ReadTrajectory(path, TrajectoryFormat::kTum);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].t, 1311868164363181000);
  EXPECT_EQ(t[1].t, 1311868164399026000);
  EXPECT_TRUE(t[1].p_WB.isApprox(Eigen::Vector3d(1.5, 2, 3)));
  EXPECT_NEAR(t[1].q_WB.z(), std::sqrt(0.5), 1e-12);  // normalised from 7 digits
}

TEST(TrajectoryTest, ReadsEurocWithNanosecondStampsAndWFirstQuaternions) {
  const std::string path = WriteFile(
      "a.csv", "#timestamp, p_x, p_y, p_z, q_w, q_x, q_y, q_z, v_x\n"
               "1403715273262142976,0.1,0.2,0.3,1,0,0,0,5\n"
               "1403715273267142912,0.1,0.2,0.3,0,1,0,0,5\n");
  const Trajectory t = ReadTrajectory(path, TrajectoryFormat::kEuroc);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].t, 1403715273262142976);
  EXPECT_DOUBLE_EQ(t[1].q_WB.x(), 1.0);
}

// Found by fuzzing (tests/data/fuzz/): values are parsed in long double, and one that does not
// fit the type it goes into was silently inf or an unspecified timestamp.
TEST(TrajectoryTest, RejectsNumbersBeyondTheirTypes) {
  const auto parse = [](const std::string& text, TrajectoryFormat format) {
    return [=] {
      std::istringstream in(text);
      ParseTrajectory(in, "x", format);
    };
  };
  EXPECT_THAT(parse("1.0 1e400 0 0 0 0 0 1\n", TrajectoryFormat::kTum),
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("x:1: column 2 is out of range: '1e400'")));
  EXPECT_THAT(parse("1e300 0 0 0 0 0 0 1\n", TrajectoryFormat::kTum),
              ThrowsMessage<std::runtime_error>(HasSubstr("x:1: timestamp out of range")));
  EXPECT_THAT(parse("1e30,0,0,0,1,0,0,0\n", TrajectoryFormat::kEuroc),
              ThrowsMessage<std::runtime_error>(HasSubstr("x:1: timestamp out of range")));
}

TEST(TrajectoryTest, BadFilesNameTheFileLineAndProblem) {
  const auto read_tum = [](const std::string& name, const std::string& text) {
    return [=] { ReadTrajectory(WriteFile(name, text), TrajectoryFormat::kTum); };
  };
  EXPECT_THAT(read_tum("cols.tum", "1 2 3\n"),
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("cols.tum:1: TUM rows need exactly 8 space-separated numbers, got 3")));
  EXPECT_THAT(read_tum("nan.tum", "# c\n1 nan 0 0 0 0 0 1\n"),
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("nan.tum:2: column 2 is not a finite number: 'nan'")));
  EXPECT_THAT(read_tum("q.tum", "1 0 0 0 1 0 0 1\n"),
              ThrowsMessage<std::runtime_error>(HasSubstr("q.tum:1: quaternion norm is 1.414")));
  EXPECT_THAT(read_tum("order.tum", "2 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n"),
              ThrowsMessage<std::runtime_error>(HasSubstr("order.tum:2: timestamps must not decrease")));
  EXPECT_THAT(read_tum("empty.tum", "# nothing\n"),
              ThrowsMessage<std::runtime_error>(HasSubstr("empty.tum: no poses in the file")));
  EXPECT_THAT([] { ReadTrajectory("no/such.tum", TrajectoryFormat::kTum); },
              ThrowsMessage<std::runtime_error>(HasSubstr("no/such.tum: cannot open")));
  EXPECT_THAT([] { ParseTrajectoryFormat("kitti"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("unknown trajectory format 'kitti'")));
}

TEST(TrajectoryTest, WrittenTumReadsBackToTheSamePoses) {
  Trajectory original;
  for (int i = 0; i < 5; ++i) {
    StampedPose p;
    p.t = 1'000'000'000LL * 1700000000 + i * 5'000'001;
    p.p_WB = Eigen::Vector3d(0.1 * i, -2.0 + i, 1.0 / 3.0);
    p.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d(1, 2, 3).normalized()));
    original.push_back(p);
  }
  const std::string path = ::testing::TempDir() + "round_trip.tum";
  WriteTumTrajectory(original, path);
  const Trajectory back = ReadTrajectory(path, TrajectoryFormat::kTum);
  ASSERT_EQ(back.size(), original.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].t, original[i].t);
    // 9 significant digits are written: relative error below 5e-9.
    EXPECT_LT((back[i].p_WB - original[i].p_WB).norm(), 1e-8);
    EXPECT_NEAR(std::abs(back[i].q_WB.dot(original[i].q_WB)), 1.0, 1e-9);
  }
}

Trajectory AtTimes(const std::vector<double>& seconds) {
  Trajectory t;
  for (const double s : seconds) {
    StampedPose pose;
    pose.t = SecondsToNs(s);
    t.push_back(pose);
  }
  return t;
}

TEST(AssociationTest, GreedyInjectiveWithinAStrictWindow) {
  const Trajectory gt = AtTimes({0.00, 0.10, 0.20, 0.30});
  // est 0.104 and 0.108 both want gt 0.10; the closer wins, the other finds nothing else.
  // 0.29 is exactly 0.01 from 0.30: outside a strict 0.01 window.
  const Trajectory est = AtTimes({0.004, 0.104, 0.108, 0.29});
  const std::vector<AssociatedPair> pairs = Associate(gt, est, 0.01);
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].gt_index, 0u);
  EXPECT_EQ(pairs[0].est_index, 0u);
  EXPECT_EQ(pairs[1].gt_index, 1u);
  EXPECT_EQ(pairs[1].est_index, 1u);
  // An offset moves the estimate's clock.
  EXPECT_EQ(Associate(gt, AtTimes({1.0, 1.1}), 0.01, -1.0).size(), 2u);
  EXPECT_THROW(Associate(gt, est, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace dve::eval
