# Controller regression: the paper's 4.8 m x 1.95 m rectangle flown by the linear MPC on the
# TRUE state (no estimator, no sensors, no rendering). It checks the flight stack alone: take-off
# from the floor, two laps with rounded corners at 0.5 m/s, hold. Runs in about a second.
name: rectangle_flight_truth
description: >-
  Truth-fed rectangle flight (controller regression): MPC + attitude loop on the plant state,
  over an open floor at 1 m altitude.
seed: 1
duration_s: 60.0
rates:
  physics_hz: 1000.0
  control_hz: 100.0
world:
  model: models/open_floor.xml       # nothing to hit: only the flight stack is under test
  vehicle: models/hexarotor.xml
  start_p_WB: [-2.0, -0.975, 0.18]   # on its skids on the floor, below the loop's start
  start_yaw_deg: 0.0
control:
  feedback: truth
reference:
  kind: rectangle
  takeoff_speed_m_s: 0.5
  settle_s: 2.0
  rectangle:
    start: [-2.4, -0.975, 1.0]       # first corner; sides along +x (4.8 m) and +y (1.95 m)
    length_m: 4.8
    width_m: 1.95
    corner: round
    corner_radius_m: 0.4
    speed_m_s: 0.5
    laps: 2
    yaw_deg: 0.0
pass_criteria:
  tracking_rms_max_m: 0.05
  tracking_error_max_m: 0.15
  tilt_within_limits: true
