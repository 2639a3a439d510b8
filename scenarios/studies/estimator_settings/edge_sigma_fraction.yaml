# The depth sigma of an edge feature widened by a fraction of the step behind it
# (estimator.filter.depth.edge_sigma_fraction; the default is 0), for the three estimator
# scenarios, seeds 1-20. 0.25 was the default before (README: measured over seeds 1-20, and
# 0.1 over seeds 1-10); the baseline is seed_robustness.yaml.
name: edge_sigma_fraction
scenarios:
  - scenarios/rectangle_flight_lowlight.yaml
  - scenarios/rectangle_flight_dark.yaml
  - scenarios/dark_room_handheld.yaml
seeds: {from: 1, to: 20}
sweep:
  estimator.filter.depth.edge_sigma_fraction: [0.1, 0.25]
criteria: {success_rate_min: 0.9}
run_timeout_s: 1200
