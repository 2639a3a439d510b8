#pragma once

#include <string>

#include "estimator/core/config.h"

namespace dve {

/// How the onboard RGB-D camera is rendered (sim/render/renderer.h). Defaults: the D435 colour
/// stream at 640 x 480 with fx = fy = 615 px (fov_y_deg = 2 atan(240 / 615)), no shadows.
/// Square pixels and a centred principal point (all MuJoCo 2.2.2 can model).
struct RenderConfig {
  std::string camera = "d435";   ///< MJCF camera to render from
  int width_px = 640;            ///< image width [px]
  int height_px = 480;           ///< image height [px]
  double fov_y_deg = 42.64;      ///< vertical field of view [deg]; fx = fy = (h/2) / tan(fov/2)
  double camera_pitch_deg = 0.0; ///< tilt of the camera mount about body y, positive down [deg]
  double near_m = 0.05;          ///< near clip plane [m]; also bounds depth quantisation
  double far_m = 50.0;           ///< far clip plane [m]; nothing beyond it is drawn (depth 0)
  bool shadows = false;          ///< shadow-casting lights (about 1.7x the cost on llvmpipe)
  bool show_vehicle = false;     ///< draw the vehicle's own geoms (geom group 3)

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("camera", camera);
    a.Field("width_px", width_px);
    a.Field("height_px", height_px);
    a.Field("fov_y_deg", fov_y_deg);
    a.Field("camera_pitch_deg", camera_pitch_deg);
    a.Field("near_m", near_m);
    a.Field("far_m", far_m);
    a.Field("shadows", shadows);
    a.Field("show_vehicle", show_vehicle);
  }
  void Validate() const;
};

}  // namespace dve
