<?xml version="1.0" ?>
<!-- Generated using onshape-to-robot -->
<!-- rsrkit corpus copy: every mesh <visual>/<collision> of the upstream file removed (the
     meshes are Git LFS objects, not in the snapshot); one 4 mm sphere per link instead.
     Kinematics and inertia unchanged. See SOURCE.md. -->
<!-- Onshape https://cad.onshape.com/documents/7836ed39be931c6ece17e007/w/39d557f31a0ba179c9e7bd5b/e/c82436d68c7d00e142abc581 -->
<robot name="robot">
  <!-- Link body_foot_3dprint -->
  <link name="body_foot_3dprint">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0.00290221 0.000112574 0.0132607" rpy="0 0 0"/>
      <mass value="0.0617881"/>
      <inertia ixx="6.91521e-05" ixy="-1.98794e-07" ixz="-4.91678e-08" iyy="6.07324e-05" iyz="-3.02441e-08" izz="0.000110345"/>
    </inertial>
  </link>
  <!-- Link body_down_3dprint -->
  <link name="body_down_3dprint">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="2.19196e-06 0.000620543 0.0201687" rpy="0 0 0"/>
      <mass value="0.78209"/>
      <inertia ixx="0.00233791" ixy="1.10376e-07" ixz="-1.41892e-07" iyy="0.00224458" iyz="-4.46122e-05" izz="0.00254424"/>
    </inertial>
  </link>
  <!-- Link dc15_a01_horn_dummy -->
  <link name="dc15_a01_horn_dummy">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0.0237505 1.13786e-09 0.00335838" rpy="0 0 0"/>
      <mass value="0.00366675"/>
      <inertia ixx="8.57063e-08" ixy="1.81822e-13" ixz="-1.93125e-07" iyy="1.28019e-06" iyz="1.09002e-14" izz="1.26546e-06"/>
    </inertial>
  </link>
  <!-- Link passive_1_link_x -->
  <link name="passive_1_link_x">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-09"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <!-- Link passive_1_link_y -->
  <link name="passive_1_link_y">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-09"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <!-- Link stewart_link_rod -->
  <link name="stewart_link_rod">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0.0425001 8.43768e-11 -1.88428e-09" rpy="0 0 0"/>
      <mass value="0.00503424"/>
      <inertia ixx="2.63976e-08" ixy="-3.69517e-13" ixz="7.12534e-14" iyy="3.65211e-06" iyz="5.21041e-14" izz="3.66473e-06"/>
    </inertial>
  </link>
  <!-- Frame closing_1_1 (dummy link + fixed joint) -->
  <link name="closing_1_1">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="closing_1_1_frame" type="fixed">
    <origin xyz="0.085 -1.38778e-17 0" rpy="-4.80812e-17 3.69195e-17 -3.11194e-17"/>
    <parent link="stewart_link_rod"/>
    <child link="closing_1_1"/>
    <axis xyz="0 0 0"/>
  </joint>
  <!-- Joint from passive_1_link_y to stewart_link_rod -->
  <joint name="passive_1_z" type="revolute">
    <origin xyz="6.93889e-18 0 0" rpy="-4.80812e-17 3.69195e-17 -3.11194e-17"/>
    <parent link="passive_1_link_y"/>
    <child link="stewart_link_rod"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from passive_1_link_x to passive_1_link_y -->
  <joint name="passive_1_y" type="revolute">
    <origin xyz="6.93889e-18 0 0" rpy="-4.80812e-17 3.69195e-17 -3.11194e-17"/>
    <parent link="passive_1_link_x"/>
    <child link="passive_1_link_y"/>
    <axis xyz="0 1 0"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from dc15_a01_horn_dummy to passive_1_link_x -->
  <joint name="passive_1_x" type="revolute">
    <origin xyz="0.04 -1.6545e-10 0.007" rpy="-0.13754 -0.0882156 2.10349"/>
    <parent link="dc15_a01_horn_dummy"/>
    <child link="passive_1_link_x"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from body_down_3dprint to dc15_a01_horn_dummy -->
  <joint name="stewart_1" type="revolute">
    <origin xyz="-0.0328112 0.0304906 0.0418333" rpy="1.5708 5.91241e-14 1.0472"/>
    <parent link="body_down_3dprint"/>
    <child link="dc15_a01_horn_dummy"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="8" lower="-0.837758" upper="1.39626"/>
  </joint>
  <!-- Link dc15_a01_horn_dummy_2 -->
  <link name="dc15_a01_horn_dummy_2">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0.0237505 1.27591e-09 0.00335838" rpy="0 0 0"/>
      <mass value="0.00366675"/>
      <inertia ixx="8.57063e-08" ixy="1.79436e-13" ixz="-1.93125e-07" iyy="1.28019e-06" iyz="1.03818e-14" izz="1.26546e-06"/>
    </inertial>
  </link>
  <!-- Link passive_2_link_x -->
  <link name="passive_2_link_x">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-09"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <!-- Link passive_2_link_y -->
  <link name="passive_2_link_y">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-09"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <!-- Link stewart_link_rod_2 -->
  <link name="stewart_link_rod_2">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0.0214999 -0.0364688 -0.00374429" rpy="0 0 0"/>
      <mass value="0.00503424"/>
      <inertia ixx="2.72424e-06" ixy="1.57393e-06" ixz="1.6134e-07" iyy="9.82586e-07" iyz="-2.75528e-07" izz="3.63642e-06"/>
    </inertial>
  </link>
  <!-- Frame closing_2_1 (dummy link + fixed joint) -->
  <link name="closing_2_1">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="closing_2_1_frame" type="fixed">
    <origin xyz="0.043 -0.0729378 -0.00748861" rpy="3.06617 -0.0882156 2.10349"/>
    <parent link="stewart_link_rod_2"/>
    <child link="closing_2_1"/>
    <axis xyz="0 0 0"/>
  </joint>
  <!-- Joint from passive_2_link_y to stewart_link_rod_2 -->
  <joint name="passive_2_z" type="revolute">
    <origin xyz="-6.93889e-18 0 6.93889e-18" rpy="-4.29816e-30 7.32263e-17 -8.42229e-30"/>
    <parent link="passive_2_link_y"/>
    <child link="stewart_link_rod_2"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from passive_2_link_x to passive_2_link_y -->
  <joint name="passive_2_y" type="revolute">
    <origin xyz="-6.93889e-18 0 6.93889e-18" rpy="-4.29816e-30 7.32263e-17 -8.42229e-30"/>
    <parent link="passive_2_link_x"/>
    <child link="passive_2_link_y"/>
    <axis xyz="0 1 0"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from dc15_a01_horn_dummy_2 to passive_2_link_x -->
  <joint name="passive_2_x" type="revolute">
    <origin xyz="0.04 1.249e-16 0.007" rpy="-3.14159 5.37396e-16 -3.14159"/>
    <parent link="dc15_a01_horn_dummy_2"/>
    <child link="passive_2_link_x"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from body_down_3dprint to dc15_a01_horn_dummy_2 -->
  <joint name="stewart_2" type="revolute">
    <origin xyz="-0.0428112 0.01317 0.0418333" rpy="-1.5708 1.47282e-13 -2.0944"/>
    <parent link="body_down_3dprint"/>
    <child link="dc15_a01_horn_dummy_2"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="8" lower="-1.39626" upper="1.22173"/>
  </joint>
  <!-- Link dc15_a01_horn_dummy_3 -->
  <link name="dc15_a01_horn_dummy_3">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0.0237505 1.27591e-09 0.00335838" rpy="0 0 0"/>
      <mass value="0.00366675"/>
      <inertia ixx="8.57063e-08" ixy="1.79436e-13" ixz="-1.93125e-07" iyy="1.28019e-06" iyz="1.03818e-14" izz="1.26546e-06"/>
    </inertial>
  </link>
  <!-- Link passive_3_link_x -->
  <link name="passive_3_link_x">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-09"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <!-- Link passive_3_link_y -->
  <link name="passive_3_link_y">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-09"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <!-- Link stewart_link_rod_3 -->
  <link name="stewart_link_rod_3">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="-0.0424999 8.43768e-11 -1.88428e-09" rpy="0 0 0"/>
      <mass value="0.00503424"/>
      <inertia ixx="2.63976e-08" ixy="-3.69517e-13" ixz="7.12534e-14" iyy="3.65211e-06" iyz="5.21041e-14" izz="3.66473e-06"/>
    </inertial>
  </link>
  <!-- Frame closing_3_1 (dummy link + fixed joint) -->
  <link name="closing_3_1">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="closing_3_1_frame" type="fixed">
    <origin xyz="-0.085 -1.38778e-17 0" rpy="-4.71809e-17 -7.61919e-18 5.54539e-17"/>
    <parent link="stewart_link_rod_3"/>
    <child link="closing_3_1"/>
    <axis xyz="0 0 0"/>
  </joint>
  <!-- Joint from passive_3_link_y to stewart_link_rod_3 -->
  <joint name="passive_3_z" type="revolute">
    <origin xyz="-6.93889e-18 0 -1.38778e-17" rpy="-4.71809e-17 -7.61919e-18 5.54539e-17"/>
    <parent link="passive_3_link_y"/>
    <child link="stewart_link_rod_3"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from passive_3_link_x to passive_3_link_y -->
  <joint name="passive_3_y" type="revolute">
    <origin xyz="-6.93889e-18 0 -1.38778e-17" rpy="-4.71809e-17 -7.61919e-18 5.54539e-17"/>
    <parent link="passive_3_link_x"/>
    <child link="passive_3_link_y"/>
    <axis xyz="0 1 0"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from dc15_a01_horn_dummy_3 to passive_3_link_x -->
  <joint name="passive_3_x" type="revolute">
    <origin xyz="0.04 8.32667e-17 0.007" rpy="0.373569 0.0882156 -1.0381"/>
    <parent link="dc15_a01_horn_dummy_3"/>
    <child link="passive_3_link_x"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from body_down_3dprint to dc15_a01_horn_dummy_3 -->
  <joint name="stewart_3" type="revolute">
    <origin xyz="-0.01 -0.0436606 0.0418333" rpy="1.5708 5.72146e-14 3.14159"/>
    <parent link="body_down_3dprint"/>
    <child link="dc15_a01_horn_dummy_3"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="8" lower="-0.837758" upper="1.39626"/>
  </joint>
  <!-- Link dc15_a01_horn_dummy_4 -->
  <link name="dc15_a01_horn_dummy_4">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0.0237505 1.27591e-09 0.00335838" rpy="0 0 0"/>
      <mass value="0.00366675"/>
      <inertia ixx="8.57063e-08" ixy="1.79436e-13" ixz="-1.93125e-07" iyy="1.28019e-06" iyz="1.03818e-14" izz="1.26546e-06"/>
    </inertial>
  </link>
  <!-- Link passive_4_link_x -->
  <link name="passive_4_link_x">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-09"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <!-- Link passive_4_link_y -->
  <link name="passive_4_link_y">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-09"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <!-- Link stewart_link_rod_4 -->
  <link name="stewart_link_rod_4">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="-0.0424999 8.43769e-11 -1.88428e-09" rpy="0 0 0"/>
      <mass value="0.00503424"/>
      <inertia ixx="2.63976e-08" ixy="-3.69517e-13" ixz="7.12534e-14" iyy="3.65211e-06" iyz="5.21041e-14" izz="3.66473e-06"/>
    </inertial>
  </link>
  <!-- Frame closing_4_1 (dummy link + fixed joint) -->
  <link name="closing_4_1">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="closing_4_1_frame" type="fixed">
    <origin xyz="-0.085 2.77556e-17 0" rpy="-3.54762e-18 2.76754e-18 -1.40989e-17"/>
    <parent link="stewart_link_rod_4"/>
    <child link="closing_4_1"/>
    <axis xyz="0 0 0"/>
  </joint>
  <!-- Joint from passive_4_link_y to stewart_link_rod_4 -->
  <joint name="passive_4_z" type="revolute">
    <origin xyz="6.93889e-18 0 0" rpy="-3.54762e-18 2.76754e-18 -1.40989e-17"/>
    <parent link="passive_4_link_y"/>
    <child link="stewart_link_rod_4"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from passive_4_link_x to passive_4_link_y -->
  <joint name="passive_4_y" type="revolute">
    <origin xyz="6.93889e-18 0 0" rpy="-3.54762e-18 2.76754e-18 -1.40989e-17"/>
    <parent link="passive_4_link_x"/>
    <child link="passive_4_link_y"/>
    <axis xyz="0 1 0"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from dc15_a01_horn_dummy_4 to passive_4_link_x -->
  <joint name="passive_4_x" type="revolute">
    <origin xyz="0.04 2.77556e-17 0.007" rpy="-0.0860846 0.0882156 1.0381"/>
    <parent link="dc15_a01_horn_dummy_4"/>
    <child link="passive_4_link_x"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from body_down_3dprint to dc15_a01_horn_dummy_4 -->
  <joint name="stewart_4" type="revolute">
    <origin xyz="0.01 -0.0436606 0.0418333" rpy="-1.5708 -7.49452e-14 3.47181e-14"/>
    <parent link="body_down_3dprint"/>
    <child link="dc15_a01_horn_dummy_4"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="8" lower="-1.39626" upper="0.837758"/>
  </joint>
  <!-- Link dc15_a01_horn_dummy_5 -->
  <link name="dc15_a01_horn_dummy_5">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0.0237505 1.27591e-09 0.00335838" rpy="0 0 0"/>
      <mass value="0.00366675"/>
      <inertia ixx="8.57063e-08" ixy="1.79436e-13" ixz="-1.93125e-07" iyy="1.28019e-06" iyz="1.03818e-14" izz="1.26546e-06"/>
    </inertial>
  </link>
  <!-- Link passive_5_link_x -->
  <link name="passive_5_link_x">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-09"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <!-- Link passive_5_link_y -->
  <link name="passive_5_link_y">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-09"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <!-- Link stewart_link_rod_5 -->
  <link name="stewart_link_rod_5">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="-0.0424999 8.43768e-11 -1.88428e-09" rpy="0 0 0"/>
      <mass value="0.00503424"/>
      <inertia ixx="2.63976e-08" ixy="-3.69517e-13" ixz="7.12534e-14" iyy="3.65211e-06" iyz="5.21041e-14" izz="3.66473e-06"/>
    </inertial>
  </link>
  <!-- Frame closing_5_1 (dummy link + fixed joint) -->
  <link name="closing_5_1">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="closing_5_1_frame" type="fixed">
    <origin xyz="-0.085 -1.38778e-17 0" rpy="-1.10888e-16 -3.21444e-17 3.55033e-17"/>
    <parent link="stewart_link_rod_5"/>
    <child link="closing_5_1"/>
    <axis xyz="0 0 0"/>
  </joint>
  <!-- Joint from passive_5_link_y to stewart_link_rod_5 -->
  <joint name="passive_5_z" type="revolute">
    <origin xyz="0 0 -6.93889e-18" rpy="-1.10888e-16 -3.21444e-17 3.55033e-17"/>
    <parent link="passive_5_link_y"/>
    <child link="stewart_link_rod_5"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from passive_5_link_x to passive_5_link_y -->
  <joint name="passive_5_y" type="revolute">
    <origin xyz="0 0 -6.93889e-18" rpy="-1.10888e-16 -3.21444e-17 3.55033e-17"/>
    <parent link="passive_5_link_x"/>
    <child link="passive_5_link_y"/>
    <axis xyz="0 1 0"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from dc15_a01_horn_dummy_5 to passive_5_link_x -->
  <joint name="passive_5_x" type="revolute">
    <origin xyz="0.04 5.55112e-17 0.007" rpy="0.123977 0.0882156 -1.0381"/>
    <parent link="dc15_a01_horn_dummy_5"/>
    <child link="passive_5_link_x"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from body_down_3dprint to dc15_a01_horn_dummy_5 -->
  <joint name="stewart_5" type="revolute">
    <origin xyz="0.0428112 0.01317 0.0418333" rpy="1.5708 -1.79054e-13 -1.0472"/>
    <parent link="body_down_3dprint"/>
    <child link="dc15_a01_horn_dummy_5"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="8" lower="-1.22173" upper="1.39626"/>
  </joint>
  <!-- Link dc15_a01_horn_dummy_6 -->
  <link name="dc15_a01_horn_dummy_6">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0.0237505 1.27591e-09 0.00335838" rpy="0 0 0"/>
      <mass value="0.00366675"/>
      <inertia ixx="8.57063e-08" ixy="1.79436e-13" ixz="-1.93125e-07" iyy="1.28019e-06" iyz="1.03818e-14" izz="1.26546e-06"/>
    </inertial>
  </link>
  <!-- Link passive_6_link_x -->
  <link name="passive_6_link_x">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-09"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <!-- Link passive_6_link_y -->
  <link name="passive_6_link_y">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-09"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <!-- Link stewart_link_rod_6 -->
  <link name="stewart_link_rod_6">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="-0.0424999 8.43768e-11 -1.88428e-09" rpy="0 0 0"/>
      <mass value="0.00503424"/>
      <inertia ixx="2.63976e-08" ixy="-3.69517e-13" ixz="7.12534e-14" iyy="3.65211e-06" iyz="5.21041e-14" izz="3.66473e-06"/>
    </inertial>
  </link>
  <!-- Link passive_7_link_x -->
  <link name="passive_7_link_x">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-09"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <!-- Link passive_7_link_y -->
  <link name="passive_7_link_y">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-09"/>
      <inertia ixx="1e-09" ixy="0" ixz="0" iyy="1e-09" iyz="0" izz="1e-09"/>
    </inertial>
  </link>
  <!-- Link xl_330 -->
  <link name="xl_330">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="-0.0487051 -0.0237648 0.020658" rpy="0 0 0"/>
      <mass value="0.259259"/>
      <inertia ixx="0.000634651" ixy="3.65691e-05" ixz="-2.18087e-05" iyy="0.000587786" iyz="9.29467e-05" izz="0.000460283"/>
    </inertial>
  </link>
  <!-- Frame closing_1_2 (dummy link + fixed joint) -->
  <link name="closing_1_2">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="closing_1_2_frame" type="fixed">
    <origin xyz="0.00768882 -0.0217774 0.0368953" rpy="-2.90143 1.05953 -0.832675"/>
    <parent link="xl_330"/>
    <child link="closing_1_2"/>
    <axis xyz="0 0 0"/>
  </joint>
  <!-- Frame closing_2_2 (dummy link + fixed joint) -->
  <link name="closing_2_2">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="closing_2_2_frame" type="fixed">
    <origin xyz="0.00307947 -0.0167102 0.049105" rpy="-2.90143 1.05953 -0.832675"/>
    <parent link="xl_330"/>
    <child link="closing_2_2"/>
    <axis xyz="0 0 0"/>
  </joint>
  <!-- Frame closing_3_2 (dummy link + fixed joint) -->
  <link name="closing_3_2">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="closing_3_2_frame" type="fixed">
    <origin xyz="-0.0189403 0.0208215 0.050171" rpy="-2.92045 -1.01151 -1.23139"/>
    <parent link="xl_330"/>
    <child link="closing_3_2"/>
    <axis xyz="0 0 0"/>
  </joint>
  <!-- Frame closing_4_2 (dummy link + fixed joint) -->
  <link name="closing_4_2">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="closing_4_2_frame" type="fixed">
    <origin xyz="-0.0214133 0.0278259 0.0383042" rpy="-2.92045 -1.01151 -1.23139"/>
    <parent link="xl_330"/>
    <child link="closing_4_2"/>
    <axis xyz="0 0 0"/>
  </joint>
  <!-- Frame closing_5_2 (dummy link + fixed joint) -->
  <link name="closing_5_2">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="closing_5_2_frame" type="fixed">
    <origin xyz="-0.00708235 0.0120716 0.000342873" rpy="-3.11693 -0.116645 0.52771"/>
    <parent link="xl_330"/>
    <child link="closing_5_2"/>
    <axis xyz="0 0 0"/>
  </joint>
  <!-- Frame camera_optical (dummy link + fixed joint) -->
  <link name="camera_optical">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="camera_optical_frame" type="fixed">
    <origin xyz="-0.0321159 -0.05047 0.00257878" rpy="2.92045 1.01151 1.9102"/>
    <parent link="xl_330"/>
    <child link="camera_optical"/>
    <axis xyz="0 0 0"/>
  </joint>
  <!-- Frame camera (dummy link + fixed joint) -->
  <link name="camera">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="camera_frame" type="fixed">
    <origin xyz="-0.0321159 -0.05047 0.00257878" rpy="1.70724 0.544115 -0.97213"/>
    <parent link="xl_330"/>
    <child link="camera"/>
    <axis xyz="0 0 0"/>
  </joint>
  <!-- Frame head (dummy link + fixed joint) -->
  <link name="head">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <origin xyz="0 0 0" rpy="0 -0 0"/>
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1e-9"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="head_frame" type="fixed">
    <origin xyz="-0.00611127 0.00370522 0.0291364" rpy="1.70724 0.544115 -0.97213"/>
    <parent link="xl_330"/>
    <child link="head"/>
    <axis xyz="0 0 0"/>
  </joint>
  <!-- Link dc15_a01_horn_dummy_7 -->
  <link name="dc15_a01_horn_dummy_7">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="2.09613e-05 -0.0378463 -0.00866471" rpy="0 0 0"/>
      <mass value="0.0105926"/>
      <inertia ixx="2.69314e-05" ixy="2.22219e-09" ixz="3.62599e-10" iyy="2.98203e-07" iyz="-6.63107e-07" izz="2.68876e-05"/>
    </inertial>
  </link>
  <!-- Joint from xl_330 to dc15_a01_horn_dummy_7 -->
  <joint name="right_antenna" type="revolute">
    <origin xyz="-0.0948524 0.0197779 -0.00445785" rpy="1.63922 1.39152 0.701924"/>
    <parent link="xl_330"/>
    <child link="dc15_a01_horn_dummy_7"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="8" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Link dc15_a01_horn_dummy_8 -->
  <link name="dc15_a01_horn_dummy_8">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
    <inertial>
      <origin xyz="2.09613e-05 -0.0378463 -0.00866471" rpy="0 0 0"/>
      <mass value="0.0105926"/>
      <inertia ixx="2.69314e-05" ixy="2.22219e-09" ixz="3.62599e-10" iyy="2.98203e-07" iyz="-6.63107e-07" izz="2.68876e-05"/>
    </inertial>
  </link>
  <!-- Joint from xl_330 to dc15_a01_horn_dummy_8 -->
  <joint name="left_antenna" type="revolute">
    <origin xyz="-0.0764135 -0.0324475 0.0840224" rpy="2.93649 0.508471 2.10225"/>
    <parent link="xl_330"/>
    <child link="dc15_a01_horn_dummy_8"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="8" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from passive_7_link_y to xl_330 -->
  <joint name="passive_7_z" type="revolute">
    <origin xyz="0 0 0" rpy="-7.27418e-17 -2.10388e-17 -4.15523e-17"/>
    <parent link="passive_7_link_y"/>
    <child link="xl_330"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from passive_7_link_x to passive_7_link_y -->
  <joint name="passive_7_y" type="revolute">
    <origin xyz="0 0 0" rpy="-7.27418e-17 -2.10388e-17 -4.15523e-17"/>
    <parent link="passive_7_link_x"/>
    <child link="passive_7_link_y"/>
    <axis xyz="0 1 0"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from stewart_link_rod_6 to passive_7_link_x -->
  <joint name="passive_7_x" type="revolute">
    <origin xyz="-0.085 0 0" rpy="3.14159 2.10388e-17 4.15523e-17"/>
    <parent link="stewart_link_rod_6"/>
    <child link="passive_7_link_x"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from passive_6_link_y to stewart_link_rod_6 -->
  <joint name="passive_6_z" type="revolute">
    <origin xyz="1.38778e-17 0 0" rpy="-7.27418e-17 2.10388e-17 4.15523e-17"/>
    <parent link="passive_6_link_y"/>
    <child link="stewart_link_rod_6"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from passive_6_link_x to passive_6_link_y -->
  <joint name="passive_6_y" type="revolute">
    <origin xyz="1.38778e-17 0 0" rpy="-7.27418e-17 2.10388e-17 4.15523e-17"/>
    <parent link="passive_6_link_x"/>
    <child link="passive_6_link_y"/>
    <axis xyz="0 1 0"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from dc15_a01_horn_dummy_6 to passive_6_link_x -->
  <joint name="passive_6_x" type="revolute">
    <origin xyz="0.04 9.71445e-17 0.007" rpy="3.0613 0.0882156 1.0381"/>
    <parent link="dc15_a01_horn_dummy_6"/>
    <child link="passive_6_link_x"/>
    <axis xyz="1 0 0"/>
    <limit effort="10" velocity="1e+08" lower="-3.141592653589793" upper="3.141592653589793"/>
  </joint>
  <!-- Joint from body_down_3dprint to dc15_a01_horn_dummy_6 -->
  <joint name="stewart_6" type="revolute">
    <origin xyz="0.0328112 0.0304906 0.0418333" rpy="-1.5708 -5.32144e-14 2.0944"/>
    <parent link="body_down_3dprint"/>
    <child link="dc15_a01_horn_dummy_6"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="8" lower="-1.39626" upper="0.837758"/>
  </joint>
  <!-- Joint from body_foot_3dprint to body_down_3dprint -->
  <joint name="yaw_body" type="revolute">
    <origin xyz="-2.45997e-07 6.93889e-18 0.0348" rpy="-3.74039e-16 1.77636e-15 -1.5708"/>
    <parent link="body_foot_3dprint"/>
    <child link="body_down_3dprint"/>
    <axis xyz="0 0 1"/>
    <limit effort="10" velocity="8" lower="-2.79253" upper="2.79253"/>
  </joint>
    <!-- Dummy Link head_oriented_yaw used for constraint setting in placo-kinematics -->
  <link name="dummy_torso_yaw">
    <visual>
      <geometry>
        <sphere radius="0.004"/>
      </geometry>
    </visual>
  </link>
  <!-- Joint from pp01071_turning_bowl to dc15_a01_case_b_dummy -->
  <joint name="dummy_yaw" type="fixed">
    <origin xyz="0 0 0" rpy="3.14 0 1.57"/>
    <!-- <origin xyz="4.85723e-17 -5.60663e-19 0.0339" rpy="3.14159 -2.22045e-16 1.5708"/> -->
    <parent link="body_down_3dprint"/>
    <!-- <parent link="dc15_a01_case_b_dummy"/>   -->
    <child link="dummy_torso_yaw"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
