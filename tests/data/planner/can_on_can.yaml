# Two cans (r 3 cm, 8 cm tall) standing apart on the table; the goal puts can b on can a: one
# pick and place, the can held upright by its side and set down on the other's top.
name: can-on-can
robot:
  model: panda
  base: {xyz: [0, 0, 0]}
  start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
workspace:
  min: [0.35, -0.25, 0.00]
  max: [0.65,  0.25, 0.25]
obstacles:
  - {name: table, shape: box, size: [0.8, 1.0, 0.1], pose: {xyz: [0.6, 0, -0.05]}}
objects:
  - {name: a, shape: cylinder, radius: 0.03, length: 0.08, mass: 0.1}
  - {name: b, shape: cylinder, radius: 0.03, length: 0.08, mass: 0.1}
start:
  a: {xyz: [0.5, -0.1, 0.04]}
  b: {xyz: [0.5, 0.1, 0.04]}
goal:
  a: {xyz: [0.5, -0.1, 0.04]}
  b: {xyz: [0.5, -0.1, 0.12]}
