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
      <origin xyz="2.133937572631177019e-17 -0.050000000000000002776 -1.4204319679281401247e-18" rpy="0 0 0" />
      <mass value="92.082931928983413172" />
      <inertia ixx="0.58595310159407065775" ixy="-1.3456131691739636933e-32" ixz="2.1975530742591775404e-16" iyy="2.4156912433752961711" iyz="2.648185719563769116e-17" izz="1.9832096949961979249" />
    </inertial>
  </link>
  <link name="part_2">
    <visual>
      <origin xyz="0.1500000000000000222 -5.5511151231257827021e-17 0.050000000000000009714" rpy="1.570796326794896558 5.0640822818844577147e-34 -3.4234241156159908835e-17" />
      <geometry>
        <mesh filename="package:///part_2.stl" />
      </geometry>
      <material name="part_2_material">
        <color rgba="0.64705882352941179736 0.64705882352941179736 0.64705882352941179736 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.1500000000000000222 -5.5511151231257827021e-17 0.050000000000000009714" rpy="1.570796326794896558 5.0640822818844577147e-34 -3.4234241156159908835e-17" />
      <geometry>
        <mesh filename="package:///part_2.stl" />
      </geometry>
      <material name="part_2_material">
        <color rgba="0.64705882352941179736 0.64705882352941179736 0.64705882352941179736 1.0" />
      </material>
    </collision>
    <inertial>
      <origin xyz="8.3266726846886740532e-17 0.16600739343989773245 -0.02499999999999998751" rpy="0 0 0" />
      <mass value="22.491465964491734297" />
      <inertia ixx="0.46013766308738546229" ixy="1.0038074105002225016e-16" ixz="-2.6094311408762736956e-33" iyy="0.039690634569228097628" iyz="-2.3055667862940216791e-34" izz="0.49045685350474199637" />
    </inertial>
  </link>
  <link name="part_3">
    <visual>
      <origin xyz="0.1500000000000000222 0.31500000000000000222 -0.14999999999999999445" rpy="-1.570796326794896558 -1.9767743177353790467e-33 -6.8466417766835428529e-17" />
      <geometry>
        <mesh filename="package:///part_3.stl" />
      </geometry>
      <material name="part_3_material">
        <color rgba="0.37254901960784314596 0.65490196078431373028 0.23921568627450981448 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.1500000000000000222 0.31500000000000000222 -0.14999999999999999445" rpy="-1.570796326794896558 -1.9767743177353790467e-33 -6.8466417766835428529e-17" />
      <geometry>
        <mesh filename="package:///part_3.stl" />
      </geometry>
      <material name="part_3_material">
        <color rgba="0.37254901960784314596 0.65490196078431373028 0.23921568627450981448 1.0" />
      </material>
    </collision>
    <inertial>
      <origin xyz="5.5511151231257827021e-17 -0.16581003443622860383 -0.024999999999999966693" rpy="0 0 0" />
      <mass value="22.719584861050531543" />
      <inertia ixx="0.45310332180485130005" ixy="-2.9983035043408413008e-17" ixz="1.0683321663664219478e-33" iyy="0.038533637618477743769" iyz="8.1300081846919967334e-34" izz="0.48189261280496564765" />
    </inertial>
  </link>
  <link name="part_4">
    <visual>
      <origin xyz="0.12500000000000002776 -0.66000000000000025313 -0.084999999999999853451" rpy="1.570796326794896558 1.570796326794896558 0" />
      <geometry>
        <mesh filename="package:///part_4.stl" />
      </geometry>
      <material name="part_4_material">
        <color rgba="0.2313725490196078538 0.38039215686274507888 0.7058823529411765163 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.12500000000000002776 -0.66000000000000025313 -0.084999999999999853451" rpy="1.570796326794896558 1.570796326794896558 0" />
      <geometry>
        <mesh filename="package:///part_4.stl" />
      </geometry>
      <material name="part_4_material">
        <color rgba="0.2313725490196078538 0.38039215686274507888 0.7058823529411765163 1.0" />
      </material>
    </collision>
    <inertial>
      <origin xyz="1.7593426217719615133e-32 -0.061147185566865942807 -0.065000000000000029976" rpy="0 0 0" />
      <mass value="11.473851878804650184" />
      <inertia ixx="0.078156743360060398906" ixy="5.4935526024817702018e-34" ixz="-9.9639242965374802885e-34" iyy="0.018688320333863688016" iyz="6.2922478854775610338e-18" izz="0.064527047568624332219" />
    </inertial>
  </link>
  <link name="closedloop3D_1A">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
  </link>
  <joint name="closedloop3D_1A_frame" type="fixed">
    <origin xyz="0 -0.18000000000000015987 -0.062500000000000166533" rpy="1.570796326794896558 -1.570796326794896336 0" />
    <parent link="part_4" />
    <child link="closedloop3D_1A" />
    <axis xyz="0 0 0" />
  </joint>
  <link name="effector">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
  </link>
  <joint name="effector_frame" type="fixed">
    <origin xyz="0.025000000000000022204 -0.18000000000000004885 -0.067500000000000115463" rpy="3.141592653589793116 -2.0243283558835282576e-16 -1.570796326794896558" />
    <parent link="part_4" />
    <child link="effector" />
    <axis xyz="0 0 0" />
  </joint>
  <joint name="freeortho" type="revolute">
    <origin xyz="-0.06500000000000000222 -0.34500000000000008438 -0.024999999999999994449" rpy="-1.45215238593493469e-17 1.570796326794896558 0" />
    <parent link="part_3" />
    <child link="part_4" />
    <axis xyz="0 0 1" />
    <limit effort="1" velocity="20" />
    <joint_properties friction="0.0" />
  </joint>
  <joint name="free1" type="revolute">
    <origin xyz="1.9428902930940239457e-16 0.31500000000000022427 -0.04999999999999997502" rpy="3.3991432702649502991e-18 -8.5627342893293126743e-18 2.0318009336061488845" />
    <parent link="part_2" />
    <child link="part_3" />
    <axis xyz="0 0 1" />
    <limit effort="1" velocity="20" />
    <joint_properties friction="0.0" />
  </joint>
  <joint name="mot1" type="revolute">
    <origin xyz="-0.1500000000000000222 -0.10000000000000001943 -6.9388939039072283776e-17" rpy="-1.570796326794896558 0.4499682340871898889 2.6830530223580279575e-17" />
    <parent link="part_1" />
    <child link="part_2" />
    <axis xyz="0 0 1" />
    <limit effort="1" velocity="20" />
    <joint_properties friction="0.0" />
  </joint>
  <link name="part_2_2">
    <visual>
      <origin xyz="0.14999999999999999445 6.9388939039072283776e-17 -0.099999999999999991673" rpy="-1.570796326794896558 -1.3523734913567282342e-33 4.2852142356635875214e-18" />
      <geometry>
        <mesh filename="package:///part_2.stl" />
      </geometry>
      <material name="part_2_material">
        <color rgba="0.64705882352941179736 0.64705882352941179736 0.64705882352941179736 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.14999999999999999445 6.9388939039072283776e-17 -0.099999999999999991673" rpy="-1.570796326794896558 -1.3523734913567282342e-33 4.2852142356635875214e-18" />
      <geometry>
        <mesh filename="package:///part_2.stl" />
      </geometry>
      <material name="part_2_material">
        <color rgba="0.64705882352941179736 0.64705882352941179736 0.64705882352941179736 1.0" />
      </material>
    </collision>
    <inertial>
      <origin xyz="5.5511151231257827021e-17 -0.16600739343989767693 -0.024999999999999994449" rpy="0 0 0" />
      <mass value="22.491465964491734297" />
      <inertia ixx="0.46013766308738546229" ixy="-1.1092992294448677002e-16" ixz="1.0929994685009833049e-33" iyy="0.03969063456922808375" iyz="1.0924485580396059345e-33" izz="0.49045685350474199637" />
    </inertial>
  </link>
  <link name="part_5">
    <visual>
      <origin xyz="0.14999999999999999445 0.31500000000000005773 -0.2000000000000000111" rpy="-1.570796326794896558 2.292770057044957109e-33 -3.950820200155798758e-17" />
      <geometry>
        <mesh filename="package:///part_5.stl" />
      </geometry>
      <material name="part_5_material">
        <color rgba="1 0 0 1.0" />
      </material>
    </visual>
    <collision>
      <origin xyz="0.14999999999999999445 0.31500000000000005773 -0.2000000000000000111" rpy="-1.570796326794896558 2.292770057044957109e-33 -3.950820200155798758e-17" />
      <geometry>
        <mesh filename="package:///part_5.stl" />
      </geometry>
      <material name="part_5_material">
        <color rgba="1 0 0 1.0" />
      </material>
    </collision>
    <inertial>
      <origin xyz="2.7755575615628913511e-17 -0.14985851544842820893 -0.024999999999999994449" rpy="0 0 0" />
      <mass value="21.450732982245874325" />
      <inertia ixx="0.35978646332031638533" ixy="-1.1478626460273531886e-17" ixz="3.673235733348409227e-34" iyy="0.036343400617947392572" iyz="2.1854188839680033925e-33" izz="0.38719205852899474252" />
    </inertial>
  </link>
  <link name="closedloop3D_1B">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0" />
      <mass value="1e-9" />
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0" />
    </inertial>
  </link>
  <joint name="closedloop3D_1B_frame" type="fixed">
    <origin xyz="-0.0025000000000001132427 -0.36500000000000010214 -0.024999999999999994449" rpy="1.570796326794896558 4.8549226442908764763e-28 -3.1415926535897926719" />
    <parent link="part_5" />
    <child link="closedloop3D_1B" />
    <axis xyz="0 0 0" />
  </joint>
  <joint name="mot2" type="revolute">
    <origin xyz="0 -0.31500000000000016875 -0.049999999999999947264" rpy="1.0528841606375484437e-17 -1.1720630025914921839e-17 0.85688142715104098635" />
    <parent link="part_2_2" />
    <child link="part_5" />
    <axis xyz="0 0 1" />
    <limit effort="1" velocity="20" />
    <joint_properties friction="0.0" />
  </joint>
  <joint name="free2" type="revolute">
    <origin xyz="0.15000000000000004996 -0.10000000000000001943 -1.249000902703301108e-16" rpy="1.570796326794896558 0.44184666170691727638 3.141592653589793116" />
    <parent link="part_1" />
    <child link="part_2_2" />
    <axis xyz="0 0 1" />
    <limit effort="1" velocity="20" />
    <joint_properties friction="0.0" />
  </joint>
</robot>
