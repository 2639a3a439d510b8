// `dve export` and `dve replay` end to end: the round trip in every format (export a scenario,
// replay it, and the estimate equals the run's byte for byte), the bag as Debian's `rosbag info`
// lists it, the EuRoC export read as EuRoC loaders read it, and an export killed mid-way.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/test_utilities/run_dve.h"

namespace dve {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::RunDve;

// Short and small, so that each export or run takes seconds: the hand-held dark-room loop
// (the estimator open-loop: nothing reads its estimate) and the default flight (closed loop).
const std::string kHandheld =
    "scenarios/dark_room_handheld.yaml --set duration_s=2.0 --set render.width_px=160 "
    "--set render.height_px=120";
const std::string kFlight =
    "scenarios/rectangle_flight_lowlight.yaml --set duration_s=1.5 --set render.width_px=160 "
    "--set render.height_px=120";

std::string Fresh(const std::string& name) {
  const std::string path = ::testing::TempDir() + name;
  fs::remove_all(path);
  fs::remove_all(path + ".partial");
  return path;
}

std::string ReadText(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

nlohmann::json ReadJson(const std::string& path) { return nlohmann::json::parse(ReadText(path)); }

// What a shell command prints (stdout and stderr).
std::string Shell(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string output;
  if (pipe == nullptr) return output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  pclose(pipe);
  return output;
}

// The run directory of `dve run` on `scenario`, made once per scenario.
const std::string& RunOf(const std::string& scenario) {
  static std::map<std::string, std::string> runs;
  auto it = runs.find(scenario);
  if (it == runs.end()) {
    const std::string out = Fresh("ds_run_" + std::to_string(runs.size()));
    const auto r = RunDve("run " + scenario + " --quiet --out " + out);
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.output;  // pass or criteria missed
    it = runs.emplace(scenario, out).first;
  }
  return it->second;
}

// frames.csv without its last four columns (the track audit).
std::string WithoutTrackAudit(const std::string& path) {
  std::istringstream lines(ReadText(path));
  std::string line, kept;
  while (std::getline(lines, line)) {
    for (int i = 0; i < 4; ++i) line = line.substr(0, line.rfind(','));
    kept += line + "\n";
  }
  return kept;
}

std::string Export(const std::string& scenario, const std::string& format,
                   const std::string& name) {
  const std::string out = Fresh(name);
  const auto r = RunDve("export " + scenario + " --format " + format + " --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("frames written per second"));
  return out;
}

std::string Replay(const std::string& dataset, const std::string& format) {
  const std::string out = Fresh(fs::path(dataset).filename().string() + "_replay");
  const auto r = RunDve("replay " + dataset + " --format " + format + " --out " + out);
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("outcome: "));
  return out;
}

void ExpectRoundTrip(const std::string& scenario, const std::string& format) {
  const std::string& run = RunOf(scenario);
  const std::string dataset = Export(scenario, format, "ds_" + format + "_" +
                                                           std::to_string(scenario.size()));
  const std::string replay = Replay(dataset, format);
  const std::string estimate = ReadText(run + "/estimate.tum");
  ASSERT_GT(estimate.size(), 1000u);
  EXPECT_TRUE(estimate == ReadText(replay + "/estimate.tum")) << format << ": estimate.tum differs";
  EXPECT_TRUE(ReadText(run + "/estimate.csv") == ReadText(replay + "/estimate.csv"));
  // The frames' reports too: the same features detected, matched, used, the same grey levels;
  // all but the track audit, which needs the true depth that no dataset holds.
  EXPECT_EQ(WithoutTrackAudit(run + "/frames.csv"), WithoutTrackAudit(replay + "/frames.csv"));
  // Scored against the dataset's ground truth.
  const nlohmann::json metrics = ReadJson(replay + "/metrics.json");
  const nlohmann::json run_metrics = ReadJson(run + "/metrics.json");
  EXPECT_NEAR(metrics["ate_posyaw_rmse_m"].get<double>(),
              run_metrics["ate_posyaw_rmse_m"].get<double>(), 1e-4);
  EXPECT_TRUE(fs::exists(replay + "/report.html"));
  EXPECT_TRUE(fs::exists(replay + "/result.json"));
}

TEST(DatasetCommandsTest, EurocRoundTripEqualsTheOpenLoopEstimate) {
  ExpectRoundTrip(kHandheld, "euroc");
}
TEST(DatasetCommandsTest, TumRoundTripEqualsTheOpenLoopEstimate) {
  ExpectRoundTrip(kHandheld, "tum");
}
TEST(DatasetCommandsTest, RosbagRoundTripEqualsTheOpenLoopEstimate) {
  ExpectRoundTrip(kHandheld, "rosbag");
}
// A flight's estimate closes the loop; it too is a function of the sensor streams alone.
TEST(DatasetCommandsTest, FlightRoundTripEqualsTheRunsEstimate) {
  ExpectRoundTrip(kFlight, "euroc");
}

TEST(DatasetCommandsTest, RosbagInfoListsTopicsTypesAndCounts) {
  const std::string dataset = Export(kHandheld, "rosbag", "ds_bag_info");
  const nlohmann::json provenance = ReadJson(dataset + "/dve_export.json");
  const long frames = provenance["frames"], imu = provenance["imu_samples"];
  const std::string text = Shell("rosbag info " + dataset + "/dataset.bag");
  ASSERT_THAT(text, HasSubstr("messages:"));
  // rosbag info's topic lines: "<topic>  <count> msgs    : <type>".
  const auto expect_topic = [&](const std::string& topic, long count, const std::string& type) {
    std::istringstream lines(text);
    std::string line;
    bool found = false;
    while (std::getline(lines, line)) {
      if (line.find(topic + " ") == std::string::npos) continue;
      found = true;
      EXPECT_THAT(line, HasSubstr(" " + std::to_string(count) + " msg")) << line;
      EXPECT_THAT(line, HasSubstr(": " + type)) << line;
    }
    EXPECT_TRUE(found) << topic << " not listed:\n" << text;
  };
  expect_topic("/cam0/image_raw", frames, "sensor_msgs/Image");
  expect_topic("/cam0/camera_info", frames, "sensor_msgs/CameraInfo");
  expect_topic("/depth0/image_raw", frames, "sensor_msgs/Image");
  expect_topic("/imu0", imu, "sensor_msgs/Imu");
  expect_topic("/groundtruth/pose", imu, "geometry_msgs/PoseStamped");
  // 10 Hz over 2 s, both ends included, less the last: stamped late by the stamp jitter, it
  // would reach the estimator after the run's end.
  EXPECT_EQ(frames, 20);
  EXPECT_EQ(imu, 401);    // 200 Hz
}

// Splits a EuRoC CSV row.
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream row(line);
  std::string field;
  while (std::getline(row, field, ',')) fields.push_back(field);
  return fields;
}

// As EuRoC loaders (OpenVINS, ORB-SLAM3, evo) read a sequence: the CSV header names the
// columns, stamps are integer nanoseconds, the quaternion is w-first, sensor.yaml holds T_BS
// (4 x 4, row-major), rate_hz, and intrinsics or noise densities.
TEST(DatasetCommandsTest, EurocExportParsesAsEuroc) {
  const std::string dataset = Export(kFlight, "euroc", "ds_euroc_parse");
  const std::string mav = dataset + "/mav0/";
  std::ifstream gt(mav + "state_groundtruth_estimate0/data.csv");
  std::string header, first;
  std::getline(gt, header);
  std::getline(gt, first);
  const std::vector<std::string> columns = Fields(header);
  ASSERT_EQ(columns.size(), 17u);
  EXPECT_EQ(columns[0], "#timestamp");
  EXPECT_EQ(columns[1], " p_RS_R_x [m]");
  EXPECT_EQ(columns[4], " q_RS_w []");
  const std::vector<std::string> row = Fields(first);
  ASSERT_EQ(row.size(), 17u);
  EXPECT_EQ(row[0], "1000000000");  // the run's t = 0 on the dataset's clock (1 s offset)
  // The scenario's start: world.start_p_WB, level, facing world.start_yaw_deg (1e-12: the
  // plant places the body there; only the last bits of MuJoCo's pose may differ).
  const YAML::Node scenario = YAML::LoadFile(dataset + "/dve_scenario.yaml");
  const YAML::Node start = scenario["world"]["start_p_WB"];
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::stod(row[1 + i]), start[i].as<double>(), 1e-12);
  const double yaw = scenario["world"]["start_yaw_deg"].as<double>() * M_PI / 180.0;
  EXPECT_NEAR(std::stod(row[4]), std::cos(yaw / 2), 1e-15);  // q_w
  EXPECT_NEAR(std::stod(row[5]), 0.0, 1e-15);
  EXPECT_NEAR(std::stod(row[6]), 0.0, 1e-15);
  EXPECT_NEAR(std::stod(row[7]), std::sin(yaw / 2), 1e-15);  // q_z

