// `dve export-benchmark` end to end on short sequences of the shipped set: the folder layout,
// the README and manifests, a killed call that leaves no set looking complete, and bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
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
using ::testing::Not;
using testing::RunDve;

// Every sequence cut to a second at 160 x 120, so that each takes seconds.
const std::string kShort =
    " --set duration_s=1.0 --set render.width_px=160 --set render.height_px=120";

std::string Fresh(const std::string& name) {
  const std::string path = ::testing::TempDir() + name;
  fs::remove_all(path);
  return path;
}

std::string ReadText(const std::string& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

int ShaCheck(const std::string& dir) {
  return std::system(("cd " + dir + " && sha256sum --quiet -c manifest.sha256").c_str());
}

TEST(ExportBenchmarkTest, OnlyTwoShortSequencesGiveACompleteCheckedSet) {
  const std::string out = Fresh("bench_two");
  const auto r = RunDve("export-benchmark --out " + out +
                        " --only rectangle_dark --only room01_dark" + kShort);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("sequence 1 of 2: rectangle_dark"));
  EXPECT_THAT(r.output, HasSubstr("frames written per second"));
  // Layout: the marker, the README, the manifest and one EuRoC dataset per sequence.
  std::vector<std::string> entries;
  for (const auto& e : fs::directory_iterator(out)) entries.push_back(e.path().filename());
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{"README.md", "dve_benchmark.json",
                                               "manifest.sha256", "rectangle_dark",
                                               "room01_dark"}));
  for (const std::string s : {"rectangle_dark", "room01_dark"}) {
    const std::string dir = out + "/" + s;
    EXPECT_TRUE(fs::exists(dir + "/mav0/cam0/data.csv")) << s;
    EXPECT_TRUE(fs::exists(dir + "/mav0/imu0/data.csv")) << s;
    EXPECT_TRUE(fs::exists(dir + "/kalibr_camchain.yaml")) << s;
    EXPECT_EQ(ShaCheck(dir), 0) << s;
  }
  // The procedural room's MJCF is in its dataset, so the sequence can be rebuilt.
  EXPECT_THAT(ReadText(out + "/room01_dark/room.xml"), HasSubstr("<mujoco"));
  EXPECT_THAT(ReadText(out + "/room01_dark/manifest.sha256"), HasSubstr("  room.xml"));
  // Neither ran an estimator: the flight flew on its true state.
  const auto variant = [&](const std::string& s) {
    return nlohmann::json::parse(ReadText(out + "/" + s + "/dve_export.json"))["variant"];
  };
  EXPECT_EQ(variant("rectangle_dark"), "truth_fed_sensor_flight");
  EXPECT_EQ(variant("room01_dark"), "handheld_sensor_path");
  const nlohmann::json provenance =
      nlohmann::json::parse(ReadText(out + "/rectangle_dark/dve_export.json"));
  EXPECT_EQ(provenance["frames"], 11);  // 10 Hz over 1 s, both ends included
  // The set's manifest covers the marker, the README and each sequence's manifest.
  EXPECT_EQ(ShaCheck(out), 0);
  const std::string manifest = ReadText(out + "/manifest.sha256");
  EXPECT_EQ(std::count(manifest.begin(), manifest.end(), '\n'), 4) << manifest;
  EXPECT_THAT(manifest, HasSubstr("  room01_dark/manifest.sha256\n"));
  // The README describes each sequence in the folder and names those that are not.
  const std::string readme = ReadText(out + "/README.md");
  EXPECT_THAT(readme, HasSubstr("# Benchmark set dve_dark_rooms"));
  EXPECT_THAT(readme, HasSubstr("## rectangle_dark\n\nThe rectangle flight in near-total"));
  EXPECT_THAT(readme, HasSubstr("the flight flown on ground truth"));
  EXPECT_THAT(readme, HasSubstr("11 frames at 10 Hz (160 x 120"));
  EXPECT_THAT(readme, HasSubstr("`world.lighting.light_scale: 0.02`"));
  EXPECT_THAT(readme, HasSubstr("`duration_s: 1.0`"));
  EXPECT_THAT(readme, HasSubstr("## room01_dark"));
  EXPECT_THAT(readme, HasSubstr("procedural room (world.generator seed 1)"));
  EXPECT_THAT(readme, HasSubstr("Not in this folder (export them with `--only NAME`): lit, dim"));
  EXPECT_THAT(readme, Not(HasSubstr("## lit")));
}

