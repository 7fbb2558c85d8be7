<?xml version="1.0"?>
<!-- Converted by hand from MuJoCo Menagerie ufactory_xarm7/hand.xml (see SOURCE.md); the two equality/connect constraints are the loops of robot.yaml. -->
<robot name="xarm7_gripper">
  <link name="xarm_gripper_base_link">
    <inertial>
      <origin xyz="-0.00065489 -0.0018497 0.048028" rpy="-0.1436399095 -0.01226687746 0.001839979911"/>
      <mass value="0.54156"/>
      <inertia ixx="0.000471093" ixy="0" ixz="0" iyy="0.000332307" iyz="0" izz="0.000254799"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/base_link.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <link name="left_outer_knuckle">
    <inertial>
      <origin xyz="0 0.021559 0.015181" rpy="2.145090757 0 0"/>
      <mass value="0.033618"/>
      <inertia ixx="1.9111e-05" ixy="0" ixz="0" iyy="1.79089e-05" iyz="0" izz="1.90167e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/left_outer_knuckle.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <link name="left_finger">
    <inertial>
      <origin xyz="0 -0.016413 0.029258" rpy="0 -0.327732465 1.570796327"/>
      <mass value="0.048304"/>
      <inertia ixx="1.88037e-05" ixy="0" ixz="0" iyy="1.7493e-05" iyz="0" izz="3.56792e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/left_finger.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <link name="left_inner_knuckle">
    <inertial>
      <origin xyz="1.86601e-06 0.0220468 0.0261335" rpy="-2.85726772e-05 0.7007746676 1.570796424"/>
      <mass value="0.0230126"/>
      <inertia ixx="8.34216e-06" ixy="0" ixz="0" iyy="6.0949e-06" iyz="0" izz="2.75601e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/left_inner_knuckle.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <link name="right_outer_knuckle">
    <inertial>
      <origin xyz="0 -0.021559 0.015181" rpy="0.9965018969 0 0"/>
      <mass value="0.033618"/>
      <inertia ixx="1.9111e-05" ixy="0" ixz="0" iyy="1.79089e-05" iyz="0" izz="1.90167e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/right_outer_knuckle.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <link name="right_finger">
    <inertial>
      <origin xyz="0 0.016413 0.029258" rpy="0 0.3277408366 1.570796327"/>
      <mass value="0.048304"/>
      <inertia ixx="1.88038e-05" ixy="0" ixz="0" iyy="1.7493e-05" iyz="0" izz="3.56779e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/right_finger.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <link name="right_inner_knuckle">
    <inertial>
      <origin xyz="1.866e-06 -0.022047 0.026133" rpy="-2.920732355e-05 -0.7007410763 1.570797966"/>
      <mass value="0.023013"/>
      <inertia ixx="8.34209e-06" ixy="0" ixz="0" iyy="6.0949e-06" iyz="0" izz="2.75601e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/right_inner_knuckle.stl" scale="1 1 1"/></geometry>
    </visual>
  </link>
  <joint name="left_driver_joint" type="revolute">
    <parent link="xarm_gripper_base_link"/>
    <child link="left_outer_knuckle"/>
    <origin xyz="0 0.035 0.059098" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.85" effort="10" velocity="10"/>
  </joint>
  <joint name="left_finger_joint" type="revolute">
    <parent link="left_outer_knuckle"/>
    <child link="left_finger"/>
    <origin xyz="0 0.035465 0.042039" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.85" effort="10" velocity="10"/>
  </joint>
  <joint name="left_inner_knuckle_joint" type="revolute">
    <parent link="xarm_gripper_base_link"/>
    <child link="left_inner_knuckle"/>
    <origin xyz="0 0.02 0.074098" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.85" effort="10" velocity="10"/>
  </joint>
  <joint name="right_driver_joint" type="revolute">
    <parent link="xarm_gripper_base_link"/>
    <child link="right_outer_knuckle"/>
    <origin xyz="0 -0.035 0.059098" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.85" effort="10" velocity="10"/>
  </joint>
  <joint name="right_finger_joint" type="revolute">
    <parent link="right_outer_knuckle"/>
    <child link="right_finger"/>
    <origin xyz="0 -0.035465 0.042039" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.85" effort="10" velocity="10"/>
  </joint>
  <joint name="right_inner_knuckle_joint" type="revolute">
    <parent link="xarm_gripper_base_link"/>
    <child link="right_inner_knuckle"/>
    <origin xyz="0 -0.02 0.074098" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.85" effort="10" velocity="10"/>
  </joint>
  <link name="right_finger_loop"/>
  <joint name="right_finger_loop_fixed" type="fixed">
    <parent link="right_finger"/>
    <child link="right_finger_loop"/>
    <origin xyz="0 0.015 0.015" rpy="0 0 0"/>
  </joint>
  <link name="right_inner_knuckle_loop"/>
  <joint name="right_inner_knuckle_loop_fixed" type="fixed">
    <parent link="right_inner_knuckle"/>
    <child link="right_inner_knuckle_loop"/>
    <origin xyz="0 -0.035465 0.042039" rpy="0 0 0"/>
  </joint>
  <link name="left_finger_loop"/>
  <joint name="left_finger_loop_fixed" type="fixed">
    <parent link="left_finger"/>
    <child link="left_finger_loop"/>
    <origin xyz="0 -0.015 0.015" rpy="0 0 0"/>
  </joint>
  <link name="left_inner_knuckle_loop"/>
  <joint name="left_inner_knuckle_loop_fixed" type="fixed">
    <parent link="left_inner_knuckle"/>
    <child link="left_inner_knuckle_loop"/>
    <origin xyz="0 0.035465 0.042039" rpy="0 0 0"/>
  </joint>
</robot>
