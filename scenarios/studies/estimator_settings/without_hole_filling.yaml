# The three estimator scenarios without the D435 dropout filling and with the former template
# noise allowance (fill_holes false, template_noise_factor 1.0), everything else at the
# defaults, over seeds 1-20: what the dark flight loses without them (README "Estimator
# settings, measured"; compare seed_robustness.yaml, the defaults).
name: without_hole_filling
scenarios:
  - scenarios/rectangle_flight_lowlight.yaml
  - scenarios/rectangle_flight_dark.yaml
  - scenarios/dark_room_handheld.yaml
seeds: {from: 1, to: 20}
set:
  estimator.features.depth.fill_holes: false
  estimator.features.match.template_noise_factor: 1.0
run_timeout_s: 1800
