# The hand-held dark room with the pixel and the foreground keypoint depth
# (features.depth.keypoint_depth), seeds 1-20: does what the default scenario shows carry over?
name: darkroom_keypoint_depth
scenarios: [scenarios/dark_room_handheld.yaml]
seeds: {from: 1, to: 20}
sweep:
  estimator.features.depth.keypoint_depth: [pixel, foreground]
run_timeout_s: 1800
