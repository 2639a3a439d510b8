#pragma once

#include <cstdint>
#include <string>

#include "estimator/core/config.h"
#include "sim/scenario/control_config.h"
#include "estimator/estimator_config.h"
#include "sim/scenario/camera_noise_config.h"
#include "sim/scenario/camera_timing_config.h"
#include "sim/scenario/depth_noise_config.h"
#include "sim/scenario/imu_config.h"
#include "sim/scenario/outcome_config.h"
#include "sim/scenario/mapping_config.h"
#include "sim/scenario/pass_criteria_config.h"
#include "sim/scenario/rates_config.h"
#include "sim/scenario/reference_config.h"
#include "sim/scenario/render_config.h"
#include "sim/scenario/world_config.h"

namespace dve {

/// The sensors carried by the vehicle (or by hand).
struct SensorsConfig {
  ImuConfig imu;
  CameraNoiseConfig camera;  ///< low-light model of the colour camera
  CameraTimingConfig camera_timing;  ///< exposure in time (blur, rolling shutter), stamps, drops
  DepthNoiseConfig depth;    ///< D435 depth model

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("imu", imu);
    a.Field("camera", camera);
    a.Field("camera_timing", camera_timing);
    a.Field("depth", depth);
  }
  void Validate() const;
};

/// One scenario: everything a run needs, and nothing it does not. Loaded from YAML by
/// sim/scenario/scenario_yaml.h; every run writes the resolved scenario beside its results.
struct Scenario {
  std::string name = "unnamed";  ///< identifier: lower case letters, digits and '_'
  std::string description;       ///< free text for people
  std::uint64_t seed = 1;        ///< root seed of every random stream of the run
  double duration_s = 30.0;      ///< simulated time [s]
  RatesConfig rates;
  WorldConfig world;
  RenderConfig render;
  SensorsConfig sensors;
  ControlConfig control;
  ReferenceConfig reference;
  PassCriteriaConfig pass_criteria;
  OutcomeConfig outcome;
  EstimatorConfig estimator;
  MappingConfig mapping;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name);
    a.Field("description", description);
    a.Field("seed", seed);
    a.Field("duration_s", duration_s);
    a.Field("rates", rates);
    a.Field("world", world);
    a.Field("render", render);
    a.Field("sensors", sensors);
    a.Field("control", control);
    a.Field("reference", reference);
    a.Field("pass_criteria", pass_criteria);
    a.Field("outcome", outcome);
    a.Field("estimator", estimator);
    a.Field("mapping", mapping);
  }
  void Validate() const;
};

}  // namespace dve
