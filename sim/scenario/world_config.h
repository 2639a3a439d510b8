#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "estimator/core/config.h"

namespace dve {

/// Scales one light of the world or vehicle model, found by its MJCF name.
struct LightOverride {
  std::string name;    ///< MJCF light name
  double scale = 1.0;  ///< multiplies the light's ambient, diffuse and specular (after light_scale)

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name);
    a.Field("scale", scale);
  }
  void Validate() const;
};

/// The spot light beside the vehicle's camera (light "onboard_spot" of the vehicle model).
struct OnboardLightConfig {
  bool enabled = false;     ///< off by default: the paper's flights carry no light
  double intensity = 1.0;   ///< diffuse intensity, 1 = white at full power [0..]
  double cutoff_deg = 35.0; ///< half-angle of the cone [deg]
  double exponent = 8.0;    ///< fall-off towards the cone's edge (OpenGL spot exponent)

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("enabled", enabled);
    a.Field("intensity", intensity);
    a.Field("cutoff_deg", cutoff_deg);
    a.Field("exponent", exponent);
  }
  void Validate() const;
};

/// How much light there is. Intensities are OpenGL fixed-function light colours (grey levels,
/// 1 = full white).
struct LightingConfig {
  /// Multiplies every light: the model's, the headlight, the ambient and the onboard light.
  /// 1 = as modelled, 0 = black.
  double light_scale = 1.0;
  double headlight = 0.0;  ///< diffuse intensity of a light at the camera (MuJoCo headlight)
  double ambient = 0.0;    ///< uniform ambient intensity over the whole scene
  std::vector<LightOverride> lights;  ///< per-light scales by name
  OnboardLightConfig onboard_light;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("light_scale", light_scale);
    a.Field("headlight", headlight);
    a.Field("ambient", ambient);
    a.Field("lights", lights);
    a.Field("onboard_light", onboard_light);
  }
  void Validate() const;
};

/// A closed interval a generator draws uniformly from.
struct UniformRange {
  double min = 0.0;
  double max = 0.0;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("min", min);
    a.Field("max", max);
  }
  void Validate() const;  ///< min <= max, both finite
  /// Validates as `key`, and both ends within [lowest, highest].
  void Require(const std::string& key, double lowest, double highest) const;
};

/// A closed interval of counts a generator draws uniformly from.
struct CountRange {
  int min = 0;
  int max = 0;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("min", min);
    a.Field("max", max);
  }
  void Validate() const;  ///< min <= max
  /// Validates as `key`, and both ends within [lowest, highest].
  void Require(const std::string& key, int lowest, int highest) const;
};

/// A dark room drawn from its own seed (sim/world/room_generator.h): an axis-aligned box
/// centred on the path the scenario follows, furniture (boxes, crates, tables, shelves) kept
/// clear of the walls, of each other and of that path, procedural wall and floor textures and
/// ceiling lights named light_1, light_2, ... (world.lighting.lights scales them by name).
/// When enabled it replaces world.model.
struct RoomGeneratorConfig {
  bool enabled = false;
  /// The room's seed, apart from the run's: a noise study over seeds stays in one room, and a
  /// sweep over this key visits rooms.
  std::uint64_t seed = 1;
  /// Inner extents along x_W and y_W [m], around the paper's 7.6 x 5 m room: the smallest
  /// holds its rectangle flight and its hand-held loop with the default clearance.
  UniformRange length_m{7.0, 10.0};
  UniformRange width_m{5.0, 7.5};
  UniformRange height_m{2.4, 3.2};  ///< floor to ceiling [m]
  CountRange furniture{6, 12};      ///< pieces to place; as many as fit are placed
  CountRange lights{2, 6};          ///< ceiling lights
  UniformRange light_intensity{0.4, 1.5};  ///< diffuse grey level of each ceiling light
  /// Grey-level difference between the two colours of each wall and floor texture [0..1]:
  /// low is textureless, high is strong visual texture.
  UniformRange texture_contrast{0.1, 0.6};
  /// Least horizontal distance from furniture and walls to the path [m] (the vehicle's
  /// radius plus a margin for tracking error).
  double path_clearance_m = 0.7;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("enabled", enabled);
    a.Field("seed", seed);
    a.Field("length_m", length_m);
    a.Field("width_m", width_m);
    a.Field("height_m", height_m);
    a.Field("furniture", furniture);
    a.Field("lights", lights);
    a.Field("light_intensity", light_intensity);
    a.Field("texture_contrast", texture_contrast);
    a.Field("path_clearance_m", path_clearance_m);
  }
  void Validate() const;
};

/// Where the run takes place: the MJCF world and vehicle, the start pose and the light.
/// Relative model paths are resolved against the repository root (ResolveRepositoryPath).
struct WorldConfig {
  std::string model = "models/dark_room.xml";     ///< world MJCF
  std::string vehicle = "models/hexarotor.xml";   ///< vehicle MJCF (models/README.md contract)
  /// Further MJCF files composed into the world, each loadable on its own: props a scenario
  /// adds to a shared world (furniture, clutter) without a copy of the world file.
  std::vector<std::string> props;
  Eigen::Vector3d start_p_WB{0.0, 0.0, 1.2};      ///< start position of B in W [m]
  double start_yaw_deg = 0.0;                     ///< start heading about W's z [deg]
  LightingConfig lighting;
  RoomGeneratorConfig generator;                  ///< when enabled, the world model is drawn

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("model", model);
    a.Field("vehicle", vehicle);
    a.Field("props", props);
    a.Field("start_p_WB", start_p_WB);
    a.Field("start_yaw_deg", start_yaw_deg);
    a.Field("lighting", lighting);
    a.Field("generator", generator);
  }
  void Validate() const;
};

/// The repository root that relative paths in scenarios are resolved against: the environment
/// variable DVE_REPOSITORY_ROOT when set, else the source folder this build was configured from.
std::string RepositoryRoot();

/// `path` unchanged when absolute, else RepositoryRoot()/path.
std::string ResolveRepositoryPath(const std::string& path);

/// The files to compose for a world, resolved: the world model, its props, then the vehicle.
/// Throws ConfigError for an enabled generator: its room must be written first
/// (WithGeneratedRoom in sim/world/room_generator.h), which points world.model at it.
std::vector<std::string> WorldModelFiles(const WorldConfig& world);

}  // namespace dve
