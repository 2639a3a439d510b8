// The bad-input catalogue of README.md ("Bad input"): one test per row, each checking the exit
// code and the message the user gets. Inputs are written to the test's temporary folder.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/test_utilities/run_dve.h"
#include "tests/test_utilities/tiny_euroc.h"

namespace dve {
namespace {

using ::testing::HasSubstr;
using testing::RunDve;
using testing::WriteTemporaryFile;

constexpr int kBadInput = 2;

// A 2 s truth-fed hover over the open floor: no camera, so it runs in about a second.
std::string Hover(const std::string& world_extra = "") {
  return "name: catalogue_hover\nduration_s: 2.0\n"
         "world: {model: models/open_floor.xml, start_p_WB: [0, 0, 1.2]" + world_extra + "}\n"
         "reference: {kind: hover, hover_position: [0, 0, 1.2]}\n";
}

std::string Fresh(const std::string& name) {
  const std::string path = ::testing::TempDir() + name;
  std::filesystem::remove_all(path);
  std::filesystem::remove_all(path + ".partial");
  return path;
}

// The first lines of a TUM file with 8 numbers per row.
std::string TumRows(int rows) {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  for (int i = 0; i < rows; ++i) {
    text += std::to_string(i) + ".0 " + std::to_string(0.1 * i) + " 0.2 0.3 0 0 0 1\n";
  }
  return text;
}

TEST(BadInputCatalogueTest, MisspeltKey) {
  const std::string scenario = WriteTemporaryFile(
      "c_misspelt.yaml",
      "name: x\nduration_s: 1\nsensors:\n  imu:\n    gyro_noise_denisty: 1e-4\n");
  const auto r = RunDve("validate " + scenario);
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("c_misspelt.yaml:5: sensors.imu.gyro_noise_denisty: unknown key "
                                  "(did you mean 'gyro_noise_density'?)"));
}

TEST(BadInputCatalogueTest, WrongType) {
  const auto r =
      RunDve("validate " + WriteTemporaryFile("c_type.yaml", "name: x\nduration_s: long\n"));
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("c_type.yaml:2: duration_s: expected a number, got 'long'"));
}

TEST(BadInputCatalogueTest, OutOfRangeValue) {
  const auto r = RunDve("validate " + WriteTemporaryFile("c_range.yaml",
                                                          "name: x\nsensors:\n  imu:\n"
                                                          "    gyro_noise_density: -0.1\n"));
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr("c_range.yaml:4: sensors.imu.gyro_noise_density: must be >= 0, got -0.1"));
}

TEST(BadInputCatalogueTest, MissingModel) {
  const std::string scenario = WriteTemporaryFile(
      "c_model.yaml", "name: x\nworld: {model: models/no_such_world.xml}\n");
  const auto r = RunDve("run " + scenario + " --out " + Fresh("c_model_run"));
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("c_model.yaml:2: world.model: file 'models/no_such_world.xml' "
                                  "not found (resolved to '"));
}

TEST(BadInputCatalogueTest, MalformedMjcf) {
  const std::string model = WriteTemporaryFile(
      "c_broken.xml", "<mujoco model=\"broken\">\n  <worldbody>\n    <geom type=\"plane\"\n");
  const std::string scenario =
      WriteTemporaryFile("c_mjcf.yaml", "name: x\nworld: {model: " + model + "}\n");
  const auto r = RunDve("run " + scenario + " --out " + Fresh("c_mjcf_run"));
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("cannot load model file '" + model + "'"));
  EXPECT_THAT(r.output, HasSubstr("XML"));
}

TEST(BadInputCatalogueTest, TruncatedTrajectory) {
  std::string text = TumRows(5);
  text.resize(text.size() - 9);  // the last row loses its quaternion
  const std::string gt = WriteTemporaryFile("c_truncated.tum", text);
  const auto r = RunDve("score " + gt + " " + WriteTemporaryFile("c_est.tum", TumRows(5)));
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("c_truncated.tum:6: TUM rows need exactly 8 space-separated "
                                  "numbers, got 4"));
}

TEST(BadInputCatalogueTest, UnreadableTrajectory) {
  const std::string est = WriteTemporaryFile("c_est.tum", TumRows(5));
  const auto missing = RunDve("score " + ::testing::TempDir() + "c_absent.tum " + est);
  EXPECT_EQ(missing.exit_code, kBadInput) << missing.output;
  EXPECT_THAT(missing.output, HasSubstr("c_absent.tum: cannot open the trajectory file"));
  // A folder opens like a file but cannot be read (root ignores file modes, so no chmod here).
  const auto folder = RunDve("score " + ::testing::TempDir() + " " + est);
  EXPECT_EQ(folder.exit_code, kBadInput) << folder.output;
  EXPECT_THAT(folder.output, HasSubstr(": read error"));
}

TEST(BadInputCatalogueTest, NanInTrajectory) {
  std::string text = TumRows(5);
  text.replace(text.find("0.100000"), 8, "nan");
  const auto r = RunDve("score " + WriteTemporaryFile("c_nan.tum", text) + " " +
                        WriteTemporaryFile("c_est.tum", TumRows(5)));
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("c_nan.tum:3: column 2 is not a finite number: 'nan'"));
}

TEST(BadInputCatalogueTest, NonMonotonicTimestamps) {
  const auto r = RunDve("score " +
                        WriteTemporaryFile("c_order.tum", TumRows(3) + "1.5 0 0 0 0 0 0 1\n") +
                        " " + WriteTemporaryFile("c_est.tum", TumRows(5)));
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("c_order.tum:5: timestamps must not decrease"));
}

