// One-point consensus (estimator/filter/consensus.h) on predictions whose bearings share one
// uncertain rotation, as after a gyro error: one match's update moves every prediction.
#include "estimator/filter/consensus.h"

#include <gtest/gtest.h>

namespace dve::filter {
namespace {

constexpr double kFocalPx = 615.0;
constexpr double kCommonSigmaRad = 0.01;   // shared by every bearing (about 6 px)
constexpr double kOwnSigmaRad = 0.001;     // each bearing's own
constexpr double kPixelVar = 1.0;          // [px^2]

// A state with `n` active slots whose bearing errors are one common error plus their own.
FilterState SharedRotationState(int n) {
  FilterState state(n);
  for (int i = 0; i < n; ++i) {
    state.slots[i].active = true;
    for (int j = 0; j < n; ++j) {
      const double var = kCommonSigmaRad * kCommonSigmaRad +
                         (i == j ? kOwnSigmaRad * kOwnSigmaRad : 0.0);
      state.covariance.block<2, 2>(FeatureIndex(i), FeatureIndex(j)) =
          var * Eigen::Matrix2d::Identity();
    }
  }
  return state;
}

// A match of slot i seen `shift_px` from its prediction at (100 i, 240).
SlotMatch MatchOf(const FilterState& state, int i, const Eigen::Vector2d& shift_px) {
  SlotMatch m;
  m.slot = i;
  m.prediction.valid = true;
  m.prediction.uv_px = Eigen::Vector2d(100.0 * i, 240.0);
  m.prediction.d_bearing = kFocalPx * Eigen::Matrix2d::Identity();
  const int b = FeatureIndex(i);
  m.prediction.S = m.prediction.d_bearing * state.covariance.block<2, 2>(b, b) *
                       m.prediction.d_bearing.transpose() +
                   kPixelVar * Eigen::Matrix2d::Identity();
  m.measured_px = m.prediction.uv_px + shift_px;
  return m;
}

TEST(ConsensusTest, TheMatchesThatShareOneShiftAgreeAndTheOddOnesDoNot) {
  const FilterState state = SharedRotationState(6);
  // Four matches see the rotation error as a 5 px shift (within 0.3 px); slot 1 slid 9 px the
  // other way and slot 4 4 px down, each within its own gate.
  std::vector<SlotMatch> matches = {
      MatchOf(state, 0, {5.0, 0.0}),  MatchOf(state, 1, {-4.0, 0.0}), MatchOf(state, 2, {5.2, 0.1}),
      MatchOf(state, 3, {4.8, -0.2}), MatchOf(state, 4, {5.0, 4.0}),  MatchOf(state, 5, {5.1, 0.3})};
  EXPECT_EQ(AgreeingMatches(state, matches, 9.21, 9.21), (std::vector<int>{0, 2, 3, 5}));
}

TEST(ConsensusTest, AMatchOutsideItsOwnGateIsNoHypothesis) {
  const FilterState state = SharedRotationState(3);
  // All three agree with each other, but every one is far outside a gate of chi2 0.1.
  std::vector<SlotMatch> matches = {MatchOf(state, 0, {5.0, 0.0}), MatchOf(state, 1, {5.0, 0.0}),
                                    MatchOf(state, 2, {5.0, 0.0})};
  EXPECT_EQ(AgreeingMatches(state, matches, 9.21, 9.21).size(), 3u);
  EXPECT_TRUE(AgreeingMatches(state, matches, 9.21, 0.1).empty());
  EXPECT_TRUE(AgreeingMatches(state, {}, 9.21, 9.21).empty());
}

TEST(ConsensusTest, WithoutSharedUncertaintyAMatchAgreesOnlyWithItself) {
  FilterState state(3);
  for (int i = 0; i < 3; ++i) {
    state.slots[i].active = true;
    state.covariance.block<2, 2>(FeatureIndex(i), FeatureIndex(i)) =
        kCommonSigmaRad * kCommonSigmaRad * Eigen::Matrix2d::Identity();
  }
  // The same shift in every match, but independent bearings: one update moves no other
  // prediction, so each hypothesis explains its own match alone.
  std::vector<SlotMatch> matches = {MatchOf(state, 0, {5.0, 0.0}), MatchOf(state, 1, {5.0, 0.0}),
                                    MatchOf(state, 2, {5.0, 0.0})};
  EXPECT_EQ(AgreeingMatches(state, matches, 9.21, 9.21).size(), 1u);
}

}  // namespace
}  // namespace dve::filter
