name: two-cubes
robot:
  model: panda
  base: {xyz: [0, 0, 0]}
  start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
physics:
  time_step: 0.001
  settle_time: 1.0
  displacement_tolerance: 0.005
  friction: 0.8
workspace:
  min: [0.30, -0.35, 0.00]
  max: [0.75,  0.35, 0.35]
obstacles:
  - {name: table, shape: box, size: [1.0, 1.2, 0.1], pose: {xyz: [0.5, 0, -0.05]}}
  - {name: bump0, shape: sphere, radius: 0.015, pose: {xyz: [0.6, 0.3, 0]}}
  - {name: post, shape: cylinder, radius: 0.02, length: 0.1, pose: {xyz: [0.4, 0.3, 0.05], rpy: [0, 0, 0.3]}}
objects:
  - {name: c0, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1}
  - {name: can, shape: cylinder, radius: 0.03, length: 0.1, mass: 0.2}
start:
  c0: {xyz: [0.5, 0.0, 0.025]}
  can: {xyz: [0.5, 0.2, 0.05], quat: [0, 0, 0.3826834, 0.9238795]}
goal:
  c0: {xyz: [0.5, 0.0, 0.125]}
  can: {xyz: [0.5, 0.0, 0.05]}
