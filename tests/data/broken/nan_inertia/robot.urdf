<?xml version="1.0" encoding="utf-8"?>
<!-- A parallelogram four-bar: the smallest closed loop, one motor. Valid; every
     folder under tests/data/broken/ breaks one thing in it. -->
<robot name="fourbar">
  <link name="base">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/>
    </inertial>
  </link>
  <link name="crank">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="nan" ixy="0" ixz="0" iyy="5e-6" iyz="0" izz="1e-7"/>
    </inertial>
  </link>
  <link name="rocker">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="5e-6" ixy="0" ixz="0" iyy="5e-6" iyz="0" izz="1e-7"/>
    </inertial>
  </link>
  <link name="coupler">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.03"/>
      <inertia ixx="1e-7" ixy="0" ixz="0" iyy="2.5e-5" iyz="0" izz="2.5e-5"/>
    </inertial>
  </link>
  <link name="closedloop1_A"/>
  <link name="closedloop1_B"/>
  <joint name="crank_joint" type="revolute">
    <parent link="base"/>
    <child link="crank"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="5"/>
  </joint>
  <joint name="rocker_joint" type="revolute">
    <parent link="base"/>
    <child link="rocker"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="5"/>
  </joint>
  <joint name="coupler_joint" type="revolute">
    <parent link="crank"/>
    <child link="coupler"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="5"/>
  </joint>
  <joint name="closedloop1_A_fixed" type="fixed">
    <parent link="rocker"/>
    <child link="closedloop1_A"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
  <joint name="closedloop1_B_fixed" type="fixed">
    <parent link="coupler"/>
    <child link="closedloop1_B"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
  </joint>
</robot>
