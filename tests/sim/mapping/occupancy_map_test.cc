#include "sim/mapping/occupancy_map.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <octomap/OcTree.h>

#include "sim/mapping/map_figure.h"
#include "sim/mapping/map_files.h"

namespace dve::mapping {
namespace {

namespace fs = std::filesystem;

CameraIntrinsics SmallCamera() {
  CameraIntrinsics k;
  k.width_px = 64;
  k.height_px = 48;
  k.fx = k.fy = 60.0;
  k.cx = 31.5;
  k.cy = 23.5;
  return k;
}

std::string ReadBytes(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

fs::path FreshDirectory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(OccupancyMapTest, PixelStepKeepsSamplesWithinAVoxelAtMaximumRange) {
  CameraIntrinsics d435;  // fx = 615 px
  EXPECT_EQ(OccupancyMap(0.05, 6.0).PixelStep(d435), 5);  // 5 px at 6 m: 4.9 cm apart
  EXPECT_EQ(OccupancyMap(0.01, 6.0).PixelStep(d435), 1);
  EXPECT_EQ(OccupancyMap(0.05, 60.0).PixelStep(d435), 1);  // never below one pixel
}

TEST(OccupancyMapTest, AFrontoParallelPlaneFillsOneLayerOfVoxels) {
  // A plane 2.02 m ahead of a camera at the origin looking along W z (X_WC = identity); depth
  // 0 in one corner (no return) and 7 m (beyond range) in another must add nothing.
  const CameraIntrinsics k = SmallCamera();
  cv::Mat depth(k.height_px, k.width_px, CV_32FC1, cv::Scalar(2.02f));
  depth(cv::Rect(0, 0, 10, 10)).setTo(0.0f);
  depth(cv::Rect(54, 38, 10, 10)).setTo(7.0f);
  OccupancyMap map(0.05, 6.0);
  map.InsertDepth(depth, k, Eigen::Isometry3d::Identity());
  const std::vector<Eigen::Vector3d> centres = map.OccupiedCentres_W();
  ASSERT_FALSE(centres.empty());
  for (const Eigen::Vector3d& c : centres) {
    // The voxel [2.00, 2.05) holds the plane; OctoMap's coordinates are floats (1e-7 m here).
    EXPECT_NEAR(c.z(), 2.025, 1e-6);
    // The image spans |x| <= 31.5 / 60 * 2.02 = 1.06 m.
    EXPECT_LE(std::abs(c.x()), 1.06 + 0.05);
  }
  EXPECT_EQ(map.images(), 1u);
}

TEST(OccupancyMapTest, RejectsBadSettingsAndADepthImageThatDoesNotMatchTheIntrinsics) {
  OccupancyMap map(0.05, 6.0);
  const CameraIntrinsics k = SmallCamera();
  EXPECT_THROW(map.InsertDepth(cv::Mat(k.height_px, k.width_px, CV_16UC1), k,
                               Eigen::Isometry3d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(map.InsertDepth(cv::Mat(10, 10, CV_32FC1), k, Eigen::Isometry3d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(OccupancyMap(0.0, 6.0), std::invalid_argument);
  EXPECT_THROW(OccupancyMap(0.05, -1.0), std::invalid_argument);
}

TEST(OccupancyMapTest, BinaryFileIsAnOctoMapThatReadsBackAndIsReproducible) {
  const fs::path dir = FreshDirectory("dve_occupancy_map_test");
  const CameraIntrinsics k = SmallCamera();
  cv::Mat depth(k.height_px, k.width_px, CV_32FC1);
  for (int v = 0; v < k.height_px; ++v) {
    for (int u = 0; u < k.width_px; ++u) depth.at<float>(v, u) = 1.0f + 0.03f * float(u);
  }
  const Eigen::Isometry3d X_WC(Eigen::Translation3d(0.3, -0.2, 1.0) *
                               Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()));
  std::vector<std::string> files;
  for (int copy = 0; copy < 2; ++copy) {
    OccupancyMap map(0.05, 6.0);
    map.InsertDepth(depth, k, X_WC);
    map.InsertDepth(depth, k, Eigen::Isometry3d(Eigen::Translation3d(0.1, 0, 0)) * X_WC);
    const fs::path path = dir / ("map" + std::to_string(copy) + ".bt");
    map.WriteBinary(path.string());
    files.push_back(ReadBytes(path));
    EXPECT_FALSE(fs::exists(path.string() + ".partial"));

    octomap::OcTree read(0.1);
    ASSERT_TRUE(read.readBinary(path.string()));
    EXPECT_DOUBLE_EQ(read.getResolution(), 0.05);
    std::size_t occupied = 0;
    for (auto leaf = read.begin_leafs(); leaf != read.end_leafs(); ++leaf) {
      if (read.isNodeOccupied(*leaf)) occupied += 1;
    }
    EXPECT_EQ(occupied, map.OccupiedCentres_W().size());
  }
  EXPECT_EQ(files[0], files[1]);
}

TEST(OccupancyMapTest, WritingIntoAMissingFolderNamesThePathAndLeavesNothing) {
  OccupancyMap map(0.05, 6.0);
  const std::string path = "/nonexistent_dve_folder/map.bt";
  try {
    map.WriteBinary(path);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(MapFilesTest, PlyHasTheDeclaredVerticesAndColoursByError) {
  const fs::path dir = FreshDirectory("dve_map_files_test");
  const std::vector<Eigen::Vector3d> points = {{0, 0, 0}, {1, 2, 3}, {-1, 0.5, 2}};
  const std::vector<double> errors = {0.0, 0.2, std::numeric_limits<double>::infinity()};
  const fs::path path = dir / "map.ply";
  WriteErrorPly(path.string(), points, errors, 0.05);
  const std::string bytes = ReadBytes(path);
  const std::string end = "end_header\n";
  const std::size_t body = bytes.find(end);
  ASSERT_NE(body, std::string::npos);
  EXPECT_EQ(bytes.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(bytes.find("element vertex 3\n"), std::string::npos);
  constexpr std::size_t kVertexBytes = 3 * 4 + 3 + 4;  // xyz, rgb, error
  ASSERT_EQ(bytes.size() - body - end.size(), 3 * kVertexBytes);
  // Vertex 1: y = 2.0f; error 0.2 m is the full scale (4 voxels): turbo's dark red end.
  const char* vertex1 = bytes.data() + body + end.size() + kVertexBytes;
  float y = 0.0f;
  std::memcpy(&y, vertex1 + 4, 4);
  EXPECT_EQ(y, 2.0f);
  const auto red = static_cast<unsigned char>(vertex1[12]);
  const auto blue = static_cast<unsigned char>(vertex1[14]);
  EXPECT_GT(red, blue);
  // Vertex 0 (no error) is at turbo's blue end.
  const char* vertex0 = bytes.data() + body + end.size();
  EXPECT_GT(static_cast<unsigned char>(vertex0[14]), static_cast<unsigned char>(vertex0[12]));
  float missing = 0.0f;
  std::memcpy(&missing, vertex1 + kVertexBytes + 15, 4);
  EXPECT_EQ(missing, -1.0f);  // an infinite error is stored as -1
  EXPECT_THROW(WriteErrorPly(path.string(), points, {0.0}, 0.05), std::invalid_argument);
}

TEST(MapFigureTest, AnEmptyMapStillGetsItsFigure) {
  // A run whose estimator diverged at once has an empty estimated map; its report must still
  // be written.
  const fs::path dir = FreshDirectory("dve_map_figure_test");
  const fs::path png = dir / "empty.png";
  DrawMapViews({}, {}, 0.05, 2.0, "Estimated map", png.string());
  EXPECT_TRUE(fs::exists(png));
  DrawMapViews({{0, 0, 3.0}}, {0.0}, 0.05, 2.0, "Only a ceiling", png.string());
  EXPECT_TRUE(fs::exists(png));
  DrawMapViews({{0, 0, 1.0}, {1, 0, 1.0}}, {0.0, 0.1}, 0.05, 2.0, "Two voxels", png.string());
  EXPECT_GT(fs::file_size(png), 1000u);
}

}  // namespace
}  // namespace dve::mapping
