// End to end, render to photons: dimming the scene by its lights, by the scenario's light scale
// or by the camera's illuminance scale gives the same photons.
#include "sim/render/onboard_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <opencv2/core.hpp>

#include "sim/render/lighting.h"
#include "sim/sensors/low_light_camera.h"

namespace dve {
namespace {

// Mean photo-electrons per value above the dark frame, from the raw image, and its standard
// error (shot and read noise of the mean over every value).
struct Signal {
  double electrons = 0.0;
  double standard_error = 0.0;
};

Signal MeasuredSignal(const LowLightCamera& camera, const cv::Mat& render, RandomStream& stream) {
  const CameraNoiseConfig& c = camera.config();
  const cv::Mat raw = camera.Apply(render, stream).raw_dn.reshape(1);
  cv::Scalar mean, stddev;
  cv::meanStdDev(raw, mean, stddev);
  const double gain = c.system_gain_dn_per_e();
  const double dark_dn = PredictEmva(c, 0.0).mean_dn;
  return {(mean[0] - dark_dn) / gain, stddev[0] / gain / std::sqrt(double(raw.total()))};
}

// What the photons should give: the nominal render's values times `factor`, in electrons.
double ExpectedElectrons(const CameraNoiseConfig& c, const cv::Mat& nominal_render, double factor) {
  return c.quantum_efficiency * PhotonsPerPixel(c, cv::mean(nominal_render.reshape(1))[0] / 255.0) *
         factor;
}

TEST(OnboardCameraTest, SamePhotonsWhicheverKnobDimsTheScene) {
  cv::setNumThreads(1);
  Scenario scenario;  // the dark room from its start pose, four ceiling lights
  Plant plant = LoadPlantAtStart(scenario);
  OnboardCamera camera(plant, scenario.render, scenario.world.lighting);
  const cv::Mat nominal = camera.Render().color;
  const CameraNoiseConfig config;
  RandomStream stream(3, "camera");
  for (const double s : {0.3, 0.1, 0.02}) {
    const double expected = ExpectedElectrons(config, nominal, s);
    // 1. The scenario's light scale: left out of the render, put into photons.
    LightingConfig dimmed = scenario.world.lighting;
    dimmed.light_scale = s;
    camera.SetLighting(dimmed);
    EXPECT_DOUBLE_EQ(camera.light_level(), s);
    const Signal by_light_scale =
        MeasuredSignal(LowLightCamera(config, camera.light_level()), camera.Render().color, stream);
    // 2. The camera's illuminance scale, on the nominal render.
    CameraNoiseConfig darker = config;
    darker.illuminance_scale = s;
    const Signal by_illuminance = MeasuredSignal(LowLightCamera(darker), nominal, stream);
    // 3. Every light of the model at scale s: dimmed in the render itself, which MuJoCo's
    // lighting makes linear in the light, rounded to 8 bits.
    LightingConfig each_light = scenario.world.lighting;
    for (const std::string& name : LightingControl(plant.mujoco().model()).LightNames()) {
      each_light.lights.push_back({name, s});
    }
    camera.SetLighting(each_light);
    ASSERT_DOUBLE_EQ(camera.light_level(), 1.0);
    const Signal by_each_light = MeasuredSignal(LowLightCamera(config), camera.Render().color, stream);
    std::printf("light %.2f: expected %.4f e-, light scale %.4f, illuminance %.4f, each light %.4f "
                "(+- %.4f)\n", s, expected, by_light_scale.electrons, by_illuminance.electrons,
                by_each_light.electrons, by_illuminance.standard_error);
    // Shot and read noise of a mean over 921600 values: 5 standard errors. The third is
    // rendered dimmed, so its rounding to whole codes moves it by up to half a code on
    // average, 0.5 / 255 of the white signal (1.06 e-); measured, it also sits 2-3 % high,
    // as the few highlights that the nominal render clips at 255 are not clipped dimmed.
    const double noise = 5.0 * by_illuminance.standard_error;
    const double rounding = 0.5 / 255.0 * config.quantum_efficiency * PhotonsPerPixel(config, 1.0);
    EXPECT_NEAR(by_light_scale.electrons, expected, noise) << "light " << s;
    EXPECT_NEAR(by_illuminance.electrons, expected, noise) << "light " << s;
    EXPECT_NEAR(by_each_light.electrons, expected, noise + rounding) << "light " << s;
  }
}

TEST(OnboardCameraTest, LightingErrorsNameTheWorldLightingKey) {
  Scenario scenario;
  Plant plant = LoadPlantAtStart(scenario);
  LightingConfig bad;
  bad.lights = {{"no_such_light", 0.5}};
  try {
    OnboardCamera camera(plant, scenario.render, bad);
    FAIL() << "an unknown light was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key_path(), "world.lighting.lights[0].name");
  }
}

}  // namespace
}  // namespace dve
