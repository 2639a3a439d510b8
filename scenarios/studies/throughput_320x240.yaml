# Throughput benchmark: the default scenario as it stands (60 s) at 320 x 240, four seeds.
# `dve study scenarios/studies/throughput_320x240.yaml --jobs J --out DIR` prints runs per hour.
name: throughput_320x240
scenarios: [scenarios/rectangle_flight_lowlight.yaml]
seeds: [1, 2, 3, 4]
set: {render.width_px: 320, render.height_px: 240}
run_timeout_s: 1200
