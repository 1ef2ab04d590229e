<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- A 6-DOF test arm (not a real robot) with package:// mesh links (scripts/make_test_meshes)
     and a two-finger gripper: prismatic fingers, the right one mimicking the left, the TCP link
     their sibling. The kinematics of tests/data/arm6.urdf; straight up at q = 0. -->
<robot name="arm6_mesh">
  <link name="base_link">
    <collision><geometry><mesh filename="package://arm6_description/meshes/base.stl"/></geometry></collision>
  </link>
  <joint name="shoulder_pan" type="revolute">
    <parent link="base_link"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="100" velocity="2"/>
  </joint>
  <link name="shoulder_link">
    <collision><geometry><mesh filename="package://arm6_description/meshes/shoulder.stl"/></geometry></collision>
  </link>
  <joint name="shoulder_lift" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="2"/>
  </joint>
  <link name="upper_arm">
    <collision><geometry><mesh filename="package://arm6_description/meshes/upper_arm.stl"/></geometry></collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="100" velocity="2"/>
  </joint>
  <link name="forearm">
    <collision><geometry><mesh filename="package://arm6_description/meshes/forearm.stl"/></geometry></collision>
  </link>
  <joint name="wrist_1" type="revolute">
    <parent link="forearm"/><child link="wrist_1_link"/>
    <origin xyz="0 0 0.25"/><axis xyz="0 1 0"/>
    <limit lower="-3.1" upper="3.1" effort="50" velocity="3"/>
  </joint>
  <link name="wrist_1_link">
    <collision><geometry><mesh filename="package://arm6_description/meshes/wrist.stl"/></geometry></collision>
  </link>
  <joint name="wrist_2" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0 0.08"/><axis xyz="0 0 1"/>
    <limit lower="-3.1" upper="3.1" effort="50" velocity="3"/>
  </joint>
  <link name="wrist_2_link">
    <collision><geometry><mesh filename="package://arm6_description/meshes/wrist.stl"/></geometry></collision>
  </link>
  <joint name="wrist_3" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.08"/><axis xyz="0 1 0"/>
    <limit lower="-3.1" upper="3.1" effort="50" velocity="3"/>
  </joint>
  <link name="wrist_3_link">
    <collision><geometry><mesh filename="package://arm6_description/meshes/wrist.stl"/></geometry></collision>
  </link>
  <joint name="hand_joint" type="fixed">
    <parent link="wrist_3_link"/><child link="hand"/>
    <origin xyz="0 0 0.06"/>
  </joint>
  <link name="hand">
    <collision><geometry><mesh filename="package://arm6_description/meshes/hand.stl"/></geometry></collision>
  </link>
  <joint name="left_finger_joint" type="prismatic">
    <parent link="hand"/><child link="left_finger"/>
    <origin xyz="0 0 0.04"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.03" effort="10" velocity="0.1"/>
  </joint>
  <link name="left_finger">
    <collision><origin xyz="0 0.005 0"/><geometry><mesh filename="package://arm6_description/meshes/finger.stl"/></geometry></collision>
  </link>
  <joint name="right_finger_joint" type="prismatic">
    <parent link="hand"/><child link="right_finger"/>
    <origin xyz="0 0 0.04"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.03" effort="10" velocity="0.1"/>
    <mimic joint="left_finger_joint"/>
  </joint>
  <link name="right_finger">
    <collision><origin xyz="0 -0.005 0"/><geometry><mesh filename="package://arm6_description/meshes/finger.stl"/></geometry></collision>
  </link>
  <joint name="tcp_joint" type="fixed">
    <parent link="hand"/><child link="tcp"/>
    <origin xyz="0 0 0.05"/>
  </joint>
  <link name="tcp"/>
</robot>
