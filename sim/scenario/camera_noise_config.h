#pragma once

#include <string>

#include "estimator/core/config.h"

namespace dve {

/// Low-light model of the colour camera (EMVA 1288 linear model), applied to a rendered image.
///
/// The render is taken as the scene's relative radiance, linear in the light: MuJoCo's lighting
/// is a sum over lights of colour times light, so a render value c in [0, 255] gives
/// c / 255 * light_level * illuminance_scale * white_photon_rate_per_s * exposure_s photons per
/// pixel, where light_level is world.lighting.light_scale (taken out of the render so that the
/// 8-bit render keeps its dark end, OnboardCamera). Whichever knob dims the scene, a light's
/// scale, light_scale or illuminance_scale, the same factor gives the same photons. The
/// sensor turns them into electrons (quantum efficiency, Poisson shot noise), adds dark current
/// (Poisson) and read noise (Gaussian), clips at the full well, converts with the system gain
/// conversion_gain_dn_per_e * analog_gain, adds the black level and quantises with an
/// adc_bits-bit ADC. The image the estimator sees subtracts the black level and applies the
/// output curve (output_gamma) to the raw signal at the ADC's depth, then rounds to 8 bits: with
/// 12 bits the steepest part of the sRGB curve (12.92 near black) still maps one DN to under
/// one output code, so no code near black is left empty.
///
/// Defaults: a preset for the D435 colour imager (OmniVision OV2740, 1.4 um pixels). Intel and
/// OmniVision publish no EMVA 1288 sheet for it, so every sensor constant below is an
/// ASSUMPTION within the range typical of small-pixel CMOS sensors (research notes, section 5);
/// the exposure and gain stand for a camera that has run its auto-exposure up in a dark room.
struct CameraNoiseConfig {
  /// Darkness knob: scales the scene's light (1 = as rendered, 0.01 = a hundred times darker).
  double illuminance_scale = 1.0;
  double exposure_s = 0.03;  ///< exposure time [s] (assumption: 30 fps stream, full frame time)
  /// Photons per second reaching one pixel for a white render (c = 255) at illuminance_scale 1.
  /// Assumption, chosen so that white at scale 1 reads about 249 of 255 in 8-bit terms with the
  /// preset's gain and exposure: 30000 * 0.6 * 0.03 = 540 e-, (64 + 540 * 7.28) / 16 = 250.
  double white_photon_rate_per_s = 30000.0;
  double quantum_efficiency = 0.6;       ///< eta, electrons per photon (assumption)
  double full_well_e = 4500.0;           ///< saturation capacity [e-] (assumption, 1.4 um pixel)
  double read_noise_e = 2.5;             ///< temporal dark noise sigma_d0 [e-] (assumption)
  double dark_current_e_per_s = 20.0;    ///< mu_I at room temperature [e-/s] (assumption)
  /// System gain at analog gain 1 [DN/e-]: the full well fills the 12-bit range (assumption).
  double conversion_gain_dn_per_e = 4095.0 / 4500.0;
  double analog_gain = 8.0;              ///< analog gain (assumption: dark-room auto gain)
  double black_level_dn = 64.0;          ///< ADC offset added before quantisation [DN] (assumption)
  int adc_bits = 12;                     ///< ADC resolution [bits] (assumption)
  /// Encoding of the output image: "srgb" (the D435 colour stream) or "linear" (raw DN scaled
  /// to 8 bits).
  std::string output_gamma = "srgb";

  /// Overall system gain K [DN/e-].
  double system_gain_dn_per_e() const { return conversion_gain_dn_per_e * analog_gain; }
  /// Largest ADC code [DN].
  int adc_max_dn() const { return (1 << adc_bits) - 1; }

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("illuminance_scale", illuminance_scale);
    a.Field("exposure_s", exposure_s);
    a.Field("white_photon_rate_per_s", white_photon_rate_per_s);
    a.Field("quantum_efficiency", quantum_efficiency);
    a.Field("full_well_e", full_well_e);
    a.Field("read_noise_e", read_noise_e);
    a.Field("dark_current_e_per_s", dark_current_e_per_s);
    a.Field("conversion_gain_dn_per_e", conversion_gain_dn_per_e);
    a.Field("analog_gain", analog_gain);
    a.Field("black_level_dn", black_level_dn);
    a.Field("adc_bits", adc_bits);
    a.Field("output_gamma", output_gamma);
  }
  void Validate() const;
};

}  // namespace dve
