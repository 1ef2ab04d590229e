<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- A Panda-like 7-DOF test arm, written for sast from the published Franka Emika Panda
     kinematics (modified DH parameters, joint limits of the datasheet), with the structure of
     the Panda URDFs in common use: package:// collision meshes, panda_link8 as the flange, the
     TCP link panda_grasptarget a sibling of the fingers, prismatic finger joints, the second
     mimicking the first. Meshes: scripts/make_test_meshes. Not a physical model (no inertias). -->
<robot name="panda_like">
  <link name="panda_link0">
    <collision><geometry><mesh filename="package://panda_like_description/meshes/collision/link0.stl"/></geometry></collision>
  </link>
  <joint name="panda_joint1" type="revolute">
    <parent link="panda_link0"/><child link="panda_link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link1">
    <collision><geometry><mesh filename="package://panda_like_description/meshes/collision/link1.stl"/></geometry></collision>
  </link>
  <joint name="panda_joint2" type="revolute">
    <parent link="panda_link1"/><child link="panda_link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link2">
    <collision><geometry><mesh filename="package://panda_like_description/meshes/collision/link2.stl"/></geometry></collision>
  </link>
  <joint name="panda_joint3" type="revolute">
    <parent link="panda_link2"/><child link="panda_link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link3">
    <collision><geometry><mesh filename="package://panda_like_description/meshes/collision/link3.stl"/></geometry></collision>
  </link>
  <joint name="panda_joint4" type="revolute">
    <parent link="panda_link3"/><child link="panda_link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link4">
    <collision><geometry><mesh filename="package://panda_like_description/meshes/collision/link4.stl"/></geometry></collision>
  </link>
  <joint name="panda_joint5" type="revolute">
    <parent link="panda_link4"/><child link="panda_link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link5">
    <collision><geometry><mesh filename="package://panda_like_description/meshes/collision/link5.stl"/></geometry></collision>
  </link>
  <joint name="panda_joint6" type="revolute">
    <parent link="panda_link5"/><child link="panda_link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.0175" upper="3.7525" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link6">
    <collision><geometry><mesh filename="package://panda_like_description/meshes/collision/link6.stl"/></geometry></collision>
  </link>
  <joint name="panda_joint7" type="revolute">
    <parent link="panda_link6"/><child link="panda_link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/>
  </joint>
  <link name="panda_link7">
    <collision><geometry><mesh filename="package://panda_like_description/meshes/collision/link7.stl"/></geometry></collision>
  </link>
  <joint name="panda_joint8" type="fixed">
    <parent link="panda_link7"/><child link="panda_link8"/>
    <origin xyz="0 0 0.107"/>
  </joint>
  <link name="panda_link8"/>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/><child link="panda_hand"/>
    <origin rpy="0 0 -0.7853981633974483"/>
  </joint>
  <link name="panda_hand">
    <collision><geometry><mesh filename="package://panda_like_description/meshes/collision/hand.stl"/></geometry></collision>
  </link>
  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand"/><child link="panda_leftfinger"/>
    <origin xyz="0 0 0.0584"/><axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <link name="panda_leftfinger">
    <collision><geometry><mesh filename="package://panda_like_description/meshes/collision/finger.stl"/></geometry></collision>
  </link>
  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand"/><child link="panda_rightfinger"/>
    <origin xyz="0 0 0.0584"/><axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.04" effort="20" velocity="0.2"/>
    <mimic joint="panda_finger_joint1"/>
  </joint>
  <link name="panda_rightfinger">
    <collision><origin rpy="0 0 3.141592653589793"/><geometry><mesh filename="package://panda_like_description/meshes/collision/finger.stl"/></geometry></collision>
  </link>
  <joint name="panda_grasptarget_hand" type="fixed">
    <parent link="panda_hand"/><child link="panda_grasptarget"/>
    <origin xyz="0 0 0.1034"/>
  </joint>
  <link name="panda_grasptarget"/>
</robot>
