# A 6-run study for the study tests: the default scenario shortened to 3 s at 160 x 120, two
# light levels x three seeds. Each run takes a few seconds.
name: six_runs
scenarios: [scenarios/rectangle_flight_lowlight.yaml]
seeds: [1, 2, 3]
set:
  render.width_px: 160
  render.height_px: 120
  duration_s: 3.0
sweep:
  sensors.camera.illuminance_scale: [0.2, 0.05]
criteria: {success_rate_min: 0.0}
run_timeout_s: 300
