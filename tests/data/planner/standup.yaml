# A long box lying on the table must end standing on its end elsewhere: its goal shows a face
# up that its start does not, so a plan turns it (through intermediate resting poses if no
# single grasp serves both ends). The Resting sampler's reach (docs/planner.md).
name: standup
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
  - {name: bar, shape: box, size: [0.04, 0.04, 0.12], mass: 0.1, symmetry: box}
start:
  bar: {xyz: [0.5, -0.1, 0.02], rpy: [0, 1.5707963267948966, 0]}   # lying, its long axis along x
goal:
  bar: {xyz: [0.5, 0.12, 0.06]}                                     # standing on its end
