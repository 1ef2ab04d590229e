<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<package format="2">
  <name>arm6_description</name>
  <version>0.1.0</version>
  <description>A 6-DOF test arm of sast (tests/data): mesh links, two prismatic fingers.</description>
  <maintainer email="sast@example.invalid">sast</maintainer>
  <license>BSD-3-Clause</license>
</package>
