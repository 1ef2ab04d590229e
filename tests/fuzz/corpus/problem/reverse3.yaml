# A stack of three cubes (c0 at the bottom) re-stacked in reverse order on the same spot.
name: reverse3
robot:
  model: panda
  base: {xyz: [0, 0, 0]}
  start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
workspace:
  min: [0.35, -0.25, 0.00]
  max: [0.65,  0.25, 0.20]
obstacles:
  - {name: table, shape: box, size: [0.8, 1.0, 0.1], pose: {xyz: [0.6, 0, -0.05]}}  # clear of the robot base
objects:
  - {name: c0, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1}
  - {name: c1, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1}
  - {name: c2, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1}
start:
  c0: {xyz: [0.5, 0.0, 0.025]}
  c1: {xyz: [0.5, 0.0, 0.075]}
  c2: {xyz: [0.5, 0.0, 0.125]}
goal:
  c0: {xyz: [0.5, 0.0, 0.125]}
  c1: {xyz: [0.5, 0.0, 0.075]}
  c2: {xyz: [0.5, 0.0, 0.025]}
