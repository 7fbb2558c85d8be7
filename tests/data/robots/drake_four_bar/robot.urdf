<?xml version="1.0"?>
<!-- Planar four-bar linkage, converted by hand from Drake's
     examples/multibody/four_bar/four_bar.sdf (see SOURCE.md for the commit and
     every change).  Links A (crank), B (coupler), C (rocker), each 4 m long, and
     the ground W ("world").  Drake models the fourth revolute (B-C) with a
     LinearBushingRollPitchYaw between the frames Bc_bushing and Cb_bushing; here that
     joint is the 3d loop of robot.yaml between B_loop and C_loop instead.  The SDF
     gives the three joints no position limits, so they are continuous here. -->
<robot name="four_bar">
  <link name="world"/>
  <link name="A">
    <inertial>
      <origin xyz="2 0 0" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="0.08333333333333334" ixy="0" ixz="0" iyy="29.46666666666666" iyz="0" izz="29.416666666666668"/>
    </inertial>
    <visual>
      <origin xyz="2 0 0" rpy="0 0 0"/>
      <geometry><box size="4.2 0.1 0.2"/></geometry>
      <material name="red"><color rgba="1 0 0 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.01" length="0.15"/></geometry>
      <material name="green"><color rgba="0 1 0 1"/></material>
    </visual>
  </link>
  <link name="B">
    <inertial>
      <origin xyz="2 0 0" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="0.08333333333333334" ixy="0" ixz="0" iyy="29.46666666666666" iyz="0" izz="29.416666666666668"/>
    </inertial>
    <visual>
      <origin xyz="2 0 0" rpy="0 0 0"/>
      <geometry><box size="4.2 0.1 0.2"/></geometry>
      <material name="blue"><color rgba="0 0 1 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 -0.05 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.01" length="0.25"/></geometry>
      <material name="green"/>
    </visual>
    <visual>
      <origin xyz="2 0 -2" rpy="0 0 0"/>
      <geometry><sphere radius="0.1"/></geometry>
      <material name="blue"/>
    </visual>
  </link>
  <link name="C">
    <inertial>
      <origin xyz="2 0 0" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="0.08333333333333334" ixy="0" ixz="0" iyy="29.46666666666666" iyz="0" izz="29.416666666666668"/>
    </inertial>
    <visual>
      <origin xyz="2 0 0" rpy="0 0 0"/>
      <geometry><box size="4.2 0.1 0.2"/></geometry>
      <material name="yellow"><color rgba="1 1 0 1"/></material>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.01" length="0.15"/></geometry>
      <material name="green"/>
    </visual>
  </link>
  <joint name="joint_WA" type="continuous">
    <parent link="world"/>
    <child link="A"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="joint_AB" type="continuous">
    <parent link="A"/>
    <child link="B"/>
    <origin xyz="4 0.1 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="joint_WC" type="continuous">
    <parent link="world"/>
    <child link="C"/>
    <origin xyz="-2 0.2 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <!-- Drake's bushing frames, kept as they are in the SDF (not used by robot.yaml:
       they lie 0.1 m apart along the B-C pin axis). -->
  <link name="Bc_bushing"/>
  <joint name="Bc_bushing_fixed" type="fixed">
    <parent link="B"/>
    <child link="Bc_bushing"/>
    <origin xyz="4 0 0" rpy="-1.57079632679 0 0"/>
  </joint>
  <link name="Cb_bushing"/>
  <joint name="Cb_bushing_fixed" type="fixed">
    <parent link="C"/>
    <child link="Cb_bushing"/>
    <origin xyz="4 0 0" rpy="-1.57079632679 0 0"/>
  </joint>
  <!-- Loop frames (added for robot.yaml): both on the B-C pin axis, at the same
       world y (0.15 m), so that a point (3d) loop is the revolute joint B-C. -->
  <link name="B_loop"/>
  <joint name="B_loop_fixed" type="fixed">
    <parent link="B"/>
    <child link="B_loop"/>
    <origin xyz="4 0.05 0" rpy="0 0 0"/>
  </joint>
  <link name="C_loop"/>
  <joint name="C_loop_fixed" type="fixed">
    <parent link="C"/>
    <child link="C_loop"/>
    <origin xyz="4 -0.05 0" rpy="0 0 0"/>
  </joint>
</robot>
