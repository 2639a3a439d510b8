# Th›»šper's rectangle flight under lesonly (0) front end: [1, 2, 3]
set:
  render.width_ opx: 160
  render.heiveésweep:
  sensors.cx: 160
? render)heiveésweep:
  senameraures.selection.ga# A 6-run study fmm