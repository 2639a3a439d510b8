# The guided search window equal to the innovation gate: sqrt(9.21) = 3.035 sigma instead of 4
# (filter.features.search_sigma), seeds 1-20; 4 is the baseline (lowlight_baseline.yaml).
name: lowlight_search_window
scenarios: [scenarios/rectangle_flight_lowlight.yaml]
seeds: {from: 1, to: 20}
sweep:
  estimator.filter.features.search_sigma: [3.035]
run_timeout_s: 1800
