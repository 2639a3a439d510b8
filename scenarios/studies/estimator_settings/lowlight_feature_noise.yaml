# Process noise on the features' bearings (filter.features.bearing_random_walk [rad/sqrt(s)]):
# 0.002 lets a bearing wander about 1.2 px (at 615 px) in 1 s, so a track that slides slowly is
# not all read as motion of the vehicle. Seeds 1-20; 0 is the baseline (lowlight_baseline.yaml).
name: lowlight_feature_noise
scenarios: [scenarios/rectangle_flight_lowlight.yaml]
seeds: {from: 1, to: 20}
sweep:
  estimator.filter.features.bearing_random_walk: [0.002]
run_timeout_s: 1800
