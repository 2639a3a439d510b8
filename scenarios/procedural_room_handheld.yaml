# The hand-held loop of dark_room_handheld.yaml, walked through a generated room instead of the
# paper's: a different size, furniture, textures and light layout per world.generator.seed, the
# furniture kept clear of the path. Dim overall (light_scale 0.3).
name: procedural_room_handheld
description: >-
  The dark-room hand-held loop through a procedural room (world.generator, room seed 1).
seed: 1
duration_s: 22.0
rates:
  physics_hz: 1000.0
  control_hz: 100.0
world:
  vehicle: models/hexarotor.xml
  # A room drawn from its own seed within the default ranges; sweep world.generator.seed to
  # visit rooms. The generated MJCF is written beside the run (room.xml).
  generator:
    enabled: true
    seed: 1
  lighting:
    light_scale: 0.3
control:
  feedback: estimate               # run the estimator along the path (no controller)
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
estimator:
  features:
    selection:
      gamma: 0.5
    # I_DN of the default camera model (dark_room_handheld.yaml).
    brand:
      dark_noise_intensity: 7.234
pass_criteria:
  ate_rmse_max_m: 0.15               # the issue's criterion for the hand-held run
  no_divergence: true
