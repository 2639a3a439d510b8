# The default scenario at the estimator's defaults over seeds 1-20: the baseline that every
# study of this folder's settings is compared with (README "Estimator settings").
name: lowlight_baseline
scenarios: [scenarios/rectangle_flight_lowlight.yaml]
seeds: {from: 1, to: 20}
run_timeout_s: 1800
