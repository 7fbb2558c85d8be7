<?xml version='1.0' encoding='utf-8'?>
<robot name="rsr_double_uncoupled">
  <link name="base">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.0686150530285"/>
      <inertia ixx="3.47815576106e-05" ixy="0.0" ixz="0.0" iyy="3.47815576106e-05" iyz="0.0" izz="6.93801417466e-05"/>
    </inertial>
    <visual name="base_disc0">
      <geometry>
        <cylinder radius="0.04497" length="0.004"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <material name="base"/>
    </visual>
    <collision name="base_disc0">
      <geometry>
        <cylinder radius="0.04497" length="0.004"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    </collision>
  </link>
  <link name="l1_platform">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.0686150530285"/>
      <inertia ixx="3.47815576106e-05" ixy="0.0" ixz="0.0" iyy="3.47815576106e-05" iyz="0.0" izz="6.93801417466e-05"/>
    </inertial>
    <visual name="l1_platform_disc0">
      <geometry>
        <cylinder radius="0.04497" length="0.004"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <material name="layer1_platform"/>
    </visual>
    <collision name="l1_platform_disc0">
      <geometry>
        <cylinder radius="0.04497" length="0.004"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    </collision>
  </link>
  <link name="l1_lower_1">
    <inertial>
      <origin xyz="-0.0169143368551 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.00675451216981"/>
      <inertia ixx="6.926791758e-08" ixy="0.0" ixz="0.0" iyy="1.82979632696e-06" iyz="0.0" izz="1.84443028978e-06"/>
    </inertial>
    <visual name="l1_lower_1_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
      <material name="layer1"/>
    </visual>
    <visual name="l1_lower_1_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <material name="layer1"/>
    </visual>
    <visual name="l1_lower_1_knee2">
      <geometry>
        <sphere radius="0.005"/>
      </geometry>
      <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <material name="layer1"/>
    </visual>
    <collision name="l1_lower_1_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
    </collision>
    <collision name="l1_lower_1_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
    </collision>
    <collision name="l1_lower_1_knee2">
      <geometry>
        <sphere radius="0.005"/>
      </geometry>
      <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
    </collision>
  </link>
  <link name="l1_upper_1">
    <inertial>
      <origin xyz="-0.0110046998285 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.0053407954757"/>
      <inertia ixx="5.5130750635e-08" ixy="0.0" ixz="0.0" iyy="9.2449202226e-07" iyz="0.0" izz="9.39125985081e-07"/>
    </inertial>
    <visual name="l1_upper_1_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
      <material name="layer1"/>
    </visual>
    <visual name="l1_upper_1_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <material name="layer1"/>
    </visual>
    <collision name="l1_upper_1_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
    </collision>
    <collision name="l1_upper_1_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="closedloop1_A"/>
  <link name="closedloop1_B"/>
  <link name="l1_lower_2">
    <inertial>
      <origin xyz="-0.0169143368551 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.00675451216981"/>
      <inertia ixx="6.926791758e-08" ixy="0.0" ixz="0.0" iyy="1.82979632696e-06" iyz="0.0" izz="1.84443028978e-06"/>
    </inertial>
    <visual name="l1_lower_2_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
      <material name="layer1"/>
    </visual>
    <visual name="l1_lower_2_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <material name="layer1"/>
    </visual>
    <visual name="l1_lower_2_knee2">
      <geometry>
        <sphere radius="0.005"/>
      </geometry>
      <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <material name="layer1"/>
    </visual>
    <collision name="l1_lower_2_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
    </collision>
    <collision name="l1_lower_2_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
    </collision>
    <collision name="l1_lower_2_knee2">
      <geometry>
        <sphere radius="0.005"/>
      </geometry>
      <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
    </collision>
  </link>
  <link name="l1_upper_2">
    <inertial>
      <origin xyz="-0.0110046998285 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.0053407954757"/>
      <inertia ixx="5.5130750635e-08" ixy="0.0" ixz="0.0" iyy="9.2449202226e-07" iyz="0.0" izz="9.39125985081e-07"/>
    </inertial>
    <visual name="l1_upper_2_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
      <material name="layer1"/>
    </visual>
    <visual name="l1_upper_2_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <material name="layer1"/>
    </visual>
    <collision name="l1_upper_2_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
    </collision>
    <collision name="l1_upper_2_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="closedloop2_A"/>
  <link name="closedloop2_B"/>
  <link name="l1_lower_3">
    <inertial>
      <origin xyz="-0.0169143368551 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.00675451216981"/>
      <inertia ixx="6.926791758e-08" ixy="0.0" ixz="0.0" iyy="1.82979632696e-06" iyz="0.0" izz="1.84443028978e-06"/>
    </inertial>
    <visual name="l1_lower_3_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
      <material name="layer1"/>
    </visual>
    <visual name="l1_lower_3_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <material name="layer1"/>
    </visual>
    <visual name="l1_lower_3_knee2">
      <geometry>
        <sphere radius="0.005"/>
      </geometry>
      <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <material name="layer1"/>
    </visual>
    <collision name="l1_lower_3_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
    </collision>
    <collision name="l1_lower_3_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
    </collision>
    <collision name="l1_lower_3_knee2">
      <geometry>
        <sphere radius="0.005"/>
      </geometry>
      <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
    </collision>
  </link>
  <link name="l1_upper_3">
    <inertial>
      <origin xyz="-0.0110046998285 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.0053407954757"/>
      <inertia ixx="5.5130750635e-08" ixy="0.0" ixz="0.0" iyy="9.2449202226e-07" iyz="0.0" izz="9.39125985081e-07"/>
    </inertial>
    <visual name="l1_upper_3_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
      <material name="layer1"/>
    </visual>
    <visual name="l1_upper_3_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <material name="layer1"/>
    </visual>
    <collision name="l1_upper_3_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
    </collision>
    <collision name="l1_upper_3_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="closedloop3_A"/>
  <link name="closedloop3_B"/>
  <link name="l2_platform">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.0686150530285"/>
      <inertia ixx="3.47815576106e-05" ixy="0.0" ixz="0.0" iyy="3.47815576106e-05" iyz="0.0" izz="6.93801417466e-05"/>
    </inertial>
    <visual name="l2_platform_disc0">
      <geometry>
        <cylinder radius="0.04497" length="0.004"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <material name="layer2_platform"/>
    </visual>
    <collision name="l2_platform_disc0">
      <geometry>
        <cylinder radius="0.04497" length="0.004"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0"/>
    </collision>
  </link>
  <link name="l2_lower_1">
    <inertial>
      <origin xyz="-0.0169143368551 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.00675451216981"/>
      <inertia ixx="6.926791758e-08" ixy="0.0" ixz="0.0" iyy="1.82979632696e-06" iyz="0.0" izz="1.84443028978e-06"/>
    </inertial>
    <visual name="l2_lower_1_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
      <material name="layer2"/>
    </visual>
    <visual name="l2_lower_1_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <material name="layer2"/>
    </visual>
    <visual name="l2_lower_1_knee2">
      <geometry>
        <sphere radius="0.005"/>
      </geometry>
      <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <material name="layer2"/>
    </visual>
    <collision name="l2_lower_1_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
    </collision>
    <collision name="l2_lower_1_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
    </collision>
    <collision name="l2_lower_1_knee2">
      <geometry>
        <sphere radius="0.005"/>
      </geometry>
      <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
    </collision>
  </link>
  <link name="l2_upper_1">
    <inertial>
      <origin xyz="-0.0110046998285 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.0053407954757"/>
      <inertia ixx="5.5130750635e-08" ixy="0.0" ixz="0.0" iyy="9.2449202226e-07" iyz="0.0" izz="9.39125985081e-07"/>
    </inertial>
    <visual name="l2_upper_1_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
      <material name="layer2"/>
    </visual>
    <visual name="l2_upper_1_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <material name="layer2"/>
    </visual>
    <collision name="l2_upper_1_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
    </collision>
    <collision name="l2_upper_1_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="closedloop4_A"/>
  <link name="closedloop4_B"/>
  <link name="l2_lower_2">
    <inertial>
      <origin xyz="-0.0169143368551 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.00675451216981"/>
      <inertia ixx="6.926791758e-08" ixy="0.0" ixz="0.0" iyy="1.82979632696e-06" iyz="0.0" izz="1.84443028978e-06"/>
    </inertial>
    <visual name="l2_lower_2_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
      <material name="layer2"/>
    </visual>
    <visual name="l2_lower_2_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <material name="layer2"/>
    </visual>
    <visual name="l2_lower_2_knee2">
      <geometry>
        <sphere radius="0.005"/>
      </geometry>
      <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <material name="layer2"/>
    </visual>
    <collision name="l2_lower_2_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
    </collision>
    <collision name="l2_lower_2_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
    </collision>
    <collision name="l2_lower_2_knee2">
      <geometry>
        <sphere radius="0.005"/>
      </geometry>
      <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
    </collision>
  </link>
  <link name="l2_upper_2">
    <inertial>
      <origin xyz="-0.0110046998285 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.0053407954757"/>
      <inertia ixx="5.5130750635e-08" ixy="0.0" ixz="0.0" iyy="9.2449202226e-07" iyz="0.0" izz="9.39125985081e-07"/>
    </inertial>
    <visual name="l2_upper_2_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
      <material name="layer2"/>
    </visual>
    <visual name="l2_upper_2_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <material name="layer2"/>
    </visual>
    <collision name="l2_upper_2_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
    </collision>
    <collision name="l2_upper_2_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="closedloop5_A"/>
  <link name="closedloop5_B"/>
  <link name="l2_lower_3">
    <inertial>
      <origin xyz="-0.0169143368551 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.00675451216981"/>
      <inertia ixx="6.926791758e-08" ixy="0.0" ixz="0.0" iyy="1.82979632696e-06" iyz="0.0" izz="1.84443028978e-06"/>
    </inertial>
    <visual name="l2_lower_3_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
      <material name="layer2"/>
    </visual>
    <visual name="l2_lower_3_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <material name="layer2"/>
    </visual>
    <visual name="l2_lower_3_knee2">
      <geometry>
        <sphere radius="0.005"/>
      </geometry>
      <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <material name="layer2"/>
    </visual>
    <collision name="l2_lower_3_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
    </collision>
    <collision name="l2_lower_3_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
    </collision>
    <collision name="l2_lower_3_knee2">
      <geometry>
        <sphere radius="0.005"/>
      </geometry>
      <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
    </collision>
  </link>
  <link name="l2_upper_3">
    <inertial>
      <origin xyz="-0.0110046998285 0.0 0.0" rpy="0.0 0.0 0.0"/>
      <mass value="0.0053407954757"/>
      <inertia ixx="5.5130750635e-08" ixy="0.0" ixz="0.0" iyy="9.2449202226e-07" iyz="0.0" izz="9.39125985081e-07"/>
    </inertial>
    <visual name="l2_upper_3_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
      <material name="layer2"/>
    </visual>
    <visual name="l2_upper_3_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
      <material name="layer2"/>
    </visual>
    <collision name="l2_upper_3_hub0">
      <geometry>
        <cylinder radius="0.0048" length="0.012"/>
      </geometry>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0"/>
    </collision>
    <collision name="l2_upper_3_link1">
      <geometry>
        <cylinder radius="0.003" length="0.03924"/>
      </geometry>
      <origin xyz="-0.01962 0.0 0.0" rpy="0.0 1.5707963267948966 0.0"/>
    </collision>
  </link>
  <link name="closedloop6_A"/>
  <link name="closedloop6_B"/>
  <joint name="l1_platform_joint" type="floating">
    <parent link="base"/>
    <child link="l1_platform"/>
    <origin xyz="0.0 0.0 0.0554937401875" rpy="0.0 0.0 0.0"/>
  </joint>
  <joint name="l1_input_1" type="revolute">
    <parent link="base"/>
    <child link="l1_lower_1"/>
    <origin xyz="0.04497 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="5.0" velocity="10.0" lower="0.0" upper="3.141592653589793"/>
  </joint>
  <joint name="l1_passive_1" type="revolute">
    <parent link="l1_platform"/>
    <child link="l1_upper_1"/>
    <origin xyz="0.04497 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="5.0" velocity="10.0" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <joint name="closedloop1_A_fixed" type="fixed">
    <parent link="l1_lower_1"/>
    <child link="closedloop1_A"/>
    <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <joint name="closedloop1_B_fixed" type="fixed">
    <parent link="l1_upper_1"/>
    <child link="closedloop1_B"/>
    <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <joint name="l1_input_2" type="revolute">
    <parent link="base"/>
    <child link="l1_lower_2"/>
    <origin xyz="-0.022485 0.0389451624082 0.0" rpy="0.0 0.0 2.0943951023931953"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="5.0" velocity="10.0" lower="0.0" upper="3.141592653589793"/>
  </joint>
  <joint name="l1_passive_2" type="revolute">
    <parent link="l1_platform"/>
    <child link="l1_upper_2"/>
    <origin xyz="-0.022485 0.0389451624082 0.0" rpy="0.0 0.0 2.0943951023931953"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="5.0" velocity="10.0" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <joint name="closedloop2_A_fixed" type="fixed">
    <parent link="l1_lower_2"/>
    <child link="closedloop2_A"/>
    <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <joint name="closedloop2_B_fixed" type="fixed">
    <parent link="l1_upper_2"/>
    <child link="closedloop2_B"/>
    <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <joint name="l1_input_3" type="revolute">
    <parent link="base"/>
    <child link="l1_lower_3"/>
    <origin xyz="-0.022485 -0.0389451624082 0.0" rpy="0.0 0.0 -2.0943951023931953"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="5.0" velocity="10.0" lower="0.0" upper="3.141592653589793"/>
  </joint>
  <joint name="l1_passive_3" type="revolute">
    <parent link="l1_platform"/>
    <child link="l1_upper_3"/>
    <origin xyz="-0.022485 -0.0389451624082 0.0" rpy="0.0 0.0 -2.0943951023931953"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="5.0" velocity="10.0" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <joint name="closedloop3_A_fixed" type="fixed">
    <parent link="l1_lower_3"/>
    <child link="closedloop3_A"/>
    <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <joint name="closedloop3_B_fixed" type="fixed">
    <parent link="l1_upper_3"/>
    <child link="closedloop3_B"/>
    <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <joint name="l2_platform_joint" type="floating">
    <parent link="l1_platform"/>
    <child link="l2_platform"/>
    <origin xyz="0.0 0.0 0.0554937401875" rpy="0.0 0.0 0.0"/>
  </joint>
  <joint name="l2_input_1" type="revolute">
    <parent link="l1_platform"/>
    <child link="l2_lower_1"/>
    <origin xyz="0.04497 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="5.0" velocity="10.0" lower="0.0" upper="3.141592653589793"/>
  </joint>
  <joint name="l2_passive_1" type="revolute">
    <parent link="l2_platform"/>
    <child link="l2_upper_1"/>
    <origin xyz="0.04497 0.0 0.0" rpy="0.0 0.0 0.0"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="5.0" velocity="10.0" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <joint name="closedloop4_A_fixed" type="fixed">
    <parent link="l2_lower_1"/>
    <child link="closedloop4_A"/>
    <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <joint name="closedloop4_B_fixed" type="fixed">
    <parent link="l2_upper_1"/>
    <child link="closedloop4_B"/>
    <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <joint name="l2_input_2" type="revolute">
    <parent link="l1_platform"/>
    <child link="l2_lower_2"/>
    <origin xyz="-0.022485 0.0389451624082 0.0" rpy="0.0 0.0 2.0943951023931953"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="5.0" velocity="10.0" lower="0.0" upper="3.141592653589793"/>
  </joint>
  <joint name="l2_passive_2" type="revolute">
    <parent link="l2_platform"/>
    <child link="l2_upper_2"/>
    <origin xyz="-0.022485 0.0389451624082 0.0" rpy="0.0 0.0 2.0943951023931953"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="5.0" velocity="10.0" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <joint name="closedloop5_A_fixed" type="fixed">
    <parent link="l2_lower_2"/>
    <child link="closedloop5_A"/>
    <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <joint name="closedloop5_B_fixed" type="fixed">
    <parent link="l2_upper_2"/>
    <child link="closedloop5_B"/>
    <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <joint name="l2_input_3" type="revolute">
    <parent link="l1_platform"/>
    <child link="l2_lower_3"/>
    <origin xyz="-0.022485 -0.0389451624082 0.0" rpy="0.0 0.0 -2.0943951023931953"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="5.0" velocity="10.0" lower="0.0" upper="3.141592653589793"/>
  </joint>
  <joint name="l2_passive_3" type="revolute">
    <parent link="l2_platform"/>
    <child link="l2_upper_3"/>
    <origin xyz="-0.022485 -0.0389451624082 0.0" rpy="0.0 0.0 -2.0943951023931953"/>
    <axis xyz="0.0 1.0 0.0"/>
    <limit effort="5.0" velocity="10.0" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <joint name="closedloop6_A_fixed" type="fixed">
    <parent link="l2_lower_3"/>
    <child link="closedloop6_A"/>
    <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <joint name="closedloop6_B_fixed" type="fixed">
    <parent link="l2_upper_3"/>
    <child link="closedloop6_B"/>
    <origin xyz="-0.03924 0.0 0.0" rpy="0.0 0.0 0.0"/>
  </joint>
  <material name="base">
    <color rgba="0.55 0.55 0.55 1.0"/>
  </material>
  <material name="layer1">
    <color rgba="0.1125 0.4635 0.7875 1.0"/>
  </material>
  <material name="layer1_platform">
    <color rgba="0.566 0.7262 0.874 1.0"/>
  </material>
  <material name="layer2">
    <color rgba="0.7875 0.4365 0.1125 1.0"/>
  </material>
  <material name="layer2_platform">
    <color rgba="0.874 0.7138 0.566 1.0"/>
  </material>
</robot>