  std::ifstream imu(mav + "imu0/data.csv");
  std::getline(imu, header);
  EXPECT_EQ(Fields(header).size(), 7u);
  EXPECT_EQ(Fields(header)[1], "w_RS_S_x [rad s^-1]");
  EXPECT_EQ(Fields(header)[4], "a_RS_S_x [m s^-2]");
  std::string line;
  long long last = -1;
  int rows = 0;
  while (std::getline(imu, line)) {
    const std::vector<std::string> f = Fields(line);
    ASSERT_EQ(f.size(), 7u) << line;
    const long long t = std::stoll(f[0]);
    EXPECT_EQ(t - last, last < 0 ? t + 1 : 5'000'000) << line;  // 200 Hz in ns
    last = t;
    ++rows;
  }
  EXPECT_EQ(rows, 301);

  std::ifstream cam(mav + "cam0/data.csv");
  std::getline(cam, header);
  EXPECT_EQ(header, "#timestamp [ns],filename");
  int frames = 0;
  while (std::getline(cam, line)) {
    const std::vector<std::string> f = Fields(line);
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[1], f[0] + ".png");
    EXPECT_TRUE(fs::exists(mav + "cam0/data/" + f[1]));
    EXPECT_TRUE(fs::exists(mav + "depth0/data/" + f[1]));
    ++frames;
  }
  EXPECT_EQ(frames, 15);  // 0-1.4 s; the frame of 1.5 s would arrive after the end

  const YAML::Node cam_yaml = YAML::LoadFile(mav + "cam0/sensor.yaml");
  EXPECT_EQ(cam_yaml["sensor_type"].as<std::string>(), "camera");
  EXPECT_EQ(cam_yaml["T_BS"]["rows"].as<int>(), 4);
  EXPECT_EQ(cam_yaml["T_BS"]["data"].size(), 16u);
  EXPECT_EQ(cam_yaml["rate_hz"].as<double>(), 10.0);
  EXPECT_EQ(cam_yaml["resolution"][0].as<int>(), 160);
  EXPECT_EQ(cam_yaml["intrinsics"].size(), 4u);
  EXPECT_EQ(cam_yaml["camera_model"].as<std::string>(), "pinhole");
  const YAML::Node imu_yaml = YAML::LoadFile(mav + "imu0/sensor.yaml");
  EXPECT_EQ(imu_yaml["rate_hz"].as<double>(), 200.0);
  EXPECT_EQ(imu_yaml["gyroscope_noise_density"].as<double>(),
            scenario["sensors"]["imu"]["gyro_noise_density"].as<double>());
  EXPECT_EQ(imu_yaml["accelerometer_random_walk"].as<double>(),
            scenario["sensors"]["imu"]["accel_bias_random_walk"].as<double>());

  // Kalibr's files, as OpenVINS reads them: T_cam_imu is T_BS(cam)^-1 T_BS(imu).
  const YAML::Node camchain = YAML::LoadFile(dataset + "/kalibr_camchain.yaml")["cam0"];
  EXPECT_EQ(camchain["T_cam_imu"].size(), 4u);
  EXPECT_EQ(camchain["timeshift_cam_imu"].as<double>(), 0.0);
  EXPECT_EQ(camchain["intrinsics"][0].as<double>(), cam_yaml["intrinsics"][0].as<double>());
  const YAML::Node kalibr_imu = YAML::LoadFile(dataset + "/kalibr_imu.yaml")["imu0"];
  EXPECT_EQ(kalibr_imu["gyroscope_random_walk"].as<double>(),
            scenario["sensors"]["imu"]["gyro_bias_random_walk"].as<double>());
  // The manifest checks out with coreutils.
  EXPECT_EQ(std::system(("cd " + dataset + " && sha256sum --quiet -c manifest.sha256").c_str()),
            0);
  // Per-frame metadata: one row per frame.
  std::ifstream meta(dataset + "/frames.csv");
  std::getline(meta, header);
  EXPECT_THAT(header, HasSubstr("dark_pixel_share"));
  int metadata_rows = 0;
  while (std::getline(meta, line)) ++metadata_rows;
  EXPECT_EQ(metadata_rows, frames);
}

