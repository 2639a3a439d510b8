# dve-harness's synthetic dark-room benchmark: `dve export-benchmark --out DIR` exports each
# sequence below (its scenario file with its `set` keys, as `dve export --set` sets them) into
# DIR/<name>/ and describes them in DIR/README.md. Every sequence is recorded without the
# estimator under test (control.feedback: truth): hand-held paths are carried, flights fly on
# ground truth. Light levels: `world.lighting.light_scale` scales every light of the world,
# `sensors.camera.illuminance_scale` the light reaching the camera on top of it.
name: dve_dark_rooms
description: >-
  Hand-held walks and rectangle flights in dark rooms, from lit to near-total darkness, with
  registered D435 depth, VN-100 IMU and exact ground truth.
sequences:
  - name: lit
    scenario: scenarios/benchmarks/dark_room_walk.yaml
    description: The paper's dark room with every light at full power.
    set: {world.lighting.light_scale: 1.0}
  - name: dim
    scenario: scenarios/benchmarks/dark_room_walk.yaml
    description: The paper's dark room with every light at 10 %.
    set: {world.lighting.light_scale: 0.1}
  - name: dark
    scenario: scenarios/benchmarks/dark_room_walk.yaml
    description: >-
      The paper's dark room with every light at 1 % and the camera at 10 % of that (0.1 % in
      all): the colour image is mostly the camera's own noise, the depth is unaffected.
    set: {world.lighting.light_scale: 0.01, sensors.camera.illuminance_scale: 0.1}
  - name: dark_textureless
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: >-
      A procedural room (room seed 1) whose walls and floor have no texture (texture contrast 0;
      the furniture keeps its wood and cardboard), as dark as `dark`.
    set: {world.generator.texture_contrast: {min: 0.0, max: 0.0},
          world.lighting.light_scale: 0.01, sensors.camera.illuminance_scale: 0.1}
  - name: fast_handheld
    scenario: scenarios/benchmarks/dark_room_walk.yaml
    description: >-
      The loop through the paper's dark room at twice the pace (1.6 m/s), with a faster gait
      and twice the bob and wobble, lights at 10 %.
    set: {duration_s: 12.0, world.lighting.light_scale: 0.1,
          reference.handheld.walking_speed_m_s: 1.6, reference.handheld.step_frequency_hz: 2.4,
          reference.handheld.bob_amplitude_m: 0.03, reference.handheld.sway_amplitude_m: 0.02,
          reference.handheld.roll_amplitude_deg: 4.0, reference.handheld.pitch_amplitude_deg: 4.0,
          reference.handheld.yaw_amplitude_deg: 6.0}
  - name: rectangle_lit
    scenario: scenarios/benchmarks/rectangle_flight.yaml
    description: The rectangle flight with the arena's lights at full power.
    set: {world.lighting.light_scale: 1.0, sensors.camera.illuminance_scale: 1.0}
  - name: rectangle_lowlight
    scenario: scenarios/benchmarks/rectangle_flight.yaml
    description: >-
      The rectangle flight in low light: the camera at 20 % (as rectangle_flight_lowlight.yaml).
    set: {world.lighting.light_scale: 1.0, sensors.camera.illuminance_scale: 0.2}
  - name: rectangle_dark
    scenario: scenarios/benchmarks/rectangle_flight.yaml
    description: >-
      The rectangle flight in near-total darkness: lights at 2 %, the camera at 5 % (as
      rectangle_flight_dark.yaml).
    set: {world.lighting.light_scale: 0.02, sensors.camera.illuminance_scale: 0.05}
  - name: room01_dim
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 1, lights at 10 %.
    set: {world.generator.seed: 1, world.lighting.light_scale: 0.1}
  - name: room01_dark
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 1, as dark as `dark`.
    set: {world.generator.seed: 1, world.lighting.light_scale: 0.01, sensors.camera.illuminance_scale: 0.1}
  - name: room02_dim
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 2, lights at 10 %.
    set: {world.generator.seed: 2, world.lighting.light_scale: 0.1}
  - name: room02_dark
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 2, as dark as `dark`.
    set: {world.generator.seed: 2, world.lighting.light_scale: 0.01, sensors.camera.illuminance_scale: 0.1}
  - name: room03_dim
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 3, lights at 10 %.
    set: {world.generator.seed: 3, world.lighting.light_scale: 0.1}
  - name: room03_dark
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 3, as dark as `dark`.
    set: {world.generator.seed: 3, world.lighting.light_scale: 0.01, sensors.camera.illuminance_scale: 0.1}
  - name: room04_dim
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 4, lights at 10 %.
    set: {world.generator.seed: 4, world.lighting.light_scale: 0.1}
  - name: room04_dark
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 4, as dark as `dark`.
    set: {world.generator.seed: 4, world.lighting.light_scale: 0.01, sensors.camera.illuminance_scale: 0.1}
  - name: room05_dim
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 5, lights at 10 %.
    set: {world.generator.seed: 5, world.lighting.light_scale: 0.1}
  - name: room05_dark
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 5, as dark as `dark`.
    set: {world.generator.seed: 5, world.lighting.light_scale: 0.01, sensors.camera.illuminance_scale: 0.1}
  - name: room06_dim
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 6, lights at 10 %.
    set: {world.generator.seed: 6, world.lighting.light_scale: 0.1}
  - name: room06_dark
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 6, as dark as `dark`.
    set: {world.generator.seed: 6, world.lighting.light_scale: 0.01, sensors.camera.illuminance_scale: 0.1}
  - name: room07_dim
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 7, lights at 10 %.
    set: {world.generator.seed: 7, world.lighting.light_scale: 0.1}
  - name: room07_dark
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 7, as dark as `dark`.
    set: {world.generator.seed: 7, world.lighting.light_scale: 0.01, sensors.camera.illuminance_scale: 0.1}
  - name: room08_dim
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 8, lights at 10 %.
    set: {world.generator.seed: 8, world.lighting.light_scale: 0.1}
  - name: room08_dark
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 8, as dark as `dark`.
    set: {world.generator.seed: 8, world.lighting.light_scale: 0.01, sensors.camera.illuminance_scale: 0.1}
  - name: room09_dim
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 9, lights at 10 %.
    set: {world.generator.seed: 9, world.lighting.light_scale: 0.1}
  - name: room09_dark
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 9, as dark as `dark`.
    set: {world.generator.seed: 9, world.lighting.light_scale: 0.01, sensors.camera.illuminance_scale: 0.1}
  - name: room10_dim
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 10, lights at 10 %.
    set: {world.generator.seed: 10, world.lighting.light_scale: 0.1}
  - name: room10_dark
    scenario: scenarios/benchmarks/procedural_room_walk.yaml
    description: Procedural room 10, as dark as `dark`.
    set: {world.generator.seed: 10, world.lighting.light_scale: 0.01, sensors.camera.illuminance_scale: 0.1}
