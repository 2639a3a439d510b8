#include "sim/scenario/camera_noise_config.h"

namespace dve {

void CameraNoiseConfig::Validate() const {
  RequireInRange("illuminance_scale", illuminance_scale, 0.0, 1e6);
  RequireInRange("exposure_s", exposure_s, 1e-6, 10.0);
  RequireAtLeast("white_photon_rate_per_s", white_photon_rate_per_s, 0.0);
  RequireInRange("quantum_efficiency", quantum_efficiency, 0.0, 1.0);
  RequireInRange("full_well_e", full_well_e, 1.0, 1e7);
  RequireInRange("read_noise_e", read_noise_e, 0.0, 1e4);
  RequireAtLeast("dark_current_e_per_s", dark_current_e_per_s, 0.0);
  RequirePositive("conversion_gain_dn_per_e", conversion_gain_dn_per_e);
  RequireInRange("analog_gain", analog_gain, 1e-3, 1e4);
  RequireInRange("adc_bits", adc_bits, 8, 12);
  RequireInRange("black_level_dn", black_level_dn, 0.0, adc_max_dn() - 1.0);
  RequireOneOf("output_gamma", output_gamma, {"srgb", "linear"});
  // The per-level output distributions are tabulated over the electron counts that reach the
  // ADC range; a gain this small would make that table enormous.
  if (system_gain_dn_per_e() < 1e-4) {
    throw ConfigError("analog_gain", "gives a system gain of " +
                                         FormatValue(system_gain_dn_per_e()) +
                                         " DN/e-, below the supported 1e-4 DN/e-");
  }
}

}  // namespace dve
