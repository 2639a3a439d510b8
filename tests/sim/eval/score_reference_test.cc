// Agreement with evo and the TUM benchmark tools on their own data (tests/data/eval/README.md
// gives the source and the reference numbers).
#include <gtest/gtest.h>

#include "sim/eval/score.h"

namespace dve::eval {
namespace {

const std::string kData = "tests/data/eval/";

Score ScoreTum(const std::string& gt, const std::string& est, Alignment alignment,
               double max_difference_s) {
  ScoreOptions options;
  options.alignment = alignment;
  options.max_difference_s = max_difference_s;
  return ScoreTrajectories(ReadTrajectory(kData + gt, TrajectoryFormat::kTum),
                           ReadTrajectory(kData + est, TrajectoryFormat::kTum), options);
}

// The reference values are quoted to 9 decimals (evo); the issue asks for agreement to 1e-6 m.
constexpr double kReferenceTolerance = 1e-6;
// Values quoted by the TUM script to 6 decimals carry a rounding error of up to 5e-7.
constexpr double kSixDecimals = 5e-7 + 1e-9;

TEST(ScoreReferenceTest, Fr2DeskOrbSe3MatchesEvoAndTum) {
  const Score s = ScoreTum("fr2_desk_groundtruth.txt", "fr2_desk_ORB.txt", Alignment::kSe3, 0.01);
  EXPECT_EQ(s.pairs, 2174u);
  EXPECT_NEAR(s.ate.translation_m.rmse, 0.008118978, kReferenceTolerance);
  EXPECT_NEAR(s.ate.translation_m.mean, 0.007491777, kReferenceTolerance);
  EXPECT_NEAR(s.ate.translation_m.median, 0.007414630, kReferenceTolerance);
  EXPECT_NEAR(s.ate.translation_m.std, 0.003129070, kReferenceTolerance);
  EXPECT_NEAR(s.ate.translation_m.max, 0.024299594, kReferenceTolerance);
}

TEST(ScoreReferenceTest, Fr2DeskOrbSim3MatchesEvo) {
  const Score s = ScoreTum("fr2_desk_groundtruth.txt", "fr2_desk_ORB.txt", Alignment::kSim3, 0.01);
  EXPECT_NEAR(s.ate.translation_m.rmse, 0.006123163, kReferenceTolerance);
}

TEST(ScoreReferenceTest, Fr2DeskOrbWithTheTumDefaultWindowMatchesTum) {
  const Score s = ScoreTum("fr2_desk_groundtruth.txt", "fr2_desk_ORB.txt", Alignment::kSe3, 0.02);
  EXPECT_EQ(s.pairs, 2223u);
  EXPECT_NEAR(s.ate.translation_m.rmse, 0.008144, kSixDecimals);
  EXPECT_NEAR(s.ate.translation_m.mean, 0.007514, kSixDecimals);
  EXPECT_NEAR(s.ate.translation_m.max, 0.024329, kSixDecimals);
}

TEST(ScoreReferenceTest, Fr1XyzRgbdslamSe3MatchesEvoAndTum) {
  const Score s = ScoreTum("freiburg1_xyz-groundtruth.txt", "freiburg1_xyz-rgbdslam.txt",
                           Alignment::kSe3, 0.01);
  EXPECT_EQ(s.pairs, 785u);
  EXPECT_NEAR(s.ate.translation_m.rmse, 0.013470089, kReferenceTolerance);
  EXPECT_NEAR(s.ate.translation_m.mean, 0.012024499, kReferenceTolerance);
  EXPECT_NEAR(s.ate.translation_m.max, 0.034759546, kReferenceTolerance);
  const Score wide = ScoreTum("freiburg1_xyz-groundtruth.txt", "freiburg1_xyz-rgbdslam.txt",
                              Alignment::kSe3, 0.02);
  EXPECT_EQ(wide.pairs, 786u);
  EXPECT_NEAR(wide.ate.translation_m.rmse, 0.013473, kSixDecimals);
}

// rpg_trajectory_evaluation ships no expected numbers for its EuRoC runs, so these check what
// must hold on real data: more alignment freedom never raises the least-squares ATE, and the
// rpg relative-error segments exist for all five default lengths.
TEST(ScoreReferenceTest, RpgEurocRunOrdersAlignmentsAndHasAllSegments) {
  const std::string folder = kData + "rpg_V1_02/";
  const Trajectory gt = ReadTrajectory(folder + "stamped_groundtruth.txt", TrajectoryFormat::kTum);
  const Trajectory est =
      ReadTrajectory(folder + "stamped_traj_estimate0.txt", TrajectoryFormat::kTum);
  double previous = 0.0;
  for (const Alignment a : {Alignment::kSim3, Alignment::kSe3, Alignment::kPosYaw}) {
    ScoreOptions options;
    options.alignment = a;
    const Score s = ScoreTrajectories(gt, est, options);
    EXPECT_GE(s.ate.translation_m.rmse, previous - 1e-12) << AlignmentName(a);
    previous = s.ate.translation_m.rmse;
    ASSERT_EQ(s.relative.size(), 5u);
    for (const RelativeError& r : s.relative) EXPECT_GT(r.translation_m.count, 100u);
  }
  // A VIO estimate is gravity-aligned: posyaw should be close to the full se3 fit, and far
  // better than no alignment at all (the estimate starts in its own frame).
  ScoreOptions none;
  none.alignment = Alignment::kNone;
  EXPECT_GT(ScoreTrajectories(gt, est, none).ate.translation_m.rmse, 2.0 * previous);
}

}  // namespace
}  // namespace dve::eval
