<?xml version="1.0"?>
<!-- Theo Jansen's Strandbeest, 12 legs on one crank: Drake's
     examples/multibody/strandbeest/model/StrandbeestConstraints.urdf.xacro (with
     Strandbeest.xacro, LegPair.xacro, LegAssembly.xacro, Macros.xacro) expanded by hand
     into plain URDF.  See SOURCE.md for the commit and every change: the floor and its
     weld are dropped (the crossbar is the fixed root here, floating in Drake), every
     drake:linear_bushing_rpy is a 3d loop of robot.yaml between its two frames, and
     Drake's <frame> tags are links on fixed joints. -->
<robot name="Strandbeest">
  <material name="tri_red"><color rgba="0.8 0 0 1"/></material>
  <material name="tri_black"><color rgba="0 0 0 1"/></material>
  <material name="tri_grey"><color rgba="0.6 0.6 0.6 1"/></material>
  <link name="crossbar">
    <inertial>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <mass value="0.5714549544"/>
      <inertia ixx="0.0688698058158" ixy="0" ixz="0" iyy="0.0688698058158" iyz="0" izz="0.000590422575573"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder length="1.2" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="crank_axle">
    <inertial>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <mass value="0.5714549544"/>
      <inertia ixx="0.0688698058158" ixy="0" ixz="0" iyy="0.0688698058158" iyz="0" izz="0.000590422575573"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder length="1.2" radius="0.02"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <joint name="joint_crossbar_crank" type="continuous">
    <axis xyz="0 1 0"/>
    <parent link="crossbar"/>
    <child link="crank_axle"/>
    <origin rpy="0 0 0" xyz="0 0 0.078"/>
  </joint>
  <link name="pair01_leg1_bar_j">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="0.238106231"/>
      <inertia ixx="0.00508355118241" ixy="0" ixz="0" iyy="0.00508355118241" iyz="0" izz="0.000246009406489"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder length="0.5" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair01_leg1_bar_k">
    <inertial>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <mass value="0.294775513978"/>
      <inertia ixx="0.00956448654856" ixy="0" ixz="0" iyy="0.00956448654856" iyz="0" izz="0.000304559645233"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <geometry><cylinder length="0.619" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair01_leg1_bar_c">
    <inertial>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <mass value="0.187151497566"/>
      <inertia ixx="0.00250546183405" ixy="0" ixz="0" iyy="0.00250546183405" iyz="0" izz="0.0001933633935"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <geometry><cylinder length="0.393" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair01_leg1_bar_g">
    <inertial>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <mass value="0.23334410638"/>
      <inertia ixx="0.004789371271" ixy="0" ixz="0" iyy="0.004789371271" iyz="0" izz="0.000241089218359"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <geometry><cylinder length="0.49" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <link name="pair01_leg1_bar_h">
    <inertial>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <mass value="0.174769973554"/>
      <inertia ixx="0.00205191819952" ixy="0" ixz="0" iyy="0.00205191819952" iyz="0" izz="0.000180570904363"/>
    </inertial>
    <visual>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <geometry><cylinder length="0.367" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair01_leg1_bar_i">
    <inertial>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <mass value="0.312871587534"/>
      <inertia ixx="0.0114158538374" ixy="0" ixz="0" iyy="0.0114158538374" iyz="0" izz="0.000323256360126"/>
    </inertial>
    <visual>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <geometry><cylinder length="0.657" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair01_leg1_bar_b">
    <inertial>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <mass value="0.265726553796"/>
      <inertia ixx="0.00703208014017" ixy="0" ixz="0" iyy="0.00703208014017" iyz="0" izz="0.000274546497641"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <geometry><cylinder length="0.558" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair01_leg1_bar_d">
    <inertial>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <mass value="0.190961197262"/>
      <inertia ixx="0.00265754572875" ixy="0" ixz="0" iyy="0.00265754572875" iyz="0" izz="0.000197299544004"/>
    </inertial>
    <visual>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <geometry><cylinder length="0.401" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair01_leg1_bar_e">
    <inertial>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <mass value="0.19762817173"/>
      <inertia ixx="0.00293846989338" ixy="0" ixz="0" iyy="0.00293846989338" iyz="0" izz="0.000204187807386"/>
    </inertial>
    <visual>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <geometry><cylinder length="0.415" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair01_leg1_bar_f">
    <inertial>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <mass value="0.187627710028"/>
      <inertia ixx="0.00252414230565" ixy="0" ixz="0" iyy="0.00252414230565" iyz="0" izz="0.000193855412313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <geometry><cylinder length="0.394" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <joint name="pair01_leg1_joint_j_k" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair01_leg1_bar_j"/>
    <child link="pair01_leg1_bar_k"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <limit lower="-1.8" upper="-1.1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair01_leg1_joint_k_c" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair01_leg1_bar_k"/>
    <child link="pair01_leg1_bar_c"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="1.57079632679" upper="3.14159265359" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair01_leg1_joint_g_h" type="fixed">
    <parent link="pair01_leg1_bar_g"/>
    <child link="pair01_leg1_bar_h"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair01_leg1_joint_g_i" type="fixed">
    <parent link="pair01_leg1_bar_g"/>
    <child link="pair01_leg1_bar_i"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair01_leg1_joint_k_i" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair01_leg1_bar_k"/>
    <child link="pair01_leg1_bar_g"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="-2" upper="-0.05" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair01_leg1_joint_b_d" type="fixed">
    <parent link="pair01_leg1_bar_b"/>
    <child link="pair01_leg1_bar_d"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair01_leg1_joint_b_e" type="fixed">
    <parent link="pair01_leg1_bar_b"/>
    <child link="pair01_leg1_bar_e"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair01_leg1_joint_j_e" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair01_leg1_bar_j"/>
    <child link="pair01_leg1_bar_b"/>
    <origin rpy="0 0 0" xyz="0 0 0.50"/>
    <limit lower="-1.9" upper="-1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair01_leg1_joint_e_f" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair01_leg1_bar_b"/>
    <child link="pair01_leg1_bar_f"/>
    <origin rpy="0 0 0" xyz="0 0 0.558"/>
    <limit lower="-1.7" upper="0.4" effort="0" velocity="1000"/>
  </joint>
  <link name="pair01_leg1_loop_f_g_bushing_frameA"/>
  <joint name="pair01_leg1_loop_f_g_bushing_frameA_fixed" type="fixed">
    <parent link="pair01_leg1_bar_f"/>
    <child link="pair01_leg1_loop_f_g_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.394"/>
  </joint>
  <link name="pair01_leg1_loop_f_g_bushing_frameC"/>
  <joint name="pair01_leg1_loop_f_g_bushing_frameC_fixed" type="fixed">
    <parent link="pair01_leg1_bar_g"/>
    <child link="pair01_leg1_loop_f_g_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0.3624 0 -0.0582"/>
  </joint>
  <link name="pair01_leg1_loop_b_c_bushing_frameA"/>
  <joint name="pair01_leg1_loop_b_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair01_leg1_bar_b"/>
    <child link="pair01_leg1_loop_b_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.2978 0 0.2892"/>
  </joint>
  <link name="pair01_leg1_loop_b_c_bushing_frameC"/>
  <joint name="pair01_leg1_loop_b_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair01_leg1_bar_c"/>
    <child link="pair01_leg1_loop_b_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair01_leg2_bar_j">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="0.238106231"/>
      <inertia ixx="0.00508355118241" ixy="0" ixz="0" iyy="0.00508355118241" iyz="0" izz="0.000246009406489"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder length="0.5" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair01_leg2_bar_k">
    <inertial>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <mass value="0.294775513978"/>
      <inertia ixx="0.00956448654856" ixy="0" ixz="0" iyy="0.00956448654856" iyz="0" izz="0.000304559645233"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <geometry><cylinder length="0.619" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair01_leg2_bar_c">
    <inertial>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <mass value="0.187151497566"/>
      <inertia ixx="0.00250546183405" ixy="0" ixz="0" iyy="0.00250546183405" iyz="0" izz="0.0001933633935"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <geometry><cylinder length="0.393" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair01_leg2_bar_g">
    <inertial>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <mass value="0.23334410638"/>
      <inertia ixx="0.004789371271" ixy="0" ixz="0" iyy="0.004789371271" iyz="0" izz="0.000241089218359"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <geometry><cylinder length="0.49" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <link name="pair01_leg2_bar_h">
    <inertial>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <mass value="0.174769973554"/>
      <inertia ixx="0.00205191819952" ixy="0" ixz="0" iyy="0.00205191819952" iyz="0" izz="0.000180570904363"/>
    </inertial>
    <visual>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <geometry><cylinder length="0.367" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair01_leg2_bar_i">
    <inertial>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <mass value="0.312871587534"/>
      <inertia ixx="0.0114158538374" ixy="0" ixz="0" iyy="0.0114158538374" iyz="0" izz="0.000323256360126"/>
    </inertial>
    <visual>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <geometry><cylinder length="0.657" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair01_leg2_bar_b">
    <inertial>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <mass value="0.265726553796"/>
      <inertia ixx="0.00703208014017" ixy="0" ixz="0" iyy="0.00703208014017" iyz="0" izz="0.000274546497641"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <geometry><cylinder length="0.558" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair01_leg2_bar_d">
    <inertial>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <mass value="0.190961197262"/>
      <inertia ixx="0.00265754572875" ixy="0" ixz="0" iyy="0.00265754572875" iyz="0" izz="0.000197299544004"/>
    </inertial>
    <visual>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <geometry><cylinder length="0.401" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair01_leg2_bar_e">
    <inertial>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <mass value="0.19762817173"/>
      <inertia ixx="0.00293846989338" ixy="0" ixz="0" iyy="0.00293846989338" iyz="0" izz="0.000204187807386"/>
    </inertial>
    <visual>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <geometry><cylinder length="0.415" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair01_leg2_bar_f">
    <inertial>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <mass value="0.187627710028"/>
      <inertia ixx="0.00252414230565" ixy="0" ixz="0" iyy="0.00252414230565" iyz="0" izz="0.000193855412313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <geometry><cylinder length="0.394" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <joint name="pair01_leg2_joint_j_k" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair01_leg2_bar_j"/>
    <child link="pair01_leg2_bar_k"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <limit lower="-1.8" upper="-1.1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair01_leg2_joint_k_c" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair01_leg2_bar_k"/>
    <child link="pair01_leg2_bar_c"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="1.57079632679" upper="3.14159265359" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair01_leg2_joint_g_h" type="fixed">
    <parent link="pair01_leg2_bar_g"/>
    <child link="pair01_leg2_bar_h"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair01_leg2_joint_g_i" type="fixed">
    <parent link="pair01_leg2_bar_g"/>
    <child link="pair01_leg2_bar_i"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair01_leg2_joint_k_i" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair01_leg2_bar_k"/>
    <child link="pair01_leg2_bar_g"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="-2" upper="-0.05" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair01_leg2_joint_b_d" type="fixed">
    <parent link="pair01_leg2_bar_b"/>
    <child link="pair01_leg2_bar_d"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair01_leg2_joint_b_e" type="fixed">
    <parent link="pair01_leg2_bar_b"/>
    <child link="pair01_leg2_bar_e"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair01_leg2_joint_j_e" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair01_leg2_bar_j"/>
    <child link="pair01_leg2_bar_b"/>
    <origin rpy="0 0 0" xyz="0 0 0.50"/>
    <limit lower="-1.9" upper="-1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair01_leg2_joint_e_f" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair01_leg2_bar_b"/>
    <child link="pair01_leg2_bar_f"/>
    <origin rpy="0 0 0" xyz="0 0 0.558"/>
    <limit lower="-1.7" upper="0.4" effort="0" velocity="1000"/>
  </joint>
  <link name="pair01_leg2_loop_f_g_bushing_frameA"/>
  <joint name="pair01_leg2_loop_f_g_bushing_frameA_fixed" type="fixed">
    <parent link="pair01_leg2_bar_f"/>
    <child link="pair01_leg2_loop_f_g_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.394"/>
  </joint>
  <link name="pair01_leg2_loop_f_g_bushing_frameC"/>
  <joint name="pair01_leg2_loop_f_g_bushing_frameC_fixed" type="fixed">
    <parent link="pair01_leg2_bar_g"/>
    <child link="pair01_leg2_loop_f_g_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0.3624 0 -0.0582"/>
  </joint>
  <link name="pair01_leg2_loop_b_c_bushing_frameA"/>
  <joint name="pair01_leg2_loop_b_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair01_leg2_bar_b"/>
    <child link="pair01_leg2_loop_b_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.2978 0 0.2892"/>
  </joint>
  <link name="pair01_leg2_loop_b_c_bushing_frameC"/>
  <joint name="pair01_leg2_loop_b_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair01_leg2_bar_c"/>
    <child link="pair01_leg2_loop_b_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair01_bar_l">
    <inertial>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <mass value="0.037144572036"/>
      <inertia ixx="3.80210317284e-05" ixy="0" ixz="0" iyy="3.80210317284e-05" iyz="0" izz="3.83774674122e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <geometry><cylinder length="0.078" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair01_bar_a">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.36192147112"/>
      <inertia ixx="0.0176074539588" ixy="0" ixz="0" iyy="0.0176074539588" iyz="0" izz="0.000373934297863"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.76" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair01_bar_m">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="0.0714318693"/>
      <inertia ixx="0.000170836165911" ixy="0" ixz="0" iyy="0.000170836165911" iyz="0" izz="7.38028219466e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder length="0.15" radius="0.01"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <joint name="pair01_joint_l_a" type="fixed">
    <parent link="pair01_bar_l"/>
    <child link="pair01_bar_a"/>
    <origin rpy="0 -1.5707963267948966 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair01_leg1_joint_m_j" type="continuous">
    <axis xyz="0 1 0"/>
    <parent link="pair01_bar_m"/>
    <child link="pair01_leg1_bar_j"/>
    <origin rpy="0 0 0" xyz="0 0 0.15"/>
  </joint>
  <joint name="pair01_leg2_joint_m_j" type="continuous">
    <axis xyz="0 1 0"/>
    <parent link="pair01_bar_m"/>
    <child link="pair01_leg2_bar_j"/>
    <origin rpy="0 0 3.141592653589793" xyz="0 0 0.15"/>
  </joint>
  <link name="pair01_leg1_loop_a_c_bushing_frameA"/>
  <joint name="pair01_leg1_loop_a_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair01_bar_a"/>
    <child link="pair01_leg1_loop_a_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.38"/>
  </joint>
  <link name="pair01_leg1_loop_a_c_bushing_frameC"/>
  <joint name="pair01_leg1_loop_a_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair01_leg1_bar_c"/>
    <child link="pair01_leg1_loop_a_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair01_leg2_loop_a_c_bushing_frameA"/>
  <joint name="pair01_leg2_loop_a_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair01_bar_a"/>
    <child link="pair01_leg2_loop_a_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 3.141592653589793" xyz="0 0 -0.38"/>
  </joint>
  <link name="pair01_leg2_loop_a_c_bushing_frameC"/>
  <joint name="pair01_leg2_loop_a_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair01_leg2_bar_c"/>
    <child link="pair01_leg2_loop_a_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <joint name="pair01_joint_crossbar_l" type="fixed">
    <axis xyz="0 1 0"/>
    <parent link="crossbar"/>
    <child link="pair01_bar_l"/>
    <origin rpy="0 0 0" xyz="0 0.6 0"/>
  </joint>
  <joint name="pair01_joint_crank_axle_m" type="fixed">
    <axis xyz="0 1 0"/>
    <parent link="crank_axle"/>
    <child link="pair01_bar_m"/>
    <origin rpy="0 0 0" xyz="0 0.6 0"/>
  </joint>
  <link name="pair02_leg1_bar_j">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="0.238106231"/>
      <inertia ixx="0.00508355118241" ixy="0" ixz="0" iyy="0.00508355118241" iyz="0" izz="0.000246009406489"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder length="0.5" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair02_leg1_bar_k">
    <inertial>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <mass value="0.294775513978"/>
      <inertia ixx="0.00956448654856" ixy="0" ixz="0" iyy="0.00956448654856" iyz="0" izz="0.000304559645233"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <geometry><cylinder length="0.619" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair02_leg1_bar_c">
    <inertial>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <mass value="0.187151497566"/>
      <inertia ixx="0.00250546183405" ixy="0" ixz="0" iyy="0.00250546183405" iyz="0" izz="0.0001933633935"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <geometry><cylinder length="0.393" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair02_leg1_bar_g">
    <inertial>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <mass value="0.23334410638"/>
      <inertia ixx="0.004789371271" ixy="0" ixz="0" iyy="0.004789371271" iyz="0" izz="0.000241089218359"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <geometry><cylinder length="0.49" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <link name="pair02_leg1_bar_h">
    <inertial>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <mass value="0.174769973554"/>
      <inertia ixx="0.00205191819952" ixy="0" ixz="0" iyy="0.00205191819952" iyz="0" izz="0.000180570904363"/>
    </inertial>
    <visual>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <geometry><cylinder length="0.367" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair02_leg1_bar_i">
    <inertial>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <mass value="0.312871587534"/>
      <inertia ixx="0.0114158538374" ixy="0" ixz="0" iyy="0.0114158538374" iyz="0" izz="0.000323256360126"/>
    </inertial>
    <visual>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <geometry><cylinder length="0.657" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair02_leg1_bar_b">
    <inertial>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <mass value="0.265726553796"/>
      <inertia ixx="0.00703208014017" ixy="0" ixz="0" iyy="0.00703208014017" iyz="0" izz="0.000274546497641"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <geometry><cylinder length="0.558" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair02_leg1_bar_d">
    <inertial>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <mass value="0.190961197262"/>
      <inertia ixx="0.00265754572875" ixy="0" ixz="0" iyy="0.00265754572875" iyz="0" izz="0.000197299544004"/>
    </inertial>
    <visual>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <geometry><cylinder length="0.401" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair02_leg1_bar_e">
    <inertial>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <mass value="0.19762817173"/>
      <inertia ixx="0.00293846989338" ixy="0" ixz="0" iyy="0.00293846989338" iyz="0" izz="0.000204187807386"/>
    </inertial>
    <visual>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <geometry><cylinder length="0.415" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair02_leg1_bar_f">
    <inertial>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <mass value="0.187627710028"/>
      <inertia ixx="0.00252414230565" ixy="0" ixz="0" iyy="0.00252414230565" iyz="0" izz="0.000193855412313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <geometry><cylinder length="0.394" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <joint name="pair02_leg1_joint_j_k" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair02_leg1_bar_j"/>
    <child link="pair02_leg1_bar_k"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <limit lower="-1.8" upper="-1.1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair02_leg1_joint_k_c" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair02_leg1_bar_k"/>
    <child link="pair02_leg1_bar_c"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="1.57079632679" upper="3.14159265359" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair02_leg1_joint_g_h" type="fixed">
    <parent link="pair02_leg1_bar_g"/>
    <child link="pair02_leg1_bar_h"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair02_leg1_joint_g_i" type="fixed">
    <parent link="pair02_leg1_bar_g"/>
    <child link="pair02_leg1_bar_i"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair02_leg1_joint_k_i" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair02_leg1_bar_k"/>
    <child link="pair02_leg1_bar_g"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="-2" upper="-0.05" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair02_leg1_joint_b_d" type="fixed">
    <parent link="pair02_leg1_bar_b"/>
    <child link="pair02_leg1_bar_d"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair02_leg1_joint_b_e" type="fixed">
    <parent link="pair02_leg1_bar_b"/>
    <child link="pair02_leg1_bar_e"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair02_leg1_joint_j_e" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair02_leg1_bar_j"/>
    <child link="pair02_leg1_bar_b"/>
    <origin rpy="0 0 0" xyz="0 0 0.50"/>
    <limit lower="-1.9" upper="-1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair02_leg1_joint_e_f" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair02_leg1_bar_b"/>
    <child link="pair02_leg1_bar_f"/>
    <origin rpy="0 0 0" xyz="0 0 0.558"/>
    <limit lower="-1.7" upper="0.4" effort="0" velocity="1000"/>
  </joint>
  <link name="pair02_leg1_loop_f_g_bushing_frameA"/>
  <joint name="pair02_leg1_loop_f_g_bushing_frameA_fixed" type="fixed">
    <parent link="pair02_leg1_bar_f"/>
    <child link="pair02_leg1_loop_f_g_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.394"/>
  </joint>
  <link name="pair02_leg1_loop_f_g_bushing_frameC"/>
  <joint name="pair02_leg1_loop_f_g_bushing_frameC_fixed" type="fixed">
    <parent link="pair02_leg1_bar_g"/>
    <child link="pair02_leg1_loop_f_g_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0.3624 0 -0.0582"/>
  </joint>
  <link name="pair02_leg1_loop_b_c_bushing_frameA"/>
  <joint name="pair02_leg1_loop_b_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair02_leg1_bar_b"/>
    <child link="pair02_leg1_loop_b_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.2978 0 0.2892"/>
  </joint>
  <link name="pair02_leg1_loop_b_c_bushing_frameC"/>
  <joint name="pair02_leg1_loop_b_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair02_leg1_bar_c"/>
    <child link="pair02_leg1_loop_b_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair02_leg2_bar_j">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="0.238106231"/>
      <inertia ixx="0.00508355118241" ixy="0" ixz="0" iyy="0.00508355118241" iyz="0" izz="0.000246009406489"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder length="0.5" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair02_leg2_bar_k">
    <inertial>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <mass value="0.294775513978"/>
      <inertia ixx="0.00956448654856" ixy="0" ixz="0" iyy="0.00956448654856" iyz="0" izz="0.000304559645233"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <geometry><cylinder length="0.619" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair02_leg2_bar_c">
    <inertial>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <mass value="0.187151497566"/>
      <inertia ixx="0.00250546183405" ixy="0" ixz="0" iyy="0.00250546183405" iyz="0" izz="0.0001933633935"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <geometry><cylinder length="0.393" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair02_leg2_bar_g">
    <inertial>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <mass value="0.23334410638"/>
      <inertia ixx="0.004789371271" ixy="0" ixz="0" iyy="0.004789371271" iyz="0" izz="0.000241089218359"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <geometry><cylinder length="0.49" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <link name="pair02_leg2_bar_h">
    <inertial>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <mass value="0.174769973554"/>
      <inertia ixx="0.00205191819952" ixy="0" ixz="0" iyy="0.00205191819952" iyz="0" izz="0.000180570904363"/>
    </inertial>
    <visual>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <geometry><cylinder length="0.367" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair02_leg2_bar_i">
    <inertial>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <mass value="0.312871587534"/>
      <inertia ixx="0.0114158538374" ixy="0" ixz="0" iyy="0.0114158538374" iyz="0" izz="0.000323256360126"/>
    </inertial>
    <visual>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <geometry><cylinder length="0.657" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair02_leg2_bar_b">
    <inertial>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <mass value="0.265726553796"/>
      <inertia ixx="0.00703208014017" ixy="0" ixz="0" iyy="0.00703208014017" iyz="0" izz="0.000274546497641"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <geometry><cylinder length="0.558" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair02_leg2_bar_d">
    <inertial>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <mass value="0.190961197262"/>
      <inertia ixx="0.00265754572875" ixy="0" ixz="0" iyy="0.00265754572875" iyz="0" izz="0.000197299544004"/>
    </inertial>
    <visual>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <geometry><cylinder length="0.401" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair02_leg2_bar_e">
    <inertial>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <mass value="0.19762817173"/>
      <inertia ixx="0.00293846989338" ixy="0" ixz="0" iyy="0.00293846989338" iyz="0" izz="0.000204187807386"/>
    </inertial>
    <visual>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <geometry><cylinder length="0.415" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair02_leg2_bar_f">
    <inertial>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <mass value="0.187627710028"/>
      <inertia ixx="0.00252414230565" ixy="0" ixz="0" iyy="0.00252414230565" iyz="0" izz="0.000193855412313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <geometry><cylinder length="0.394" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <joint name="pair02_leg2_joint_j_k" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair02_leg2_bar_j"/>
    <child link="pair02_leg2_bar_k"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <limit lower="-1.8" upper="-1.1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair02_leg2_joint_k_c" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair02_leg2_bar_k"/>
    <child link="pair02_leg2_bar_c"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="1.57079632679" upper="3.14159265359" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair02_leg2_joint_g_h" type="fixed">
    <parent link="pair02_leg2_bar_g"/>
    <child link="pair02_leg2_bar_h"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair02_leg2_joint_g_i" type="fixed">
    <parent link="pair02_leg2_bar_g"/>
    <child link="pair02_leg2_bar_i"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair02_leg2_joint_k_i" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair02_leg2_bar_k"/>
    <child link="pair02_leg2_bar_g"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="-2" upper="-0.05" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair02_leg2_joint_b_d" type="fixed">
    <parent link="pair02_leg2_bar_b"/>
    <child link="pair02_leg2_bar_d"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair02_leg2_joint_b_e" type="fixed">
    <parent link="pair02_leg2_bar_b"/>
    <child link="pair02_leg2_bar_e"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair02_leg2_joint_j_e" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair02_leg2_bar_j"/>
    <child link="pair02_leg2_bar_b"/>
    <origin rpy="0 0 0" xyz="0 0 0.50"/>
    <limit lower="-1.9" upper="-1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair02_leg2_joint_e_f" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair02_leg2_bar_b"/>
    <child link="pair02_leg2_bar_f"/>
    <origin rpy="0 0 0" xyz="0 0 0.558"/>
    <limit lower="-1.7" upper="0.4" effort="0" velocity="1000"/>
  </joint>
  <link name="pair02_leg2_loop_f_g_bushing_frameA"/>
  <joint name="pair02_leg2_loop_f_g_bushing_frameA_fixed" type="fixed">
    <parent link="pair02_leg2_bar_f"/>
    <child link="pair02_leg2_loop_f_g_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.394"/>
  </joint>
  <link name="pair02_leg2_loop_f_g_bushing_frameC"/>
  <joint name="pair02_leg2_loop_f_g_bushing_frameC_fixed" type="fixed">
    <parent link="pair02_leg2_bar_g"/>
    <child link="pair02_leg2_loop_f_g_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0.3624 0 -0.0582"/>
  </joint>
  <link name="pair02_leg2_loop_b_c_bushing_frameA"/>
  <joint name="pair02_leg2_loop_b_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair02_leg2_bar_b"/>
    <child link="pair02_leg2_loop_b_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.2978 0 0.2892"/>
  </joint>
  <link name="pair02_leg2_loop_b_c_bushing_frameC"/>
  <joint name="pair02_leg2_loop_b_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair02_leg2_bar_c"/>
    <child link="pair02_leg2_loop_b_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair02_bar_l">
    <inertial>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <mass value="0.037144572036"/>
      <inertia ixx="3.80210317284e-05" ixy="0" ixz="0" iyy="3.80210317284e-05" iyz="0" izz="3.83774674122e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <geometry><cylinder length="0.078" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair02_bar_a">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.36192147112"/>
      <inertia ixx="0.0176074539588" ixy="0" ixz="0" iyy="0.0176074539588" iyz="0" izz="0.000373934297863"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.76" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair02_bar_m">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="0.0714318693"/>
      <inertia ixx="0.000170836165911" ixy="0" ixz="0" iyy="0.000170836165911" iyz="0" izz="7.38028219466e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder length="0.15" radius="0.01"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <joint name="pair02_joint_l_a" type="fixed">
    <parent link="pair02_bar_l"/>
    <child link="pair02_bar_a"/>
    <origin rpy="0 -1.5707963267948966 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair02_leg1_joint_m_j" type="continuous">
    <axis xyz="0 1 0"/>
    <parent link="pair02_bar_m"/>
    <child link="pair02_leg1_bar_j"/>
    <origin rpy="0 0 0" xyz="0 0 0.15"/>
  </joint>
  <joint name="pair02_leg2_joint_m_j" type="continuous">
    <axis xyz="0 1 0"/>
    <parent link="pair02_bar_m"/>
    <child link="pair02_leg2_bar_j"/>
    <origin rpy="0 0 3.141592653589793" xyz="0 0 0.15"/>
  </joint>
  <link name="pair02_leg1_loop_a_c_bushing_frameA"/>
  <joint name="pair02_leg1_loop_a_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair02_bar_a"/>
    <child link="pair02_leg1_loop_a_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.38"/>
  </joint>
  <link name="pair02_leg1_loop_a_c_bushing_frameC"/>
  <joint name="pair02_leg1_loop_a_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair02_leg1_bar_c"/>
    <child link="pair02_leg1_loop_a_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair02_leg2_loop_a_c_bushing_frameA"/>
  <joint name="pair02_leg2_loop_a_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair02_bar_a"/>
    <child link="pair02_leg2_loop_a_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 3.141592653589793" xyz="0 0 -0.38"/>
  </joint>
  <link name="pair02_leg2_loop_a_c_bushing_frameC"/>
  <joint name="pair02_leg2_loop_a_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair02_leg2_bar_c"/>
    <child link="pair02_leg2_loop_a_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <joint name="pair02_joint_crossbar_l" type="fixed">
    <axis xyz="0 1 0"/>
    <parent link="crossbar"/>
    <child link="pair02_bar_l"/>
    <origin rpy="0 0 0" xyz="0 0.36 0"/>
  </joint>
  <joint name="pair02_joint_crank_axle_m" type="fixed">
    <axis xyz="0 1 0"/>
    <parent link="crank_axle"/>
    <child link="pair02_bar_m"/>
    <origin rpy="0 2.0943951023931953 0" xyz="0 0.36 0"/>
  </joint>
  <link name="pair03_leg1_bar_j">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="0.238106231"/>
      <inertia ixx="0.00508355118241" ixy="0" ixz="0" iyy="0.00508355118241" iyz="0" izz="0.000246009406489"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder length="0.5" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair03_leg1_bar_k">
    <inertial>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <mass value="0.294775513978"/>
      <inertia ixx="0.00956448654856" ixy="0" ixz="0" iyy="0.00956448654856" iyz="0" izz="0.000304559645233"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <geometry><cylinder length="0.619" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair03_leg1_bar_c">
    <inertial>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <mass value="0.187151497566"/>
      <inertia ixx="0.00250546183405" ixy="0" ixz="0" iyy="0.00250546183405" iyz="0" izz="0.0001933633935"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <geometry><cylinder length="0.393" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair03_leg1_bar_g">
    <inertial>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <mass value="0.23334410638"/>
      <inertia ixx="0.004789371271" ixy="0" ixz="0" iyy="0.004789371271" iyz="0" izz="0.000241089218359"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <geometry><cylinder length="0.49" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <link name="pair03_leg1_bar_h">
    <inertial>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <mass value="0.174769973554"/>
      <inertia ixx="0.00205191819952" ixy="0" ixz="0" iyy="0.00205191819952" iyz="0" izz="0.000180570904363"/>
    </inertial>
    <visual>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <geometry><cylinder length="0.367" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair03_leg1_bar_i">
    <inertial>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <mass value="0.312871587534"/>
      <inertia ixx="0.0114158538374" ixy="0" ixz="0" iyy="0.0114158538374" iyz="0" izz="0.000323256360126"/>
    </inertial>
    <visual>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <geometry><cylinder length="0.657" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair03_leg1_bar_b">
    <inertial>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <mass value="0.265726553796"/>
      <inertia ixx="0.00703208014017" ixy="0" ixz="0" iyy="0.00703208014017" iyz="0" izz="0.000274546497641"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <geometry><cylinder length="0.558" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair03_leg1_bar_d">
    <inertial>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <mass value="0.190961197262"/>
      <inertia ixx="0.00265754572875" ixy="0" ixz="0" iyy="0.00265754572875" iyz="0" izz="0.000197299544004"/>
    </inertial>
    <visual>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <geometry><cylinder length="0.401" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair03_leg1_bar_e">
    <inertial>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <mass value="0.19762817173"/>
      <inertia ixx="0.00293846989338" ixy="0" ixz="0" iyy="0.00293846989338" iyz="0" izz="0.000204187807386"/>
    </inertial>
    <visual>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <geometry><cylinder length="0.415" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair03_leg1_bar_f">
    <inertial>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <mass value="0.187627710028"/>
      <inertia ixx="0.00252414230565" ixy="0" ixz="0" iyy="0.00252414230565" iyz="0" izz="0.000193855412313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <geometry><cylinder length="0.394" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <joint name="pair03_leg1_joint_j_k" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair03_leg1_bar_j"/>
    <child link="pair03_leg1_bar_k"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <limit lower="-1.8" upper="-1.1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair03_leg1_joint_k_c" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair03_leg1_bar_k"/>
    <child link="pair03_leg1_bar_c"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="1.57079632679" upper="3.14159265359" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair03_leg1_joint_g_h" type="fixed">
    <parent link="pair03_leg1_bar_g"/>
    <child link="pair03_leg1_bar_h"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair03_leg1_joint_g_i" type="fixed">
    <parent link="pair03_leg1_bar_g"/>
    <child link="pair03_leg1_bar_i"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair03_leg1_joint_k_i" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair03_leg1_bar_k"/>
    <child link="pair03_leg1_bar_g"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="-2" upper="-0.05" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair03_leg1_joint_b_d" type="fixed">
    <parent link="pair03_leg1_bar_b"/>
    <child link="pair03_leg1_bar_d"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair03_leg1_joint_b_e" type="fixed">
    <parent link="pair03_leg1_bar_b"/>
    <child link="pair03_leg1_bar_e"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair03_leg1_joint_j_e" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair03_leg1_bar_j"/>
    <child link="pair03_leg1_bar_b"/>
    <origin rpy="0 0 0" xyz="0 0 0.50"/>
    <limit lower="-1.9" upper="-1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair03_leg1_joint_e_f" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair03_leg1_bar_b"/>
    <child link="pair03_leg1_bar_f"/>
    <origin rpy="0 0 0" xyz="0 0 0.558"/>
    <limit lower="-1.7" upper="0.4" effort="0" velocity="1000"/>
  </joint>
  <link name="pair03_leg1_loop_f_g_bushing_frameA"/>
  <joint name="pair03_leg1_loop_f_g_bushing_frameA_fixed" type="fixed">
    <parent link="pair03_leg1_bar_f"/>
    <child link="pair03_leg1_loop_f_g_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.394"/>
  </joint>
  <link name="pair03_leg1_loop_f_g_bushing_frameC"/>
  <joint name="pair03_leg1_loop_f_g_bushing_frameC_fixed" type="fixed">
    <parent link="pair03_leg1_bar_g"/>
    <child link="pair03_leg1_loop_f_g_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0.3624 0 -0.0582"/>
  </joint>
  <link name="pair03_leg1_loop_b_c_bushing_frameA"/>
  <joint name="pair03_leg1_loop_b_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair03_leg1_bar_b"/>
    <child link="pair03_leg1_loop_b_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.2978 0 0.2892"/>
  </joint>
  <link name="pair03_leg1_loop_b_c_bushing_frameC"/>
  <joint name="pair03_leg1_loop_b_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair03_leg1_bar_c"/>
    <child link="pair03_leg1_loop_b_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair03_leg2_bar_j">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="0.238106231"/>
      <inertia ixx="0.00508355118241" ixy="0" ixz="0" iyy="0.00508355118241" iyz="0" izz="0.000246009406489"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder length="0.5" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair03_leg2_bar_k">
    <inertial>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <mass value="0.294775513978"/>
      <inertia ixx="0.00956448654856" ixy="0" ixz="0" iyy="0.00956448654856" iyz="0" izz="0.000304559645233"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <geometry><cylinder length="0.619" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair03_leg2_bar_c">
    <inertial>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <mass value="0.187151497566"/>
      <inertia ixx="0.00250546183405" ixy="0" ixz="0" iyy="0.00250546183405" iyz="0" izz="0.0001933633935"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <geometry><cylinder length="0.393" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair03_leg2_bar_g">
    <inertial>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <mass value="0.23334410638"/>
      <inertia ixx="0.004789371271" ixy="0" ixz="0" iyy="0.004789371271" iyz="0" izz="0.000241089218359"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <geometry><cylinder length="0.49" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <link name="pair03_leg2_bar_h">
    <inertial>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <mass value="0.174769973554"/>
      <inertia ixx="0.00205191819952" ixy="0" ixz="0" iyy="0.00205191819952" iyz="0" izz="0.000180570904363"/>
    </inertial>
    <visual>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <geometry><cylinder length="0.367" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair03_leg2_bar_i">
    <inertial>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <mass value="0.312871587534"/>
      <inertia ixx="0.0114158538374" ixy="0" ixz="0" iyy="0.0114158538374" iyz="0" izz="0.000323256360126"/>
    </inertial>
    <visual>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <geometry><cylinder length="0.657" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair03_leg2_bar_b">
    <inertial>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <mass value="0.265726553796"/>
      <inertia ixx="0.00703208014017" ixy="0" ixz="0" iyy="0.00703208014017" iyz="0" izz="0.000274546497641"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <geometry><cylinder length="0.558" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair03_leg2_bar_d">
    <inertial>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <mass value="0.190961197262"/>
      <inertia ixx="0.00265754572875" ixy="0" ixz="0" iyy="0.00265754572875" iyz="0" izz="0.000197299544004"/>
    </inertial>
    <visual>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <geometry><cylinder length="0.401" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair03_leg2_bar_e">
    <inertial>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <mass value="0.19762817173"/>
      <inertia ixx="0.00293846989338" ixy="0" ixz="0" iyy="0.00293846989338" iyz="0" izz="0.000204187807386"/>
    </inertial>
    <visual>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <geometry><cylinder length="0.415" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair03_leg2_bar_f">
    <inertial>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <mass value="0.187627710028"/>
      <inertia ixx="0.00252414230565" ixy="0" ixz="0" iyy="0.00252414230565" iyz="0" izz="0.000193855412313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <geometry><cylinder length="0.394" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <joint name="pair03_leg2_joint_j_k" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair03_leg2_bar_j"/>
    <child link="pair03_leg2_bar_k"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <limit lower="-1.8" upper="-1.1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair03_leg2_joint_k_c" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair03_leg2_bar_k"/>
    <child link="pair03_leg2_bar_c"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="1.57079632679" upper="3.14159265359" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair03_leg2_joint_g_h" type="fixed">
    <parent link="pair03_leg2_bar_g"/>
    <child link="pair03_leg2_bar_h"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair03_leg2_joint_g_i" type="fixed">
    <parent link="pair03_leg2_bar_g"/>
    <child link="pair03_leg2_bar_i"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair03_leg2_joint_k_i" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair03_leg2_bar_k"/>
    <child link="pair03_leg2_bar_g"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="-2" upper="-0.05" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair03_leg2_joint_b_d" type="fixed">
    <parent link="pair03_leg2_bar_b"/>
    <child link="pair03_leg2_bar_d"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair03_leg2_joint_b_e" type="fixed">
    <parent link="pair03_leg2_bar_b"/>
    <child link="pair03_leg2_bar_e"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair03_leg2_joint_j_e" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair03_leg2_bar_j"/>
    <child link="pair03_leg2_bar_b"/>
    <origin rpy="0 0 0" xyz="0 0 0.50"/>
    <limit lower="-1.9" upper="-1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair03_leg2_joint_e_f" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair03_leg2_bar_b"/>
    <child link="pair03_leg2_bar_f"/>
    <origin rpy="0 0 0" xyz="0 0 0.558"/>
    <limit lower="-1.7" upper="0.4" effort="0" velocity="1000"/>
  </joint>
  <link name="pair03_leg2_loop_f_g_bushing_frameA"/>
  <joint name="pair03_leg2_loop_f_g_bushing_frameA_fixed" type="fixed">
    <parent link="pair03_leg2_bar_f"/>
    <child link="pair03_leg2_loop_f_g_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.394"/>
  </joint>
  <link name="pair03_leg2_loop_f_g_bushing_frameC"/>
  <joint name="pair03_leg2_loop_f_g_bushing_frameC_fixed" type="fixed">
    <parent link="pair03_leg2_bar_g"/>
    <child link="pair03_leg2_loop_f_g_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0.3624 0 -0.0582"/>
  </joint>
  <link name="pair03_leg2_loop_b_c_bushing_frameA"/>
  <joint name="pair03_leg2_loop_b_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair03_leg2_bar_b"/>
    <child link="pair03_leg2_loop_b_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.2978 0 0.2892"/>
  </joint>
  <link name="pair03_leg2_loop_b_c_bushing_frameC"/>
  <joint name="pair03_leg2_loop_b_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair03_leg2_bar_c"/>
    <child link="pair03_leg2_loop_b_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair03_bar_l">
    <inertial>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <mass value="0.037144572036"/>
      <inertia ixx="3.80210317284e-05" ixy="0" ixz="0" iyy="3.80210317284e-05" iyz="0" izz="3.83774674122e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <geometry><cylinder length="0.078" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair03_bar_a">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.36192147112"/>
      <inertia ixx="0.0176074539588" ixy="0" ixz="0" iyy="0.0176074539588" iyz="0" izz="0.000373934297863"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.76" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair03_bar_m">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="0.0714318693"/>
      <inertia ixx="0.000170836165911" ixy="0" ixz="0" iyy="0.000170836165911" iyz="0" izz="7.38028219466e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder length="0.15" radius="0.01"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <joint name="pair03_joint_l_a" type="fixed">
    <parent link="pair03_bar_l"/>
    <child link="pair03_bar_a"/>
    <origin rpy="0 -1.5707963267948966 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair03_leg1_joint_m_j" type="continuous">
    <axis xyz="0 1 0"/>
    <parent link="pair03_bar_m"/>
    <child link="pair03_leg1_bar_j"/>
    <origin rpy="0 0 0" xyz="0 0 0.15"/>
  </joint>
  <joint name="pair03_leg2_joint_m_j" type="continuous">
    <axis xyz="0 1 0"/>
    <parent link="pair03_bar_m"/>
    <child link="pair03_leg2_bar_j"/>
    <origin rpy="0 0 3.141592653589793" xyz="0 0 0.15"/>
  </joint>
  <link name="pair03_leg1_loop_a_c_bushing_frameA"/>
  <joint name="pair03_leg1_loop_a_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair03_bar_a"/>
    <child link="pair03_leg1_loop_a_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.38"/>
  </joint>
  <link name="pair03_leg1_loop_a_c_bushing_frameC"/>
  <joint name="pair03_leg1_loop_a_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair03_leg1_bar_c"/>
    <child link="pair03_leg1_loop_a_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair03_leg2_loop_a_c_bushing_frameA"/>
  <joint name="pair03_leg2_loop_a_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair03_bar_a"/>
    <child link="pair03_leg2_loop_a_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 3.141592653589793" xyz="0 0 -0.38"/>
  </joint>
  <link name="pair03_leg2_loop_a_c_bushing_frameC"/>
  <joint name="pair03_leg2_loop_a_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair03_leg2_bar_c"/>
    <child link="pair03_leg2_loop_a_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <joint name="pair03_joint_crossbar_l" type="fixed">
    <axis xyz="0 1 0"/>
    <parent link="crossbar"/>
    <child link="pair03_bar_l"/>
    <origin rpy="0 0 0" xyz="0 0.12 0"/>
  </joint>
  <joint name="pair03_joint_crank_axle_m" type="fixed">
    <axis xyz="0 1 0"/>
    <parent link="crank_axle"/>
    <child link="pair03_bar_m"/>
    <origin rpy="0 4.1887902047863905 0" xyz="0 0.12 0"/>
  </joint>
  <link name="pair04_leg1_bar_j">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="0.238106231"/>
      <inertia ixx="0.00508355118241" ixy="0" ixz="0" iyy="0.00508355118241" iyz="0" izz="0.000246009406489"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder length="0.5" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair04_leg1_bar_k">
    <inertial>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <mass value="0.294775513978"/>
      <inertia ixx="0.00956448654856" ixy="0" ixz="0" iyy="0.00956448654856" iyz="0" izz="0.000304559645233"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <geometry><cylinder length="0.619" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair04_leg1_bar_c">
    <inertial>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <mass value="0.187151497566"/>
      <inertia ixx="0.00250546183405" ixy="0" ixz="0" iyy="0.00250546183405" iyz="0" izz="0.0001933633935"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <geometry><cylinder length="0.393" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair04_leg1_bar_g">
    <inertial>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <mass value="0.23334410638"/>
      <inertia ixx="0.004789371271" ixy="0" ixz="0" iyy="0.004789371271" iyz="0" izz="0.000241089218359"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <geometry><cylinder length="0.49" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <link name="pair04_leg1_bar_h">
    <inertial>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <mass value="0.174769973554"/>
      <inertia ixx="0.00205191819952" ixy="0" ixz="0" iyy="0.00205191819952" iyz="0" izz="0.000180570904363"/>
    </inertial>
    <visual>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <geometry><cylinder length="0.367" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair04_leg1_bar_i">
    <inertial>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <mass value="0.312871587534"/>
      <inertia ixx="0.0114158538374" ixy="0" ixz="0" iyy="0.0114158538374" iyz="0" izz="0.000323256360126"/>
    </inertial>
    <visual>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <geometry><cylinder length="0.657" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair04_leg1_bar_b">
    <inertial>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <mass value="0.265726553796"/>
      <inertia ixx="0.00703208014017" ixy="0" ixz="0" iyy="0.00703208014017" iyz="0" izz="0.000274546497641"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <geometry><cylinder length="0.558" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair04_leg1_bar_d">
    <inertial>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <mass value="0.190961197262"/>
      <inertia ixx="0.00265754572875" ixy="0" ixz="0" iyy="0.00265754572875" iyz="0" izz="0.000197299544004"/>
    </inertial>
    <visual>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <geometry><cylinder length="0.401" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair04_leg1_bar_e">
    <inertial>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <mass value="0.19762817173"/>
      <inertia ixx="0.00293846989338" ixy="0" ixz="0" iyy="0.00293846989338" iyz="0" izz="0.000204187807386"/>
    </inertial>
    <visual>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <geometry><cylinder length="0.415" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair04_leg1_bar_f">
    <inertial>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <mass value="0.187627710028"/>
      <inertia ixx="0.00252414230565" ixy="0" ixz="0" iyy="0.00252414230565" iyz="0" izz="0.000193855412313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <geometry><cylinder length="0.394" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <joint name="pair04_leg1_joint_j_k" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair04_leg1_bar_j"/>
    <child link="pair04_leg1_bar_k"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <limit lower="-1.8" upper="-1.1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair04_leg1_joint_k_c" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair04_leg1_bar_k"/>
    <child link="pair04_leg1_bar_c"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="1.57079632679" upper="3.14159265359" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair04_leg1_joint_g_h" type="fixed">
    <parent link="pair04_leg1_bar_g"/>
    <child link="pair04_leg1_bar_h"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair04_leg1_joint_g_i" type="fixed">
    <parent link="pair04_leg1_bar_g"/>
    <child link="pair04_leg1_bar_i"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair04_leg1_joint_k_i" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair04_leg1_bar_k"/>
    <child link="pair04_leg1_bar_g"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="-2" upper="-0.05" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair04_leg1_joint_b_d" type="fixed">
    <parent link="pair04_leg1_bar_b"/>
    <child link="pair04_leg1_bar_d"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair04_leg1_joint_b_e" type="fixed">
    <parent link="pair04_leg1_bar_b"/>
    <child link="pair04_leg1_bar_e"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair04_leg1_joint_j_e" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair04_leg1_bar_j"/>
    <child link="pair04_leg1_bar_b"/>
    <origin rpy="0 0 0" xyz="0 0 0.50"/>
    <limit lower="-1.9" upper="-1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair04_leg1_joint_e_f" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair04_leg1_bar_b"/>
    <child link="pair04_leg1_bar_f"/>
    <origin rpy="0 0 0" xyz="0 0 0.558"/>
    <limit lower="-1.7" upper="0.4" effort="0" velocity="1000"/>
  </joint>
  <link name="pair04_leg1_loop_f_g_bushing_frameA"/>
  <joint name="pair04_leg1_loop_f_g_bushing_frameA_fixed" type="fixed">
    <parent link="pair04_leg1_bar_f"/>
    <child link="pair04_leg1_loop_f_g_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.394"/>
  </joint>
  <link name="pair04_leg1_loop_f_g_bushing_frameC"/>
  <joint name="pair04_leg1_loop_f_g_bushing_frameC_fixed" type="fixed">
    <parent link="pair04_leg1_bar_g"/>
    <child link="pair04_leg1_loop_f_g_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0.3624 0 -0.0582"/>
  </joint>
  <link name="pair04_leg1_loop_b_c_bushing_frameA"/>
  <joint name="pair04_leg1_loop_b_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair04_leg1_bar_b"/>
    <child link="pair04_leg1_loop_b_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.2978 0 0.2892"/>
  </joint>
  <link name="pair04_leg1_loop_b_c_bushing_frameC"/>
  <joint name="pair04_leg1_loop_b_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair04_leg1_bar_c"/>
    <child link="pair04_leg1_loop_b_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair04_leg2_bar_j">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="0.238106231"/>
      <inertia ixx="0.00508355118241" ixy="0" ixz="0" iyy="0.00508355118241" iyz="0" izz="0.000246009406489"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder length="0.5" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair04_leg2_bar_k">
    <inertial>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <mass value="0.294775513978"/>
      <inertia ixx="0.00956448654856" ixy="0" ixz="0" iyy="0.00956448654856" iyz="0" izz="0.000304559645233"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <geometry><cylinder length="0.619" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair04_leg2_bar_c">
    <inertial>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <mass value="0.187151497566"/>
      <inertia ixx="0.00250546183405" ixy="0" ixz="0" iyy="0.00250546183405" iyz="0" izz="0.0001933633935"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <geometry><cylinder length="0.393" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair04_leg2_bar_g">
    <inertial>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <mass value="0.23334410638"/>
      <inertia ixx="0.004789371271" ixy="0" ixz="0" iyy="0.004789371271" iyz="0" izz="0.000241089218359"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <geometry><cylinder length="0.49" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <link name="pair04_leg2_bar_h">
    <inertial>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <mass value="0.174769973554"/>
      <inertia ixx="0.00205191819952" ixy="0" ixz="0" iyy="0.00205191819952" iyz="0" izz="0.000180570904363"/>
    </inertial>
    <visual>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <geometry><cylinder length="0.367" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair04_leg2_bar_i">
    <inertial>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <mass value="0.312871587534"/>
      <inertia ixx="0.0114158538374" ixy="0" ixz="0" iyy="0.0114158538374" iyz="0" izz="0.000323256360126"/>
    </inertial>
    <visual>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <geometry><cylinder length="0.657" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair04_leg2_bar_b">
    <inertial>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <mass value="0.265726553796"/>
      <inertia ixx="0.00703208014017" ixy="0" ixz="0" iyy="0.00703208014017" iyz="0" izz="0.000274546497641"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <geometry><cylinder length="0.558" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair04_leg2_bar_d">
    <inertial>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <mass value="0.190961197262"/>
      <inertia ixx="0.00265754572875" ixy="0" ixz="0" iyy="0.00265754572875" iyz="0" izz="0.000197299544004"/>
    </inertial>
    <visual>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <geometry><cylinder length="0.401" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair04_leg2_bar_e">
    <inertial>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <mass value="0.19762817173"/>
      <inertia ixx="0.00293846989338" ixy="0" ixz="0" iyy="0.00293846989338" iyz="0" izz="0.000204187807386"/>
    </inertial>
    <visual>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <geometry><cylinder length="0.415" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair04_leg2_bar_f">
    <inertial>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <mass value="0.187627710028"/>
      <inertia ixx="0.00252414230565" ixy="0" ixz="0" iyy="0.00252414230565" iyz="0" izz="0.000193855412313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <geometry><cylinder length="0.394" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <joint name="pair04_leg2_joint_j_k" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair04_leg2_bar_j"/>
    <child link="pair04_leg2_bar_k"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <limit lower="-1.8" upper="-1.1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair04_leg2_joint_k_c" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair04_leg2_bar_k"/>
    <child link="pair04_leg2_bar_c"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="1.57079632679" upper="3.14159265359" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair04_leg2_joint_g_h" type="fixed">
    <parent link="pair04_leg2_bar_g"/>
    <child link="pair04_leg2_bar_h"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair04_leg2_joint_g_i" type="fixed">
    <parent link="pair04_leg2_bar_g"/>
    <child link="pair04_leg2_bar_i"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair04_leg2_joint_k_i" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair04_leg2_bar_k"/>
    <child link="pair04_leg2_bar_g"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="-2" upper="-0.05" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair04_leg2_joint_b_d" type="fixed">
    <parent link="pair04_leg2_bar_b"/>
    <child link="pair04_leg2_bar_d"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair04_leg2_joint_b_e" type="fixed">
    <parent link="pair04_leg2_bar_b"/>
    <child link="pair04_leg2_bar_e"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair04_leg2_joint_j_e" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair04_leg2_bar_j"/>
    <child link="pair04_leg2_bar_b"/>
    <origin rpy="0 0 0" xyz="0 0 0.50"/>
    <limit lower="-1.9" upper="-1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair04_leg2_joint_e_f" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair04_leg2_bar_b"/>
    <child link="pair04_leg2_bar_f"/>
    <origin rpy="0 0 0" xyz="0 0 0.558"/>
    <limit lower="-1.7" upper="0.4" effort="0" velocity="1000"/>
  </joint>
  <link name="pair04_leg2_loop_f_g_bushing_frameA"/>
  <joint name="pair04_leg2_loop_f_g_bushing_frameA_fixed" type="fixed">
    <parent link="pair04_leg2_bar_f"/>
    <child link="pair04_leg2_loop_f_g_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.394"/>
  </joint>
  <link name="pair04_leg2_loop_f_g_bushing_frameC"/>
  <joint name="pair04_leg2_loop_f_g_bushing_frameC_fixed" type="fixed">
    <parent link="pair04_leg2_bar_g"/>
    <child link="pair04_leg2_loop_f_g_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0.3624 0 -0.0582"/>
  </joint>
  <link name="pair04_leg2_loop_b_c_bushing_frameA"/>
  <joint name="pair04_leg2_loop_b_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair04_leg2_bar_b"/>
    <child link="pair04_leg2_loop_b_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.2978 0 0.2892"/>
  </joint>
  <link name="pair04_leg2_loop_b_c_bushing_frameC"/>
  <joint name="pair04_leg2_loop_b_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair04_leg2_bar_c"/>
    <child link="pair04_leg2_loop_b_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair04_bar_l">
    <inertial>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <mass value="0.037144572036"/>
      <inertia ixx="3.80210317284e-05" ixy="0" ixz="0" iyy="3.80210317284e-05" iyz="0" izz="3.83774674122e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <geometry><cylinder length="0.078" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair04_bar_a">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.36192147112"/>
      <inertia ixx="0.0176074539588" ixy="0" ixz="0" iyy="0.0176074539588" iyz="0" izz="0.000373934297863"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.76" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair04_bar_m">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="0.0714318693"/>
      <inertia ixx="0.000170836165911" ixy="0" ixz="0" iyy="0.000170836165911" iyz="0" izz="7.38028219466e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder length="0.15" radius="0.01"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <joint name="pair04_joint_l_a" type="fixed">
    <parent link="pair04_bar_l"/>
    <child link="pair04_bar_a"/>
    <origin rpy="0 -1.5707963267948966 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair04_leg1_joint_m_j" type="continuous">
    <axis xyz="0 1 0"/>
    <parent link="pair04_bar_m"/>
    <child link="pair04_leg1_bar_j"/>
    <origin rpy="0 0 0" xyz="0 0 0.15"/>
  </joint>
  <joint name="pair04_leg2_joint_m_j" type="continuous">
    <axis xyz="0 1 0"/>
    <parent link="pair04_bar_m"/>
    <child link="pair04_leg2_bar_j"/>
    <origin rpy="0 0 3.141592653589793" xyz="0 0 0.15"/>
  </joint>
  <link name="pair04_leg1_loop_a_c_bushing_frameA"/>
  <joint name="pair04_leg1_loop_a_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair04_bar_a"/>
    <child link="pair04_leg1_loop_a_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.38"/>
  </joint>
  <link name="pair04_leg1_loop_a_c_bushing_frameC"/>
  <joint name="pair04_leg1_loop_a_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair04_leg1_bar_c"/>
    <child link="pair04_leg1_loop_a_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair04_leg2_loop_a_c_bushing_frameA"/>
  <joint name="pair04_leg2_loop_a_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair04_bar_a"/>
    <child link="pair04_leg2_loop_a_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 3.141592653589793" xyz="0 0 -0.38"/>
  </joint>
  <link name="pair04_leg2_loop_a_c_bushing_frameC"/>
  <joint name="pair04_leg2_loop_a_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair04_leg2_bar_c"/>
    <child link="pair04_leg2_loop_a_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <joint name="pair04_joint_crossbar_l" type="fixed">
    <axis xyz="0 1 0"/>
    <parent link="crossbar"/>
    <child link="pair04_bar_l"/>
    <origin rpy="0 0 0" xyz="0 -0.12 0"/>
  </joint>
  <joint name="pair04_joint_crank_axle_m" type="fixed">
    <axis xyz="0 1 0"/>
    <parent link="crank_axle"/>
    <child link="pair04_bar_m"/>
    <origin rpy="0 1.0471975511965976 0" xyz="0 -0.12 0"/>
  </joint>
  <link name="pair05_leg1_bar_j">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="0.238106231"/>
      <inertia ixx="0.00508355118241" ixy="0" ixz="0" iyy="0.00508355118241" iyz="0" izz="0.000246009406489"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder length="0.5" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair05_leg1_bar_k">
    <inertial>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <mass value="0.294775513978"/>
      <inertia ixx="0.00956448654856" ixy="0" ixz="0" iyy="0.00956448654856" iyz="0" izz="0.000304559645233"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <geometry><cylinder length="0.619" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair05_leg1_bar_c">
    <inertial>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <mass value="0.187151497566"/>
      <inertia ixx="0.00250546183405" ixy="0" ixz="0" iyy="0.00250546183405" iyz="0" izz="0.0001933633935"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <geometry><cylinder length="0.393" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair05_leg1_bar_g">
    <inertial>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <mass value="0.23334410638"/>
      <inertia ixx="0.004789371271" ixy="0" ixz="0" iyy="0.004789371271" iyz="0" izz="0.000241089218359"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <geometry><cylinder length="0.49" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <link name="pair05_leg1_bar_h">
    <inertial>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <mass value="0.174769973554"/>
      <inertia ixx="0.00205191819952" ixy="0" ixz="0" iyy="0.00205191819952" iyz="0" izz="0.000180570904363"/>
    </inertial>
    <visual>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <geometry><cylinder length="0.367" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair05_leg1_bar_i">
    <inertial>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <mass value="0.312871587534"/>
      <inertia ixx="0.0114158538374" ixy="0" ixz="0" iyy="0.0114158538374" iyz="0" izz="0.000323256360126"/>
    </inertial>
    <visual>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <geometry><cylinder length="0.657" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair05_leg1_bar_b">
    <inertial>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <mass value="0.265726553796"/>
      <inertia ixx="0.00703208014017" ixy="0" ixz="0" iyy="0.00703208014017" iyz="0" izz="0.000274546497641"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <geometry><cylinder length="0.558" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair05_leg1_bar_d">
    <inertial>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <mass value="0.190961197262"/>
      <inertia ixx="0.00265754572875" ixy="0" ixz="0" iyy="0.00265754572875" iyz="0" izz="0.000197299544004"/>
    </inertial>
    <visual>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <geometry><cylinder length="0.401" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair05_leg1_bar_e">
    <inertial>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <mass value="0.19762817173"/>
      <inertia ixx="0.00293846989338" ixy="0" ixz="0" iyy="0.00293846989338" iyz="0" izz="0.000204187807386"/>
    </inertial>
    <visual>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <geometry><cylinder length="0.415" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair05_leg1_bar_f">
    <inertial>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <mass value="0.187627710028"/>
      <inertia ixx="0.00252414230565" ixy="0" ixz="0" iyy="0.00252414230565" iyz="0" izz="0.000193855412313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <geometry><cylinder length="0.394" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <joint name="pair05_leg1_joint_j_k" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair05_leg1_bar_j"/>
    <child link="pair05_leg1_bar_k"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <limit lower="-1.8" upper="-1.1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair05_leg1_joint_k_c" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair05_leg1_bar_k"/>
    <child link="pair05_leg1_bar_c"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="1.57079632679" upper="3.14159265359" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair05_leg1_joint_g_h" type="fixed">
    <parent link="pair05_leg1_bar_g"/>
    <child link="pair05_leg1_bar_h"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair05_leg1_joint_g_i" type="fixed">
    <parent link="pair05_leg1_bar_g"/>
    <child link="pair05_leg1_bar_i"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair05_leg1_joint_k_i" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair05_leg1_bar_k"/>
    <child link="pair05_leg1_bar_g"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="-2" upper="-0.05" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair05_leg1_joint_b_d" type="fixed">
    <parent link="pair05_leg1_bar_b"/>
    <child link="pair05_leg1_bar_d"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair05_leg1_joint_b_e" type="fixed">
    <parent link="pair05_leg1_bar_b"/>
    <child link="pair05_leg1_bar_e"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair05_leg1_joint_j_e" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair05_leg1_bar_j"/>
    <child link="pair05_leg1_bar_b"/>
    <origin rpy="0 0 0" xyz="0 0 0.50"/>
    <limit lower="-1.9" upper="-1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair05_leg1_joint_e_f" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair05_leg1_bar_b"/>
    <child link="pair05_leg1_bar_f"/>
    <origin rpy="0 0 0" xyz="0 0 0.558"/>
    <limit lower="-1.7" upper="0.4" effort="0" velocity="1000"/>
  </joint>
  <link name="pair05_leg1_loop_f_g_bushing_frameA"/>
  <joint name="pair05_leg1_loop_f_g_bushing_frameA_fixed" type="fixed">
    <parent link="pair05_leg1_bar_f"/>
    <child link="pair05_leg1_loop_f_g_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.394"/>
  </joint>
  <link name="pair05_leg1_loop_f_g_bushing_frameC"/>
  <joint name="pair05_leg1_loop_f_g_bushing_frameC_fixed" type="fixed">
    <parent link="pair05_leg1_bar_g"/>
    <child link="pair05_leg1_loop_f_g_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0.3624 0 -0.0582"/>
  </joint>
  <link name="pair05_leg1_loop_b_c_bushing_frameA"/>
  <joint name="pair05_leg1_loop_b_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair05_leg1_bar_b"/>
    <child link="pair05_leg1_loop_b_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.2978 0 0.2892"/>
  </joint>
  <link name="pair05_leg1_loop_b_c_bushing_frameC"/>
  <joint name="pair05_leg1_loop_b_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair05_leg1_bar_c"/>
    <child link="pair05_leg1_loop_b_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair05_leg2_bar_j">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="0.238106231"/>
      <inertia ixx="0.00508355118241" ixy="0" ixz="0" iyy="0.00508355118241" iyz="0" izz="0.000246009406489"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder length="0.5" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair05_leg2_bar_k">
    <inertial>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <mass value="0.294775513978"/>
      <inertia ixx="0.00956448654856" ixy="0" ixz="0" iyy="0.00956448654856" iyz="0" izz="0.000304559645233"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <geometry><cylinder length="0.619" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair05_leg2_bar_c">
    <inertial>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <mass value="0.187151497566"/>
      <inertia ixx="0.00250546183405" ixy="0" ixz="0" iyy="0.00250546183405" iyz="0" izz="0.0001933633935"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <geometry><cylinder length="0.393" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair05_leg2_bar_g">
    <inertial>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <mass value="0.23334410638"/>
      <inertia ixx="0.004789371271" ixy="0" ixz="0" iyy="0.004789371271" iyz="0" izz="0.000241089218359"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <geometry><cylinder length="0.49" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <link name="pair05_leg2_bar_h">
    <inertial>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <mass value="0.174769973554"/>
      <inertia ixx="0.00205191819952" ixy="0" ixz="0" iyy="0.00205191819952" iyz="0" izz="0.000180570904363"/>
    </inertial>
    <visual>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <geometry><cylinder length="0.367" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair05_leg2_bar_i">
    <inertial>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <mass value="0.312871587534"/>
      <inertia ixx="0.0114158538374" ixy="0" ixz="0" iyy="0.0114158538374" iyz="0" izz="0.000323256360126"/>
    </inertial>
    <visual>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <geometry><cylinder length="0.657" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair05_leg2_bar_b">
    <inertial>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <mass value="0.265726553796"/>
      <inertia ixx="0.00703208014017" ixy="0" ixz="0" iyy="0.00703208014017" iyz="0" izz="0.000274546497641"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <geometry><cylinder length="0.558" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair05_leg2_bar_d">
    <inertial>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <mass value="0.190961197262"/>
      <inertia ixx="0.00265754572875" ixy="0" ixz="0" iyy="0.00265754572875" iyz="0" izz="0.000197299544004"/>
    </inertial>
    <visual>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <geometry><cylinder length="0.401" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair05_leg2_bar_e">
    <inertial>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <mass value="0.19762817173"/>
      <inertia ixx="0.00293846989338" ixy="0" ixz="0" iyy="0.00293846989338" iyz="0" izz="0.000204187807386"/>
    </inertial>
    <visual>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <geometry><cylinder length="0.415" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair05_leg2_bar_f">
    <inertial>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <mass value="0.187627710028"/>
      <inertia ixx="0.00252414230565" ixy="0" ixz="0" iyy="0.00252414230565" iyz="0" izz="0.000193855412313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <geometry><cylinder length="0.394" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <joint name="pair05_leg2_joint_j_k" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair05_leg2_bar_j"/>
    <child link="pair05_leg2_bar_k"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <limit lower="-1.8" upper="-1.1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair05_leg2_joint_k_c" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair05_leg2_bar_k"/>
    <child link="pair05_leg2_bar_c"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="1.57079632679" upper="3.14159265359" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair05_leg2_joint_g_h" type="fixed">
    <parent link="pair05_leg2_bar_g"/>
    <child link="pair05_leg2_bar_h"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair05_leg2_joint_g_i" type="fixed">
    <parent link="pair05_leg2_bar_g"/>
    <child link="pair05_leg2_bar_i"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair05_leg2_joint_k_i" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair05_leg2_bar_k"/>
    <child link="pair05_leg2_bar_g"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="-2" upper="-0.05" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair05_leg2_joint_b_d" type="fixed">
    <parent link="pair05_leg2_bar_b"/>
    <child link="pair05_leg2_bar_d"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair05_leg2_joint_b_e" type="fixed">
    <parent link="pair05_leg2_bar_b"/>
    <child link="pair05_leg2_bar_e"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair05_leg2_joint_j_e" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair05_leg2_bar_j"/>
    <child link="pair05_leg2_bar_b"/>
    <origin rpy="0 0 0" xyz="0 0 0.50"/>
    <limit lower="-1.9" upper="-1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair05_leg2_joint_e_f" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair05_leg2_bar_b"/>
    <child link="pair05_leg2_bar_f"/>
    <origin rpy="0 0 0" xyz="0 0 0.558"/>
    <limit lower="-1.7" upper="0.4" effort="0" velocity="1000"/>
  </joint>
  <link name="pair05_leg2_loop_f_g_bushing_frameA"/>
  <joint name="pair05_leg2_loop_f_g_bushing_frameA_fixed" type="fixed">
    <parent link="pair05_leg2_bar_f"/>
    <child link="pair05_leg2_loop_f_g_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.394"/>
  </joint>
  <link name="pair05_leg2_loop_f_g_bushing_frameC"/>
  <joint name="pair05_leg2_loop_f_g_bushing_frameC_fixed" type="fixed">
    <parent link="pair05_leg2_bar_g"/>
    <child link="pair05_leg2_loop_f_g_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0.3624 0 -0.0582"/>
  </joint>
  <link name="pair05_leg2_loop_b_c_bushing_frameA"/>
  <joint name="pair05_leg2_loop_b_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair05_leg2_bar_b"/>
    <child link="pair05_leg2_loop_b_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.2978 0 0.2892"/>
  </joint>
  <link name="pair05_leg2_loop_b_c_bushing_frameC"/>
  <joint name="pair05_leg2_loop_b_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair05_leg2_bar_c"/>
    <child link="pair05_leg2_loop_b_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair05_bar_l">
    <inertial>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <mass value="0.037144572036"/>
      <inertia ixx="3.80210317284e-05" ixy="0" ixz="0" iyy="3.80210317284e-05" iyz="0" izz="3.83774674122e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <geometry><cylinder length="0.078" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair05_bar_a">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.36192147112"/>
      <inertia ixx="0.0176074539588" ixy="0" ixz="0" iyy="0.0176074539588" iyz="0" izz="0.000373934297863"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.76" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair05_bar_m">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="0.0714318693"/>
      <inertia ixx="0.000170836165911" ixy="0" ixz="0" iyy="0.000170836165911" iyz="0" izz="7.38028219466e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder length="0.15" radius="0.01"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <joint name="pair05_joint_l_a" type="fixed">
    <parent link="pair05_bar_l"/>
    <child link="pair05_bar_a"/>
    <origin rpy="0 -1.5707963267948966 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair05_leg1_joint_m_j" type="continuous">
    <axis xyz="0 1 0"/>
    <parent link="pair05_bar_m"/>
    <child link="pair05_leg1_bar_j"/>
    <origin rpy="0 0 0" xyz="0 0 0.15"/>
  </joint>
  <joint name="pair05_leg2_joint_m_j" type="continuous">
    <axis xyz="0 1 0"/>
    <parent link="pair05_bar_m"/>
    <child link="pair05_leg2_bar_j"/>
    <origin rpy="0 0 3.141592653589793" xyz="0 0 0.15"/>
  </joint>
  <link name="pair05_leg1_loop_a_c_bushing_frameA"/>
  <joint name="pair05_leg1_loop_a_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair05_bar_a"/>
    <child link="pair05_leg1_loop_a_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.38"/>
  </joint>
  <link name="pair05_leg1_loop_a_c_bushing_frameC"/>
  <joint name="pair05_leg1_loop_a_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair05_leg1_bar_c"/>
    <child link="pair05_leg1_loop_a_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair05_leg2_loop_a_c_bushing_frameA"/>
  <joint name="pair05_leg2_loop_a_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair05_bar_a"/>
    <child link="pair05_leg2_loop_a_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 3.141592653589793" xyz="0 0 -0.38"/>
  </joint>
  <link name="pair05_leg2_loop_a_c_bushing_frameC"/>
  <joint name="pair05_leg2_loop_a_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair05_leg2_bar_c"/>
    <child link="pair05_leg2_loop_a_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <joint name="pair05_joint_crossbar_l" type="fixed">
    <axis xyz="0 1 0"/>
    <parent link="crossbar"/>
    <child link="pair05_bar_l"/>
    <origin rpy="0 0 0" xyz="0 -0.36 0"/>
  </joint>
  <joint name="pair05_joint_crank_axle_m" type="fixed">
    <axis xyz="0 1 0"/>
    <parent link="crank_axle"/>
    <child link="pair05_bar_m"/>
    <origin rpy="0 3.141592653589793 0" xyz="0 -0.36 0"/>
  </joint>
  <link name="pair06_leg1_bar_j">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="0.238106231"/>
      <inertia ixx="0.00508355118241" ixy="0" ixz="0" iyy="0.00508355118241" iyz="0" izz="0.000246009406489"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder length="0.5" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair06_leg1_bar_k">
    <inertial>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <mass value="0.294775513978"/>
      <inertia ixx="0.00956448654856" ixy="0" ixz="0" iyy="0.00956448654856" iyz="0" izz="0.000304559645233"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <geometry><cylinder length="0.619" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair06_leg1_bar_c">
    <inertial>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <mass value="0.187151497566"/>
      <inertia ixx="0.00250546183405" ixy="0" ixz="0" iyy="0.00250546183405" iyz="0" izz="0.0001933633935"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <geometry><cylinder length="0.393" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair06_leg1_bar_g">
    <inertial>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <mass value="0.23334410638"/>
      <inertia ixx="0.004789371271" ixy="0" ixz="0" iyy="0.004789371271" iyz="0" izz="0.000241089218359"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <geometry><cylinder length="0.49" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <link name="pair06_leg1_bar_h">
    <inertial>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <mass value="0.174769973554"/>
      <inertia ixx="0.00205191819952" ixy="0" ixz="0" iyy="0.00205191819952" iyz="0" izz="0.000180570904363"/>
    </inertial>
    <visual>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <geometry><cylinder length="0.367" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair06_leg1_bar_i">
    <inertial>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <mass value="0.312871587534"/>
      <inertia ixx="0.0114158538374" ixy="0" ixz="0" iyy="0.0114158538374" iyz="0" izz="0.000323256360126"/>
    </inertial>
    <visual>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <geometry><cylinder length="0.657" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair06_leg1_bar_b">
    <inertial>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <mass value="0.265726553796"/>
      <inertia ixx="0.00703208014017" ixy="0" ixz="0" iyy="0.00703208014017" iyz="0" izz="0.000274546497641"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <geometry><cylinder length="0.558" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair06_leg1_bar_d">
    <inertial>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <mass value="0.190961197262"/>
      <inertia ixx="0.00265754572875" ixy="0" ixz="0" iyy="0.00265754572875" iyz="0" izz="0.000197299544004"/>
    </inertial>
    <visual>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <geometry><cylinder length="0.401" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair06_leg1_bar_e">
    <inertial>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <mass value="0.19762817173"/>
      <inertia ixx="0.00293846989338" ixy="0" ixz="0" iyy="0.00293846989338" iyz="0" izz="0.000204187807386"/>
    </inertial>
    <visual>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <geometry><cylinder length="0.415" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair06_leg1_bar_f">
    <inertial>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <mass value="0.187627710028"/>
      <inertia ixx="0.00252414230565" ixy="0" ixz="0" iyy="0.00252414230565" iyz="0" izz="0.000193855412313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <geometry><cylinder length="0.394" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <joint name="pair06_leg1_joint_j_k" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair06_leg1_bar_j"/>
    <child link="pair06_leg1_bar_k"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <limit lower="-1.8" upper="-1.1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair06_leg1_joint_k_c" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair06_leg1_bar_k"/>
    <child link="pair06_leg1_bar_c"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="1.57079632679" upper="3.14159265359" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair06_leg1_joint_g_h" type="fixed">
    <parent link="pair06_leg1_bar_g"/>
    <child link="pair06_leg1_bar_h"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair06_leg1_joint_g_i" type="fixed">
    <parent link="pair06_leg1_bar_g"/>
    <child link="pair06_leg1_bar_i"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair06_leg1_joint_k_i" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair06_leg1_bar_k"/>
    <child link="pair06_leg1_bar_g"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="-2" upper="-0.05" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair06_leg1_joint_b_d" type="fixed">
    <parent link="pair06_leg1_bar_b"/>
    <child link="pair06_leg1_bar_d"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair06_leg1_joint_b_e" type="fixed">
    <parent link="pair06_leg1_bar_b"/>
    <child link="pair06_leg1_bar_e"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair06_leg1_joint_j_e" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair06_leg1_bar_j"/>
    <child link="pair06_leg1_bar_b"/>
    <origin rpy="0 0 0" xyz="0 0 0.50"/>
    <limit lower="-1.9" upper="-1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair06_leg1_joint_e_f" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair06_leg1_bar_b"/>
    <child link="pair06_leg1_bar_f"/>
    <origin rpy="0 0 0" xyz="0 0 0.558"/>
    <limit lower="-1.7" upper="0.4" effort="0" velocity="1000"/>
  </joint>
  <link name="pair06_leg1_loop_f_g_bushing_frameA"/>
  <joint name="pair06_leg1_loop_f_g_bushing_frameA_fixed" type="fixed">
    <parent link="pair06_leg1_bar_f"/>
    <child link="pair06_leg1_loop_f_g_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.394"/>
  </joint>
  <link name="pair06_leg1_loop_f_g_bushing_frameC"/>
  <joint name="pair06_leg1_loop_f_g_bushing_frameC_fixed" type="fixed">
    <parent link="pair06_leg1_bar_g"/>
    <child link="pair06_leg1_loop_f_g_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0.3624 0 -0.0582"/>
  </joint>
  <link name="pair06_leg1_loop_b_c_bushing_frameA"/>
  <joint name="pair06_leg1_loop_b_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair06_leg1_bar_b"/>
    <child link="pair06_leg1_loop_b_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.2978 0 0.2892"/>
  </joint>
  <link name="pair06_leg1_loop_b_c_bushing_frameC"/>
  <joint name="pair06_leg1_loop_b_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair06_leg1_bar_c"/>
    <child link="pair06_leg1_loop_b_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair06_leg2_bar_j">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="0.238106231"/>
      <inertia ixx="0.00508355118241" ixy="0" ixz="0" iyy="0.00508355118241" iyz="0" izz="0.000246009406489"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder length="0.5" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair06_leg2_bar_k">
    <inertial>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <mass value="0.294775513978"/>
      <inertia ixx="0.00956448654856" ixy="0" ixz="0" iyy="0.00956448654856" iyz="0" izz="0.000304559645233"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.3095" rpy="0 0 0"/>
      <geometry><cylinder length="0.619" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair06_leg2_bar_c">
    <inertial>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <mass value="0.187151497566"/>
      <inertia ixx="0.00250546183405" ixy="0" ixz="0" iyy="0.00250546183405" iyz="0" izz="0.0001933633935"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1965" rpy="0 0 0"/>
      <geometry><cylinder length="0.393" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <link name="pair06_leg2_bar_g">
    <inertial>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <mass value="0.23334410638"/>
      <inertia ixx="0.004789371271" ixy="0" ixz="0" iyy="0.004789371271" iyz="0" izz="0.000241089218359"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.245" rpy="0 0 0"/>
      <geometry><cylinder length="0.49" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.49"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <link name="pair06_leg2_bar_h">
    <inertial>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <mass value="0.174769973554"/>
      <inertia ixx="0.00205191819952" ixy="0" ixz="0" iyy="0.00205191819952" iyz="0" izz="0.000180570904363"/>
    </inertial>
    <visual>
      <origin xyz="0.1812 0 -0.0291" rpy="0 1.73 0"/>
      <geometry><cylinder length="0.367" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair06_leg2_bar_i">
    <inertial>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <mass value="0.312871587534"/>
      <inertia ixx="0.0114158538374" ixy="0" ixz="0" iyy="0.0114158538374" iyz="0" izz="0.000323256360126"/>
    </inertial>
    <visual>
      <origin xyz="0.1811 0 0.2159" rpy="0 2.5576 0"/>
      <geometry><cylinder length="0.657" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair06_leg2_bar_b">
    <inertial>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <mass value="0.265726553796"/>
      <inertia ixx="0.00703208014017" ixy="0" ixz="0" iyy="0.00703208014017" iyz="0" izz="0.000274546497641"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.279" rpy="0 0 0"/>
      <geometry><cylinder length="0.558" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair06_leg2_bar_d">
    <inertial>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <mass value="0.190961197262"/>
      <inertia ixx="0.00265754572875" ixy="0" ixz="0" iyy="0.00265754572875" iyz="0" izz="0.000197299544004"/>
    </inertial>
    <visual>
      <origin xyz="-0.1488 0 0.4236" rpy="0 -2.3056 0"/>
      <geometry><cylinder length="0.401" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair06_leg2_bar_e">
    <inertial>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <mass value="0.19762817173"/>
      <inertia ixx="0.00293846989338" ixy="0" ixz="0" iyy="0.00293846989338" iyz="0" izz="0.000204187807386"/>
    </inertial>
    <visual>
      <origin xyz="-0.1489 0 0.1446" rpy="0 -0.8 0"/>
      <geometry><cylinder length="0.415" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair06_leg2_bar_f">
    <inertial>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <mass value="0.187627710028"/>
      <inertia ixx="0.00252414230565" ixy="0" ixz="0" iyy="0.00252414230565" iyz="0" izz="0.000193855412313"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.197" rpy="0 0 0"/>
      <geometry><cylinder length="0.394" radius="0.01"/></geometry>
      <material name="tri_grey"/>
    </visual>
  </link>
  <joint name="pair06_leg2_joint_j_k" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair06_leg2_bar_j"/>
    <child link="pair06_leg2_bar_k"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <limit lower="-1.8" upper="-1.1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair06_leg2_joint_k_c" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair06_leg2_bar_k"/>
    <child link="pair06_leg2_bar_c"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="1.57079632679" upper="3.14159265359" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair06_leg2_joint_g_h" type="fixed">
    <parent link="pair06_leg2_bar_g"/>
    <child link="pair06_leg2_bar_h"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair06_leg2_joint_g_i" type="fixed">
    <parent link="pair06_leg2_bar_g"/>
    <child link="pair06_leg2_bar_i"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair06_leg2_joint_k_i" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair06_leg2_bar_k"/>
    <child link="pair06_leg2_bar_g"/>
    <origin rpy="0 0 0" xyz="0 0 0.619"/>
    <limit lower="-2" upper="-0.05" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair06_leg2_joint_b_d" type="fixed">
    <parent link="pair06_leg2_bar_b"/>
    <child link="pair06_leg2_bar_d"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair06_leg2_joint_b_e" type="fixed">
    <parent link="pair06_leg2_bar_b"/>
    <child link="pair06_leg2_bar_e"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair06_leg2_joint_j_e" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair06_leg2_bar_j"/>
    <child link="pair06_leg2_bar_b"/>
    <origin rpy="0 0 0" xyz="0 0 0.50"/>
    <limit lower="-1.9" upper="-1" effort="0" velocity="1000"/>
  </joint>
  <joint name="pair06_leg2_joint_e_f" type="revolute">
    <axis xyz="0 1 0"/>
    <parent link="pair06_leg2_bar_b"/>
    <child link="pair06_leg2_bar_f"/>
    <origin rpy="0 0 0" xyz="0 0 0.558"/>
    <limit lower="-1.7" upper="0.4" effort="0" velocity="1000"/>
  </joint>
  <link name="pair06_leg2_loop_f_g_bushing_frameA"/>
  <joint name="pair06_leg2_loop_f_g_bushing_frameA_fixed" type="fixed">
    <parent link="pair06_leg2_bar_f"/>
    <child link="pair06_leg2_loop_f_g_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.394"/>
  </joint>
  <link name="pair06_leg2_loop_f_g_bushing_frameC"/>
  <joint name="pair06_leg2_loop_f_g_bushing_frameC_fixed" type="fixed">
    <parent link="pair06_leg2_bar_g"/>
    <child link="pair06_leg2_loop_f_g_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0.3624 0 -0.0582"/>
  </joint>
  <link name="pair06_leg2_loop_b_c_bushing_frameA"/>
  <joint name="pair06_leg2_loop_b_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair06_leg2_bar_b"/>
    <child link="pair06_leg2_loop_b_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.2978 0 0.2892"/>
  </joint>
  <link name="pair06_leg2_loop_b_c_bushing_frameC"/>
  <joint name="pair06_leg2_loop_b_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair06_leg2_bar_c"/>
    <child link="pair06_leg2_loop_b_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair06_bar_l">
    <inertial>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <mass value="0.037144572036"/>
      <inertia ixx="3.80210317284e-05" ixy="0" ixz="0" iyy="3.80210317284e-05" iyz="0" izz="3.83774674122e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.039" rpy="0 0 0"/>
      <geometry><cylinder length="0.078" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair06_bar_a">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.36192147112"/>
      <inertia ixx="0.0176074539588" ixy="0" ixz="0" iyy="0.0176074539588" iyz="0" izz="0.000373934297863"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder length="0.76" radius="0.01"/></geometry>
      <material name="tri_black"/>
    </visual>
  </link>
  <link name="pair06_bar_m">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="0.0714318693"/>
      <inertia ixx="0.000170836165911" ixy="0" ixz="0" iyy="0.000170836165911" iyz="0" izz="7.38028219466e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder length="0.15" radius="0.01"/></geometry>
      <material name="tri_red"/>
    </visual>
  </link>
  <joint name="pair06_joint_l_a" type="fixed">
    <parent link="pair06_bar_l"/>
    <child link="pair06_bar_a"/>
    <origin rpy="0 -1.5707963267948966 0" xyz="0 0 0"/>
  </joint>
  <joint name="pair06_leg1_joint_m_j" type="continuous">
    <axis xyz="0 1 0"/>
    <parent link="pair06_bar_m"/>
    <child link="pair06_leg1_bar_j"/>
    <origin rpy="0 0 0" xyz="0 0 0.15"/>
  </joint>
  <joint name="pair06_leg2_joint_m_j" type="continuous">
    <axis xyz="0 1 0"/>
    <parent link="pair06_bar_m"/>
    <child link="pair06_leg2_bar_j"/>
    <origin rpy="0 0 3.141592653589793" xyz="0 0 0.15"/>
  </joint>
  <link name="pair06_leg1_loop_a_c_bushing_frameA"/>
  <joint name="pair06_leg1_loop_a_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair06_bar_a"/>
    <child link="pair06_leg1_loop_a_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.38"/>
  </joint>
  <link name="pair06_leg1_loop_a_c_bushing_frameC"/>
  <joint name="pair06_leg1_loop_a_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair06_leg1_bar_c"/>
    <child link="pair06_leg1_loop_a_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <link name="pair06_leg2_loop_a_c_bushing_frameA"/>
  <joint name="pair06_leg2_loop_a_c_bushing_frameA_fixed" type="fixed">
    <parent link="pair06_bar_a"/>
    <child link="pair06_leg2_loop_a_c_bushing_frameA"/>
    <origin rpy="-1.5707963267948966 0 3.141592653589793" xyz="0 0 -0.38"/>
  </joint>
  <link name="pair06_leg2_loop_a_c_bushing_frameC"/>
  <joint name="pair06_leg2_loop_a_c_bushing_frameC_fixed" type="fixed">
    <parent link="pair06_leg2_bar_c"/>
    <child link="pair06_leg2_loop_a_c_bushing_frameC"/>
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0.393"/>
  </joint>
  <joint name="pair06_joint_crossbar_l" type="fixed">
    <axis xyz="0 1 0"/>
    <parent link="crossbar"/>
    <child link="pair06_bar_l"/>
    <origin rpy="0 0 0" xyz="0 -0.6 0"/>
  </joint>
  <joint name="pair06_joint_crank_axle_m" type="fixed">
    <axis xyz="0 1 0"/>
    <parent link="crank_axle"/>
    <child link="pair06_bar_m"/>
    <origin rpy="0 5.235987755982989 0" xyz="0 -0.6 0"/>
  </joint>
</robot>
