# Benchmark family: the paper's rectangle flight (4.8 m x 1.95 m, two laps at 0.5 m/s) in the
# flight arena with the low crates under the path, flown on the TRUE state (control.feedback:
# truth) while the onboard sensors run into the dataset: the flight cannot depend on the
# estimator under test. The benchmark set (dark_rooms.yaml) sets the light of each sequence.
name: rectangle_flight
description: >-
  Rectangle flight of Khattak et al. (ISVC 2018) in the flight arena, flown on ground truth,
  D435 at 10 Hz and VN-100 at 200 Hz.
seed: 1
duration_s: 60.0
rates:
  physics_hz: 1000.0
  imu_hz: 200.0
  camera_hz: 10.0
  control_hz: 100.0
world:
  model: models/flight_arena.xml     # lit west half, very dark east half
  props: [models/arena_low_crates.xml]
  vehicle: models/hexarotor.xml
  start_p_WB: [-2.4, -0.975, 1.2]    # south-west corner of the rectangle [m]
  start_yaw_deg: 0.0
  lighting:
    light_scale: 1.0
sensors:
  imu:
    gyro_noise_density: 6.11e-5      # rad/s/sqrt(Hz), VN-100
    gyro_bias_random_walk: 4.0e-6    # rad/s^2/sqrt(Hz), assumption (see ImuConfig)
    accel_noise_density: 1.37e-3     # m/s^2/sqrt(Hz), VN-100
    accel_bias_random_walk: 5.0e-5   # m/s^3/sqrt(Hz)
  camera:
    illuminance_scale: 1.0
render:
  width_px: 640
  height_px: 480
  shadows: false
control:
  feedback: truth                    # the truth-fed flight: no estimator in the loop
reference:
  kind: rectangle
  rectangle:
    start: [-2.4, -0.975, 1.2]
    length_m: 4.8
    width_m: 1.95
    corner: round
    corner_radius_m: 0.4
    speed_m_s: 0.5
    laps: 2
# The estimator's settings that `dve replay` of a sequence uses (and frames.csv's detections):
# those of rectangle_flight_lowlight.yaml.
estimator:
  features:
    selection:
      gamma: 0.5
    brand:
      dark_noise_intensity: 7.234    # I_DN of the default camera model (dve calibrate dark-noise)
# What a replay of a sequence is scored by: the estimator's criteria of the paper's flight.
pass_criteria:
  ate_rmse_max_m: 0.10
  final_drift_max_percent: 1.5
  no_divergence: true
