# Foreground-aware keypoint depth (features.depth.keypoint_depth) with the depth sigma widened
# by a quarter of the edge step behind it (filter.depth.edge_sigma_fraction), seeds 1-20; the
# pixel reading is the baseline (lowlight_baseline.yaml).
name: lowlight_keypoint_depth
scenarios: [scenarios/rectangle_flight_lowlight.yaml]
seeds: {from: 1, to: 20}
set:
  estimator.filter.depth.edge_sigma_fraction: 0.25  # the default then; 0 now
sweep:
  estimator.features.depth.keypoint_depth: [foreground]
run_timeout_s: 1800
