# Benchmark family: the hand-held loop of dark_room_handheld.yaml through the paper's 7.6 x 5 x
# 2.3 m dark room, recorded without an estimator (control.feedback: truth: the path is carried,
# the sensors run into the dataset alone). The benchmark set (dark_rooms.yaml) sets the light
# and the pace of each sequence.
name: dark_room_walk
description: >-
  Hand-held loop through the paper's dark room at walking speed, D435 at 10 Hz and VN-100 at
  200 Hz.
seed: 1
duration_s: 22.0
rates:
  physics_hz: 1000.0
  control_hz: 100.0
world:
  model: models/dark_room.xml
  vehicle: models/hexarotor.xml
  lighting:
    light_scale: 1.0
control:
  feedback: truth                  # no estimator: the sequence is the sensors' alone
render:
  width_px: 640
  height_px: 480
  shadows: false
reference:
  kind: handheld
  handheld:
    walking_speed_m_s: 0.8
    step_frequency_hz: 1.8
    bob_amplitude_m: 0.015
    sway_amplitude_m: 0.01
    roll_amplitude_deg: 2.0
    pitch_amplitude_deg: 2.0
    yaw_amplitude_deg: 3.0
    ramp_s: 1.0
    # Counter-clockwise around the room's middle, 1.3-1.5 m above the floor, looking ahead.
    waypoints:
      - {position: [-0.5, -1.6, 1.4], yaw_deg: 0.0}
      - {position: [1.5, -1.7, 1.4], yaw_deg: 10.0}
      - {position: [2.6, -0.3, 1.5], yaw_deg: 80.0}
      - {position: [1.6, 1.5, 1.4], yaw_deg: 160.0}
      - {position: [-0.6, 1.4, 1.3], yaw_deg: 180.0}
      - {position: [-2.6, 0.8, 1.4], yaw_deg: 230.0}
      - {position: [-2.3, -1.4, 1.5], yaw_deg: 320.0}
      - {position: [-0.5, -1.6, 1.4], yaw_deg: 360.0}
# The estimator's settings that `dve replay` of a sequence uses (and frames.csv's detections):
# those of dark_room_handheld.yaml.
estimator:
  features:
    selection:
      gamma: 0.5
    brand:
      dark_noise_intensity: 7.234  # I_DN of the default camera model (dve calibrate dark-noise)
    match:
      template_noise_factor: 0.0
pass_criteria:
  ate_rmse_max_m: 0.15
  no_divergence: true
