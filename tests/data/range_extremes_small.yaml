# Range extremes: a 1000 kg cube on a 1 g cube, a 1 mm cube, a 100 m table.
name: range-extremes-small
robot:
  model: panda
  start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
physics: {time_step: 0.0001, settle_time: 0.5}
obstacles:
  - {name: table, shape: box, size: [100, 100, 0.1], pose: {xyz: [0.5, 0, -0.05]}}
objects:
  - {name: light, shape: box, size: [0.05, 0.05, 0.05], mass: 0.001}
  - {name: heavy, shape: box, size: [0.05, 0.05, 0.05], mass: 1000}
  - {name: tiny, shape: box, size: [0.001, 0.001, 0.001], mass: 1000}
  - {name: dust, shape: sphere, radius: 0.001, mass: 0.001}
  - {name: rod, shape: cylinder, radius: 0.001, length: 0.2, mass: 0.001}
start:
  light: {xyz: [0.5, 0.0, 0.025]}
  heavy: {xyz: [0.5, 0.0, 0.075]}
  tiny: {xyz: [0.5, 0.3, 0.0005]}
  dust: {xyz: [0.6, 0.3, 0.001]}
  rod: {xyz: [0.7, 0.3, 0.001], rpy: [1.5707963, 0, 0]}
goal:
  heavy: {xyz: [0.5, 0.0, 0.025]}
  light: {xyz: [0.5, 0.0, 0.075]}
  tiny: {xyz: [0.5, 0.3, 0.0005]}
  dust: {xyz: [0.6, 0.3, 0.001]}
  rod: {xyz: [0.7, 0.3, 0.001], rpy: [1.5707963, 0, 0]}
