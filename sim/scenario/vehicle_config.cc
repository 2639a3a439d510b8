#include "sim/scenario/vehicle_config.h"

namespace dve {

void InitialStateConfig::Validate() const {
  for (int i = 0; i < 3; ++i) {
    RequireFinite("position[" + std::to_string(i) + "]", position[i]);
  }
  RequireFinite("yaw_deg", yaw_deg);
}

void VehicleConfig::Validate() const {
  if (model.empty()) throw ConfigError("model", "must name an MJCF file");
}

}  // namespace dve
