# The paper's rectangle flight (4.8 m x 1.95 m) in low light: the default scenario.
# Its world, trajectory, estimator and pass criteria join this file as those capabilities land;
# every key not given here takes its documented default (`dve validate` prints them all).
name: rectangle_flight_lowlight
description: >-
  Khattak et al. (ISVC 2018) rectangle flight in the flight arena under low light, D435 at 10 Hz
  and VN-100 at 200 Hz.
seed: 1
duration_s: 60.0
rates:
  physics_hz: 1000.0
  imu_hz: 200.0
  camera_hz: 10.0
  control_hz: 100.0
world:
  model: models/flight_arena.xml     # lit west half, very dark east half
  vehicle: models/hexarotor.xml
  start_p_WB: [-2.4, -0.975, 1.2]    # south-west corner of the rectangle [m]
  start_yaw_deg: 0.0
sensors:
  imu:
    gyro_noise_density: 6.11e-5      # rad/s/sqrt(Hz), VN-100
    gyro_bias_random_walk: 4.0e-6    # rad/s^2/sqrt(Hz), assumption (see ImuConfig)
    accel_noise_density: 1.37e-3     # m/s^2/sqrt(Hz), VN-100
    accel_bias_random_walk: 5.0e-5   # m/s^3/sqrt(Hz)
