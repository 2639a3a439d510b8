#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "sim/scenario/world_config.h"

/// Lighting control: applies a scenario's LightingConfig to a loaded model by rewriting its
/// light colours (and headlight) from the values the model was loaded with, so applying is
/// idempotent and any configuration can follow any other.
namespace dve {

class LightingControl {
 public:
  /// Name of the vehicle's optional onboard spot light (models/README.md).
  static constexpr const char* kOnboardLight = "onboard_spot";

  /// Records the model's own light colours. `model` must outlive this object.
  explicit LightingControl(mjModel* model);

  /// Sets every light from the nominal values: colour = nominal * light_scale * override;
  /// the headlight gets `headlight` as diffuse and `ambient` as ambient (both times
  /// light_scale; the headlight stays on even at zero intensity, because MuJoCo draws a scene
  /// with no light unlit); the onboard light follows onboard_light. Throws ConfigError (key relative to
  /// the lighting section) for an override naming no light of the model, or an onboard light
  /// enabled on a vehicle that has none.
  void Apply(const LightingConfig& config);

  /// Names of the model's lights, for messages.
  std::vector<std::string> LightNames() const;

 private:
  struct Nominal {
    float ambient[3], diffuse[3], specular[3];
    mjtByte active;
    float cutoff, exponent;
  };
  mjModel* model_;
  std::vector<Nominal> nominal_;
};

}  // namespace dve