TEST(BadInputCatalogueTest, NoEgl) {
  // glvnd finds no EGL vendor library, as on a machine without libegl-mesa0.
  const std::string out = Fresh("c_no_egl");
  const auto r = RunDve("render scenarios/rectangle_flight_lowlight.yaml --frames 1 --out " + out,
                        "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json ");
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("EGL: "));
  EXPECT_THAT(r.output, HasSubstr("libegl-mesa0"));
  EXPECT_FALSE(std::filesystem::exists(out + "/frames.json"));
}

TEST(BadInputCatalogueTest, FullDisk) {
  // A file-size limit stands in for a full disk: the write fails the same way (EFBIG instead of
  // ENOSPC). The limit is 16 blocks (8 or 16 KiB, as the shell counts them); truth.csv is ~30 kB.
  const std::string out = Fresh("c_full_disk");
  const auto r = RunDve("run " + WriteTemporaryFile("c_hover.yaml", Hover()) + " --out " + out,
                        "ulimit -f 16; ");
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("dve run: cannot write '" + out + ".partial/"));
  EXPECT_THAT(r.output, HasSubstr("File too large"));
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out + ".partial"));
}

TEST(BadInputCatalogueTest, OutputFolderThatIsNotAPreviousRun) {
  const std::string out = Fresh("c_not_a_run");
  std::filesystem::create_directories(out);
  std::ofstream(out + "/notes.txt") << "someone's notes\n";
  const auto r = RunDve("run " + WriteTemporaryFile("c_hover.yaml", Hover()) + " --out " + out);
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("output folder '" + out +
                                  "' exists and is not a previous result (it has no result.json)"));
  EXPECT_TRUE(std::filesystem::exists(out + "/notes.txt"));  // untouched
  EXPECT_FALSE(std::filesystem::exists(out + "/truth.csv"));
}

// A hand-written EuRoC dataset (tests/test_utilities/tiny_euroc.h), fresh for each row.
std::string TinyEuroc(const std::string& name) {
  return testing::WriteTinyEuroc(::testing::TempDir() + name);
}

testing::DveResult Replay(const std::string& dataset) {
  return RunDve("replay " + dataset + " --format euroc --out " + Fresh("c_replay_out"));
}

TEST(BadInputCatalogueTest, MissingDatasetFile) {
  const std::string dataset = TinyEuroc("c_missing");
  std::filesystem::remove(dataset + "/mav0/imu0/data.csv");
  const auto r = Replay(dataset);
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("dve replay: mav0/imu0/data.csv: cannot open the file"));
  std::filesystem::remove(dataset + "/kalibr_camchain.yaml");
  std::ofstream(dataset + "/mav0/imu0/data.csv") << "#timestamp\n1,0,0,0,0,0,9.81\n";
  const auto no_calibration = Replay(dataset);
  EXPECT_EQ(no_calibration.exit_code, kBadInput) << no_calibration.output;
  EXPECT_THAT(no_calibration.output, HasSubstr("kalibr_camchain.yaml: cannot open the "
                                               "calibration file"));
}

TEST(BadInputCatalogueTest, TruncatedDatasetCsv) {
  const std::string dataset = TinyEuroc("c_truncated");
  testing::ReplaceLine(dataset + "/mav0/imu0/data.csv", 52, "1403636580250000000,0.001,-0.0");
  const auto r = Replay(dataset);
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("dve replay: mav0/imu0/data.csv:52: expected 7 comma-separated "
                                  "columns, got 3 (a truncated or malformed row)"));
}

TEST(BadInputCatalogueTest, NonMonotonicDatasetStamps) {
  const std::string dataset = TinyEuroc("c_stamps");
  testing::ReplaceLine(dataset + "/mav0/imu0/data.csv", 6,
                       "1403636580000000000,0.001,-0.002,0.0005,0.01,-0.02,9.81");
  const auto r = Replay(dataset);
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("dve replay: mav0/imu0/data.csv:6: timestamps must increase: "
                                  "1403636580000000000 ns after 1403636580015000000 ns"));
}

TEST(BadInputCatalogueTest, DatasetImageOfTheWrongSize) {
  const std::string dataset = TinyEuroc("c_image_size");
  cv::imwrite(dataset + "/mav0/cam0/data/1403636580100000000.png",
              cv::Mat(24, 32, CV_8UC1, cv::Scalar(90)));
  const auto r = Replay(dataset);
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("dve replay: mav0/cam0/data.csv:3: " + dataset +
                                  "/mav0/cam0/data/1403636580100000000.png: the image is "
                                  "32x24, the calibration says 64x48"));
  EXPECT_FALSE(std::filesystem::exists(::testing::TempDir() + "c_replay_out"));
}

TEST(BadInputCatalogueTest, NanInDatasetImu) {
  const std::string dataset = TinyEuroc("c_nan");
  testing::ReplaceLine(dataset + "/mav0/imu0/data.csv", 4,
                       "1403636580010000000,0.001,nan,0.0005,0.01,-0.02,9.81");
  const auto r = Replay(dataset);
  EXPECT_EQ(r.exit_code, kBadInput) << r.output;
  EXPECT_THAT(r.output, HasSubstr("dve replay: mav0/imu0/data.csv:4: column 3: 'nan' is not a "
                                  "finite number"));
}

// The tiny dataset as it is replays: the rows above fail for their fault alone.
TEST(BadInputCatalogueTest, TheTinyDatasetReplays) {
  const auto r = Replay(TinyEuroc("c_good"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(::testing::TempDir() + "c_replay_out/result.json"));
}

}  // namespace
}  // namespace dve
