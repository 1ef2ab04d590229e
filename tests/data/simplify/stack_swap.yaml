# A two-cube stack turned upside down in place: c1 (on top) must leave, c0 must leave, then
# c1 and c0 come back in the other order. Four moves at the fewest; tests/planner/test_simplify
# builds longer plans for it by hand.
name: stack-swap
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
  c0: {xyz: [0.50, 0.00, 0.025]}
  c1: {xyz: [0.50, 0.00, 0.075]}
goal:
  c0: {xyz: [0.50, 0.00, 0.075]}
  c1: {xyz: [0.50, 0.00, 0.025]}
