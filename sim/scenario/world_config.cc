#include "sim/scenario/world_config.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "sim/scenario/render_config.h"

namespace dve {
namespace {

void RequireModelFile(const std::string& key, const std::string& path) {
  if (path.empty()) throw ConfigError(key, "must name an MJCF file");
  const std::string resolved = ResolveRepositoryPath(path);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(resolved, ec)) {
    throw ConfigError(key, "file '" + path + "' not found (resolved to '" + resolved +
                               "'; relative paths are relative to the repository root)");
  }
}

}  // namespace

std::string RepositoryRoot() {
  const char* root = std::getenv("DVE_REPOSITORY_ROOT");
  return root != nullptr && *root != '\0' ? root : DVE_REPOSITORY_ROOT;
}

std::string ResolveRepositoryPath(const std::string& path) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(RepositoryRoot()) / path).lexically_normal().string();
}

void LightOverride::Validate() const {
  if (name.empty()) throw ConfigError("name", "must name a light of the model");
  RequireInRange("scale", scale, 0.0, 100.0);
}

void OnboardLightConfig::Validate() const {
  RequireInRange("intensity", intensity, 0.0, 100.0);
  RequireInRange("cutoff_deg", cutoff_deg, 1.0, 90.0);
  RequireInRange("exponent", exponent, 0.0, 128.0);  // OpenGL's GL_SPOT_EXPONENT range
}

void LightingConfig::Validate() const {
  RequireInRange("light_scale", light_scale, 0.0, 100.0);
  RequireInRange("headlight", headlight, 0.0, 1.0);
  RequireInRange("ambient", ambient, 0.0, 1.0);
  std::set<std::string> names;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const std::string key = "lights[" + std::to_string(i) + "]";
    ValidateNested(key, lights[i]);
    if (!names.insert(lights[i].name).second) {
      throw ConfigError(key + ".name", "light '" + lights[i].name + "' is listed twice");
    }
  }
  ValidateNested("onboard_light", onboard_light);
}

void UniformRange::Validate() const {
  RequireFinite("min", min);
  RequireFinite("max", max);
  if (min > max) {
    throw ConfigError("max", "must be >= min (" + FormatValue(min) + "), got " + FormatValue(max));
  }
}

void UniformRange::Require(const std::string& key, double lowest, double highest) const {
  RequireInRange(key + ".min", min, lowest, highest);
  RequireInRange(key + ".max", max, lowest, highest);
  ValidateNested(key, *this);
}

void CountRange::Validate() const {
  if (min > max) {
    throw ConfigError("max", "must be >= min (" + std::to_string(min) + "), got " +
                                 std::to_string(max));
  }
}

void CountRange::Require(const std::string& key, int lowest, int highest) const {
  RequireInRange(key + ".min", min, lowest, highest);
  RequireInRange(key + ".max", max, lowest, highest);
  ValidateNested(key, *this);
}

void RoomGeneratorConfig::Validate() const {
  length_m.Require("length_m", 2.0, 50.0);
  width_m.Require("width_m", 2.0, 50.0);
  height_m.Require("height_m", 2.0, 10.0);
  furniture.Require("furniture", 0, 64);
  // OpenGL's fixed-function pipeline draws 8 lights; the headlight and the onboard spot take two.
  lights.Require("lights", 1, 6);
  light_intensity.Require("light_intensity", 0.0, 10.0);
  texture_contrast.Require("texture_contrast", 0.0, 1.0);
  RequireInRange("path_clearance_m", path_clearance_m, 0.0, 5.0);
}

void WorldConfig::Validate() const {
  // With the generator on, world.model is unused: the room is drawn per run.
  if (!generator.enabled) RequireModelFile("model", model);
  RequireModelFile("vehicle", vehicle);
  for (std::size_t k = 0; k < props.size(); ++k) {
    RequireModelFile("props[" + std::to_string(k) + "]", props[k]);
  }
  for (int k = 0; k < 3; ++k) RequireFinite("start_p_WB", start_p_WB[k]);
  RequireInRange("start_yaw_deg", start_yaw_deg, -360.0, 360.0);
  ValidateNested("lighting", lighting);
  ValidateNested("generator", generator);
}

void RenderConfig::Validate() const {
  if (camera.empty()) throw ConfigError("camera", "must name an MJCF camera");
  RequireInRange("width_px", width_px, 16, 4096);
  RequireInRange("height_px", height_px, 16, 4096);
  RequireInRange("fov_y_deg", fov_y_deg, 1.0, 170.0);
  RequireInRange("camera_pitch_deg", camera_pitch_deg, -90.0, 90.0);
  RequireInRange("near_m", near_m, 1e-4, 10.0);
  if (!(far_m > near_m)) {
    throw ConfigError("far_m", "must be > near_m (" + FormatValue(near_m) + "), got " +
                                   FormatValue(far_m));
  }
  RequireInRange("far_m", far_m, near_m, 1e4);
}

std::vector<std::string> WorldModelFiles(const WorldConfig& world) {
  if (world.generator.enabled) {
    throw ConfigError("world.generator", "the room is generated into a run or export folder; "
                                         "this command does not write one");
  }
  std::vector<std::string> files{ResolveRepositoryPath(world.model)};
  for (const std::string& prop : world.props) files.push_back(ResolveRepositoryPath(prop));
  files.push_back(ResolveRepositoryPath(world.vehicle));
  return files;
}

}  // namespace dve