// An export killed mid-way (SIGKILL: nothing can clean up) leaves no folder at its path.
TEST(DatasetCommandsTest, AKilledExportLeavesNoDataset) {
  const std::string out = Fresh("ds_killed");
  const std::string pid_file = ::testing::TempDir() + "ds_killed.pid";
  const std::string command = std::string(DVE_BINARY) + " export " +
                              "scenarios/dark_room_handheld.yaml --set render.width_px=160 "
                              "--set render.height_px=120 --format euroc --out " + out +
                              " > /dev/null 2>&1 & echo $! > " + pid_file;
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const pid_t pid = std::stoi(ReadText(pid_file));
  // Wait until it has written frames, then kill it.
  const fs::path frames = out + ".partial/mav0/cam0/data";
  for (int i = 0; i < 600 && !(fs::exists(frames) && !fs::is_empty(frames)); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(fs::exists(frames)) << "the export wrote no frame within 30 s";
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  for (int i = 0; i < 100 && kill(pid, 0) == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out + ".partial/manifest.sha256"));
  // The next export over it starts afresh and completes.
  Export(kHandheld, "euroc", "ds_killed");
  EXPECT_TRUE(fs::exists(out + "/manifest.sha256"));
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

// Without an estimator (control.feedback: truth) the sensors run alone and the flight flies on
// its true state: the data does not depend on the estimator's settings, as it does when the
// estimate flies the vehicle.
TEST(DatasetCommandsTest, ATruthFedFlightIsRecordedWithoutTheEstimator) {
  const std::string truth_fed = kFlight + " --set control.feedback=truth";
  // Any estimator setting that moves the estimate: the filter's pixel noise changes every
  // update's gain (the front end's gamma left this short flight's features as they were).
  const std::string other_estimator = " --set estimator.filter.features.pixel_noise_px=3";
  const std::string a = Export(truth_fed, "euroc", "ds_truth_fed_a");
  const std::string b = Export(truth_fed + other_estimator, "euroc", "ds_truth_fed_b");
  const std::string truth = "/mav0/state_groundtruth_estimate0/data.csv";
  const std::string imu = "/mav0/imu0/data.csv";
  ASSERT_GT(ReadText(a + truth).size(), 1000u);
  EXPECT_TRUE(ReadText(a + truth) == ReadText(b + truth));
  EXPECT_TRUE(ReadText(a + imu) == ReadText(b + imu));
  EXPECT_TRUE(ReadText(a + "/mav0/cam0/data.csv") == ReadText(b + "/mav0/cam0/data.csv"));
  EXPECT_EQ(ReadJson(a + "/dve_export.json")["variant"], "truth_fed_sensor_flight");
  const std::string c = Export(kFlight, "euroc", "ds_estimate_fed_a");
  const std::string d = Export(kFlight + other_estimator, "euroc", "ds_estimate_fed_b");
  EXPECT_FALSE(ReadText(c + truth) == ReadText(d + truth));
  EXPECT_EQ(ReadJson(c + "/dve_export.json")["variant"], "estimator_fed_flight");
  // frames.csv: the front end's detections are counted, nothing used them.
  std::istringstream rows(ReadText(a + "/frames.csv"));
  std::string row;
  std::getline(rows, row);
  int detected = 0, used = 0, frames = 0;
  while (std::getline(rows, row)) {
    const std::vector<std::string> f = Fields(row);
    ASSERT_EQ(f.size(), 11u) << row;
    detected += std::stoi(f[5]) + std::stoi(f[6]) + std::stoi(f[7]);
    used += std::stoi(f[8]) + std::stoi(f[9]) + std::stoi(f[10]);
    ++frames;
  }
  EXPECT_EQ(frames, 16);
  EXPECT_GT(detected, 16);
  EXPECT_EQ(used, 0);
  // The recorded scenario carries the vehicle model's mounting, as an estimator run's does,
  // so a replay of it mounts the camera where it was.
  const YAML::Node ran = YAML::LoadFile(a + "/dve_scenario.yaml");
  const YAML::Node flown = YAML::LoadFile(c + "/dve_scenario.yaml");
  EXPECT_EQ(YAML::Dump(ran["estimator"]["filter"]["extrinsics"]),
            YAML::Dump(flown["estimator"]["filter"]["extrinsics"]));
  // And replay runs the estimator on it.
  const std::string replay = Replay(a, "euroc");
  EXPECT_TRUE(fs::exists(replay + "/estimate.tum"));
}

// A procedural room (world.generator): the generated MJCF goes into the dataset and its
// manifest, the recorded scenario keeps the generator, which rebuilds the same room, and the
// round trip holds as for a fixed world.
TEST(DatasetCommandsTest, AGeneratedRoomIsExportedWithItsMjcf) {
  const std::string procedural =
      "scenarios/procedural_room_handheld.yaml --set duration_s=2.0 --set render.width_px=160 "
      "--set render.height_px=120";
  ExpectRoundTrip(procedural, "tum");
  const std::string& run = RunOf(procedural);
  const std::string dataset = Export(procedural, "euroc", "ds_generated");
  const std::string room = ReadText(dataset + "/room.xml");
  EXPECT_THAT(room, HasSubstr("<mujoco"));
  EXPECT_TRUE(room == ReadText(run + "/room.xml"));
  EXPECT_THAT(ReadText(dataset + "/manifest.sha256"), HasSubstr("  room.xml\n"));
  const YAML::Node scenario = YAML::LoadFile(dataset + "/dve_scenario.yaml");
  EXPECT_TRUE(scenario["world"]["generator"]["enabled"].as<bool>());
  // Rebuilt from the recorded scenario alone, the sequence has the same room and data.
  const std::string rebuilt = Fresh("ds_generated_rebuilt");
  const auto r = RunDve("export " + dataset + "/dve_scenario.yaml --format euroc --out " + rebuilt);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(room == ReadText(rebuilt + "/room.xml"));
  const std::string imu = "/mav0/imu0/data.csv";
  EXPECT_TRUE(ReadText(dataset + imu) == ReadText(rebuilt + imu));
  EXPECT_TRUE(ReadText(dataset + "/frames.csv") == ReadText(rebuilt + "/frames.csv"));
}

}  // namespace
}  // namespace dve
