<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<package format="2">
  <name>panda_like_description</name>
  <version>0.1.0</version>
  <description>A Panda-like test arm of sast (tests/data): written for this project from the
    published Franka Emika Panda kinematics (DH parameters, joint limits); not Franka's files.</description>
  <maintainer email="sast@example.invalid">sast</maintainer>
  <license>BSD-3-Clause</license>
</package>
