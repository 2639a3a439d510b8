# The default scenario and the hand-held dark room as they stand, seeds 1-4 each: the CI check
# of the estimator's rates (tests/tools/estimator_flight_regression_test.cc).
name: estimator_scenarios
scenarios: [scenarios/rectangle_flight_lowlight.yaml, scenarios/dark_room_handheld.yaml]
seeds: {from: 1, to: 4}
run_timeout_s: 1200
