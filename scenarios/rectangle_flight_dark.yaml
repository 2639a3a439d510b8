# The paper's rectangle flight (4.8 m x 1.95 m) in near-total darkness: every arena light at 2 %
# and the camera at 5 % illuminance, so the image is mostly dark noise and depth carries the
# estimator. The MPC flies on the estimate of the multimodal estimator (gamma 0.5), fed by the
# simulated D435 at 10 Hz and VN-100 at 200 Hz; the estimator starts from the true state at
# t = 0, so its world frame is the plant's. Same criteria as the low-light flight.
name: rectangle_flight_dark
description: >-
  Khattak et al. (ISVC 2018) rectangle flight in the flight arena in near-total
  darkness, D435 at 10 Hz and VN-100 at 200 Hz.
# Its verdict is a rate over seeds (README "Estimator settings, measured"); the estimator keys
# below are only the scenario's camera (I_DN) and the front end it compares (gamma).
seed: 1
duration_s: 60.0
rates:
  physics_hz: 1000.0
  imu_hz: 200.0
  camera_hz: 10.0
  control_hz: 100.0
world:
  model: models/flight_arena.xml     # lit west half, very dark east half
  # Low crates under the path: depth structure within the D435's range from the west half,
  # where the storage zone is 6 m away and the colour image is dark (see the model file).
  props: [models/arena_low_crates.xml]
  vehicle: models/hexarotor.xml
  start_p_WB: [-2.4, -0.975, 1.2]    # south-west corner of the rectangle [m]
  start_yaw_deg: 0.0
  lighting:
    light_scale: 0.02                # every light of the arena at 2 %
sensors:
  imu:
    gyro_noise_density: 6.11e-5      # rad/s/sqrt(Hz), VN-100
    gyro_bias_random_walk: 4.0e-6    # rad/s^2/sqrt(Hz), assumption (see ImuConfig)
    accel_noise_density: 1.37e-3     # m/s^2/sqrt(Hz), VN-100
    accel_bias_random_walk: 5.0e-5   # m/s^3/sqrt(Hz)
  camera:
    illuminance_scale: 0.05          # near-total darkness
# 640 x 480 colour + depth; shadows off to keep the default run affordable on 2 cores.
render:
  width_px: 640
  height_px: 480
  shadows: false
# From the start pose, two laps of the rectangle at the start altitude, flown on the estimate.
control:
  feedback: estimate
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
estimator:
  features:
    selection:
      gamma: 0.5                     # multimodal: visual and depth scores weighted equally
    # I_DN of the default camera model, measured by `dve calibrate dark-noise` (README).
    brand:
      dark_noise_intensity: 7.234
# The issue's criteria for the paper's flight (not tuned to any run).
pass_criteria:
  ate_rmse_max_m: 0.10               # posyaw-aligned ATE RMSE
  final_drift_max_percent: 1.5       # final error in % of the distance travelled
  tracking_rms_max_m: 0.20           # true position against the reference
  no_divergence: true
