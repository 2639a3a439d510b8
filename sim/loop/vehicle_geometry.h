#pragma once

#include "sim/control/mixer.h"
#include "sim/physics/plant.h"

namespace dve {

/// The rigid-body facts of the plant's vehicle that the attitude loop and mixer need: mass,
/// inertia about the centre of mass in B, and per rotor its site position and thrust axis in B,
/// reaction torque per newton (the actuator gear) and thrust range, read from the loaded
/// MuJoCo model (models/README.md vehicle contract).
MultirotorGeometry VehicleGeometry(const Plant& plant);

}  // namespace dve
