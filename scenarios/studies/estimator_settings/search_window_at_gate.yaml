# The guided search window equal to the innovation gate: sqrt(9.21) = 3.035 sigma instead of 4
# (estimator.filter.features.search_sigma), for the three estimator scenarios, seeds 1-20.
# The baseline is seed_robustness.yaml.
name: search_window_at_gate
scenarios:
  - scenarios/rectangle_flight_lowlight.yaml
  - scenarios/rectangle_flight_dark.yaml
  - scenarios/dark_room_handheld.yaml
seeds: {from: 1, to: 20}
set:
  estimator.filter.features.search_sigma: 3.035
criteria: {success_rate_min: 0.9}
run_timeout_s: 1200
