# Process noise on the features' bearings (estimator.filter.features.bearing_random_walk
# [rad/sqrt(s)]): 0.002 lets a bearing wander about 1.2 px (at 615 px) in 1 s, so that a track
# that slides is not all read as motion of the vehicle. The three estimator scenarios, seeds
# 1-20; the baseline (0) is seed_robustness.yaml.
name: feature_bearing_noise
scenarios:
  - scenarios/rectangle_flight_lowlight.yaml
  - scenarios/rectangle_flight_dark.yaml
  - scenarios/dark_room_handheld.yaml
seeds: {from: 1, to: 20}
set:
  estimator.filter.features.bearing_random_walk: 0.002
criteria: {success_rate_min: 0.9}
run_timeout_s: 1200
