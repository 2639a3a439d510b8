#pragma once

#include <Eigen/Core>
#include <string>

#include "estimator/core/config.h"

namespace dve {

/// The simulated body: which MJCF model, and where it starts.
struct InitialStateConfig {
  Eigen::Vector3d position = Eigen::Vector3d(0.0, 0.0, 1.0);  ///< p_WB at t = 0 [m]
  double yaw_deg = 0.0;                                       ///< heading at t = 0 [deg]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();         ///< v_WB_W at t = 0 [m/s]

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("position", position);
    a.Field("yaw_deg", yaw_deg);
    a.Field("velocity", velocity);
  }
  void Validate() const;
};

/// The vehicle model, by its MJCF file (path relative to the working directory).
struct VehicleConfig {
  std::string model = "models/hexarotor.xml";

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("model", model);
  }
  void Validate() const;
};

}  // namespace dve
