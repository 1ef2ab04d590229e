# The swap of two 2-cube stacks with the Panda-like URDF arm (docs/robot.md): package:// meshes
# found by walking up from the URDF, fingers found below the hand that carries the TCP link.
name: swap-panda-like
robot:
  urdf: panda_like_description/urdf/panda_like.urdf
  arm_joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
  tcp_link: panda_grasptarget
  srdf: panda_like_description/srdf/panda_like.srdf
  gripper: {finger_depth: 0.0234}
  base: {xyz: [0, 0, 0]}
  start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
physics:
  time_step: 0.001
  settle_time: 1.0
  displacement_tolerance: 0.005
  friction: 0.8
workspace:
  min: [0.30, -0.30, 0.00]
  max: [0.65,  0.30, 0.20]
obstacles:
  - {name: table, shape: box, size: [1.0, 1.2, 0.1], pose: {xyz: [0.5, 0, -0.05]}}
objects:
  - {name: a0, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1}
  - {name: a1, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1}
  - {name: b0, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1}
  - {name: b1, shape: box, size: [0.05, 0.05, 0.05], mass: 0.1}
start:
  a0: {xyz: [0.5, -0.15, 0.025]}
  a1: {xyz: [0.5, -0.15, 0.075]}
  b0: {xyz: [0.5, 0.15, 0.025]}
  b1: {xyz: [0.5, 0.15, 0.075]}
goal:
  a0: {xyz: [0.5, 0.15, 0.025]}
  a1: {xyz: [0.5, 0.15, 0.075]}
  b0: {xyz: [0.5, -0.15, 0.025]}
  b1: {xyz: [0.5, -0.15, 0.075]}
