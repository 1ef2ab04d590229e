# Three 5 cm cubes stacked on a table; the goal is the same stack in reverse order.
name: cube-stackÿÿÿÿÿÿÿ
robot:
  model: panda
  base: {xyz: [0, 0, 0]}
  start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
obstacles:
  - {name: table, shape: box, size: [1.0, 1.2, 0.1], pose: {xyz: [0.5, 0, -0.05]}}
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
  c2: {xyz: [0.5, 0.0, 0.025], rpy: [0, 0, 0.3]}
