#include "sim/loop/closed_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/scenario/scenario_yaml.h"

namespace dve {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// Hover at 1 m over the open floor, starting at `start`.
Scenario HoverScenario(const Eigen::Vector3d& start, double duration_s) {
  Scenario s;
  s.name = "hover_test";
  s.duration_s = duration_s;
  s.world.model = "models/open_floor.xml";
  s.world.start_p_WB = start;
  s.reference.kind = "hover";
  s.reference.hover_position = Eigen::Vector3d(0.0, 0.0, 1.0);
  return s;
}

// Largest distance from the hover point over [from_s, to_s] of the run.
double WorstHoverError(ClosedLoop& loop, double from_s, double to_s) {
  double worst = 0.0;
  while (loop.now_ns() < SecondsToNs(to_s)) {
    loop.Step();
    if (loop.now_ns() >= SecondsToNs(from_s)) {
      worst = std::max(worst, (loop.plant().Truth().p_WB - Eigen::Vector3d(0, 0, 1)).norm());
    }
  }
  return worst;
}

TEST(ClosedLoopTest, TruthFedRectangleMeetsTheTrackingCriteria) {
  const Scenario scenario = LoadScenarioFile("scenarios/rectangle_flight_truth.yaml");
  auto loop = ClosedLoop::TruthFedFlight(scenario, nullptr);
  loop->Run();
  const LoopSummary& s = loop->summary();
  // The bounds: 5 cm RMS and 15 cm max against the reference over the whole flight.
  EXPECT_LE(s.tracking_rms_m, 0.05);
  EXPECT_LE(s.tracking_max_m, 0.15);
  EXPECT_LE(s.max_abs_roll_rad * kRadToDeg, scenario.control.mpc.roll_max_deg);
  EXPECT_LE(s.max_abs_pitch_rad * kRadToDeg, scenario.control.mpc.pitch_max_deg);
  EXPECT_EQ(s.controller.lqr_fallbacks, 0);
  EXPECT_EQ(s.controller.updates, 6001);  // 100 Hz over 60 s, including t = 0
  // Two laps of the loop (2 * 12.81 m) plus the 0.82 m climb, within the tracking error.
  EXPECT_NEAR(s.path_length_m, 2 * 12.8133 + 0.82, 0.3);
}

TEST(ClosedLoopTest, TakesOffAndHoversTenSecondsWithinOneCentimetre) {
  const Scenario scenario = HoverScenario(Eigen::Vector3d(0.0, 0.0, 0.18), 20.0);
  auto loop = ClosedLoop::TruthFedFlight(scenario, nullptr);
  // Climb 0.82 m at 0.5 m/s peak: 3.1 s, then settle 2 s; the 10 s hover follows.
  const double hover_from = 1.875 * 0.82 / 0.5 + 2.0;
  const double worst = WorstHoverError(*loop, hover_from, hover_from + 10.0);
  EXPECT_LT(worst, 0.01);
  std::printf("hover after take-off: worst %.5f m over 10 s\n", worst);
}

TEST(ClosedLoopTest, ReturnsWithinTwoCentimetresWithATenPercentMassError) {
  for (const double believed_mass_factor : {1.1, 1.0 / 1.1}) {
    Scenario scenario = HoverScenario(Eigen::Vector3d(0.0, 0.0, 1.0), 10.0);
    scenario.control.mpc.mass_kg = 2.6 * believed_mass_factor;
    auto loop = ClosedLoop::TruthFedFlight(scenario, nullptr);
    const double transient = WorstHoverError(*loop, 0.0, 8.0);
    const double settled = WorstHoverError(*loop, 8.0, 10.0);
    // The wrong thrust visibly disturbs the hover (a 10 % thrust error is 1 m/s^2 until the
    // observer has learnt it; a hover with the right mass stays within 1 mm, see above).
    EXPECT_GT(transient, 0.005) << "believed mass factor " << believed_mass_factor;
    EXPECT_LT(settled, 0.02) << "believed mass factor " << believed_mass_factor;
    std::printf("believed mass x%.3f: worst %.4f m in 0-8 s, %.4f m in 8-10 s\n",
                believed_mass_factor, transient, settled);
  }
}

TEST(ClosedLoopTest, WithoutOffsetFreeTrackingAMassErrorLeavesAnOffset) {
  Scenario scenario = HoverScenario(Eigen::Vector3d(0.0, 0.0, 1.0), 10.0);
  scenario.control.mpc.mass_kg = 2.6 * 1.1;
  scenario.control.mpc.enable_offset_free = false;
  scenario.control.mpc.enable_integrator = false;
  auto loop = ClosedLoop::TruthFedFlight(scenario, nullptr);
  const double settled = WorstHoverError(*loop, 8.0, 10.0);
  EXPECT_GT(settled, 0.02);
  std::printf("no offset-free tracking, believed mass x1.1: worst %.4f m in 8-10 s\n", settled);
}

TEST(ClosedLoopTest, AggressiveMovesUseTheQpAndKeepTheTiltWithinItsLimit) {
  Scenario scenario = HoverScenario(Eigen::Vector3d(0.0, 0.0, 1.0), 8.0);
  scenario.reference.kind = "waypoints";
  scenario.reference.settle_s = 0.0;
  scenario.reference.waypoints.points = {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(6, 0, 1),
                                         Eigen::Vector3d(6, 4, 1)};
  scenario.reference.waypoints.speed_m_s = 6.0;  // far beyond what 25 deg of tilt can follow
  scenario.control.mpc.roll_max_deg = 15.0;
  scenario.control.mpc.pitch_max_deg = 15.0;
  auto loop = ClosedLoop::TruthFedFlight(scenario, nullptr);
  loop->Run();
  const LoopSummary& s = loop->summary();
  EXPECT_GT(s.controller.qp_solves, 0);
  EXPECT_EQ(s.controller.lqr_fallbacks, 0);
  EXPECT_GT(s.controller.bound_active_updates, 0);
  // The commands stay within 15 deg; the true attitude lags them (first order, no overshoot
  // in the attitude loop's critically damped design), so it stays within the limit too.
  EXPECT_LE(s.max_abs_roll_rad * kRadToDeg, 15.0);
  EXPECT_LE(s.max_abs_pitch_rad * kRadToDeg, 15.0);
}

TEST(ClosedLoopTest, HandheldRunPlacesTheBodyOnThePath) {
  Scenario scenario = LoadScenarioFile("scenarios/dark_room_handheld_path.yaml");
  scenario.duration_s = 5.0;
  auto loop = ClosedLoop::HandheldPathRun(scenario, nullptr);
  const HandheldPath path(scenario.reference.handheld);
  while (loop->now_ns() < SecondsToNs(5.0)) {
    loop->Step();
    const KinematicSample expected = path.At(ToSeconds(loop->now_ns()));
    const TruthState& truth = loop->plant().Truth();
    ASSERT_LT((truth.p_WB - expected.p_WB).norm(), 1e-12);
    ASSERT_LT((truth.a_WB_W - expected.a_WB_W).norm(), 1e-12);
    ASSERT_LT(truth.q_WB.angularDistance(expected.q_WB), 1e-9);
  }
  EXPECT_GT(loop->summary().path_length_m, 1.0);  // it walked (0.8 m/s after a 1 s ramp)
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ClosedLoopTest, EqualRunsWriteByteIdenticalRunDirectories) {
  const Scenario scenario = HoverScenario(Eigen::Vector3d(0.0, 0.0, 0.18), 3.0);
  const std::string base = testing::TempDir() + "/closed_loop_determinism";
  for (const char* run : {"/a", "/b"}) {
    RunRecorder recorder(base + run);
    recorder.WriteText("scenario.yaml", ScenarioToYaml(scenario));
    auto loop = ClosedLoop::TruthFedFlight(scenario, &recorder);
    loop->Run();
    recorder.WriteReport(scenario.name, scenario.seed, loop->variant(), loop->summary());
  }
  for (const char* file : {"scenario.yaml", "truth.csv", "truth.tum", "reference.csv",
                           "reference.tum", "commands.csv", "report.json"}) {
    const std::string a = ReadFile(base + "/a/" + file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_EQ(a, ReadFile(base + "/b/" + file)) << file;
  }
  // 3 s at 100 Hz, t = 0 included, plus the header line.
  const std::string tum = ReadFile(base + "/a/truth.tum");
  EXPECT_EQ(std::count(tum.begin(), tum.end(), '\n'), 302);
}

// The default scenario, estimator-fed, shortened to 2 s at 320 x 240 so a test can afford it.
Scenario ShortEstimatorFlight() {
  Scenario s = LoadScenarioFile("scenarios/rectangle_flight_lowlight.yaml");
  s.duration_s = 2.0;
  s.render.width_px = 320;
  s.render.height_px = 240;
  return s;
}

TEST(ClosedLoopTest, EstimatorFedFlightFeedsTheEstimatorAtItsRates) {
  const Scenario scenario = ShortEstimatorFlight();
  auto loop = ClosedLoop::ForScenario(scenario, nullptr);
  EXPECT_EQ(loop->variant(), "estimator_fed_flight");
  ASSERT_NE(loop->estimator(), nullptr);
  EXPECT_NE(loop->Wiring().find("Estimator::AddImu"), std::string::npos);
  loop->Run();
  const LoopSummary& s = loop->summary();
  EXPECT_EQ(s.imu_samples, 401);   // 200 Hz over 2 s, t = 0 included
  // 10 Hz over 2 s, t = 0 included; the frame of t = 2 s is stamped late (the stamp jitter)
  // and the run ends before its stamp.
  EXPECT_EQ(s.camera_frames, 20);
  ASSERT_EQ(loop->frames().size(), 20u);
  // The first frame (t = 0) fills the empty filter with new features.
  EXPECT_GT(loop->frames().front().update.frame.detected.Total(), 0);
  EXPECT_GT(loop->frames().front().update.frame.initialised.Total(), 0);
  EXPECT_EQ(loop->estimator()->Estimate().t, loop->now_ns());  // the filter kept up
  EXPECT_GT(loop->timing().render_s, 0.0);
}

TEST(ClosedLoopTest, CameraStampsAreLateByTheOffsetAndJitterAndFramesDrop) {
  Scenario scenario = ShortEstimatorFlight();
  CameraTimingConfig& timing = scenario.sensors.camera_timing;
  timing.time_offset_s = 0.004;
  timing.timestamp_jitter_s = 0.002;
  timing.drop_probability = 0.3;
  auto loop = ClosedLoop::ForScenario(scenario, nullptr);
  std::vector<TimeNs> stamps;
  loop->ObserveFrames([&stamps](const RgbdFrame& frame, const FeatureList&, const Estimator&) {
    stamps.push_back(frame.t);
  });
  loop->Run();
  // Of the 21 frames some are lost (about 6 on average) ...
  const long delivered = loop->summary().camera_frames;
  EXPECT_LT(delivered, 21);
  EXPECT_GT(delivered, 10);
  // (the frame of t = 0 is taken when the loop is made, before the observer is set)
  EXPECT_LE(static_cast<long>(stamps.size()), delivered);
  EXPECT_GE(static_cast<long>(stamps.size()) + 1, delivered);
  // ... and each stamp is the frame's time on the 10 Hz grid plus 4 ms plus up to 2 ms.
  std::vector<TimeNs> delays;
  for (const TimeNs t : stamps) {
    const TimeNs late = t % PeriodNs(10.0);
    EXPECT_GE(late, SecondsToNs(0.004));
    EXPECT_LT(late, SecondsToNs(0.006));
    delays.push_back(late);
  }
  EXPECT_NE(*std::min_element(delays.begin(), delays.end()),
            *std::max_element(delays.begin(), delays.end()));  // it varies
}

// A stamp later than the next IMU samples: the frame waits for its stamp, so the estimator
// gets every IMU sample before it first, as a replay in stamp order would give them.
TEST(ClosedLoopTest, AFrameReachesTheEstimatorAtItsStampAfterTheImuSamplesBeforeIt) {
  Scenario scenario = ShortEstimatorFlight();
  scenario.sensors.camera_timing.time_offset_s = 0.0123;  // between the IMU's 10 and 15 ms
  scenario.sensors.camera_timing.timestamp_jitter_s = 0.0;
  auto loop = ClosedLoop::ForScenario(scenario, nullptr);
  std::vector<TimeNs> stamps, delivered_at, filter_t;
  ClosedLoop* observed = loop.get();
  loop->ObserveFrames([&](const RgbdFrame& frame, const FeatureList&, const Estimator& e) {
    stamps.push_back(frame.t);
    delivered_at.push_back(observed->now_ns());
    filter_t.push_back(e.Estimate().t);
  });
  loop->Run();
  // The frames of 0-1.9 s (the one of t = 0 waits for its stamp too); the one of 2 s is
  // stamped after the run's end.
  ASSERT_EQ(stamps.size(), 20u);
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    EXPECT_EQ(stamps[i] % PeriodNs(10.0), SecondsToNs(0.0123)) << i;
    // Given at the first 1 ms physics tick at or after the stamp ...
    EXPECT_GE(delivered_at[i], stamps[i]) << i;
    EXPECT_LT(delivered_at[i], stamps[i] + PeriodNs(1000.0)) << i;
    // ... with the filter at the stamp.
    EXPECT_EQ(filter_t[i], stamps[i]) << i;
  }
  EXPECT_EQ(loop->summary().camera_frames, 20);
}

TEST(ClosedLoopTest, EqualEstimatorRunsWriteByteIdenticalEstimates) {
  const Scenario scenario = ShortEstimatorFlight();
  const std::string base = testing::TempDir() + "/estimator_determinism";
  for (const char* run : {"/a", "/b"}) {
    RunRecorder recorder(base + run);
    auto loop = ClosedLoop::EstimatorFedFlight(scenario, &recorder);
    loop->Run();
  }
  for (const char* file : {"truth.tum", "estimate.tum", "estimate.csv", "frames.csv"}) {
    const std::string a = ReadFile(base + "/a/" + file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_EQ(a, ReadFile(base + "/b/" + file)) << file;
  }
}

}  // namespace
}  // namespace dve
