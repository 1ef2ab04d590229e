# Range extremes: 100 m objects, 1000 kg, coarse time step, 10 s settle, friction 10 and 0.
name: range-extremes-large
robot:
  model: panda
  start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
physics: {time_step: 0.01, settle_time: 10, friction: 10, displacement_tolerance: 1}
workspace: {min: [-100, -100, -100], max: [100, 100, 100]}
obstacles:
  - {name: table, shape: box, size: [100, 100, 0.1], pose: {xyz: [0, 0, -0.05]}}
objects:
  - {name: slab, shape: box, size: [100, 100, 0.001], mass: 1000}
  - {name: pillar, shape: cylinder, radius: 100, length: 100, mass: 0.001}
  - {name: ball, shape: sphere, radius: 100, mass: 1000}
start:
  slab: {xyz: [0, 0, 0.0005]}
  pillar: {xyz: [0, 0, 50.001]}
  ball: {xyz: [-99, 99, 99], quat: [0, 0, 1e6, 0]}
goal:
  slab: {xyz: [0, 0, 0.0005]}
  pillar: {xyz: [0, 0, 50.001]}
  ball: {xyz: [99, -99, -99], quat: [1e-6, 0, 0, 0]}
