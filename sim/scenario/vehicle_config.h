#pragma once

#include <Eigen/Core>
#include <string>

#include "estimator/core/config.h"

namespace dve {

/// Where the vehicle starts: at rest, level, rotors at hover thrust.
struct InitialStateConfig {
  Eigen::Vector3d position = Eigen::Vector3d(0.0, 0.0, 1.0);  ///< p_WB at t = 0 [m]
  double yaw_deg = 0.0;                                       ///< heading at t = 0 [deg]

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("position", position);
    a.Field("yaw_deg", yaw_deg);
  }
  void Validate() const;
};

/// The vehicle and the world it flies in, by MJCF file (paths relative to the working
/// directory, the repository root for `dve run`).
struct VehicleConfig {
  std::string model = "models/hexarotor.xml";  ///< vehicle MJCF (models/README.md contract)
  std::string world;                           ///< world MJCF; empty: empty space, no floor

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("model", model);
    a.Field("world", world);
  }
  void Validate() const;
};

}  // namespace dve
