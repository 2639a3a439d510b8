#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sim/scenario/scenario_config.h"

/// The estimator's assumed sensor model, filled from the sensors the scenario simulates.
///
/// The estimator needs the D435's stereo constants (its depth score and its depth noise), the
/// IMU's noise densities, how far its biases and its tilt may start from zero, and the camera's
/// shutter. They are the simulated sensors' own values unless a scenario sets an estimator key
/// on purpose: then the estimator believes another sensor than the one it gets
/// (mis-specification, one key a study can sweep). The resolved scenario holds both,
/// sensors.* (true) and estimator.* (assumed).
namespace dve {

/// One estimator key and the sensor key whose value it takes (dotted paths from the root), or
/// the sensor keys it is computed from.
struct AssumedSensorKey {
  const char* estimator_key;
  const char* sensor_key;
};

/// Every estimator key filled from a sensor key.
const std::vector<AssumedSensorKey>& AssumedSensorKeys();

/// Copies each sensor value into its estimator key where `given(estimator_key)` is false.
void FillAssumedSensorModel(Scenario& scenario,
                            const std::function<bool(const std::string&)>& given);

}  // namespace dve
