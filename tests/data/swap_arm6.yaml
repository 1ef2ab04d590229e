# The swap of two 2-cube stacks with the 6-DOF mesh arm (tests/data/arm6_description): fingers
# named here, the package directory given by robot.packages.
name: swap-arm6
robot:
  urdf: arm6_description/urdf/arm6_mesh.urdf
  packages: {arm6_description: arm6_description}
  arm_joints: [shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]
  tcp_link: tcp
  fingers: [left_finger_joint]
  gripper: {finger_depth: 0.03}
  base: {xyz: [0, 0, 0]}
  start: [0, 0, 0, 0, 0, 0]
physics:
  time_step: 0.001
  settle_time: 1.0
  displacement_tolerance: 0.005
  friction: 0.8
workspace:
  min: [0.25, -0.25, 0.00]
  max: [0.50,  0.25, 0.20]
obstacles:
  - {name: table, shape: box, size: [1.0, 1.2, 0.1], pose: {xyz: [0.4, 0, -0.05]}}
objects:
  - {name: a0, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1}
  - {name: a1, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1}
  - {name: b0, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1}
  - {name: b1, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1}
start:
  a0: {xyz: [0.4, -0.12, 0.025]}
  a1: {xyz: [0.4, -0.12, 0.075]}
  b0: {xyz: [0.4, 0.12, 0.025]}
  b1: {xyz: [0.4, 0.12, 0.075]}
goal:
  a0: {xyz: [0.4, 0.12, 0.025]}
  a1: {xyz: [0.4, 0.12, 0.075]}
  b0: {xyz: [0.4, -0.12, 0.025]}
  b1: {xyz: [0.4, -0.12, 0.075]}
