# The filter's bias random walk with the IMU's flicker in it: the walk that grows the bias as
# fast as the spec's walk and its in-run instability together do over times short against the
# flicker's correlation times, sqrt(K^2 + sum_i 2 sigma_c^2 / tau_i) over the five Gauss-Markov
# components of sim/sensors/bias_instability.h (for the VN-100 19 and 9 times its walk alone),
# instead of the spec's walk alone (4e-6 and 5e-5, the default). The three estimator
# scenarios, seeds 1-20; the baseline is seed_robustness.yaml.
name: bias_walk_with_flicker
scenarios:
  - scenarios/rectangle_flight_lowlight.yaml
  - scenarios/rectangle_flight_dark.yaml
  - scenarios/dark_room_handheld.yaml
seeds: {from: 1, to: 20}
set:
  estimator.filter.imu_noise.gyro_bias_random_walk: 7.503240677714755e-05
  estimator.filter.imu_noise.accel_bias_random_walk: 0.000459581416870127
criteria: {success_rate_min: 0.9}
run_timeout_s: 1200
