# The three estimator scenarios as they stand, each over seeds 1-20: how often does each meet
# its own pass criteria? About 60 runs of 60 s at 640 x 480; on a 2-core machine with
# `--jobs 2` it takes roughly 25 minutes (README "Monte-Carlo studies").
name: seed_robustness
description: >-
  rectangle_flight_lowlight, rectangle_flight_dark and dark_room_handheld at their own settings,
  seeds 1-20.
scenarios:
  - scenarios/rectangle_flight_lowlight.yaml
  - scenarios/rectangle_flight_dark.yaml
  - scenarios/dark_room_handheld.yaml
seeds: {from: 1, to: 20}
criteria: {success_rate_min: 0.9}
run_timeout_s: 1200
