# Two cubes on a table in front of the Panda; the goal stacks c0 on c1 after c1 has moved.
# tests/validate builds a two-step plan for it by hand.
name: validate-cubes
robot:
  model: panda
  base: {xyz: [0, 0, 0]}
  start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
workspace:
  min: [0.30, -0.35, 0.00]
  max: [0.75,  0.35, 0.35]
obstacles:
  - {name: table, shape: box, size: [1.0, 1.2, 0.1], pose: {xyz: [0.5, 0, -0.05]}}
objects:
  - {name: c0, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1}
  - {name: c1, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1}
start:
  c0: {xyz: [0.45, -0.15, 0.025]}
  c1: {xyz: [0.50, 0.10, 0.025]}
goal:
  c0: {xyz: [0.55, -0.05, 0.075]}
  c1: {xyz: [0.55, -0.05, 0.025]}
