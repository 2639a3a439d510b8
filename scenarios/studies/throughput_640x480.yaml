# Throughput benchmark: the default scenario as it stands (60 s) at 640 x 480, four seeds.
# `dve study scenarios/studies/throughput_640x480.yaml --jobs J --out DIR` prints runs per hour.
name: throughput_640x480
scenarios: [scenarios/rectangle_flight_lowlight.yaml]
seeds: [1, 2, 3, 4]
set: {render.width_px: 640, render.height_px: 480}
run_timeout_s: 1200
