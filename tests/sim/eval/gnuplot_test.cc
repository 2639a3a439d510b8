#include "sim/eval/gnuplot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace dve::eval {
namespace {

TEST(GnuplotTest, WritesAPngAndNothingElse) {
  const std::string path = ::testing::TempDir() + "plot_test.png";
  PlotPanel panel{"it's a test", "x [s]", "y [m]", {{"line", {0, 1, 2}, {1, 0, 1}, "lines"}}, false};
  RenderPng({panel, PlotPanel{"empty", "x", "y", {}, false}}, path);
  std::ifstream png(path, std::ios::binary);
  char signature[4] = {};
  png.read(signature, 4);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
  EXPECT_FALSE(std::ifstream(path + ".partial.png").good());
}

TEST(GnuplotTest, MismatchedSeriesAreRejectedAndLeaveNoFile) {
  const std::string path = ::testing::TempDir() + "mismatch.png";
  PlotPanel panel{"bad", "x", "y", {{"s", {0, 1}, {1}, "lines"}}, false};
  EXPECT_THAT([&] { RenderPng({panel}, path); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  ::testing::HasSubstr("series 's' has 2 x and 1 y values")));
  EXPECT_FALSE(std::ifstream(path).good());
}

}  // namespace
}  // namespace dve::eval
