// The pieces every dataset shares: depth through its integer units, stamps as text, checked
// tables, and the checksum manifest.
#include "sim/dataset/dataset_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <opencv2/core.hpp>
#include <fstream>

#include "sim/dataset/dataset.h"
#include "sim/dataset/exact_depth.h"
#include "sim/dataset/manifest.h"
#include "sim/dataset/text_table.h"

namespace dve::dataset {
namespace {

using ::testing::HasSubstr;

std::string Temporary(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// The D435 model rounds to 1 mm in float: k * 0.001f. Through 16-bit millimetres (EuRoC, bag)
// and 5000 units per metre (TUM) every such depth in its range comes back as the same float.
TEST(DatasetFilesTest, DepthReadsBackAsTheFloatItWas) {
  cv::Mat depth(1, 5851, CV_32FC1);
  for (int k = 150; k <= 6000; ++k) {
    depth.at<float>(0, k - 150) = static_cast<float>(k) * kMetresPerMillimetre;
  }
  depth.at<float>(0, 0) = 0.0f;  // no depth stays none
  for (const double units : {1000.0, kTumDepthUnitsPerMetre}) {
    const cv::Mat back = DepthFromUnits(DepthToUnits(depth, units, "test"), units);
    EXPECT_EQ(cv::countNonZero(back != depth), 0) << units;
  }
  EXPECT_EQ(DepthToUnits(depth, 1000.0, "x").at<std::uint16_t>(0, 1), 151);
  EXPECT_EQ(DepthToUnits(depth, kTumDepthUnitsPerMetre, "x").at<std::uint16_t>(0, 1), 755);
}

// A flying pixel of the D435 model is rounded to 1 mm in double, then made a float: for most
// millimetres not the float k * 0.001f that its other pixels hold. The export lists it, and
// the replay puts it back.
TEST(DatasetFilesTest, DepthsTheUnitsCannotHoldAreListedAndRestored) {
  cv::Mat depth(2, 3, CV_32FC1, cv::Scalar(0.0f));
  depth.at<float>(0, 1) = 2.5f;                                 // held exactly
  depth.at<float>(1, 2) = static_cast<float>(1234 * 0.001);     // double-rounded
  ASSERT_NE(depth.at<float>(1, 2), 1234.0f * kMetresPerMillimetre);
  const std::vector<ExactDepth> exact = DepthsNotHeldByUnits(depth, 1000.0);
  ASSERT_EQ(exact.size(), 1u);
  EXPECT_EQ(exact[0].row, 1);
  EXPECT_EQ(exact[0].col, 2);
  const std::string path = Temporary(kExactDepthFile, "# header\n" + ExactDepthRow(7, exact[0]) +
                                                          "\n");
  const auto read = ReadExactDepths(::testing::TempDir());
  ASSERT_EQ(read.count(7), 1u);
  cv::Mat back = DepthFromUnits(DepthToUnits(depth, 1000.0, "x"), 1000.0);
  RestoreExactDepths(read.at(7), back);
  EXPECT_EQ(cv::countNonZero(back != depth), 0);
  std::filesystem::remove(path);
}

TEST(DatasetFilesTest, DepthBeyondSixteenBitsIsRefused) {
  const cv::Mat far(1, 1, CV_32FC1, cv::Scalar(14.0));
  EXPECT_NO_THROW(DepthToUnits(far, 1000.0, "x"));
  EXPECT_THROW(DepthToUnits(far, kTumDepthUnitsPerMetre, "x"), DatasetError);
}

TEST(DatasetFilesTest, StampsInSecondsReadBackToTheNanosecond) {
  const std::string path = Temporary(
      "stamps.txt", StampSeconds(0) + "\n" + StampSeconds(1'000'000'001) + "\n" +
                        StampSeconds(1'403'636'580'013'555'456) + "\n1305031102.175304\n");
  TableReader table(path, "stamps.txt", ' ');
  std::vector<TimeNs> stamps;
  while (table.Next()) stamps.push_back(table.Seconds(0));
  EXPECT_THAT(stamps, ::testing::ElementsAre(0, 1'000'000'001, 1'403'636'580'013'555'456,
                                             1'305'031'102'175'304'000));
  EXPECT_EQ(StampSeconds(1'500'000'000), "1.500000000");
}

TEST(DatasetFilesTest, StampsInSecondsBeyondInt64NanosecondsAreRefused) {
  // The largest stamp int64 nanoseconds hold reads back; one nanosecond more is an error, not
  // a wrapped value (the first stamp of the pair was found by dataset_tum_fuzz).
  const std::string path = Temporary("far_stamps.txt",
                                     "9223372036.854775807\n9223372036.854775808\n"
                                     "9403258156.4\n");
  TableReader table(path, "rgb.txt", ' ');
  ASSERT_TRUE(table.Next());
  EXPECT_EQ(table.Seconds(0), std::numeric_limits<TimeNs>::max());
  for (const char* line : {"rgb.txt:2", "rgb.txt:3"}) {
    ASSERT_TRUE(table.Next());
    try {
      table.Seconds(0);
      FAIL() << line;
    } catch (const DatasetError& e) {
      EXPECT_THAT(e.what(), ::testing::StartsWith(std::string(line) + ": column 1: timestamp"));
      EXPECT_THAT(e.what(), ::testing::HasSubstr("out of range"));
    }
  }
  std::filesystem::remove(path);
}

TEST(DatasetFilesTest, TablesNameTheFileAndLineOfEachFault) {
  const std::string path = Temporary("table.csv",
                                     "#timestamp [ns],a,b\n100,1.5,2\n\n200,nan,1\n150,1,1\n"
                                     "300,1\n4e2,1,1\n");
  TableReader table(path, "imu0/data.csv", ',');
  ASSERT_TRUE(table.Next());
  table.ExpectColumns(3);
  EXPECT_EQ(table.Nanoseconds(0), 100);
  table.ExpectIncreasing(100);
  EXPECT_EQ(table.Real(1), 1.5);
  ASSERT_TRUE(table.Next());
  EXPECT_EQ(table.where(), "imu0/data.csv:4");
  try {
    table.Real(1);
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_STREQ(e.what(), "imu0/data.csv:4: column 2: 'nan' is not a finite number");
  }
  table.ExpectIncreasing(200);
  ASSERT_TRUE(table.Next());
  EXPECT_THROW(table.ExpectIncreasing(150), DatasetError);
  ASSERT_TRUE(table.Next());
  try {
    table.ExpectColumns(3);
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_THAT(e.what(), HasSubstr("imu0/data.csv:6: expected 3 comma-separated columns, got 2"));
  }
  ASSERT_TRUE(table.Next());
  EXPECT_THROW(table.Nanoseconds(0), DatasetError);  // not whole nanoseconds
  EXPECT_FALSE(table.Next());
  EXPECT_THROW(TableReader(::testing::TempDir() + "no_such.csv", "x.csv", ','), DatasetError);
}

TEST(DatasetFilesTest, ManifestAgreesWithSha256sum) {
  const std::filesystem::path dir = ::testing::TempDir() + "manifest_dir";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "sub");
  std::ofstream(dir / "a.txt") << "abc";
  std::ofstream(dir / "sub" / "b.csv") << "1,2\n";
  EXPECT_EQ(WriteManifest(dir), 2);
  std::ifstream manifest(dir / kManifestFile);
  std::string first;
  std::getline(manifest, first);
  // SHA-256 of "abc", FIPS 180-2's example.
  EXPECT_EQ(first, "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad  a.txt");
  EXPECT_EQ(std::system(("cd " + dir.string() + " && sha256sum --quiet -c manifest.sha256")
                            .c_str()),
            0);
}

}  // namespace
}  // namespace dve::dataset