// SIGKILL mid-way (nothing can clean up): the set's README and manifest are gone, the sequence
// being written is not at its name, and those finished before are intact.
TEST(ExportBenchmarkTest, AKilledCallLeavesNoSetThatLooksComplete) {
  // 20 s each: long enough to be killed while writing frames (one set's calls share keys).
  const std::string keys =
      " --set duration_s=20.0 --set render.width_px=160 --set render.height_px=120";
  const std::string out = Fresh("bench_killed");
  const auto first = RunDve("export-benchmark --out " + out + " --only rectangle_dark" + keys);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_TRUE(fs::exists(out + "/manifest.sha256"));
  const std::string pid_file = ::testing::TempDir() + "bench_killed.pid";
  const std::string command = std::string(DVE_BINARY) + " export-benchmark --out " + out +
                              " --only rectangle_lit" + keys + " > /dev/null 2>&1 & echo $! > " +
                              pid_file;
  ASSERT_EQ(std::system(command.c_str()), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const pid_t pid = std::stoi(ReadText(pid_file));
  const fs::path frames = out + "/rectangle_lit.partial/mav0/cam0/data";
  // Up to 2 minutes: on a loaded 2-core machine loading the set's 28 scenarios alone can take
  // many seconds.
  for (int i = 0; i < 2400 && !(fs::exists(frames) && !fs::is_empty(frames)); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const bool wrote_frames = fs::exists(frames);
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  ASSERT_TRUE(wrote_frames) << "the export wrote no frame within 2 minutes";
  for (int i = 0; i < 100 && kill(pid, 0) == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_FALSE(fs::exists(out + "/manifest.sha256"));
  EXPECT_FALSE(fs::exists(out + "/README.md"));
  EXPECT_FALSE(fs::exists(out + "/rectangle_lit"));
  EXPECT_EQ(ShaCheck(out + "/rectangle_dark"), 0);
  // The next call completes the set again.
  const auto again = RunDve("export-benchmark --out " + out + " --only rectangle_dark" + keys);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(ShaCheck(out), 0);
  EXPECT_FALSE(fs::exists(out + "/rectangle_lit.partial"));
}

TEST(ExportBenchmarkTest, AnUnknownSequenceIsRefused) {
  const std::string out = Fresh("bench_unknown");
  const auto r = RunDve("export-benchmark --out " + out + " --only rectangle_drak" + kShort);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--only rectangle_drak: no such sequence in benchmark set "
                                  "'dve_dark_rooms' (it has lit, dim,"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(ExportBenchmarkTest, AFolderThatIsNotABenchmarkSetIsRefused) {
  const std::string out = Fresh("bench_foreign");
  fs::create_directories(out);
  std::ofstream(out + "/notes.txt") << "mine\n";
  const auto r = RunDve("export-benchmark --out " + out + " --only lit" + kShort);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(out + ": not empty and not a benchmark set (no "
                                        "dve_benchmark.json); choose a new or empty folder"));
  EXPECT_EQ(ReadText(out + "/notes.txt"), "mine\n");
  EXPECT_FALSE(fs::exists(out + "/lit"));
  // Nor is a set made otherwise mixed in: another format, or other --set keys.
  const std::string set = Fresh("bench_other_format");
  fs::create_directories(set);
  std::ofstream(set + "/dve_benchmark.json")
      << R"({"schema": "dve.benchmark_set", "version": 1, "set": "dve_dark_rooms", )"
      << R"("format": "tum", "set_on_every_sequence": []})";
  const auto other = RunDve("export-benchmark --out " + set + " --only lit" + kShort);
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_THAT(other.output, HasSubstr("the folder holds another set, format or --set keys"));
  EXPECT_FALSE(fs::exists(set + "/lit"));
}

}  // namespace
}  // namespace dve
