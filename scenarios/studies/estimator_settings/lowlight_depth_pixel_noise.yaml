# The pixel noise of depth features, which are tracked by their depth shape
# (filter.features.depth_pixel_noise_px), against 1 px for every modality. Seeds 1-20; 1 is the
# baseline (lowlight_baseline.yaml).
name: lowlight_depth_pixel_noise
scenarios: [scenarios/rectangle_flight_lowlight.yaml]
seeds: {from: 1, to: 20}
sweep:
  estimator.filter.features.depth_pixel_noise_px: [2.0]
run_timeout_s: 1800
