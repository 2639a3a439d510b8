# A new feature's sigma_rho with the depth update's extra sigma (1 cm) in it
# (filter.depth.init_includes_extra_sigma). Seeds 1-20; false is the baseline
# (lowlight_baseline.yaml).
name: lowlight_init_sigma
scenarios: [scenarios/rectangle_flight_lowlight.yaml]
seeds: {from: 1, to: 20}
sweep:
  estimator.filter.depth.init_includes_extra_sigma: [true]
run_timeout_s: 1800
