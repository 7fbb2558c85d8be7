<?xml version="1.0"?>
<!-- Converted by hand from MuJoCo Menagerie robotiq_2f85/2f85.xml (see SOURCE.md); the two equality/connect constraints are the loops of robot.yaml. -->
<robot name="robotiq_2f85">
  <link name="base_mount">
    <inertial>
      <origin xyz="-0.0003605835958 8.536274801e-05 -5.919914145e-05" rpy="0.01071475547 -1.567950477 3.132357037"/>
      <mass value="0.1500028552"/>
      <inertia ixx="0.0001023454891" ixy="0" ixz="0" iyy="5.359968719e-05" iyz="0" izz="5.217176311e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/base_mount.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="base">
    <inertial>
      <origin xyz="0 -2.70394e-05 0.0354675" rpy="-0.003056977619 0 0"/>
      <mass value="0.777441"/>
      <inertia ixx="0.000260285" ixy="0" ixz="0" iyy="0.000225381" iyz="0" izz="0.000152708"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/base.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="right_driver">
    <inertial>
      <origin xyz="2.96931e-12 0.0177547 0.00107314" rpy="1.642515172 0 0"/>
      <mass value="0.00899563"/>
      <inertia ixx="1.72352e-06" ixy="0" ixz="0" iyy="1.60906e-06" iyz="0" izz="3.22006e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/driver.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="right_coupler">
    <inertial>
      <origin xyz="0 0.00301209 0.0232175" rpy="0 0.1290385472 1.570796327"/>
      <mass value="0.0140974"/>
      <inertia ixx="4.16206e-06" ixy="0" ixz="0" iyy="3.52216e-06" iyz="0" izz="8.88131e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/coupler.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="right_spring_link">
    <inertial>
      <origin xyz="-8.65005e-09 0.0181624 0.0212658" rpy="0 0.7068443151 1.570796327"/>
      <mass value="0.0221642"/>
      <inertia ixx="8.96853e-06" ixy="0" ixz="0" iyy="6.71733e-06" iyz="0" izz="2.63931e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/spring_link.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="right_follower">
    <inertial>
      <origin xyz="0 0.006954 0.0059786" rpy="0.3297784135 0 0"/>
      <mass value="0.0125222"/>
      <inertia ixx="2.67415e-06" ixy="0" ixz="0" iyy="2.4559e-06" iyz="0" izz="6.02031e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0.018 -0.0065" rpy="0 0 0"/>
      <geometry><mesh filename="assets/follower.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="right_pad">
    <inertial>
      <origin xyz="0 -0.0025 0.0185" rpy="0 0 1.570796327"/>
      <mass value="0.0035"/>
      <inertia ixx="4.73958e-07" ixy="0" ixz="0" iyy="3.64583e-07" iyz="0" izz="1.23958e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/pad.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="right_silicone_pad">
    <inertial>
      <origin xyz="0 -0.005799999952 0.01851737527" rpy="0 0 1.570796327"/>
      <mass value="0.001302811839"/>
      <inertia ixx="2.008043211e-07" ixy="0" ixz="0" iyy="1.495360064e-07" iyz="0" izz="5.182418101e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/silicone_pad.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="left_driver">
    <inertial>
      <origin xyz="0 0.0177547 0.00107314" rpy="1.642515172 0 0"/>
      <mass value="0.00899563"/>
      <inertia ixx="1.72352e-06" ixy="0" ixz="0" iyy="1.60906e-06" iyz="0" izz="3.22006e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/driver.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="left_coupler">
    <inertial>
      <origin xyz="0 0.00301209 0.0232175" rpy="0 0.1290385472 1.570796327"/>
      <mass value="0.0140974"/>
      <inertia ixx="4.16206e-06" ixy="0" ixz="0" iyy="3.52216e-06" iyz="0" izz="8.88131e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/coupler.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="left_spring_link">
    <inertial>
      <origin xyz="-8.65005e-09 0.0181624 0.0212658" rpy="0 0.7068443151 1.570796327"/>
      <mass value="0.0221642"/>
      <inertia ixx="8.96853e-06" ixy="0" ixz="0" iyy="6.71733e-06" iyz="0" izz="2.63931e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/spring_link.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="left_follower">
    <inertial>
      <origin xyz="0 0.006954 0.0059786" rpy="0.3297784135 0 0"/>
      <mass value="0.0125222"/>
      <inertia ixx="2.67415e-06" ixy="0" ixz="0" iyy="2.4559e-06" iyz="0" izz="6.02031e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0.018 -0.0065" rpy="0 0 0"/>
      <geometry><mesh filename="assets/follower.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="left_pad">
    <inertial>
      <origin xyz="0 -0.0025 0.0185" rpy="0 0 1.570796327"/>
      <mass value="0.0035"/>
      <inertia ixx="4.73958e-07" ixy="0" ixz="0" iyy="3.64583e-07" iyz="0" izz="1.23958e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/pad.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <link name="left_silicone_pad">
    <inertial>
      <origin xyz="0 -0.005799999952 0.01851737527" rpy="0 0 1.570796327"/>
      <mass value="0.001302811839"/>
      <inertia ixx="2.008043211e-07" ixy="0" ixz="0" iyy="1.495360064e-07" iyz="0" izz="5.182418101e-08"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="assets/silicone_pad.stl" scale="0.001 0.001 0.001"/></geometry>
    </visual>
  </link>
  <joint name="base_fixed" type="fixed">
    <parent link="base_mount"/>
    <child link="base"/>
    <origin xyz="0 0 0.0038" rpy="0 0 -1.570796327"/>
  </joint>
  <joint name="right_driver_joint" type="revolute">
    <parent link="base"/>
    <child link="right_driver"/>
    <origin xyz="0 0.0306011 0.054904" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8" effort="10" velocity="10"/>
  </joint>
  <joint name="right_coupler_joint" type="revolute">
    <parent link="right_driver"/>
    <child link="right_coupler"/>
    <origin xyz="0 0.0315 -0.0041" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.57" upper="0" effort="10" velocity="10"/>
  </joint>
  <joint name="right_spring_link_joint" type="revolute">
    <parent link="base"/>
    <child link="right_spring_link"/>
    <origin xyz="0 0.0132 0.0609" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2967059728" upper="0.8" effort="10" velocity="10"/>
  </joint>
  <joint name="right_follower_joint" type="revolute">
    <parent link="right_spring_link"/>
    <child link="right_follower"/>
    <origin xyz="0 0.037 0.044" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.872664" upper="0.872664" effort="10" velocity="10"/>
  </joint>
  <joint name="right_pad_fixed" type="fixed">
    <parent link="right_follower"/>
    <child link="right_pad"/>
    <origin xyz="0 -0.0009 0.00702" rpy="0 0 0"/>
  </joint>
  <joint name="right_silicone_pad_fixed" type="fixed">
    <parent link="right_pad"/>
    <child link="right_silicone_pad"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="left_driver_joint" type="revolute">
    <parent link="base"/>
    <child link="left_driver"/>
    <origin xyz="0 -0.0306011 0.054904" rpy="0 0 3.141592654"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8" effort="10" velocity="10"/>
  </joint>
  <joint name="left_coupler_joint" type="revolute">
    <parent link="left_driver"/>
    <child link="left_coupler"/>
    <origin xyz="0 0.0315 -0.0041" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.57" upper="0" effort="10" velocity="10"/>
  </joint>
  <joint name="left_spring_link_joint" type="revolute">
    <parent link="base"/>
    <child link="left_spring_link"/>
    <origin xyz="0 -0.0132 0.0609" rpy="0 0 3.141592654"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2967059728" upper="0.8" effort="10" velocity="10"/>
  </joint>
  <joint name="left_follower_joint" type="revolute">
    <parent link="left_spring_link"/>
    <child link="left_follower"/>
    <origin xyz="0 0.037 0.044" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.872664" upper="0.872664" effort="10" velocity="10"/>
  </joint>
  <joint name="left_pad_fixed" type="fixed">
    <parent link="left_follower"/>
    <child link="left_pad"/>
    <origin xyz="0 -0.0009 0.00702" rpy="0 0 0"/>
  </joint>
  <joint name="left_silicone_pad_fixed" type="fixed">
    <parent link="left_pad"/>
    <child link="left_silicone_pad"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="right_follower_loop"/>
  <joint name="right_follower_loop_fixed" type="fixed">
    <parent link="right_follower"/>
    <child link="right_follower_loop"/>
    <origin xyz="0 0.018 -0.0065" rpy="0 0 0"/>
  </joint>
  <link name="right_coupler_loop"/>
  <joint name="right_coupler_loop_fixed" type="fixed">
    <parent link="right_coupler"/>
    <child link="right_coupler_loop"/>
    <origin xyz="0 0.0060989 0.047596" rpy="0 0 0"/>
  </joint>
  <link name="left_follower_loop"/>
  <joint name="left_follower_loop_fixed" type="fixed">
    <parent link="left_follower"/>
    <child link="left_follower_loop"/>
    <origin xyz="0 0.018 -0.0065" rpy="0 0 0"/>
  </joint>
  <link name="left_coupler_loop"/>
  <joint name="left_coupler_loop_fixed" type="fixed">
    <parent link="left_coupler"/>
    <child link="left_coupler_loop"/>
    <origin xyz="0 0.0060989 0.047596" rpy="0 0 0"/>
  </joint>
</robot>
