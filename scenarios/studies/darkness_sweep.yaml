# The paper's rectangle flight under less and less light, for the vision-only (gamma 1), the
# multimodal (0.5) and the depth-only (0) front end: 3 x 5 cells x 10 seeds = 150 runs.
# Resolution: 320 x 240 (the intrinsics follow from fov_y_deg, so the geometry is the same), to
# end in reasonable time on a small machine: a 60 s run then takes about a third of the
# 640 x 480 one. The light level is the camera's illuminance_scale, the one knob that scales
# the photons the sensor receives (the default scenario flies at 0.2).
name: darkness_sweep
description: >-
  rectangle_flight_lowlight at 320 x 240, illuminance scale 1 to 0.01, gamma 0 / 0.5 / 1,
  seeds 1-10.
scenarios: [scenarios/rectangle_flight_lowlight.yaml]
seeds: {from: 1, to: 10}
set:
  render.width_px: 320
  render.height_px: 240
sweep:
  sensors.camera.illuminance_scale: [1.0, 0.3, 0.1, 0.03, 0.01]
  estimator.features.selection.gamma: [0.0, 0.5, 1.0]
criteria: {success_rate_min: 0.9}
run_timeout_s: 1200
