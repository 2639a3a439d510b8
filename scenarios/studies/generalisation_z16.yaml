# Generalisation (issue 15): the default scenario's rectangle at three lengths (3.6, 4.8 and
# 5.4 m, width 1.95 m, from the same south-west corner) at 1.6 m altitude, seeds 1-10. With
# generalisation_z10.yaml it is the issue's 3 sizes x 2 altitudes.
name: generalisation_z16
description: >-
  rectangle_flight_lowlight with rectangles 3.6, 4.8 and 5.4 m long at 1.6 m, seeds 1-10.
scenarios: [scenarios/rectangle_flight_lowlight.yaml]
seeds: {from: 1, to: 10}
set:
  world.start_p_WB: [-2.4, -0.975, 1.6]
  reference.rectangle.start: [-2.4, -0.975, 1.6]
sweep:
  reference.rectangle.length_m: [3.6, 4.8, 5.4]
criteria: {success_rate_min: 0.8}
run_timeout_s: 1200
