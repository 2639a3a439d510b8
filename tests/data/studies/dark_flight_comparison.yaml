# The dark flight with the multimodal (gamma 0.5) and the vision-only (gamma 1) front end, 8
# seeds each, as the scenario file stands: the CI comparison of the two
# (tests/tools/dark_flight_comparison_test.cc).
name: dark_flight_comparison
scenarios: [scenarios/rectangle_flight_dark.yaml]
seeds: {from: 1, to: 8}
sweep:
  estimator.features.selection.gamma: [0.5, 1.0]
run_timeout_s: 1200
