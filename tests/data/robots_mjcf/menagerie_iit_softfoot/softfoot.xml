<mujoco model="softfoot">

  <compiler meshdir="meshes" autolimits="true" angle="radian"/>

  <asset>
    <!--    FOOT MESHES    -->
    <!--    ADDITIONAL ELEMENTS MATERIALS    -->
    <material name="green pulleys" emission="0.8" rgba="0.1 0.9 0.3 0.4"/>

    <!--    STANDARD MATERIALS    -->
    <material name="red" rgba="0.9 0.1 0.2 1"/>
    <material name="gray" rgba="0.3 0.3 0.3 1"/>
    <material name="white" rgba="0.9 0.9 0.9 1"/>
    <material name="black" rgba="0.1 0.1 0.1 1"/>
  </asset>

  <default>
    <default class="standard_chain">
      <joint limited="true" stiffness="0.8" range="-0.15707963267948966 0.78539816339744828" armature="0.001" damping="0.04"/>
      <geom contype="0" conaffinity="0" group="1" material="gray" density="0"/>
    </default>

    <default class="collision">
      <geom contype="1" conaffinity="2" group="3"/>
    </default>

    <default class="virtual_pulley">
      <geom type="cylinder" contype="0" conaffinity="0" group="4" size="0.0035 0.006" material="green pulleys" density="0" pos="0 0 0"/>
    </default>

    <default class="tendon">
      <tendon limited="true" range="0 0.286" width="0.0004" rgba="0.9 0.7 0.1 1"/>
      <site size="0.001 0.001 0.001" pos="0 0.0038 0" rgba="0.9 0.7 0.1 0.3"/>
    </default>
  </default>

  <worldbody>
    <!--    CUBE    -->
    <body name="attachment_cube" pos="0 0 0" quat="-0.7071068 0.7071068 0 0">
      <inertial pos="-9.5664949e-05 -1.6749134000000002e-05 0.0013880927000000001" mass="0.45418805000000001" diaginertia="0.000179789 0.00017806823000000001 0.00016882624"/>
      <geom name="attachment_cube_collision" class="collision" group="0" type="sphere" material="black" size="0.005"/>

      <!--    POSTERIOR ARCH    -->
      <body name="posterior_arch" pos="0 0 0">
        <inertial pos="-0.030619549999999999 0.042380639999999997 0" mass="0.067640931000000001" fullinertia="9.8002560999999996e-05 8.6292888799999995e-05 4.8226456000000003e-05 2.0310002300000001e-05 -2.77008333e-07 3.4712049800000001e-07"/>
        <geom name="posterior_arch_collision" class="collision" group="0" type="sphere" material="white" quat="0.45338800000000001 0 0 0.89131300000000002" size="0.005"/>

        <!--    HEEL    -->
        <body name="heel" pos="-0.052999999999999999 0.072741100000000003 0" quat="0.82192600000000005 0 0 0.56959499999999996">
          <inertial pos="0.0060318100000000003 0.015158100000000001 6.61892e-05" quat="0.98347799999999996 0.000179772 5.11301e-05 0.18102499999999999" mass="0.079565300000000005" diaginertia="8.5032599999999996e-05 7.8342099999999997e-05 1.43078e-05"/>
          <joint name="posterior_arch_to_heel" pos="0 0 0" axis="0 0 1" stiffness="0.001" range="-1.5707963267948966 1.5707963267948966" armature="0.001" damping="0.001"/>
          <geom name="heel_visual" class="standard_chain" type="sphere" material="red" size="0.005"/>
          <geom name="heel_1_visual" class="standard_chain" type="sphere" material="gray" pos="0 0 0.036999999999999998" size="0.005"/>
          <geom name="heel_2_visual" class="standard_chain" type="sphere" material="gray" pos="0 0 0.018499999999999999" size="0.005"/>
          <geom name="heel_3_visual" class="standard_chain" type="sphere" material="gray" size="0.005"/>
          <geom name="heel_4_visual" class="standard_chain" type="sphere" material="gray" pos="0 0 -0.017999999999999999" size="0.005"/>
          <geom name="heel_5_visual" class="standard_chain" type="sphere" material="gray" pos="0 0 -0.036999999999999998" size="0.005"/>
          <geom name="heel_collision" class="collision" type="box" size="0.025999999999999999 0.0126 0.058000000000000003" pos="0.0050000000000000001 0.014999999999999999 0" euler="0 0 -1.2130038301360591"/>

          <geom name="roll_heel_1" class="virtual_pulley" material="gray" size="0.0025000000000000001 0.0060000000000000001" pos="0.00080000000000000004 0.033500000000000002 0.036999999999999998"/>
          <site name="site_roll_heel_1" class="tendon" pos="0.00080000000000000004 0.037999999999999999 0.036999999999999998"/>
          <site name="site_roll_heel_1_extreme" class="tendon" size="0.001 0.001 0.001" pos="-0.0070000000000000001 0.012 0.036999999999999998"/>
          <geom name="roll_virtual_phalanx_1_1" class="virtual_pulley" pos="0.012999999999999999 0 0.036999999999999998"/>
          <site name="site_roll_virtual_phalanx_1_1" class="tendon" pos="0.017000000000000001 0.002 0.036999999999999998"/>

          <geom name="roll_heel_2" class="virtual_pulley" material="gray" size="0.0025000000000000001 0.0060000000000000001" pos="0.00080000000000000004 0.033500000000000002 0.018499999999999999"/>
          <site name="site_roll_heel_2" class="tendon" pos="0.00080000000000000004 0.037999999999999999 0.018499999999999999"/>
          <site name="site_roll_heel_2_extreme" class="tendon" pos="-0.0070000000000000001 0.012 0.018499999999999999"/>
          <geom name="roll_virtual_phalanx_1_2" class="virtual_pulley" pos="0.012999999999999999 0 0.018499999999999999"/>
          <site name="site_roll_virtual_phalanx_1_2" class="tendon" pos="0.017000000000000001 0.002 0.018499999999999999"/>

          <geom name="roll_heel_3" class="virtual_pulley" material="gray" size="0.0025000000000000001 0.0060000000000000001" pos="0.00080000000000000004 0.033500000000000002 0"/>
          <site name="site_roll_heel_3" class="tendon" pos="0.00080000000000000004 0.037999999999999999 0"/>
          <site name="site_roll_heel_3_extreme" class="tendon" pos="-0.0070000000000000001 0.012 0"/>
          <geom name="roll_virtual_phalanx_1_3" class="virtual_pulley" pos="0.012999999999999999 0 0"/>
          <site name="site_roll_virtual_phalanx_1_3" class="tendon" pos="0.017000000000000001 0.002 0"/>

          <geom name="roll_heel_4" class="virtual_pulley" material="gray" size="0.0025000000000000001 0.0060000000000000001" pos="0.00080000000000000004 0.033500000000000002 -0.018499999999999996"/>
          <site name="site_roll_heel_4" class="tendon" pos="0.00080000000000000004 0.037999999999999999 -0.018499999999999996"/>
          <site name="site_roll_heel_4_extreme" class="tendon" pos="-0.0070000000000000001 0.012 -0.018499999999999996"/>
          <geom name="roll_virtual_phalanx_1_4" class="virtual_pulley" pos="0.012999999999999999 0 -0.018499999999999996"/>
          <site name="site_roll_virtual_phalanx_1_4" class="tendon" pos="0.017000000000000001 0.002 -0.018499999999999996"/>

          <geom name="roll_heel_5" class="virtual_pulley" material="gray" size="0.0025000000000000001 0.0060000000000000001" pos="0.00080000000000000004 0.033500000000000002 -0.036999999999999998"/>
          <site name="site_roll_heel_5" class="tendon" pos="0.00080000000000000004 0.037999999999999999 -0.036999999999999998"/>
          <site name="site_roll_heel_5_extreme" class="tendon" pos="-0.0070000000000000001 0.012 -0.036999999999999998"/>
          <geom name="roll_virtual_phalanx_1_5" class="virtual_pulley" pos="0.012999999999999999 0 -0.036999999999999998"/>
          <site name="site_roll_virtual_phalanx_1_5" class="tendon" pos="0.017000000000000001 0.002 -0.036999999999999998"/>


          <!--   FIRST CHAIN   -->
          <body name="phalanx_1_1" pos="0.017380606797550806 -0.012172278537059241 0.036999999999999998" quat="0.82192566568139269 0 0 -0.56959476831709033">
            <joint name="heel_phalanx_1_to_virtual_1_1" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1.0000000000000002"/>
            <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
            <joint name="virtual_1_1_to_phalanx_1_1" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
            <geom name="phalanx_1_1_visual" class="standard_chain" type="sphere" size="0.005"/>
            <geom name="phalanx_1_1_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
            <geom name="roll_phalanx_1_1" class="virtual_pulley" pos="0 0 0"/>
            <site name="site_roll_phalanx_1_1" class="tendon"/>
            <geom name="roll_virtual_phalanx_2_1" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
            <site name="site_roll_virtual_phalanx_2_1" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
            <body name="phalanx_2_1" pos="0.021999999999999999 0 0" quat="1 0 0 0">
              <joint name="phalanx_1_1_to_virtual_2_1" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
              <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
              <joint name="virtual_2_1_to_phalanx_2_1" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
              <geom name="phalanx_2_1_visual" class="standard_chain" type="sphere" size="0.005"/>
              <geom name="phalanx_2_1_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
              <geom name="roll_phalanx_2_1" class="virtual_pulley" pos="0 0 0"/>
              <site name="site_roll_phalanx_2_1" class="tendon"/>
              <geom name="roll_virtual_phalanx_3_1" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
              <site name="site_roll_virtual_phalanx_3_1" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
              <body name="phalanx_3_1" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                <joint name="phalanx_2_1_to_virtual_3_1" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                <joint name="virtual_3_1_to_phalanx_3_1" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                <geom name="phalanx_3_1_visual" class="standard_chain" type="sphere" size="0.005"/>
                <geom name="phalanx_3_1_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                <geom name="roll_phalanx_3_1" class="virtual_pulley" pos="0 0 0"/>
                <site name="site_roll_phalanx_3_1" class="tendon"/>
                <geom name="roll_virtual_phalanx_4_1" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                <site name="site_roll_virtual_phalanx_4_1" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                <body name="phalanx_4_1" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                  <joint name="phalanx_3_1_to_virtual_4_1" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                  <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                  <joint name="virtual_4_1_to_phalanx_4_1" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                  <geom name="phalanx_4_1_visual" class="standard_chain" type="sphere" size="0.005"/>
                  <geom name="phalanx_4_1_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                  <geom name="roll_phalanx_4_1" class="virtual_pulley" pos="0 0 0"/>
                  <site name="site_roll_phalanx_4_1" class="tendon"/>
                  <geom name="roll_virtual_phalanx_5_1" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                  <site name="site_roll_virtual_phalanx_5_1" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                  <body name="phalanx_5_1" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                    <joint name="phalanx_4_1_to_virtual_5_1" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                    <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                    <joint name="virtual_5_1_to_phalanx_5_1" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                    <geom name="phalanx_5_1_visual" class="standard_chain" type="sphere" size="0.005"/>
                    <geom name="phalanx_5_1_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                    <geom name="roll_phalanx_5_1" class="virtual_pulley" pos="0 0 0"/>
                    <site name="site_roll_phalanx_5_1" class="tendon"/>
                    <geom name="roll_virtual_phalanx_6_1" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                    <site name="site_roll_virtual_phalanx_6_1" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                    <body name="reverse_phalanx_1" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                      <joint name="phalanx_5_1_to_virtual_6_1" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                      <inertial pos="0.00514694 0.0015980499999999999 -1.0975099999999999e-05" quat="0 0.70710700000000004 0 0.70710700000000004" mass="0.0048234200000000001" diaginertia="2.3400300000000001e-07 2.2119899999999999e-07 1.46524e-07"/>
                      <joint name="virtual_6_1_to_reverse_phalanx_1" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                      <geom name="reverse_phalanx_1_visual" class="standard_chain" type="sphere" size="0.005"/>
                      <geom name="reverse_phalanx_1_collision" class="collision" type="box" size="0.012 0.01 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                      <geom name="roll_reverse_phalanx_1" class="virtual_pulley" pos="0 0 0"/>
                      <site name="site_roll_reverse_phalanx_1" class="tendon"/>
                      <geom name="roll_virtual_reverse_phalanx_1" class="virtual_pulley" pos="0.01 0 0"/>
                      <site name="site_roll_virtual_reverse_phalanx_1" class="tendon" pos="0.01 0.0038 0"/>
                      <body name="rollover_phalanx_1" pos="0.023300000000000001 0 0" quat="1 0 0 0">
                        <joint name="reverse_phalanx_1_to_virtual_7_1" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1" range="-0.78539816339744828 0.15707963267948966"/>
                        <inertial pos="0.0098241600000000002 -0.00192716 1.2476099999999999e-07" mass="0.0069295499999999996" diaginertia="3.2379098000000002e-07 4.8681188999999998e-07 6.2561966999999998e-07"/>
                        <joint name="virtual_7_1_to_rollover_phalanx_1" class="standard_chain" pos="0 0 0" axis="0 0 1" range="-0.78539816339744828 0.15707963267948966"/>
                        <geom name="rollover_phalanx_1_visual" class="standard_chain" type="sphere" size="0.005"/>
                        <geom name="rollover_phalanx_1_collision" class="collision" type="box" size="0.016 0.01 0.0054999999999999997" pos="0.01 0 0" euler="0 0 -0"/>
                        <geom name="roll_rollover_phalanx_1" class="virtual_pulley" pos="0 0 0"/>
                        <site name="site_roll_rollover_phalanx_1" class="tendon"/>
                        <geom name="roll_virtual_rollover_phalanx_1" class="virtual_pulley" pos="0.017999999999999999 0 0"/>
                        <site name="site_roll_virtual_rollover_phalanx_1" class="tendon" pos="0.017999999999999999 0.0038 0"/>
                        <body name="phalanx_6_1" pos="0.032000000000000001 0 0" quat="1 0 0 0">
                          <joint name="rollover_phalanx_1_to_virtual_8_1" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                          <inertial pos="0.0047710799999999996 0.00045861099999999999 1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                          <joint name="virtual_8_1_to_phalanx_6_1" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                          <geom name="phalanx_6_1_visual" class="standard_chain" type="sphere" size="0.005"/>
                          <geom name="phalanx_6_1_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                          <geom name="roll_phalanx_6_1" class="virtual_pulley" pos="0 0 0"/>
                          <site name="site_roll_phalanx_6_1" class="tendon"/>
                          <geom name="roll_virtual_phalanx_7_1" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                          <site name="site_roll_virtual_phalanx_7_1" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                          <body name="distal_phalanx_1" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                            <joint name="phalanx_6_1_to_virtual_9_1" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                            <inertial pos="0.0109173 0.0020369099999999998 1.0586999999999999e-07" quat="0.020442700000000001 0.70681099999999997 -0.020442700000000001 0.70681099999999997" mass="0.0095589200000000003" diaginertia="7.4876999999999995e-07 6.58265e-07 3.0432000000000001e-07"/>
                            <joint name="virtual_9_1_to_distal_phalanx_1" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                            <geom name="distal_phalanx_1_visual" class="standard_chain" type="sphere" size="0.005"/>
                            <geom name="distal_phalanx_1_collision" class="collision" type="box" size="0.014 0.010999999999999999 0.0054999999999999997" pos="0.0080000000000000002 0 0"/>
                            <geom name="roll_distal_phalanx_1" class="virtual_pulley" pos="0 0 0"/>
                            <site name="site_roll_distal_phalanx_1" class="tendon"/>
                            <site name="site_roll_distal_phalanx_1_extreme" class="tendon" pos="0.019 0.0038 0"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>

          <!--   SECOND CHAIN   -->
          <body name="phalanx_1_2" pos="0.017380606797550806 -0.012172278537059241 0.018499999999999999" quat="0.82192566568139269 0 0 -0.56959476831709033">
            <joint name="heel_phalanx_2_to_virtual_1_2" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1.0000000000000002"/>
            <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
            <joint name="virtual_1_2_to_phalanx_1_2" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
            <geom name="phalanx_1_2_visual" class="standard_chain" type="sphere" size="0.005"/>
            <geom name="phalanx_1_2_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
            <geom name="roll_phalanx_1_2" class="virtual_pulley" pos="0 0 0"/>
            <site name="site_roll_phalanx_1_2" class="tendon"/>
            <geom name="roll_virtual_phalanx_2_2" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
            <site name="site_roll_virtual_phalanx_2_2" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
            <body name="phalanx_2_2" pos="0.021999999999999999 0 0" quat="1 0 0 0">
              <joint name="phalanx_1_2_to_virtual_2_2" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
              <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
              <joint name="virtual_2_2_to_phalanx_2_2" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
              <geom name="phalanx_2_2_visual" class="standard_chain" type="sphere" size="0.005"/>
              <geom name="phalanx_2_2_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
              <geom name="roll_phalanx_2_2" class="virtual_pulley" pos="0 0 0"/>
              <site name="site_roll_phalanx_2_2" class="tendon"/>
              <geom name="roll_virtual_phalanx_3_2" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
              <site name="site_roll_virtual_phalanx_3_2" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
              <body name="phalanx_3_2" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                <joint name="phalanx_2_2_to_virtual_3_2" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                <joint name="virtual_3_2_to_phalanx_3_2" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                <geom name="phalanx_3_2_visual" class="standard_chain" type="sphere" size="0.005"/>
                <geom name="phalanx_3_2collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                <geom name="roll_phalanx_3_2" class="virtual_pulley" pos="0 0 0"/>
                <site name="site_roll_phalanx_3_2" class="tendon"/>
                <geom name="roll_virtual_phalanx_4_2" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                <site name="site_roll_virtual_phalanx_4_2" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                <body name="phalanx_4_2" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                  <joint name="phalanx_3_2_to_virtual_4_2" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                  <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                  <joint name="virtual_4_2_to_phalanx_4_2" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                  <geom name="phalanx_4_2_visual" class="standard_chain" type="sphere" size="0.005"/>
                  <geom name="phalanx_4_2_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                  <geom name="roll_phalanx_4_2" class="virtual_pulley" pos="0 0 0"/>
                  <site name="site_roll_phalanx_4_2" class="tendon"/>
                  <geom name="roll_virtual_phalanx_5_2" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                  <site name="site_roll_virtual_phalanx_5_2" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                  <body name="phalanx_5_2" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                    <joint name="phalanx_4_2_to_virtual_5_2" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                    <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                    <joint name="virtual_5_2_to_phalanx_5_2" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                    <geom name="phalanx_5_2_visual" class="standard_chain" type="sphere" size="0.005"/>
                    <geom name="phalanx_5_2_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                    <geom name="roll_phalanx_5_2" class="virtual_pulley" pos="0 0 0"/>
                    <site name="site_roll_phalanx_5_2" class="tendon"/>
                    <geom name="roll_virtual_phalanx_6_2" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                    <site name="site_roll_virtual_phalanx_6_2" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                    <body name="reverse_phalanx_2" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                      <joint name="phalanx_5_2_to_virtual_6_2" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                      <inertial pos="0.00514694 0.0015980499999999999 -1.0975099999999999e-05" quat="0 0.70710700000000004 0 0.70710700000000004" mass="0.0048234200000000001" diaginertia="2.3400300000000001e-07 2.2119899999999999e-07 1.46524e-07"/>
                      <joint name="virtual_6_2_to_reverse_phalanx_2" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                      <geom name="reverse_phalanx_2_visual" class="standard_chain" type="sphere" size="0.005"/>
                      <geom name="reverse_phalanx_2_collision" class="collision" type="box" size="0.012 0.01 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                      <geom name="roll_reverse_phalanx_2" class="virtual_pulley" pos="0 0 0"/>
                      <site name="site_roll_reverse_phalanx_2" class="tendon"/>
                      <geom name="roll_virtual_reverse_phalanx_2" class="virtual_pulley" pos="0.01 0 0"/>
                      <site name="site_roll_virtual_reverse_phalanx_2" class="tendon" pos="0.01 0.0038 0"/>
                      <body name="rollover_phalanx_2" pos="0.023300000000000001 0 0" quat="1 0 0 0">
                        <joint name="reverse_phalanx_2_to_virtual_7_2" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1" range="-0.78539816339744828 0.15707963267948966"/>
                        <inertial pos="0.0098241600000000002 -0.00192716 1.2476099999999999e-07" mass="0.0069295499999999996" diaginertia="3.2379098000000002e-07 4.8681188999999998e-07 6.2561966999999998e-07"/>
                        <joint name="virtual_7_2_to_rollover_phalanx_2" class="standard_chain" pos="0 0 0" axis="0 0 1" range="-0.78539816339744828 0.15707963267948966"/>
                        <geom name="rollover_phalanx_2_visual" class="standard_chain" type="sphere" size="0.005"/>
                        <geom name="rollover_phalanx_2_collision" class="collision" type="box" size="0.016 0.01 0.0054999999999999997" pos="0.01 0 0" euler="0 0 -0"/>
                        <geom name="roll_rollover_phalanx_2" class="virtual_pulley" pos="0 0 0"/>
                        <site name="site_roll_rollover_phalanx_2" class="tendon"/>
                        <geom name="roll_virtual_rollover_phalanx_2" class="virtual_pulley" pos="0.017999999999999999 0 0"/>
                        <site name="site_roll_virtual_rollover_phalanx_2" class="tendon" pos="0.017999999999999999 0.0038 0"/>
                        <body name="phalanx_6_2" pos="0.032000000000000001 0 0" quat="1 0 0 0">
                          <joint name="rollover_phalanx_2_to_virtual_8_2" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                          <inertial pos="0.0047710799999999996 0.00045861099999999999 1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                          <joint name="virtual_8_2_to_phalanx_6_2" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                          <geom name="phalanx_6_2_visual" class="standard_chain" type="sphere" size="0.005"/>
                          <geom name="phalanx_6_2_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                          <geom name="roll_phalanx_6_2" class="virtual_pulley" pos="0 0 0"/>
                          <site name="site_roll_phalanx_6_2" class="tendon"/>
                          <geom name="roll_virtual_phalanx_7_2" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                          <site name="site_roll_virtual_phalanx_7_2" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                          <body name="distal_phalanx_2" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                            <joint name="phalanx_6_2_to_virtual_9_2" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                            <inertial pos="0.0109173 0.0020369099999999998 1.0586999999999999e-07" quat="0.020442700000000001 0.70681099999999997 -0.020442700000000001 0.70681099999999997" mass="0.0095589200000000003" diaginertia="7.4876999999999995e-07 6.58265e-07 3.0432000000000001e-07"/>
                            <joint name="virtual_9_2_to_distal_phalanx_2" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                            <geom name="distal_phalanx_2_visual" class="standard_chain" type="sphere" size="0.005"/>
                            <geom name="distal_phalanx_2_collision" class="collision" type="box" size="0.014 0.010999999999999999 0.0054999999999999997" pos="0.0080000000000000002 0 0"/>
                            <geom name="roll_distal_phalanx_2" class="virtual_pulley" pos="0 0 0"/>
                            <site name="site_roll_distal_phalanx_2" class="tendon"/>
                            <site name="site_roll_distal_phalanx_2_extreme" class="tendon" pos="0.019 0.0038 0"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>

          <!--   THIRD CHAIN   -->
          <body name="phalanx_1_3" pos="0.017380606797550806 -0.012172278537059241 0" quat="0.82192566568139269 0 0 -0.56959476831709033">
            <joint name="heel_phalanx_3_to_virtual_1_3" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1.0000000000000002"/>
            <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
            <joint name="virtual_1_3_to_phalanx_1_3" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
            <geom name="phalanx_1_3_visual" class="standard_chain" type="sphere" size="0.005"/>
            <geom name="phalanx_1_3_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
            <geom name="roll_phalanx_1_3" class="virtual_pulley" pos="0 0 0"/>
            <site name="site_roll_phalanx_1_3" class="tendon"/>
            <geom name="roll_virtual_phalanx_2_3" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
            <site name="site_roll_virtual_phalanx_2_3" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
            <body name="phalanx_2_3" pos="0.021999999999999999 0 0" quat="1 0 0 0">
              <joint name="phalanx_1_3_to_virtual_2_3" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
              <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
              <joint name="virtual_2_3_to_phalanx_2_3" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
              <geom name="phalanx_2_3_visual" class="standard_chain" type="sphere" size="0.005"/>
              <geom name="phalanx_2_3_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
              <geom name="roll_phalanx_2_3" class="virtual_pulley" pos="0 0 0"/>
              <site name="site_roll_phalanx_2_3" class="tendon"/>
              <geom name="roll_virtual_phalanx_3_3" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
              <site name="site_roll_virtual_phalanx_3_3" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
              <body name="phalanx_3_3" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                <joint name="phalanx_2_3_to_virtual_3_3" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                <joint name="virtual_3_3_to_phalanx_3_3" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                <geom name="phalanx_3_3_visual" class="standard_chain" type="sphere" size="0.005"/>
                <geom name="phalanx_3_3_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                <geom name="roll_phalanx_3_3" class="virtual_pulley" pos="0 0 0"/>
                <site name="site_roll_phalanx_3_3" class="tendon"/>
                <geom name="roll_virtual_phalanx_4_3" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                <site name="site_roll_virtual_phalanx_4_3" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                <body name="phalanx_4_3" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                  <joint name="phalanx_3_3_to_virtual_4_3" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                  <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                  <joint name="virtual_4_3_to_phalanx_4_3" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                  <geom name="phalanx_4_3_visual" class="standard_chain" type="sphere" size="0.005"/>
                  <geom name="phalanx_4_3_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                  <geom name="roll_phalanx_4_3" class="virtual_pulley" pos="0 0 0"/>
                  <site name="site_roll_phalanx_4_3" class="tendon"/>
                  <geom name="roll_virtual_phalanx_5_3" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                  <site name="site_roll_virtual_phalanx_5_3" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                  <body name="phalanx_5_3" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                    <joint name="phalanx_4_3_to_virtual_5_3" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                    <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                    <joint name="virtual_5_3_to_phalanx_5_3" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                    <geom name="phalanx_5_3_visual" class="standard_chain" type="sphere" size="0.005"/>
                    <geom name="phalanx_5_3_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                    <geom name="roll_phalanx_5_3" class="virtual_pulley" pos="0 0 0"/>
                    <site name="site_roll_phalanx_5_3" class="tendon"/>
                    <geom name="roll_virtual_phalanx_6_3" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                    <site name="site_roll_virtual_phalanx_6_3" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                    <body name="reverse_phalanx_3" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                      <joint name="phalanx_5_3_to_virtual_6_3" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                      <inertial pos="0.00514694 0.0015980499999999999 -1.0975099999999999e-05" quat="0 0.70710700000000004 0 0.70710700000000004" mass="0.0048234200000000001" diaginertia="2.3400300000000001e-07 2.2119899999999999e-07 1.46524e-07"/>
                      <joint name="virtual_6_3_to_reverse_phalanx_3" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                      <geom name="reverse_phalanx_3_visual" class="standard_chain" type="sphere" size="0.005"/>
                      <geom name="reverse_phalanx_3_collision" class="collision" type="box" size="0.012 0.01 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                      <geom name="roll_reverse_phalanx_3" class="virtual_pulley" pos="0 0 0"/>
                      <site name="site_roll_reverse_phalanx_3" class="tendon"/>
                      <geom name="roll_virtual_reverse_phalanx_3" class="virtual_pulley" pos="0.01 0 0"/>
                      <site name="site_roll_virtual_reverse_phalanx_3" class="tendon" pos="0.01 0.0038 0"/>
                      <body name="rollover_phalanx_3" pos="0.023300000000000001 0 0" quat="1 0 0 0">
                        <joint name="reverse_phalanx_3_to_virtual_7_3" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1" range="-0.78539816339744828 0.15707963267948966"/>
                        <inertial pos="0.0098241600000000002 -0.00192716 1.2476099999999999e-07" mass="0.0069295499999999996" diaginertia="3.2379098000000002e-07 4.8681188999999998e-07 6.2561966999999998e-07"/>
                        <joint name="virtual_7_3_to_rollover_phalanx_3" class="standard_chain" pos="0 0 0" axis="0 0 1" range="-0.78539816339744828 0.15707963267948966"/>
                        <geom name="rollover_phalanx_3_visual" class="standard_chain" type="sphere" size="0.005"/>
                        <geom name="rollover_phalanx_3_collision" class="collision" type="box" size="0.016 0.01 0.0054999999999999997" pos="0.01 0 0" euler="0 0 -0"/>
                        <geom name="roll_rollover_phalanx_3" class="virtual_pulley" pos="0 0 0"/>
                        <site name="site_roll_rollover_phalanx_3" class="tendon"/>
                        <geom name="roll_virtual_rollover_phalanx_3" class="virtual_pulley" pos="0.017999999999999999 0 0"/>
                        <site name="site_roll_virtual_rollover_phalanx_3" class="tendon" pos="0.017999999999999999 0.0038 0"/>
                        <body name="phalanx_6_3" pos="0.032000000000000001 0 0" quat="1 0 0 0">
                          <joint name="rollover_phalanx_3_to_virtual_8_3" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                          <inertial pos="0.0047710799999999996 0.00045861099999999999 1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                          <joint name="virtual_8_3_to_phalanx_6_3" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                          <geom name="phalanx_6_3_visual" class="standard_chain" type="sphere" size="0.005"/>
                          <geom name="phalanx_6_3_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                          <geom name="roll_phalanx_6_3" class="virtual_pulley" pos="0 0 0"/>
                          <site name="site_roll_phalanx_6_3" class="tendon"/>
                          <geom name="roll_virtual_phalanx_7_3" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                          <site name="site_roll_virtual_phalanx_7_3" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                          <body name="distal_phalanx_3" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                            <joint name="phalanx_6_3_to_virtual_9_3" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                            <inertial pos="0.0109173 0.0020369099999999998 1.0586999999999999e-07" quat="0.020442700000000001 0.70681099999999997 -0.020442700000000001 0.70681099999999997" mass="0.0095589200000000003" diaginertia="7.4876999999999995e-07 6.58265e-07 3.0432000000000001e-07"/>
                            <joint name="virtual_9_3_to_distal_phalanx_3" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                            <geom name="distal_phalanx_3_visual" class="standard_chain" type="sphere" density="0" size="0.005"/>
                            <geom name="distal_phalanx_3_collision" class="collision" type="box" size="0.014 0.010999999999999999 0.0054999999999999997" pos="0.0080000000000000002 0 0"/>
                            <geom name="roll_distal_phalanx_3" class="virtual_pulley" pos="0 0 0"/>
                            <site name="site_roll_distal_phalanx_3" class="tendon"/>
                            <site name="site_roll_distal_phalanx_3_extreme" class="tendon" pos="0.019 0.0038 0"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>

          <!--   FOURTH CHAIN   -->
          <body name="phalanx_1_4" pos="0.017380606797550806 -0.012172278537059241 -0.017999999999999999" quat="0.82192566568139269 0 0 -0.56959476831709033">
            <joint name="heel_phalanx_4_to_virtual_1_4" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1.0000000000000002"/>
            <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
            <joint name="virtual_1_4_to_phalanx_1_4" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
            <geom name="phalanx_1_4_visual" class="standard_chain" type="sphere" size="0.005"/>
            <geom name="phalanx_1_4_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
            <geom name="roll_phalanx_1_4" class="virtual_pulley" pos="0 0 0"/>
            <site name="site_roll_phalanx_1_4" class="tendon"/>
            <geom name="roll_virtual_phalanx_2_4" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
            <site name="site_roll_virtual_phalanx_2_4" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
            <body name="phalanx_2_4" pos="0.021999999999999999 0 0" quat="1 0 0 0">
              <joint name="phalanx_1_4_to_virtual_2_4" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
              <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
              <joint name="virtual_2_4_to_phalanx_2_4" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
              <geom name="phalanx_2_4_visual" class="standard_chain" type="sphere" size="0.005"/>
              <geom name="phalanx_2_4_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
              <geom name="roll_phalanx_2_4" class="virtual_pulley" pos="0 0 0"/>
              <site name="site_roll_phalanx_2_4" class="tendon"/>
              <geom name="roll_virtual_phalanx_3_4" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
              <site name="site_roll_virtual_phalanx_3_4" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
              <body name="phalanx_3_4" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                <joint name="phalanx_2_4_to_virtual_3_4" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                <joint name="virtual_3_4_to_phalanx_3_4" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                <geom name="phalanx_3_4_visual" class="standard_chain" type="sphere" size="0.005"/>
                <geom name="phalanx_3_4_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                <geom name="roll_phalanx_3_4" class="virtual_pulley" pos="0 0 0"/>
                <site name="site_roll_phalanx_3_4" class="tendon"/>
                <geom name="roll_virtual_phalanx_4_4" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                <site name="site_roll_virtual_phalanx_4_4" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                <body name="phalanx_4_4" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                  <joint name="phalanx_3_4_to_virtual_4_4" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                  <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                  <joint name="virtual_4_4_to_phalanx_4_4" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                  <geom name="phalanx_4_4_visual" class="standard_chain" type="sphere" size="0.005"/>
                  <geom name="phalanx_4_4_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                  <geom name="roll_phalanx_4_4" class="virtual_pulley" pos="0 0 0"/>
                  <site name="site_roll_phalanx_4_4" class="tendon"/>
                  <geom name="roll_virtual_phalanx_5_4" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                  <site name="site_roll_virtual_phalanx_5_4" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                  <body name="phalanx_5_4" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                    <joint name="phalanx_4_4_to_virtual_5_4" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                    <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                    <joint name="virtual_5_4_to_phalanx_5_4" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                    <geom name="phalanx_5_4_visual" class="standard_chain" type="sphere" size="0.005"/>
                    <geom name="phalanx_5_4_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                    <geom name="roll_phalanx_5_4" class="virtual_pulley" pos="0 0 0"/>
                    <site name="site_roll_phalanx_5_4" class="tendon"/>
                    <geom name="roll_virtual_phalanx_6_4" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                    <site name="site_roll_virtual_phalanx_6_4" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                    <body name="reverse_phalanx_4" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                      <joint name="phalanx_5_4_to_virtual_6_4" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                      <inertial pos="0.00514694 0.0015980499999999999 -1.0975099999999999e-05" quat="0 0.70710700000000004 0 0.70710700000000004" mass="0.0048234200000000001" diaginertia="2.3400300000000001e-07 2.2119899999999999e-07 1.46524e-07"/>
                      <joint name="virtual_6_4_to_reverse_phalanx_4" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                      <geom name="reverse_phalanx_4_visual" class="standard_chain" type="sphere" size="0.005"/>
                      <geom name="reverse_phalanx_4_collision" class="collision" type="box" size="0.012 0.01 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                      <geom name="roll_reverse_phalanx_4" class="virtual_pulley" pos="0 0 0"/>
                      <site name="site_roll_reverse_phalanx_4" class="tendon"/>
                      <geom name="roll_virtual_reverse_phalanx_4" class="virtual_pulley" pos="0.01 0 0"/>
                      <site name="site_roll_virtual_reverse_phalanx_4" class="tendon" pos="0.01 0.0038 0"/>
                      <body name="rollover_phalanx_4" pos="0.023300000000000001 0 0" quat="1 0 0 0">
                        <joint name="reverse_phalanx_4_to_virtual_7_4" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1" range="-0.78539816339744828 0.15707963267948966"/>
                        <inertial pos="0.0098241600000000002 -0.00192716 1.2476099999999999e-07" mass="0.0069295499999999996" diaginertia="3.2379098000000002e-07 4.8681188999999998e-07 6.2561966999999998e-07"/>
                        <joint name="virtual_7_4_to_rollover_phalanx_4" class="standard_chain" pos="0 0 0" axis="0 0 1" range="-0.78539816339744828 0.15707963267948966"/>
                        <geom name="rollover_phalanx_4_visual" class="standard_chain" type="sphere" size="0.005"/>
                        <geom name="rollover_phalanx_4_collision" class="collision" type="box" size="0.016 0.01 0.0054999999999999997" pos="0.01 0 0" euler="0 0 -0"/>
                        <geom name="roll_rollover_phalanx_4" class="virtual_pulley" pos="0 0 0"/>
                        <site name="site_roll_rollover_phalanx_4" class="tendon"/>
                        <geom name="roll_virtual_rollover_phalanx_4" class="virtual_pulley" pos="0.017999999999999999 0 0"/>
                        <site name="site_roll_virtual_rollover_phalanx_4" class="tendon" pos="0.017999999999999999 0.0038 0"/>
                        <body name="phalanx_6_4" pos="0.032000000000000001 0 0" quat="1 0 0 0">
                          <joint name="rollover_phalanx_4_to_virtual_8_4" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                          <inertial pos="0.0047710799999999996 0.00045861099999999999 1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                          <joint name="virtual_8_4_to_phalanx_6_4" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                          <geom name="phalanx_6_4_visual" class="standard_chain" type="sphere" size="0.005"/>
                          <geom name="phalanx_6_4_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                          <geom name="roll_phalanx_6_4" class="virtual_pulley" pos="0 0 0"/>
                          <site name="site_roll_phalanx_6_4" class="tendon"/>
                          <geom name="roll_virtual_phalanx_7_4" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                          <site name="site_roll_virtual_phalanx_7_4" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                          <body name="distal_phalanx_4" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                            <joint name="phalanx_6_4_to_virtual_9_4" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                            <inertial pos="0.0109173 0.0020369099999999998 1.0586999999999999e-07" quat="0.020442700000000001 0.70681099999999997 -0.020442700000000001 0.70681099999999997" mass="0.0095589200000000003" diaginertia="7.4876999999999995e-07 6.58265e-07 3.0432000000000001e-07"/>
                            <joint name="virtual_9_4_to_distal_phalanx_4" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                            <geom name="distal_phalanx_4_visual" class="standard_chain" type="sphere" size="0.005"/>
                            <geom name="distal_phalanx_4_collision" class="collision" type="box" size="0.014 0.010999999999999999 0.0054999999999999997" pos="0.0080000000000000002 0 0"/>
                            <geom name="roll_distal_phalanx_4" class="virtual_pulley" pos="0 0 0"/>
                            <site name="site_roll_distal_phalanx_4" class="tendon"/>
                            <site name="site_roll_distal_phalanx_4_extreme" class="tendon" pos="0.019 0.0038 0"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>

          <!--   FIFTH CHAIN   -->
          <body name="phalanx_1_5" pos="0.017380606797550806 -0.012172278537059241 -0.036999999999999998" quat="0.82192566568139269 0 0 -0.56959476831709033">
            <joint name="heel_phalanx_5_to_virtual_1_5" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1.0000000000000002"/>
            <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
            <joint name="virtual_1_5_to_phalanx_1_5" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
            <geom name="phalanx_1_5_visual" class="standard_chain" type="sphere" size="0.005"/>
            <geom name="phalanx_1_5_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
            <geom name="roll_phalanx_1_5" class="virtual_pulley" pos="0 0 0"/>
            <site name="site_roll_phalanx_1_5" class="tendon"/>
            <geom name="roll_virtual_phalanx_2_5" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
            <site name="site_roll_virtual_phalanx_2_5" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
            <body name="phalanx_2_5" pos="0.021999999999999999 0 0" quat="1 0 0 0">
              <joint name="phalanx_1_5_to_virtual_2_5" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
              <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
              <joint name="virtual_2_5_to_phalanx_2_5" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
              <geom name="phalanx_2_5_visual" class="standard_chain" type="sphere" size="0.005"/>
              <geom name="phalanx_2_5_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
              <geom name="roll_phalanx_2_5" class="virtual_pulley" pos="0 0 0"/>
              <site name="site_roll_phalanx_2_5" class="tendon"/>
              <geom name="roll_virtual_phalanx_3_5" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
              <site name="site_roll_virtual_phalanx_3_5" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
              <body name="phalanx_3_5" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                <joint name="phalanx_2_5_to_virtual_3_5" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                <joint name="virtual_3_5_to_phalanx_3_5" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                <geom name="phalanx_3_5_visual" class="standard_chain" type="sphere" size="0.005"/>
                <geom name="phalanx_3_5_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                <geom name="roll_phalanx_3_5" class="virtual_pulley" pos="0 0 0"/>
                <site name="site_roll_phalanx_3_5" class="tendon"/>
                <geom name="roll_virtual_phalanx_4_5" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                <site name="site_roll_virtual_phalanx_4_5" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                <body name="phalanx_4_5" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                  <joint name="phalanx_3_5_to_virtual_4_5" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                  <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                  <joint name="virtual_4_5_to_phalanx_4_5" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                  <geom name="phalanx_4_5_visual" class="standard_chain" type="sphere" size="0.005"/>
                  <geom name="phalanx_4_5_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                  <geom name="roll_phalanx_4_5" class="virtual_pulley" pos="0 0 0"/>
                  <site name="site_roll_phalanx_4_5" class="tendon"/>
                  <geom name="roll_virtual_phalanx_5_5" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                  <site name="site_roll_virtual_phalanx_5_5" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                  <body name="phalanx_5_5" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                    <joint name="phalanx_4_5_to_virtual_5_5" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                    <inertial pos="0.0042289199999999997 0.00045861099999999999 -1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                    <joint name="virtual_5_5_to_phalanx_5_5" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                    <geom name="phalanx_5_5_visual" class="standard_chain" type="sphere" size="0.005"/>
                    <geom name="phalanx_5_5_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                    <geom name="roll_phalanx_5_5" class="virtual_pulley" pos="0 0 0"/>
                    <site name="site_roll_phalanx_5_5" class="tendon"/>
                    <geom name="roll_virtual_phalanx_6_5" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                    <site name="site_roll_virtual_phalanx_6_5" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                    <body name="reverse_phalanx_5" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                      <joint name="phalanx_5_5_to_virtual_6_5" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                      <inertial pos="0.00514694 0.0015980499999999999 -1.0975099999999999e-05" quat="0 0.70710700000000004 0 0.70710700000000004" mass="0.0048234200000000001" diaginertia="2.3400300000000001e-07 2.2119899999999999e-07 1.46524e-07"/>
                      <joint name="virtual_6_5_to_reverse_phalanx_5" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                      <geom name="reverse_phalanx_5_visual" class="standard_chain" type="sphere" size="0.005"/>
                      <geom name="reverse_phalanx_5_collision" class="collision" type="box" size="0.012 0.01 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                      <geom name="roll_reverse_phalanx_5" class="virtual_pulley" pos="0 0 0"/>
                      <site name="site_roll_reverse_phalanx_5" class="tendon"/>
                      <geom name="roll_virtual_reverse_phalanx_5" class="virtual_pulley" pos="0.01 0 0"/>
                      <site name="site_roll_virtual_reverse_phalanx_5" class="tendon" pos="0.01 0.0038 0"/>
                      <body name="rollover_phalanx_5" pos="0.023300000000000001 0 0" quat="1 0 0 0">
                        <joint name="reverse_phalanx_5_to_virtual_7_5" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1" range="-0.78539816339744828 0.15707963267948966"/>
                        <inertial pos="0.0098241600000000002 -0.00192716 1.2476099999999999e-07" mass="0.0069295499999999996" diaginertia="3.2379098000000002e-07 4.8681188999999998e-07 6.2561966999999998e-07"/>
                        <joint name="virtual_7_5_to_rollover_phalanx_5" class="standard_chain" pos="0 0 0" axis="0 0 1" range="-0.78539816339744828 0.15707963267948966"/>
                        <geom name="rollover_phalanx_5_visual" class="standard_chain" type="sphere" size="0.005"/>
                        <geom name="rollover_phalanx_5_collision" class="collision" type="box" size="0.016 0.01 0.0054999999999999997" pos="0.01 0 0" euler="0 0 -0"/>
                        <geom name="roll_rollover_phalanx_5" class="virtual_pulley" pos="0 0 0"/>
                        <site name="site_roll_rollover_phalanx_5" class="tendon"/>
                        <geom name="roll_virtual_rollover_phalanx_5" class="virtual_pulley" pos="0.017999999999999999 0 0"/>
                        <site name="site_roll_virtual_rollover_phalanx_5" class="tendon" pos="0.017999999999999999 0.0038 0"/>
                        <body name="phalanx_6_5" pos="0.032000000000000001 0 0" quat="1 0 0 0">
                          <joint name="rollover_phalanx_5_to_virtual_8_5" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                          <inertial pos="0.0047710799999999996 0.00045861099999999999 1.66954e-07" quat="0.5 0.5 -0.5 0.5" mass="0.0052390600000000002" diaginertia="2.7888000000000002e-07 2.1992600000000001e-07 1.9004600000000001e-07"/>
                          <joint name="virtual_8_5_to_phalanx_6_5" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                          <geom name="phalanx_6_5_visual" class="standard_chain" type="sphere" size="0.005"/>
                          <geom name="phalanx_6_5_collision" class="collision" type="box" size="0.01 0.010500000000000001 0.0054999999999999997" pos="0.0050000000000000001 0 0" euler="0 0 -0"/>
                          <geom name="roll_phalanx_6_5" class="virtual_pulley" pos="0 0 0"/>
                          <site name="site_roll_phalanx_6_5" class="tendon"/>
                          <geom name="roll_virtual_phalanx_7_5" class="virtual_pulley" pos="0.0089999999999999993 0 0"/>
                          <site name="site_roll_virtual_phalanx_7_5" class="tendon" pos="0.0089999999999999993 0.0038 0"/>
                          <body name="distal_phalanx_5" pos="0.021999999999999999 0 0" quat="1 0 0 0">
                            <joint name="phalanx_6_5_to_virtual_9_5" class="standard_chain" pos="-0.012999999999999999 0 0" axis="0 0 1"/>
                            <inertial pos="0.0109173 0.0020369099999999998 1.0586999999999999e-07" quat="0.020442700000000001 0.70681099999999997 -0.020442700000000001 0.70681099999999997" mass="0.0095589200000000003" diaginertia="7.4876999999999995e-07 6.58265e-07 3.0432000000000001e-07"/>
                            <joint name="virtual_9_5_to_distal_phalanx_5" class="standard_chain" pos="0 0 0" axis="0 0 1"/>
                            <geom name="distal_phalanx_5_visual" class="standard_chain" type="sphere" size="0.005"/>
                            <geom name="distal_phalanx_5_collision" class="collision" type="box" size="0.014 0.010999999999999999 0.0054999999999999997" pos="0.0080000000000000002 0 0"/>
                            <geom name="roll_distal_phalanx_5" class="virtual_pulley" pos="0 0 0"/>
                            <site name="site_roll_distal_phalanx_5" class="tendon"/>
                            <site name="site_roll_distal_phalanx_5_extreme" class="tendon" pos="0.019 0.0038 0"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!--   FRONTAL ARCH   -->
      <body name="frontal_arch" quat="0.95596199999999998 0 0 0.29349199999999998">
        <inertial pos="0.071808800000000006 -0.00348336 0" quat="0.51872200000000002 0.51872200000000002 0.480549 0.480549" mass="0.072026599999999996" diaginertia="0.00020493599999999999 0.000105624 0.00010463099999999999"/>
        <joint name="cube_to_frontal_arch" pos="0 0 0" axis="0 0 1" stiffness="0" armature="0.001" damping="0.001"/>
        <geom name="frontal_arch_collision" class="collision" group="0" type="sphere" material="white" size="0.005"/>
      </body>
    </body>
  </worldbody>

  <equality>
    <!--   JOINTS COUPLING CONSTRAINTS    -->
    <joint name="heel_phalanx_1_eq_virtual_1_1" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="heel_phalanx_1_to_virtual_1_1" joint2="virtual_1_1_to_phalanx_1_1"/>
    <joint name="phalanx_1_1_eq_virtual_2_1" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_1_1_to_virtual_2_1" joint2="virtual_2_1_to_phalanx_2_1"/>
    <joint name="phalanx_2_1_eq_virtual_3_1" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_2_1_to_virtual_3_1" joint2="virtual_3_1_to_phalanx_3_1"/>
    <joint name="phalanx_3_1_eq_virtual_4_1" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_3_1_to_virtual_4_1" joint2="virtual_4_1_to_phalanx_4_1"/>
    <joint name="phalanx_4_1_eq_virtual_5_1" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_4_1_to_virtual_5_1" joint2="virtual_5_1_to_phalanx_5_1"/>
    <joint name="phalanx_5_1_eq_virtual_6_1" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_5_1_to_virtual_6_1" joint2="virtual_6_1_to_reverse_phalanx_1"/>
    <joint name="reverse_phalanx_1_eq_virtual_7_1" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="reverse_phalanx_1_to_virtual_7_1" joint2="virtual_7_1_to_rollover_phalanx_1"/>
    <joint name="rollover_phalanx_1_eq_virtual_8_1" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="rollover_phalanx_1_to_virtual_8_1" joint2="virtual_8_1_to_phalanx_6_1"/>
    <joint name="phalanx_6_1_eq_virtual_9_1" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_6_1_to_virtual_9_1" joint2="virtual_9_1_to_distal_phalanx_1"/>

    <joint name="heel_phalanx_2_eq_virtual_1_2" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="heel_phalanx_2_to_virtual_1_2" joint2="virtual_1_2_to_phalanx_1_2"/>
    <joint name="phalanx_1_2_eq_virtual_2_2" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_1_2_to_virtual_2_2" joint2="virtual_2_2_to_phalanx_2_2"/>
    <joint name="phalanx_2_2_eq_virtual_3_2" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_2_2_to_virtual_3_2" joint2="virtual_3_2_to_phalanx_3_2"/>
    <joint name="phalanx_3_2_eq_virtual_4_2" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_3_2_to_virtual_4_2" joint2="virtual_4_2_to_phalanx_4_2"/>
    <joint name="phalanx_4_2_eq_virtual_5_2" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_4_2_to_virtual_5_2" joint2="virtual_5_2_to_phalanx_5_2"/>
    <joint name="phalanx_5_2_eq_virtual_6_2" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_5_2_to_virtual_6_2" joint2="virtual_6_2_to_reverse_phalanx_2"/>
    <joint name="reverse_phalanx_2_eq_virtual_7_2" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="reverse_phalanx_2_to_virtual_7_2" joint2="virtual_7_2_to_rollover_phalanx_2"/>
    <joint name="rollover_phalanx_2_eq_virtual_8_2" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="rollover_phalanx_2_to_virtual_8_2" joint2="virtual_8_2_to_phalanx_6_2"/>
    <joint name="phalanx_6_2_eq_virtual_9_2" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_6_2_to_virtual_9_2" joint2="virtual_9_2_to_distal_phalanx_2"/>

    <joint name="heel_phalanx_3_eq_virtual_1_3" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="heel_phalanx_3_to_virtual_1_3" joint2="virtual_1_3_to_phalanx_1_3"/>
    <joint name="phalanx_1_3_eq_virtual_2_3" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_1_3_to_virtual_2_3" joint2="virtual_2_3_to_phalanx_2_3"/>
    <joint name="phalanx_2_3_eq_virtual_3_3" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_2_3_to_virtual_3_3" joint2="virtual_3_3_to_phalanx_3_3"/>
    <joint name="phalanx_3_3_eq_virtual_4_3" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_3_3_to_virtual_4_3" joint2="virtual_4_3_to_phalanx_4_3"/>
    <joint name="phalanx_4_3_eq_virtual_5_3" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_4_3_to_virtual_5_3" joint2="virtual_5_3_to_phalanx_5_3"/>
    <joint name="phalanx_5_3_eq_virtual_6_3" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_5_3_to_virtual_6_3" joint2="virtual_6_3_to_reverse_phalanx_3"/>
    <joint name="reverse_phalanx_3_eq_virtual_7_3" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="reverse_phalanx_3_to_virtual_7_3" joint2="virtual_7_3_to_rollover_phalanx_3"/>
    <joint name="rollover_phalanx_3_eq_virtual_8_3" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="rollover_phalanx_3_to_virtual_8_3" joint2="virtual_8_3_to_phalanx_6_3"/>
    <joint name="phalanx_6_3_eq_virtual_9_3" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_6_3_to_virtual_9_3" joint2="virtual_9_3_to_distal_phalanx_3"/>

    <joint name="heel_phalanx_4_eq_virtual_1_4" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="heel_phalanx_4_to_virtual_1_4" joint2="virtual_1_4_to_phalanx_1_4"/>
    <joint name="phalanx_1_4_eq_virtual_2_4" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_1_4_to_virtual_2_4" joint2="virtual_2_4_to_phalanx_2_4"/>
    <joint name="phalanx_2_4_eq_virtual_3_4" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_2_4_to_virtual_3_4" joint2="virtual_3_4_to_phalanx_3_4"/>
    <joint name="phalanx_3_4_eq_virtual_4_4" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_3_4_to_virtual_4_4" joint2="virtual_4_4_to_phalanx_4_4"/>
    <joint name="phalanx_4_4_eq_virtual_5_4" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_4_4_to_virtual_5_4" joint2="virtual_5_4_to_phalanx_5_4"/>
    <joint name="phalanx_5_4_eq_virtual_6_4" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_5_4_to_virtual_6_4" joint2="virtual_6_4_to_reverse_phalanx_4"/>
    <joint name="reverse_phalanx_4_eq_virtual_7_4" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="reverse_phalanx_4_to_virtual_7_4" joint2="virtual_7_4_to_rollover_phalanx_4"/>
    <joint name="rollover_phalanx_4_eq_virtual_8_4" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="rollover_phalanx_4_to_virtual_8_4" joint2="virtual_8_4_to_phalanx_6_4"/>
    <joint name="phalanx_6_4_eq_virtual_9_4" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_6_4_to_virtual_9_4" joint2="virtual_9_4_to_distal_phalanx_4"/>

    <joint name="heel_phalanx_5_eq_virtual_1_5" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="heel_phalanx_5_to_virtual_1_5" joint2="virtual_1_5_to_phalanx_1_5"/>
    <joint name="phalanx_1_5_eq_virtual_2_5" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_1_5_to_virtual_2_5" joint2="virtual_2_5_to_phalanx_2_5"/>
    <joint name="phalanx_2_5_eq_virtual_3_5" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_2_5_to_virtual_3_5" joint2="virtual_3_5_to_phalanx_3_5"/>
    <joint name="phalanx_3_5_eq_virtual_4_5" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_3_5_to_virtual_4_5" joint2="virtual_4_5_to_phalanx_4_5"/>
    <joint name="phalanx_4_5_eq_virtual_5_5" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_4_5_to_virtual_5_5" joint2="virtual_5_5_to_phalanx_5_5"/>
    <joint name="phalanx_5_5_eq_virtual_6_5" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_5_5_to_virtual_6_5" joint2="virtual_6_5_to_reverse_phalanx_5"/>
    <joint name="reverse_phalanx_5_eq_virtual_7_5" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="reverse_phalanx_5_to_virtual_7_5" joint2="virtual_7_5_to_rollover_phalanx_5"/>
    <joint name="rollover_phalanx_5_eq_virtual_8_5" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="rollover_phalanx_5_to_virtual_8_5" joint2="virtual_8_5_to_phalanx_6_5"/>
    <joint name="phalanx_6_5_eq_virtual_9_5" solimp="0.84999999999999998 0.94999999999999996 0.01 0.5 2" joint1="phalanx_6_5_to_virtual_9_5" joint2="virtual_9_5_to_distal_phalanx_5"/>

    <!--    FRONTAL ARCH TO METATARSUS CONNECTION    -->
    <connect name="frontal_arch_connect_rollover_phalanx_1" solimp="0.94999999999999996 0.98999999999999999 0.001 0.5 2" body1="frontal_arch" body2="rollover_phalanx_1" anchor="0.129632 0 0.036999999999999998"/>
    <connect name="frontal_arch_connect_rollover_phalanx_2" solimp="0.94999999999999996 0.98999999999999999 0.001 0.5 2" body1="frontal_arch" body2="rollover_phalanx_2" anchor="0.129632 0 0.018499999999999999"/>
    <connect name="frontal_arch_connect_rollover_phalanx_3" solimp="0.94999999999999996 0.98999999999999999 0.001 0.5 2" body1="frontal_arch" body2="rollover_phalanx_3" anchor="0.129632 0 0"/>
    <connect name="frontal_arch_connect_rollover_phalanx_4" solimp="0.94999999999999996 0.98999999999999999 0.001 0.5 2" body1="frontal_arch" body2="rollover_phalanx_4" anchor="0.129632 0 -0.018499999999999996"/>
    <connect name="frontal_arch_connect_rollover_phalanx_5" solimp="0.94999999999999996 0.98999999999999999 0.001 0.5 2" body1="frontal_arch" body2="rollover_phalanx_5" anchor="0.129632 0 -0.036999999999999998"/>
  </equality>

  <tendon>
    <!--    FIRST CHAIN TENDON    -->
    <spatial name="tendon_1" class="tendon">
      <site site="site_roll_heel_1_extreme"/>
      <geom geom="roll_heel_1" sidesite="site_roll_heel_1"/>
      <site site="site_roll_virtual_phalanx_1_1"/>
      <geom geom="roll_virtual_phalanx_1_1" sidesite="site_roll_virtual_phalanx_1_1"/>
      <site site="site_roll_phalanx_1_1"/>
      <geom geom="roll_phalanx_1_1" sidesite="site_roll_phalanx_1_1"/>
      <site site="site_roll_virtual_phalanx_2_1"/>
      <geom geom="roll_virtual_phalanx_2_1" sidesite="site_roll_virtual_phalanx_2_1"/>
      <site site="site_roll_phalanx_2_1"/>
      <geom geom="roll_phalanx_2_1" sidesite="site_roll_phalanx_2_1"/>
      <site site="site_roll_virtual_phalanx_3_1"/>
      <geom geom="roll_virtual_phalanx_3_1" sidesite="site_roll_virtual_phalanx_3_1"/>
      <site site="site_roll_phalanx_3_1"/>
      <geom geom="roll_phalanx_3_1" sidesite="site_roll_phalanx_3_1"/>
      <site site="site_roll_virtual_phalanx_4_1"/>
      <geom geom="roll_virtual_phalanx_4_1" sidesite="site_roll_virtual_phalanx_4_1"/>
      <site site="site_roll_phalanx_4_1"/>
      <geom geom="roll_phalanx_4_1" sidesite="site_roll_phalanx_4_1"/>
      <site site="site_roll_virtual_phalanx_5_1"/>
      <geom geom="roll_virtual_phalanx_5_1" sidesite="site_roll_virtual_phalanx_5_1"/>
      <site site="site_roll_phalanx_5_1"/>
      <geom geom="roll_phalanx_5_1" sidesite="site_roll_phalanx_5_1"/>
      <site site="site_roll_virtual_phalanx_6_1"/>
      <geom geom="roll_virtual_phalanx_6_1" sidesite="site_roll_virtual_phalanx_6_1"/>
      <site site="site_roll_reverse_phalanx_1"/>
      <geom geom="roll_reverse_phalanx_1" sidesite="site_roll_reverse_phalanx_1"/>
      <site site="site_roll_virtual_reverse_phalanx_1"/>
      <geom geom="roll_virtual_reverse_phalanx_1" sidesite="site_roll_virtual_reverse_phalanx_1"/>
      <site site="site_roll_rollover_phalanx_1"/>
      <geom geom="roll_rollover_phalanx_1" sidesite="site_roll_rollover_phalanx_1"/>
      <site site="site_roll_virtual_rollover_phalanx_1"/>
      <geom geom="roll_virtual_rollover_phalanx_1" sidesite="site_roll_virtual_rollover_phalanx_1"/>
      <site site="site_roll_phalanx_6_1"/>
      <geom geom="roll_phalanx_6_1" sidesite="site_roll_phalanx_6_1"/>
      <site site="site_roll_virtual_phalanx_7_1"/>
      <geom geom="roll_virtual_phalanx_7_1" sidesite="site_roll_virtual_phalanx_7_1"/>
      <site site="site_roll_distal_phalanx_1"/>
      <geom geom="roll_distal_phalanx_1" sidesite="site_roll_distal_phalanx_1"/>
      <site site="site_roll_distal_phalanx_1_extreme"/>
    </spatial>

    <!--    SECOND CHAIN TENDON    -->
    <spatial name="tendon_2" class="tendon">
      <site site="site_roll_heel_2_extreme"/>
      <geom geom="roll_heel_2" sidesite="site_roll_heel_2"/>
      <site site="site_roll_virtual_phalanx_1_2"/>
      <geom geom="roll_virtual_phalanx_1_2" sidesite="site_roll_virtual_phalanx_1_2"/>
      <site site="site_roll_phalanx_1_2"/>
      <geom geom="roll_phalanx_1_2" sidesite="site_roll_phalanx_1_2"/>
      <site site="site_roll_virtual_phalanx_2_2"/>
      <geom geom="roll_virtual_phalanx_2_2" sidesite="site_roll_virtual_phalanx_2_2"/>
      <site site="site_roll_phalanx_2_2"/>
      <geom geom="roll_phalanx_2_2" sidesite="site_roll_phalanx_2_2"/>
      <site site="site_roll_virtual_phalanx_3_2"/>
      <geom geom="roll_virtual_phalanx_3_2" sidesite="site_roll_virtual_phalanx_3_2"/>
      <site site="site_roll_phalanx_3_2"/>
      <geom geom="roll_phalanx_3_2" sidesite="site_roll_phalanx_3_2"/>
      <site site="site_roll_virtual_phalanx_4_2"/>
      <geom geom="roll_virtual_phalanx_4_2" sidesite="site_roll_virtual_phalanx_4_2"/>
      <site site="site_roll_phalanx_4_2"/>
      <geom geom="roll_phalanx_4_2" sidesite="site_roll_phalanx_4_2"/>
      <site site="site_roll_virtual_phalanx_5_2"/>
      <geom geom="roll_virtual_phalanx_5_2" sidesite="site_roll_virtual_phalanx_5_2"/>
      <site site="site_roll_phalanx_5_2"/>
      <geom geom="roll_phalanx_5_2" sidesite="site_roll_phalanx_5_2"/>
      <site site="site_roll_virtual_phalanx_6_2"/>
      <geom geom="roll_virtual_phalanx_6_2" sidesite="site_roll_virtual_phalanx_6_2"/>
      <site site="site_roll_reverse_phalanx_2"/>
      <geom geom="roll_reverse_phalanx_2" sidesite="site_roll_reverse_phalanx_2"/>
      <site site="site_roll_virtual_reverse_phalanx_2"/>
      <geom geom="roll_virtual_reverse_phalanx_2" sidesite="site_roll_virtual_reverse_phalanx_2"/>
      <site site="site_roll_rollover_phalanx_2"/>
      <geom geom="roll_rollover_phalanx_2" sidesite="site_roll_rollover_phalanx_2"/>
      <site site="site_roll_virtual_rollover_phalanx_2"/>
      <geom geom="roll_virtual_rollover_phalanx_2" sidesite="site_roll_virtual_rollover_phalanx_2"/>
      <site site="site_roll_phalanx_6_2"/>
      <geom geom="roll_phalanx_6_2" sidesite="site_roll_phalanx_6_2"/>
      <site site="site_roll_virtual_phalanx_7_2"/>
      <geom geom="roll_virtual_phalanx_7_2" sidesite="site_roll_virtual_phalanx_7_2"/>
      <site site="site_roll_distal_phalanx_2"/>
      <geom geom="roll_distal_phalanx_2" sidesite="site_roll_distal_phalanx_2"/>
      <site site="site_roll_distal_phalanx_2_extreme"/>
    </spatial>

    <!--    THIRD CHAIN TENDON    -->
    <spatial name="tendon_3" class="tendon">
      <site site="site_roll_heel_3_extreme"/>
      <geom geom="roll_heel_3" sidesite="site_roll_heel_3"/>
      <site site="site_roll_virtual_phalanx_1_3"/>
      <geom geom="roll_virtual_phalanx_1_3" sidesite="site_roll_virtual_phalanx_1_3"/>
      <site site="site_roll_phalanx_1_3"/>
      <geom geom="roll_phalanx_1_3" sidesite="site_roll_phalanx_1_3"/>
      <site site="site_roll_virtual_phalanx_2_3"/>
      <geom geom="roll_virtual_phalanx_2_3" sidesite="site_roll_virtual_phalanx_2_3"/>
      <site site="site_roll_phalanx_2_3"/>
      <geom geom="roll_phalanx_2_3" sidesite="site_roll_phalanx_2_3"/>
      <site site="site_roll_virtual_phalanx_3_3"/>
      <geom geom="roll_virtual_phalanx_3_3" sidesite="site_roll_virtual_phalanx_3_3"/>
      <site site="site_roll_phalanx_3_3"/>
      <geom geom="roll_phalanx_3_3" sidesite="site_roll_phalanx_3_3"/>
      <site site="site_roll_virtual_phalanx_4_3"/>
      <geom geom="roll_virtual_phalanx_4_3" sidesite="site_roll_virtual_phalanx_4_3"/>
      <site site="site_roll_phalanx_4_3"/>
      <geom geom="roll_phalanx_4_3" sidesite="site_roll_phalanx_4_3"/>
      <site site="site_roll_virtual_phalanx_5_3"/>
      <geom geom="roll_virtual_phalanx_5_3" sidesite="site_roll_virtual_phalanx_5_3"/>
      <site site="site_roll_phalanx_5_3"/>
      <geom geom="roll_phalanx_5_3" sidesite="site_roll_phalanx_5_3"/>
      <site site="site_roll_virtual_phalanx_6_3"/>
      <geom geom="roll_virtual_phalanx_6_3" sidesite="site_roll_virtual_phalanx_6_3"/>
      <site site="site_roll_reverse_phalanx_3"/>
      <geom geom="roll_reverse_phalanx_3" sidesite="site_roll_reverse_phalanx_3"/>
      <site site="site_roll_virtual_reverse_phalanx_3"/>
      <geom geom="roll_virtual_reverse_phalanx_3" sidesite="site_roll_virtual_reverse_phalanx_3"/>
      <site site="site_roll_rollover_phalanx_3"/>
      <geom geom="roll_rollover_phalanx_3" sidesite="site_roll_rollover_phalanx_3"/>
      <site site="site_roll_virtual_rollover_phalanx_3"/>
      <geom geom="roll_virtual_rollover_phalanx_3" sidesite="site_roll_virtual_rollover_phalanx_3"/>
      <site site="site_roll_phalanx_6_3"/>
      <geom geom="roll_phalanx_6_3" sidesite="site_roll_phalanx_6_3"/>
      <site site="site_roll_virtual_phalanx_7_3"/>
      <geom geom="roll_virtual_phalanx_7_3" sidesite="site_roll_virtual_phalanx_7_3"/>
      <site site="site_roll_distal_phalanx_3"/>
      <geom geom="roll_distal_phalanx_3" sidesite="site_roll_distal_phalanx_3"/>
      <site site="site_roll_distal_phalanx_3_extreme"/>
    </spatial>

    <!--    FOURTH CHAIN TENDON    -->
    <spatial name="tendon_4" class="tendon">
      <site site="site_roll_heel_4_extreme"/>
      <geom geom="roll_heel_4" sidesite="site_roll_heel_4"/>
      <site site="site_roll_virtual_phalanx_1_4"/>
      <geom geom="roll_virtual_phalanx_1_4" sidesite="site_roll_virtual_phalanx_1_4"/>
      <site site="site_roll_phalanx_1_4"/>
      <geom geom="roll_phalanx_1_4" sidesite="site_roll_phalanx_1_4"/>
      <site site="site_roll_virtual_phalanx_2_4"/>
      <geom geom="roll_virtual_phalanx_2_4" sidesite="site_roll_virtual_phalanx_2_4"/>
      <site site="site_roll_phalanx_2_4"/>
      <geom geom="roll_phalanx_2_4" sidesite="site_roll_phalanx_2_4"/>
      <site site="site_roll_virtual_phalanx_3_4"/>
      <geom geom="roll_virtual_phalanx_3_4" sidesite="site_roll_virtual_phalanx_3_4"/>
      <site site="site_roll_phalanx_3_4"/>
      <geom geom="roll_phalanx_3_4" sidesite="site_roll_phalanx_3_4"/>
      <site site="site_roll_virtual_phalanx_4_4"/>
      <geom geom="roll_virtual_phalanx_4_4" sidesite="site_roll_virtual_phalanx_4_4"/>
      <site site="site_roll_phalanx_4_4"/>
      <geom geom="roll_phalanx_4_4" sidesite="site_roll_phalanx_4_4"/>
      <site site="site_roll_virtual_phalanx_5_4"/>
      <geom geom="roll_virtual_phalanx_5_4" sidesite="site_roll_virtual_phalanx_5_4"/>
      <site site="site_roll_phalanx_5_4"/>
      <geom geom="roll_phalanx_5_4" sidesite="site_roll_phalanx_5_4"/>
      <site site="site_roll_virtual_phalanx_6_4"/>
      <geom geom="roll_virtual_phalanx_6_4" sidesite="site_roll_virtual_phalanx_6_4"/>
      <site site="site_roll_reverse_phalanx_4"/>
      <geom geom="roll_reverse_phalanx_4" sidesite="site_roll_reverse_phalanx_4"/>
      <site site="site_roll_virtual_reverse_phalanx_4"/>
      <geom geom="roll_virtual_reverse_phalanx_4" sidesite="site_roll_virtual_reverse_phalanx_4"/>
      <site site="site_roll_rollover_phalanx_4"/>
      <geom geom="roll_rollover_phalanx_4" sidesite="site_roll_rollover_phalanx_4"/>
      <site site="site_roll_virtual_rollover_phalanx_4"/>
      <geom geom="roll_virtual_rollover_phalanx_4" sidesite="site_roll_virtual_rollover_phalanx_4"/>
      <site site="site_roll_phalanx_6_4"/>
      <geom geom="roll_phalanx_6_4" sidesite="site_roll_phalanx_6_4"/>
      <site site="site_roll_virtual_phalanx_7_4"/>
      <geom geom="roll_virtual_phalanx_7_4" sidesite="site_roll_virtual_phalanx_7_4"/>
      <site site="site_roll_distal_phalanx_4"/>
      <geom geom="roll_distal_phalanx_4" sidesite="site_roll_distal_phalanx_4"/>
      <site site="site_roll_distal_phalanx_4_extreme"/>
    </spatial>

    <!--    FIFTH CHAIN TENDON    -->
    <spatial name="tendon_5" class="tendon">
      <site site="site_roll_heel_5_extreme"/>
      <geom geom="roll_heel_5" sidesite="site_roll_heel_5"/>
      <site site="site_roll_virtual_phalanx_1_5"/>
      <geom geom="roll_virtual_phalanx_1_5" sidesite="site_roll_virtual_phalanx_1_5"/>
      <site site="site_roll_phalanx_1_5"/>
      <geom geom="roll_phalanx_1_5" sidesite="site_roll_phalanx_1_5"/>
      <site site="site_roll_virtual_phalanx_2_5"/>
      <geom geom="roll_virtual_phalanx_2_5" sidesite="site_roll_virtual_phalanx_2_5"/>
      <site site="site_roll_phalanx_2_5"/>
      <geom geom="roll_phalanx_2_5" sidesite="site_roll_phalanx_2_5"/>
      <site site="site_roll_virtual_phalanx_3_5"/>
      <geom geom="roll_virtual_phalanx_3_5" sidesite="site_roll_virtual_phalanx_3_5"/>
      <site site="site_roll_phalanx_3_5"/>
      <geom geom="roll_phalanx_3_5" sidesite="site_roll_phalanx_3_5"/>
      <site site="site_roll_virtual_phalanx_4_5"/>
      <geom geom="roll_virtual_phalanx_4_5" sidesite="site_roll_virtual_phalanx_4_5"/>
      <site site="site_roll_phalanx_4_5"/>
      <geom geom="roll_phalanx_4_5" sidesite="site_roll_phalanx_4_5"/>
      <site site="site_roll_virtual_phalanx_5_5"/>
      <geom geom="roll_virtual_phalanx_5_5" sidesite="site_roll_virtual_phalanx_5_5"/>
      <site site="site_roll_phalanx_5_5"/>
      <geom geom="roll_phalanx_5_5" sidesite="site_roll_phalanx_5_5"/>
      <site site="site_roll_virtual_phalanx_6_5"/>
      <geom geom="roll_virtual_phalanx_6_5" sidesite="site_roll_virtual_phalanx_6_5"/>
      <site site="site_roll_reverse_phalanx_5"/>
      <geom geom="roll_reverse_phalanx_5" sidesite="site_roll_reverse_phalanx_5"/>
      <site site="site_roll_virtual_reverse_phalanx_5"/>
      <geom geom="roll_virtual_reverse_phalanx_5" sidesite="site_roll_virtual_reverse_phalanx_5"/>
      <site site="site_roll_rollover_phalanx_5"/>
      <geom geom="roll_rollover_phalanx_5" sidesite="site_roll_rollover_phalanx_5"/>
      <site site="site_roll_virtual_rollover_phalanx_5"/>
      <geom geom="roll_virtual_rollover_phalanx_5" sidesite="site_roll_virtual_rollover_phalanx_5"/>
      <site site="site_roll_phalanx_6_5"/>
      <geom geom="roll_phalanx_6_5" sidesite="site_roll_phalanx_6_5"/>
      <site site="site_roll_virtual_phalanx_7_5"/>
      <geom geom="roll_virtual_phalanx_7_5" sidesite="site_roll_virtual_phalanx_7_5"/>
      <site site="site_roll_distal_phalanx_5"/>
      <geom geom="roll_distal_phalanx_5" sidesite="site_roll_distal_phalanx_5"/>
      <site site="site_roll_distal_phalanx_5_extreme"/>
    </spatial>
  </tendon>
</mujoco>