#pragma once

#include <string>

#include "estimator/core/config.h"

namespace dve {

/// Low-light model of the colour camera (EMVA 1288 linear model), applied to a rendered image.
///
/// The render is taken as the scene's relative radiance: a linear render value L in [0, 1]
/// gives L * illuminance_scale * white_photon_rate_per_s * exposure_s photons per pixel. The
/// sensor turns them into electrons (quantum efficiency, Poisson shot noise), adds dark current
/// (Poisson) and read noise (Gaussian), clips at the full well, converts with the system gain
/// conversion_gain_dn_per_e * analog_gain, adds the black level and quantises with an
/// adc_bits-bit ADC. The image the estimator sees subtracts the black level and is gamma-encoded
/// to 8 bits (output_gamma).
///
/// Defaults: a preset for the D435 colour imager (OmniVision OV2740, 1.4 um pixels). Intel and
/// OmniVision publish no EMVA 1288 sheet for it, so every sensor constant below is an
/// ASSUMPTION within the range typical of small-pixel CMOS sensors (research notes, section 5);
/// the exposure and gain stand for a camera that has run its auto-exposure up in a dark room.
struct CameraNoiseConfig {
  /// Darkness knob: scales the scene's light (1 = as rendered, 0.01 = a hundred times darker).
  double illuminance_scale = 1.0;
  double exposure_s = 0.03;  ///< exposure time [s] (assumption: 30 fps stream, full frame time)
  /// Photons per second reaching one pixel for a white render (L = 1) at illuminance_scale 1.
  /// Assumption, chosen so that white at scale 1 reads about 249 of 255 DN with the preset's
  /// gain and exposure: 30000 * 0.6 * 0.03 = 540 e-, 4 + 540 * 0.4533 = 249 DN.
  double white_photon_rate_per_s = 30000.0;
  double quantum_efficiency = 0.6;       ///< eta, electrons per photon (assumption)
  double full_well_e = 4500.0;           ///< saturation capacity [e-] (assumption, 1.4 um pixel)
  double read_noise_e = 2.5;             ///< temporal dark noise sigma_d0 [e-] (assumption)
  double dark_current_e_per_s = 20.0;    ///< mu_I at room temperature [e-/s] (assumption)
  /// System gain at analog gain 1 [DN/e-]: the full well fills the 8-bit range (assumption).
  double conversion_gain_dn_per_e = 255.0 / 4500.0;
  double analog_gain = 8.0;              ///< analog gain (assumption: dark-room auto gain)
  double black_level_dn = 4.0;           ///< ADC offset added before quantisation [DN] (assumption)
  int adc_bits = 8;                      ///< ADC resolution [bits]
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
