// The map on a world whose geometry is known exactly: a closed box room, rendered (EGL, Mesa's
// llvmpipe on a CPU-only machine) from known camera poses and fused into an OccupancyMap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/mapping/map_error.h"
#include "sim/mapping/occupancy_map.h"
#include "sim/physics/plant.h"
#include "sim/render/renderer.h"

namespace dve::mapping {
namespace {

constexpr double kVoxelM = 0.05;

// Inner faces of the room [m]. Off the 5 cm voxel grid on purpose: each face lies 1.5 cm (walls)
// or 0.5 cm (floor, ceiling) from the centres of the voxels that hold it, as a generic surface
// does; none lies on a voxel boundary, where rounding would pick a side.
constexpr double kXMin = -1.49, kXMax = 1.51, kYMin = -1.19, kYMax = 1.21;
constexpr double kZMin = 0.02, kZMax = 2.02;

// Six boxes, 10 cm thick, whose inner faces are the room's; the camera rides a mocap body.
std::string BoxRoomXml() {
  char walls[1024];
  const double t = 0.05;  // half thickness
  const double cx = 0.5 * (kXMin + kXMax), cy = 0.5 * (kYMin + kYMax), cz = 0.5 * (kZMin + kZMax);
  const double hx = 0.5 * (kXMax - kXMin) + 2 * t, hy = 0.5 * (kYMax - kYMin) + 2 * t;
  const double hz = 0.5 * (kZMax - kZMin) + 2 * t;
  std::snprintf(walls, sizeof walls,
                "<geom type='box' pos='%g %g %g' size='%g %g %g'/>"
                "<geom type='box' pos='%g %g %g' size='%g %g %g'/>"
                "<geom type='box' pos='%g %g %g' size='%g %g %g'/>"
                "<geom type='box' pos='%g %g %g' size='%g %g %g'/>"
                "<geom type='box' pos='%g %g %g' size='%g %g %g'/>"
                "<geom type='box' pos='%g %g %g' size='%g %g %g'/>",
                kXMin - t, cy, cz, t, hy, hz, kXMax + t, cy, cz, t, hy, hz,  //
                cx, kYMin - t, cz, hx, t, hz, cx, kYMax + t, cz, hx, t, hz,  //
                cx, cy, kZMin - t, hx, hy, t, cx, cy, kZMax + t, hx, hy, t);
  return std::string("<mujoco><worldbody>") + walls +
         "<body name='rig' mocap='true' pos='0 0 1'>"
         "<camera name='cam' xyaxes='0 -1 0 0 0 1' fovy='60'/></body>"
         "</worldbody></mujoco>";
}

// The room's inner faces sampled every `spacing_m`, edges included: the true world.
std::vector<Eigen::Vector3d> TrueSurface(double spacing_m) {
  std::vector<Eigen::Vector3d> points;
  const auto samples = [spacing_m](double lo, double hi) {
    std::vector<double> s;
    const int n = static_cast<int>(std::ceil((hi - lo) / spacing_m));
    for (int i = 0; i <= n; ++i) s.push_back(lo + (hi - lo) * i / n);
    return s;
  };
  for (double a : samples(kYMin, kYMax)) {
    for (double b : samples(kZMin, kZMax)) {
      points.emplace_back(kXMin, a, b);
      points.emplace_back(kXMax, a, b);
    }
  }
  for (double a : samples(kXMin, kXMax)) {
    for (double b : samples(kZMin, kZMax)) {
      points.emplace_back(a, kYMin, b);
      points.emplace_back(a, kYMax, b);
    }
    for (double b : samples(kYMin, kYMax)) {
      points.emplace_back(a, b, kZMin);
      points.emplace_back(a, b, kZMax);
    }
  }
  return points;
}

struct View {
  RgbdFrame frame;
  Eigen::Isometry3d X_WC;
};

// The room seen from near its centre: eight headings, each level, 35 deg up and 35 deg down.
std::vector<View> RenderViews() {
  MujocoModel model = MujocoModel::FromXmlText(BoxRoomXml(), "box_room");
  RenderConfig config;
  config.camera = "cam";
  config.width_px = 320;
  config.height_px = 240;
  config.fov_y_deg = 60.0;
  Renderer renderer(model, config);
  const int camera = model.RequireId(mjOBJ_CAMERA, "cam");
  std::vector<View> views;
  for (int heading = 0; heading < 8; ++heading) {
    for (const double pitch_deg : {-35.0, 0.0, 35.0}) {
      // Body x is the optical axis: yaw about W z, then pitch about body y (positive down).
      const Eigen::Quaterniond q_WB =
          Eigen::AngleAxisd(heading * M_PI / 4.0, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_deg * M_PI / 180.0, Eigen::Vector3d::UnitY());
      mjData* data = model.data();
      data->mocap_pos[0] = 0.13;
      data->mocap_pos[1] = -0.07;
      data->mocap_pos[2] = 1.1;
      data->mocap_quat[0] = q_WB.w();
      data->mocap_quat[1] = q_WB.x();
      data->mocap_quat[2] = q_WB.y();
      data->mocap_quat[3] = q_WB.z();
      mj_forward(model.model(), data);
      views.push_back({renderer.Render(), OpticalCameraPose(model, camera)});
    }
  }
  return views;
}

class BoxRoomMapTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { views_ = new std::vector<View>(RenderViews()); }
  static void TearDownTestSuite() { delete views_; }
  static std::vector<View>* views_;
};
std::vector<View>* BoxRoomMapTest::views_ = nullptr;

TEST_F(BoxRoomMapTest, TruePosesAndNoiseFreeDepthGiveAMapWithinHalfAVoxel) {
  OccupancyMap map(kVoxelM, 6.0);
  for (const View& view : *views_) map.InsertDepth(view.frame.depth, view.frame.intrinsics, view.X_WC);
  // 1 cm samples: a voxel centre is at most 1.5 cm from its face along the normal and
  // 0.7 cm (half the sample diagonal) from the nearest sample along it, 1.7 cm in all; a
  // corner voxel adds the other faces' offsets, sqrt(1.5^2 + 1.5^2 + 0.5^2) = 2.2 cm.
  const std::vector<Eigen::Vector3d> truth = TrueSurface(0.01);
  const MapComparison c = CompareMaps(map.OccupiedCentres_W(), truth, kVoxelM);
  const MapMetrics& m = c.metrics;
  std::printf("box room: %zu voxels; accuracy mean %.4f m, max %.4f m; completeness median "
              "%.4f m, %.1f %% within 2 voxels\n",
              m.estimate_voxels, m.accuracy.mean_m, m.accuracy.max_m, m.completeness.median_m,
              100.0 * m.completeness.within_2_voxels);
  ASSERT_GT(m.estimate_voxels, 5000u);
  EXPECT_LE(m.accuracy.max_m, 0.5 * kVoxelM);
  EXPECT_DOUBLE_EQ(m.accuracy.within_2_voxels, 1.0);
  // Completeness: a surface point is at most half a voxel diagonal (4.3 cm) from the centre of
  // its voxel, so every seen point lies within 2 voxels. The 24 views leave only parts of the
  // floor and ceiling unseen (below and above the +/- 65 deg the views reach).
  EXPECT_LE(m.completeness.median_m, 0.5 * std::sqrt(3.0) * kVoxelM);
  EXPECT_GT(m.completeness.within_2_voxels, 0.8);
}

TEST_F(BoxRoomMapTest, APoseErrorShowsUpAsMapError) {
  // The same depth at poses 20 cm off along W x: the walls facing x move by 20 cm.
  OccupancyMap map(kVoxelM, 6.0);
  const Eigen::Isometry3d offset(Eigen::Translation3d(0.2, 0.0, 0.0));
  for (const View& view : *views_) {
    map.InsertDepth(view.frame.depth, view.frame.intrinsics, offset * view.X_WC);
  }
  const MapMetrics m = CompareMaps(map.OccupiedCentres_W(), TrueSurface(0.01), kVoxelM).metrics;
  EXPECT_GT(m.accuracy.p90_m, 0.15);
  EXPECT_LT(m.accuracy.within_2_voxels, 0.9);
}

}  // namespace
}  // namespace dve::mapping
