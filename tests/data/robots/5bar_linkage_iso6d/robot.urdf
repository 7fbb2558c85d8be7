<robot name="onshape">
  <link name="part_1">
    <visual>
      <origin xyz="-3.3890050933045874864e-18 -0.050000000000000002776 -6.0418025497071217476e-18" rpy="-6.1232339957367660359e-17 -0 3.141592653589793116" />
      <geometry>
        <mesh filename="package:///part_1.stl" />
      </geometry>
      <material name="part_1_material">
        <color rgba="0.61568627450980395466 0.81176470588235294379 0.92941176470588238168 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="-3.3890050933045874864e-18 -0.050000000000000002776 -6.0418025497071217476e-18" rpy="-6.1232339957367660359e-17 -0 3.141592653589793116" />
      <geometry>
        <mesh filename="package:///part_1.stl" />
      </geometry>
      <material name="part_1_material">
        <color rgba="0.61568627450980395466 0.81176470588235294379 0.92941176470588238168 1.0" />
      </material>
    </collision>
    <inertial>
      <origin xyz="2.2494718371756517762e-17 -0.050000000000000002776 -1.2578303549265875919e-18" rpy="0 0 0" />
      <mass value="92.082931928983427383" />
      <inertia ixx="0.58595310159407065775" ixy="-1.3456131691739636933e-32" ixz="2.1975530742591775404e-16" iyy="2.4156912433752961711" iyz="2.648185719563769116e-17" izz="1.9832096949961979249" />
    </inertial>
  </link>
  <link name="part_2">
    <visual>
      <origin xyz="0.14999999999999999445 -6.9388939039072283776e-17 0.050000000000000009714" rpy="1.570796326794896558 1.0568773792578825493e-33 3.2244144845233798548e-17" />
      <geometry>
        <mesh filename="package:///part_2.stl" />
      </geometry>
      <material name="part_2_material">
        <color rgba="0.64705882352941179736 0.64705882352941179736 0.64705882352941179736 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.14999999999999999445 -6.9388939039072283776e-17 0.050000000000000009714" rpy="1.570796326794896558 1.0568773792578825493e-33 3.2244144845233798548e-17" />
      <geometry>
        <mesh filename="package:///part_2.stl" />
      </geometry>
      <material name="part_2_material">
        <color rgba="0.64705882352941179736 0.64705882352941179736 0.64705882352941179736 1.0" />
      </material>
    </collision>
    <inertial>
      <origin xyz="8.3266726846886728206e-17 0.16600739343989773245 -0.025000000000000001388" rpy="0 0 0" />
      <mass value="22.491465964491730745" />
      <inertia ixx="0.46013766308738540678" ixy="1.2656519295055813429e-16" ixz="-1.9041235544985478926e-33" iyy="0.039690634569228097628" iyz="-2.0415707062655673205e-33" izz="0.49045685350474199637" />
    </inertial>
  </link>
  <link name="part_3">
    <visual>
      <origin xyz="0.14999999999999996669 0.31500000000000000222 -0.15000000000000004996" rpy="-1.570796326794896558 3.4783273326781127205e-33 -3.6770225978610204347e-17" />
      <geometry>
        <mesh filename="package:///part_3.stl" />
      </geometry>
      <material name="part_3_material">
        <color rgba="0.37254901960784314596 0.65490196078431373028 0.23921568627450981448 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.14999999999999996669 0.31500000000000000222 -0.15000000000000004996" rpy="-1.570796326794896558 3.4783273326781127205e-33 -3.6770225978610204347e-17" />
      <geometry>
        <mesh filename="package:///part_3.stl" />
      </geometry>
      <material name="part_3_material">
        <color rgba="0.37254901960784314596 0.65490196078431373028 0.23921568627450981448 1.0" />
      </material>
    </collision>
    <inertial>
      <origin xyz="0 -0.16581003443622860383 -0.025000000000000025674" rpy="0 0 0" />
      <mass value="22.719584861050527991" />
      <inertia ixx="0.45310332180485124454" ixy="-1.5705955792531636663e-17" ixz="-3.5119736452338039168e-33" iyy="0.038533637618477757647" iyz="-1.5935807366800473237e-34" izz="0.48189261280496564765" />
    </inertial>
  </link>
  <link name="part_4">
    <visual>
      <origin xyz="0.12499999999999997224 -0.66000000000000003109 -0.084999999999999908962" rpy="1.570796326794896558 1.570796326794896558 0" />
      <geometry>
        <mesh filename="package:///part_4.stl" />
      </geometry>
      <material name="part_4_material">
        <color rgba="0.2313725490196078538 0.38039215686274507888 0.7058823529411765163 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.12499999999999997224 -0.66000000000000003109 -0.084999999999999908962" rpy="1.570796326794896558 1.570796326794896558 0" />
      <geometry>
        <mesh filename="package:///part_4.stl" />
      </geometry>
      <material name="part_4_material">
        <color rgba="0.2313725490196078538 0.38039215686274507888 0.7058823529411765163 1.0" />
      </material>
    </collision>
    <inertial>
      <origin xyz="-5.5511151231257827021e-17 -0.061147185566865824846 -0.065000000000000057732" rpy="0 0 0" />
      <mass value="11.473851878804650184" />
      <inertia ixx="0.078156743360060412784" ixy="1.6377218017411971442e-32" ixz="-4.8183968698927926532e-35" iyy="0.018688320333863677608" iyz="6.995823317576271061e-18" izz="0.064527047568624346097" />
    </inertial>
  </link>
  <link name="effector">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
  </link>
  <joint name="effector_frame" type="fixed">
    <origin xyz="0.025000000000000022204 -0.18000000000000015987 -0.067499999999999976685" rpy="-3.141592653589793116 -1.5132630134575502908e-16 -1.570796326794896558" />
    <parent link="part_4" />
    <child link="effector" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="part_6">
    <visual>
      <origin xyz="0.01999999999999985123 -0.12500000000000002776 -0.48000000000000020428" rpy="3.141592653589793116 2.2047470960906356135e-16 -2.0909840206399120753e-32" />
      <geometry>
        <mesh filename="package:///part_6.stl" />
      </geometry>
      <material name="part_6_material">
        <color rgba="0.97254901960784312376 0.52941176470588235947 0.0039215686274509803377 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.01999999999999985123 -0.12500000000000002776 -0.48000000000000020428" rpy="3.141592653589793116 2.2047470960906356135e-16 -2.0909840206399120753e-32" />
      <geometry>
        <mesh filename="package:///part_6.stl" />
      </geometry>
      <material name="part_6_material">
        <color rgba="0.97254901960784312376 0.52941176470588235947 0.0039215686274509803377 1.0" />
      </material>
    </collision>
    <inertial>
      <origin xyz="2.7755575615628913511e-17 -1.4474709164283339696e-31 -0.050000000000000044409" rpy="0 0 0" />
      <mass value="5.1025000000000018119" />
      <inertia ixx="0.0053151041666666667615" ixy="-2.0306722540802912732e-33" ixz="1.1778697192857806227e-18" iyy="0.011438104166666667599" iyz="-3.2702394662232986725e-33" izz="0.0082490416666666718792" />
    </inertial>
  </link>
  <link name="closedloop6D_1A">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
  </link>
  <joint name="closedloop6D_1A_frame" type="fixed">
    <origin xyz="5.5511151231257827021e-17 -2.7755575615628913511e-17 -0.10249999999999981348" rpy="-3.141592653589793116 7.4909873354573750005e-16 -3.141592653589793116" />
    <parent link="part_6" />
    <child link="closedloop6D_1A" />
    <axis xyz="0 0 0" />
  </joint>
  <joint name="freeortho" type="revolute">
    <origin xyz="-0.065000000000000113243 -0.34500000000000008438 -0.024999999999999994449" rpy="2.3794305551220863726e-16 1.5707963267948954478 0" />
    <parent link="part_3" />
    <child link="part_4" />
    <axis xyz="0 0 1" />
    <limit effort="1" velocity="20" />
    <joint_properties friction="0.0" />
  </joint>
  <joint name="free1" type="revolute">
    <origin xyz="0 0.31500000000000005773 -0.049999999999999961142" rpy="-4.2298279813785684808e-19 -4.639019543158211348e-18 2.3867293943822684987" />
    <parent link="part_2" />
    <child link="part_3" />
    <axis xyz="0 0 1" />
    <limit effort="1" velocity="20" />
    <joint_properties friction="0.0" />
  </joint>
  <joint name="mot1" type="revolute">
    <origin xyz="-0.15000000000000004996 -0.10000000000000000555 6.9388939039072283776e-17" rpy="-1.570796326794896558 0.45081921610076958196 2.6893697541334155267e-17" />
    <parent link="part_1" />
    <child link="part_2" />
    <axis xyz="0 0 1" />
    <limit effort="1" velocity="20" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="part_2_2">
    <visual>
      <origin xyz="0.14999999999999999445 5.0306980803327405738e-17 -0.10000000000000000555" rpy="-1.570796326794896558 3.9510305656279646069e-34 -5.810571765001203959e-19" />
      <geometry>
        <mesh filename="package:///part_2.stl" />
      </geometry>
      <material name="part_2_material">
        <color rgba="0.64705882352941179736 0.64705882352941179736 0.64705882352941179736 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.14999999999999999445 5.0306980803327405738e-17 -0.10000000000000000555" rpy="-1.570796326794896558 3.9510305656279646069e-34 -5.810571765001203959e-19" />
      <geometry>
        <mesh filename="package:///part_2.stl" />
      </geometry>
      <material name="part_2_material">
        <color rgba="0.64705882352941179736 0.64705882352941179736 0.64705882352941179736 1.0" />
      </material>
    </collision>
    <inertial>
      <origin xyz="8.3266726846886728206e-17 -0.16600739343989770469 -0.024999999999999990979" rpy="0 0 0" />
      <mass value="22.491465964491730745" />
      <inertia ixx="0.46013766308738540678" ixy="-1.1391922878940988952e-16" ixz="-5.0401818634132970958e-34" iyy="0.03969063456922808375" iyz="7.0389683507172731491e-33" izz="0.49045685350474199637" />
    </inertial>
  </link>
  <link name="part_5">
    <visual>
      <origin xyz="0.14999999999999993894 0.31500000000000005773 -0.20000000000000003886" rpy="-1.570796326794896558 -6.0375500132403526564e-34 -1.3739038596666544941e-17" />
      <geometry>
        <mesh filename="package:///part_5.stl" />
      </geometry>
      <material name="part_5_material">
        <color rgba="1 0 0 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.14999999999999993894 0.31500000000000005773 -0.20000000000000003886" rpy="-1.570796326794896558 -6.0375500132403526564e-34 -1.3739038596666544941e-17" />
      <geometry>
        <mesh filename="package:///part_5.stl" />
      </geometry>
      <material name="part_5_material">
        <color rgba="1 0 0 1.0" />
      </material>
    </collision>
    <inertial>
      <origin xyz="-2.7755575615628913511e-17 -0.14985851544842820893 -0.025000000000000022204" rpy="0 0 0" />
      <mass value="21.450732982245874325" />
      <inertia ixx="0.35978646332031649635" ixy="-5.4159294394005873887e-18" ixz="-1.9043302340401041359e-34" iyy="0.036343400617947399511" iyz="1.1422664130373293318e-33" izz="0.38719205852899474252" />
    </inertial>
  </link>
  <link name="closedloop6D_1B">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
  </link>
  <joint name="closedloop6D_1B_frame" type="fixed">
    <origin xyz="-0.0025000000000001687539 -0.36500000000000010214 -0.024999999999999994449" rpy="1.57079632679489678 -1.195073737747987526e-16 -3.141592653589793116" />
    <parent link="part_5" />
    <child link="closedloop6D_1B" />
    <axis xyz="0 0 0" />
  </joint>
  <joint name="mot2" type="revolute">
    <origin xyz="1.6653345369377348106e-16 -0.31500000000000033529 -0.05000000000000009992" rpy="9.892592801328264589e-17 -9.7934953630662716049e-17 0.43996159408955015646" />
    <parent link="part_2_2" />
    <child link="part_5" />
    <axis xyz="0 0 1" />
    <limit effort="1" velocity="20" />
    <joint_properties friction="0.0" />
  </joint>
  <joint name="free2" type="revolute">
    <origin xyz="0.1500000000000000222 -0.10000000000000000555 -2.4112656316077618612e-16" rpy="1.570796326794896558 0.058234987822223291398 3.141592653589793116" />
    <parent link="part_1" />
    <child link="part_2_2" />
    <axis xyz="0 0 1" />
    <limit effort="1" velocity="20" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="part_4_int1_1">
    <inertial>
      <mass value="0.0" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <link name="part_4_int2_1">
    <inertial>
      <mass value="0.0" />
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0" iyz="0.0" izz="0.0" />
    </inertial>
  </link>
  <joint name="part_4_part_6_rev0" type="revolute">
    <origin xyz="0 -0.18000000000000015987 -0.064999999999999918954" />
    <parent link="part_4" />
    <child link="part_4_int1_1" />
    <axis xyz="1 0 0" />
    <limit effort="1" velocity="20" />
  </joint>
  <joint name="part_4_part_6_rev1" type="revolute">
    <parent link="part_4_int1_1" />
    <child link="part_4_int2_1" />
    <axis xyz="0 1 0" />
    <limit effort="1" velocity="20" />
  </joint>
  <joint name="part_4_part_6_rev2" type="revolute">
    <parent link="part_4_int2_1" />
    <child link="part_6" />
    <axis xyz="0 0 1" />
    <limit effort="1" velocity="20" />
  </joint>
</robot>
