#include "sim/render/lighting.h"

#include "estimator/core/config.h"

namespace dve {

LightingControl::LightingControl(mjModel* model) : model_(model), nominal_(model->nlight) {
  for (int i = 0; i < model_->nlight; ++i) {
    Nominal& n = nominal_[i];
    for (int k = 0; k < 3; ++k) {
      n.ambient[k] = model_->light_ambient[3 * i + k];
      n.diffuse[k] = model_->light_diffuse[3 * i + k];
      n.specular[k] = model_->light_specular[3 * i + k];
    }
    n.active = model_->light_active[i];
    n.cutoff = model_->light_cutoff[i];
    n.exponent = model_->light_exponent[i];
  }
}

std::vector<std::string> LightingControl::LightNames() const {
  std::vector<std::string> names;
  for (int i = 0; i < model_->nlight; ++i) {
    const char* name = mj_id2name(model_, mjOBJ_LIGHT, i);
    names.emplace_back(name != nullptr ? name : "(unnamed " + std::to_string(i) + ")");
  }
  return names;
}

void LightingControl::Apply(const LightingConfig& config) {
  std::vector<double> scale(model_->nlight, config.light_scale);
  for (std::size_t j = 0; j < config.lights.size(); ++j) {
    const LightOverride& o = config.lights[j];
    const int id = mj_name2id(model_, mjOBJ_LIGHT, o.name.c_str());
    if (id < 0) {
      std::string known;
      for (const std::string& name : LightNames()) known += (known.empty() ? "" : ", ") + name;
      throw ConfigError("lights[" + std::to_string(j) + "].name",
                        "no light '" + o.name + "' in the model (lights: " + known + ")");
    }
    scale[id] *= o.scale;
  }

  const int onboard = mj_name2id(model_, mjOBJ_LIGHT, kOnboardLight);
  if (config.onboard_light.enabled && onboard < 0) {
    throw ConfigError("onboard_light.enabled",
                      std::string("the vehicle model has no light '") + kOnboardLight + "'");
  }

  for (int i = 0; i < model_->nlight; ++i) {
    const Nominal& n = nominal_[i];
    double s = scale[i];
    model_->light_active[i] = n.active;
    model_->light_cutoff[i] = n.cutoff;
    model_->light_exponent[i] = n.exponent;
    float diffuse[3] = {n.diffuse[0], n.diffuse[1], n.diffuse[2]};
    if (i == onboard) {
      model_->light_active[i] = config.onboard_light.enabled;
      model_->light_cutoff[i] = static_cast<float>(config.onboard_light.cutoff_deg);
      model_->light_exponent[i] = static_cast<float>(config.onboard_light.exponent);
      for (float& c : diffuse) c = static_cast<float>(config.onboard_light.intensity);
    }
    for (int k = 0; k < 3; ++k) {
      model_->light_ambient[3 * i + k] = static_cast<float>(n.ambient[k] * s);
      model_->light_diffuse[3 * i + k] = static_cast<float>(diffuse[k] * s);
      model_->light_specular[3 * i + k] = static_cast<float>(n.specular[k] * s);
    }
  }

  // The headlight carries both the camera light and the scene-wide ambient term.
  auto& head = model_->vis.headlight;
  const float ambient = static_cast<float>(config.ambient * config.light_scale);
  const float diffuse = static_cast<float>(config.headlight * config.light_scale);
  for (int k = 0; k < 3; ++k) {
    head.ambient[k] = ambient;
    head.diffuse[k] = diffuse;
    head.specular[k] = 0.0f;
  }
  // Always on, if only at zero intensity: with no light at all in the scene MuJoCo draws
  // unlit, which would make a pitch-dark scenario grey.
  head.active = 1;
}

}  // namespace dve
