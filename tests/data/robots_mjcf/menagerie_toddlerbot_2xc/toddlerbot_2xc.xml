<mujoco model="toddlerbot_2xc">
  <compiler angle="radian" meshdir="assets" autolimits="true"/>

  <default>
    <default class="toddlerbot">
      <geom condim="1" contype="0" conaffinity="0"/>
      <joint damping="0.01" armature="0" frictionloss="0.01"/>
      <default class="visual">
        <geom group="2" density="0"/>
      </default>
      <default class="collision">
        <geom group="3"/>
      </default>
      <default class="XC330">
        <joint damping="0.001" armature="0.0048" frictionloss="0.006"/>
      </default>
      <default class="XC430">
        <joint damping="0.0072" armature="0.0044" frictionloss="0.014"/>
      </default>
      <default class="XM430-W350">
        <joint damping="0.0133" armature="0.0025" frictionloss="0.105"/>
      </default>
      <default class="XM430-W210">
        <joint damping="0.0064" armature="0.0022" frictionloss="0.038"/>
      </default>
      <default class="2XL430">
        <joint damping="0.0013" armature="0.0083" frictionloss="0.069"/>
      </default>
      <default class="2XC430">
        <joint damping="0.0028" armature="0.0044" frictionloss="0.06"/>
      </default>
      <motor ctrlrange="-10 10"/>
    </default>
  </default>

  <worldbody>
    <body name="torso" pos="0 0 0.315053" quat="1 0 0 0" childclass="toddlerbot">
      <freejoint name="torso_freejoint"/>
      <inertial pos="-0.0185985 -0.00416082 0.0626827" mass="1.11503" fullinertia="0.00278052 0.00218904 0.0022486 7.15333e-05 4.19135e-06 -6.41579e-05"/>
      <geom type="sphere" class="visual" pos="-0.0185985 -0.00416082 0.0626827" quat="1 0 0 0" material="torso_visual_material" size="0.005"/>
      <geom type="box" class="collision" pos="-0.025508 0 0.06" quat="1 0 0 0" size="0.045 0.065 0.06" name="torso_collision_0" material="torso_visual_material"/>
      <geom type="box" class="collision" pos="-0.093008 0 0.01425" quat="1 0 0 0" size="0.0225 0.01425 0.01425" name="torso_collision_1" material="torso_visual_material"/>
      <body name="neck_yaw_gear_drive" pos="-0.0215079 0 0.119" quat="1 0 0 0">
        <joint axis="0 0 -1" name="neck_yaw_drive" range="-2.8797932657906435 2.8797932657906435" class="XC330"/>
        <inertial pos="0 0 0.0033841" mass="0.003" fullinertia="8.71388e-08 8.71388e-08 1.55295e-07 -1.01369e-37 6.75285e-37 1.49136e-36"/>
        <geom type="sphere" class="visual" pos="0 0 0.0033841" quat="1 0 0 0" material="neck_yaw_gear_drive_visual_material" size="0.005"/>
      </body>
      <body name="neck_yaw_link" pos="-0.00050787 0 0.124" quat="1 0 0 0">
        <joint name="neck_yaw_driven" range="-2.6179938779914944 2.6179938779914944"/>
        <inertial pos="-3.41e-06 0 0.00821562" mass="0.006" fullinertia="4.77698e-07 6.2064e-07 3.29073e-07 -3.8855e-15 2.24356e-09 -2.43334e-14"/>
        <geom type="sphere" class="visual" pos="-3.41e-06 0 0.00821562" quat="1 0 0 0" material="neck_yaw_link_visual_material" size="0.005"/>
        <site group="3" name="closing_neck_pitch_front_2" pos="0.00724444 -0.004 0.0169411" quat="0 0 0.70710678 0.70710678"/>
        <site group="3" name="closing_neck_pitch_front_2_z" pos="0.00724444 0.096 0.0169411" quat="0 0 0.70710678 0.70710678"/>
        <site group="3" name="closing_neck_pitch_back_2" pos="-0.00724444 -0.004 0.0130589" quat="0 0 0.70710678 0.70710678"/>
        <site group="3" name="closing_neck_pitch_back_2_z" pos="-0.00724444 0.096 0.0130589" quat="0 0 0.70710678 0.70710678"/>
        <body name="head" pos="0 0.004 0.015" quat="1 0 0 0">
          <joint axis="0 1 0" name="neck_pitch" range="-0.6108652381980767 1.3962634015954023"/>
          <inertial pos="-0.0104852 0.00111009 0.0447856" mass="0.143321" fullinertia="0.000108706 0.00012191 9.64039e-05 9.11996e-07 1.06384e-05 -1.64047e-06"/>
          <geom type="sphere" class="visual" pos="-0.0104852 0.00111009 0.0447856" quat="1 0 0 0" material="head_visual_material" size="0.005"/>
          <geom type="box" class="collision" pos="-0.0105 -0.0035 0.046416" quat="1 0 0 0" size="0.035 0.042 0.03" name="head_collision" material="head_visual_material"/>
          <body name="neck_pitch_plate" pos="-0.027 -0.0025 0.0326157" quat="1 0 0 0">
            <joint axis="0 -1 0" name="neck_pitch_act" range="-0.6108652381980207 1.3962634015954583" class="XC330"/>
            <inertial pos="0 -0.00282818 0" mass="0.002" fullinertia="6.09113e-08 5.6539e-08 1.08464e-07 1.28339e-09 7.13565e-37 -2.11158e-36"/>
            <geom type="sphere" class="visual" pos="0 -0.00282818 0" quat="1 0 0 0" material="neck_pitch_plate_visual_material" size="0.005"/>
            <body name="neck_rod" pos="0.00723736 -0.0055 0.0019674" quat="1 0 0 0">
              <joint axis="0 -1 0" name="neck_pitch_front" range="-18.488883882036344 6.643857346682001"/>
              <inertial pos="0.01348121 -0.00159086 -0.01631763" mass="0.00297389" fullinertia="9.56038e-07 1.72714e-08 9.68778e-07 4.62807e-10 -8.9204e-13 9.9499e-13"/>
              <geom type="sphere" class="visual" pos="0.01348121 -0.00159086 -0.01631763" quat="-1 0 -4.6e-07 0" material="neck_rod_visual_material" size="0.005"/>
              <site group="3" name="closing_neck_pitch_front_1" pos="0.02700705 0 -0.03264198" quat="0.30139095 -0.30139095 -0.63965889 -0.63965889"/>
              <site group="3" name="closing_neck_pitch_front_1_z" pos="0.02700705 0.1 -0.03264198" quat="0.30139095 -0.30139095 -0.63965889 -0.63965889"/>
            </body>
            <body name="neck_rod_2" pos="-0.00723736 -0.0055 -0.0019674" quat="1 0 0 0">
              <joint axis="0 -1 0" name="neck_pitch_back" range="-12.206419459589227 12.926321769129117"/>
              <inertial pos="0.01348682 -0.00159086 -0.01630248" mass="0.00297389" fullinertia="9.55017e-07 1.72711e-08 9.67757e-07 3.79503e-10 7.32906e-13 -1.0247e-14"/>
              <geom type="sphere" class="visual" pos="0.01348682 -0.00159086 -0.01630248" quat="1 0 2.6e-07 0" material="neck_rod_2_visual_material" size="0.005"/>
              <site group="3" name="closing_neck_pitch_back_1" pos="0.02699292 0 -0.03258941" quat="-0.30115987 0.30115987 0.63976772 0.63976772"/>
              <site group="3" name="closing_neck_pitch_back_1_z" pos="0.02699292 0.1 -0.03258941" quat="-0.30115987 0.30115987 0.63976772 0.63976772"/>
            </body>
          </body>
        </body>
      </body>
      <body name="waist_gears" pos="-0.0165079 0 -0.00248651" quat="1 0 0 0">
        <joint name="waist_yaw" range="-1.5707963267948895 1.5707963267949037"/>
        <inertial pos="0 0 -0.0129916" mass="0.0371617" fullinertia="2.6567e-06 1.19063e-05 1.15726e-05 4.54262e-13 -9.23141e-13 -1.27177e-12"/>
        <geom type="sphere" class="visual" pos="0 0 -0.0129916" quat="1 0 0 0" material="waist_gears_visual_material" size="0.005"/>
        <body name="pelvis_link" pos="0.0230079 0 -0.014" quat="1 0 0 0">
          <joint axis="1 0 0" name="waist_roll" range="-0.5235987755983006 0.523598775598297" damping="0.5" armature="0.002" frictionloss="0.03"/>
          <inertial pos="-0.0231545 0 -0.0260806" mass="0.1052" fullinertia="4.57052e-05 9.14349e-05 6.74285e-05 1.2688e-18 -5.62512e-09 4.46433e-07"/>
          <geom type="sphere" class="visual" pos="-0.0231545 0 -0.0260806" quat="1 0 0 0" material="pelvis_link_visual_material" size="0.005"/>
          <geom type="box" class="collision" pos="-0.02275 0 -0.035346" quat="1 0 0 0" size="0.035 0.06 0.022169" name="pelvis_link_collision" material="pelvis_link_visual_material"/>
          <body name="waist_gear_drive" pos="-0.01275 0 -0.0196" quat="1 0 0 0">
            <joint name="waist_act_1" range="-4.677482395344782 4.677482395344825" class="XC330"/>
            <inertial pos="0 0 0.00671824" mass="0.002" fullinertia="3.70258e-08 3.70258e-08 3.95436e-08 -1.39638e-16 2.14499e-15 -3.4519e-16"/>
            <geom type="sphere" class="visual" pos="0 0 0.00671824" quat="-1 0 0 0" material="waist_gear_drive_visual_material" size="0.005"/>
          </body>
          <body name="waist_gear_drive_2" pos="-0.03275 0 -0.0196" quat="1 0 0 0">
            <joint name="waist_act_2" range="-4.69883892561642 4.656125865073187" class="XC330"/>
            <inertial pos="0 0 0.00671824" mass="0.002" fullinertia="3.70258e-08 3.70258e-08 3.95436e-08 -1.39638e-16 2.14499e-15 -3.4519e-16"/>
            <geom type="sphere" class="visual" pos="0 0 0.00671824" quat="1 0 0 5e-08" material="waist_gear_drive_2_visual_material" size="0.005"/>
          </body>
          <body name="left_hip_pitch_link" pos="-0.02275 0.018 -0.0481" quat="1 0 0 0">
            <joint axis="0 1 0" name="left_hip_pitch" range="-2.356194490192345 1.8325957145940461" class="2XC430"/>
            <inertial pos="0.00049598 0.0185041 -0.0119998" mass="0.1106" fullinertia="3.08716e-05 3.08717e-05 2.28188e-05 -5.74773e-07 4.65201e-08 4.68885e-08"/>
            <geom type="sphere" class="visual" pos="0.00049598 0.0185041 -0.0119998" quat="-1 0 0 0" material="hip_pitch_link_visual_material" size="0.005"/>
            <geom type="box" class="collision" pos="0.00045 0.01854999 -0.01199995" quat="-1 0 0 0" size="0.02045 0.02045 0.02325" name="left_hip_pitch_link_collision" material="hip_pitch_link_visual_material"/>
            <body name="left_hip_roll_link" pos="0.019 0.019 -0.024" quat="1 0 0 0">
              <joint axis="1 0 0" name="left_hip_roll" range="-0.785398163397538 1.5707963267948069" class="2XC430"/>
              <inertial pos="-0.0189925 -3.33e-06 -0.0169158" mass="0.022" fullinertia="9.19022e-06 7.95765e-06 4.35604e-06 4.20028e-10 1.67422e-09 3.58155e-09"/>
              <geom type="sphere" class="visual" pos="-0.0189925 -3.33e-06 -0.0169158" quat="-1 0 0 0" material="hip_roll_link_visual_material" size="0.005"/>
              <body name="left_hip_yaw_link" pos="-0.019 0 -0.033" quat="1 0 0 0">
                <joint axis="0 0 -1" name="left_hip_yaw_driven" range="-1.5707963267948957 1.5707963267948974"/>
                <inertial pos="-0.00967359 0.00117184 -0.0353305" mass="0.159688" fullinertia="7.87703e-05 6.10529e-05 5.28311e-05 1.39999e-06 4.42417e-06 -4.14409e-06"/>
                <geom type="sphere" class="visual" pos="-0.00967359 0.00117184 -0.0353305" quat="-1 0 0 0" material="hip_yaw_link_visual_material" size="0.005"/>
                <geom type="box" class="collision" pos="-0.009525 0.000575 -0.03147496" quat="-1 0 0 0" size="0.029525 0.023975 0.031475" name="left_hip_yaw_link_collision" material="hip_yaw_link_visual_material"/>
                <body name="left_hip_yaw_gear_drive" pos="-0.0192 -0.0002 0" quat="1 0 0 0">
                  <joint name="left_hip_yaw_drive" range="-1.8325957145940461 1.8325957145940461" class="XC330"/>
                  <inertial pos="0 0 0.00175" mass="0.001" fullinertia="2.46213e-08 2.46213e-08 4.7219e-08 2.26172e-37 -2.10131e-37 3.99796e-37"/>
                  <geom type="sphere" class="visual" pos="0 0 0.00175" quat="1 0 0 0" material="hip_yaw_gear_drive_visual_material" size="0.005"/>
                </body>
                <body name="left_knee_link" pos="0 -0.019 -0.0445" quat="1 0 0 0">
                  <joint axis="0 -1 0" name="left_knee" range="-2.0943951023931953 0" class="XM430-W210"/>
                  <inertial pos="0.00452332 0.019 -0.0505695" mass="0.029" fullinertia="5.21355e-05 1.29755e-05 4.23701e-05 -6.33017e-08 -1.22636e-34 -2.26778e-34"/>
                  <geom type="sphere" class="visual" pos="0.00452332 0.019 -0.0505695" quat="-1 0 0 0" material="knee_link_visual_material" size="0.005"/>
                  <geom type="box" class="collision" pos="0 0.019 -0.05115259" quat="-1 0 0 0" size="0.015 0.023 0.0661526" name="left_knee_link_collision" material="knee_link_visual_material"/>
                  <body name="left_ankle_pitch_link" pos="0 0 -0.11" quat="1 0 0 0">
                    <joint axis="0 1 0" name="left_ankle_pitch" range="-1.8325957145940577 0.9599310885968697" class="XM430-W210"/>
                    <inertial pos="-0.0179692 0.0188074 0.0120892" mass="0.172721" fullinertia="4.63892e-05 0.000105456 0.000120422 -1.34515e-06 -5.71207e-07 -4.99723e-08"/>
                    <geom type="sphere" class="visual" pos="-0.0179692 0.0188074 0.0120892" quat="1 0 0 0" material="ankle_pitch_link_visual_material" size="0.005"/>
                    <geom type="box" class="collision" pos="-0.01855004 0.01680003 0.01200003" quat="1 0 0 0" size="0.04345 0.0212 0.02325" name="left_ankle_pitch_link_collision" material="ankle_pitch_link_visual_material"/>
                    <body name="left_ankle_roll_link" pos="-0.023 0.019 0" quat="1 0 0 0">
                      <joint axis="1 0 0" name="left_ankle_roll" range="-1.221730476395941 1.2217304763961203" class="XC430"/>
                      <inertial pos="0.0358432 -7e-08 -0.0267229" mass="0.039" fullinertia="2.88034e-05 3.04307e-05 8.87438e-06 6.52846e-11 2.12102e-06 2.65224e-10"/>
                      <geom type="sphere" class="visual" pos="0.0358432 -7e-08 -0.0267229" quat="-1 0 0 0" material="ankle_roll_link_visual_material" size="0.005"/>
                      <geom type="sphere" class="collision" pos="0.0358432 -7e-08 -0.0267229" quat="-1 0 0 0" name="left_ankle_roll_link_collision" material="ankle_roll_link_visual_material" contype="1" conaffinity="1" size="0.005"/>
                      <site name="left_foot_center" pos="0.0358432 -7e-08 -0.0374345" type="sphere" size="0.005" rgba="0.9 0.1 0.1 0.8"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
          <body name="right_hip_pitch_link" pos="-0.02275 -0.018 -0.0481" quat="1 0 0 0">
            <joint axis="0 -1 0" name="right_hip_pitch" range="-1.8325957145940186 2.3561944901923724" class="2XC430"/>
            <inertial pos="-0.00049589 -0.018504 -0.0120002" mass="0.1106" fullinertia="3.08717e-05 3.08716e-05 2.28188e-05 -5.74773e-07 -4.68885e-08 -4.65201e-08"/>
            <geom type="sphere" class="visual" pos="-0.00049589 -0.018504 -0.0120002" quat="1 0 0 0" material="hip_pitch_link_visual_material" size="0.005"/>
            <geom type="box" class="collision" pos="-0.00045 -0.01854998 -0.01200005" quat="1 0 0 0" size="0.02045 0.02045 0.02325" name="right_hip_pitch_link_collision" material="hip_pitch_link_visual_material"/>
            <body name="right_hip_roll_link" pos="-0.019 -0.019 -0.024" quat="1 0 0 0">
              <joint axis="-1 0 0" name="right_hip_roll" range="-0.7853981633974181 1.5707963267949268" class="2XC430"/>
              <inertial pos="0.0190075 -3.33e-06 -0.0169158" mass="0.022" fullinertia="9.19022e-06 7.95765e-06 4.35604e-06 -4.20028e-10 -1.67422e-09 3.58155e-09"/>
              <geom type="sphere" class="visual" pos="0.0190075 -3.33e-06 -0.0169158" quat="1 0 0 0" material="hip_roll_link_visual_material" size="0.005"/>
              <body name="right_hip_yaw_link" pos="0.019 0 -0.033" quat="1 0 0 0">
                <joint axis="0 0 -1" name="right_hip_yaw_driven" range="-1.5707963267948948 1.5707963267948983"/>
                <inertial pos="-0.00967257 -0.00117152 -0.0353303" mass="0.159688" fullinertia="7.87648e-05 6.10535e-05 5.28244e-05 -1.39863e-06 -4.42456e-06 -4.13719e-06"/>
                <geom type="sphere" class="visual" pos="-0.00967257 -0.00117152 -0.0353303" quat="1 0 0 0" material="hip_yaw_link_visual_material" size="0.005"/>
                <geom type="box" class="collision" pos="-0.009525 -0.000575 -0.03147497" quat="1 0 0 0" size="0.029525 0.023975 0.031475" name="right_hip_yaw_link_collision" material="hip_yaw_link_visual_material"/>
                <body name="right_hip_yaw_gear_drive" pos="-0.0192 0.0002 0" quat="1 0 0 0">
                  <joint name="right_hip_yaw_drive" range="-1.8325957145940461 1.8325957145940461" class="XC330"/>
                  <inertial pos="0 0 0.00175" mass="0.001" fullinertia="2.46213e-08 2.46213e-08 4.7219e-08 -1.72959e-39 -9.15733e-37 -1.78384e-35"/>
                  <geom type="sphere" class="visual" pos="0 0 0.00175" quat="-1 0 0 0" material="hip_yaw_gear_drive_visual_material" size="0.005"/>
                </body>
                <body name="right_knee_link" pos="0 0.019 -0.0445" quat="1 0 0 0">
                  <joint axis="0 1 0" name="right_knee" range="8.881784197001252e-15 2.094395102393204" class="XM430-W210"/>
                  <inertial pos="0.00452332 -0.019 -0.0505695" mass="0.029" fullinertia="5.21355e-05 1.29755e-05 4.23701e-05 6.33017e-08 8.10987e-35 -1.27497e-35"/>
                  <geom type="sphere" class="visual" pos="0.00452332 -0.019 -0.0505695" quat="-1 0 0 0" material="knee_link_visual_material" size="0.005"/>
                  <geom type="box" class="collision" pos="0 -0.019 -0.05115259" quat="-1 0 0 0" size="0.015 0.023 0.0661526" name="right_knee_link_collision" material="knee_link_visual_material"/>
                  <body name="right_ankle_pitch_link" pos="0 0 -0.11" quat="1 0 0 0">
                    <joint axis="0 -1 0" name="right_ankle_pitch" range="-0.9599310885968813 1.8325957145940461" class="XM430-W210"/>
                    <inertial pos="-0.0179692 -0.018812 0.0120892" mass="0.172721" fullinertia="4.63895e-05 0.000105456 0.000120422 1.34515e-06 6.10239e-07 -4.03833e-08"/>
                    <geom type="sphere" class="visual" pos="-0.0179692 -0.018812 0.0120892" quat="-1 0 0 0" material="ankle_pitch_link_visual_material" size="0.005"/>
                    <geom type="box" class="collision" pos="-0.01855004 -0.01680004 0.01200003" quat="-1 0 0 0" size="0.04345 0.0212 0.02325" name="right_ankle_pitch_link_collision" material="ankle_pitch_link_visual_material"/>
                    <body name="right_ankle_roll_link" pos="-0.023 -0.019 0" quat="1 0 0 0">
                      <joint axis="1 0 0" name="right_ankle_roll" range="-1.221730476396059 1.2217304763960022" class="XC430"/>
                      <inertial pos="0.0358432 -7e-08 -0.0267229" mass="0.039" fullinertia="2.88034e-05 3.04307e-05 8.87438e-06 6.52846e-11 2.12102e-06 2.65224e-10"/>
                      <geom type="sphere" class="visual" pos="0.0358432 -7e-08 -0.0267229" quat="1 0 0 0" material="ankle_roll_link_visual_material" size="0.005"/>
                      <geom type="sphere" class="collision" pos="0.0358432 -7e-08 -0.0267229" quat="1 0 0 0" name="right_ankle_roll_link_collision" material="ankle_roll_link_visual_material" contype="1" conaffinity="1" size="0.005"/>
                      <site name="right_foot_center" pos="0.0358432 -7e-08 -0.0374345" type="sphere" size="0.005" rgba="0.9 0.1 0.1 0.8"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="left_shoulder_pitch_link" pos="-0.0200079 0.067 0.10175" quat="1 0 0 0">
        <joint axis="0 1 0" name="left_shoulder_pitch" range="-4.712388980384688 4.7123889803846915" class="XC430"/>
        <inertial pos="0 0.0129132 0" mass="0.015" fullinertia="3.20331e-06 6.13264e-06 6.99606e-06 -3.67555e-35 -9.42042e-35 -1.36172e-21"/>
        <geom type="sphere" class="visual" pos="0 0.0129132 0" quat="1 0 0 0" material="shoulder_pitch_link_visual_material" size="0.005"/>
        <body name="left_shoulder_roll_link" pos="-0.019 0.027 0" quat="1 0 0 0">
          <joint axis="1 0 0" name="left_shoulder_roll" range="-0.43633231299813 1.5707963267953489" class="2XL430"/>
          <inertial pos="0.0185402 0.0117736 -0.00203648" mass="0.1152" fullinertia="2.66052e-05 3.22099e-05 3.47029e-05 -5.25219e-07 3.29206e-08 -6.36632e-07"/>
          <geom type="sphere" class="visual" pos="0.0185402 0.0117736 -0.00203648" quat="1 0 0 0" material="shoulder_roll_link_visual_material" size="0.005"/>
          <geom type="box" class="collision" pos="0.01855002 0.01200001 -0.003" quat="1 0 0 0" size="0.02045 0.02325 0.023" name="left_shoulder_roll_link_collision" material="shoulder_roll_link_visual_material"/>
          <body name="left_shoulder_gear_drive" pos="0.019 0.024 -0.019" quat="1 0 0 0">
            <joint name="left_shoulder_yaw_drive" range="-3.1415926535897993 3.141592653589787" class="2XL430"/>
            <inertial pos="0 0 -0.00662386" mass="0.004" fullinertia="1.9527e-07 1.9527e-07 2.87762e-07 -2.80555e-15 2.40741e-35 4.81482e-35"/>
            <geom type="sphere" class="visual" pos="0 0 -0.00662386" quat="1 0 0 0" material="shoulder_gear_drive_visual_material" size="0.005"/>
          </body>
          <body name="left_shoulder_yaw_link" pos="0.019 0 -0.025" quat="1 0 0 0">
            <joint axis="0 0 -1" name="left_shoulder_yaw_driven" range="-3.141592653589787 3.1415926535897993"/>
            <inertial pos="-2.1e-07 2.4e-07 -0.0257842" mass="0.0247439" fullinertia="1.01509e-05 1.54063e-05 6.98608e-06 1.95305e-11 -9.97e-11 -1.11724e-10"/>
            <geom type="sphere" class="visual" pos="-2.1e-07 2.4e-07 -0.0257842" quat="-1 0 0 0" material="shoulder_yaw_link_visual_material" size="0.005"/>
            <geom type="box" class="collision" pos="0 0 -0.04425" quat="-1 0 0 0" size="0.023 0.0129925 0.027107" name="left_shoulder_yaw_link_collision" material="shoulder_yaw_link_visual_material"/>
            <body name="left_elbow_roll_link" pos="-0.019 0 -0.061" quat="1 0 0 0">
              <joint axis="1 0 0" name="left_elbow_roll" range="-2.2689280275929393 1.9198621771934516" class="2XL430"/>
              <inertial pos="0.0185402 0.0117736 -0.00203648" mass="0.1152" fullinertia="2.66052e-05 3.22099e-05 3.47029e-05 -5.25219e-07 -3.29206e-08 6.36632e-07"/>
              <geom type="sphere" class="visual" pos="0.0185402 0.0117736 -0.00203648" quat="-1 0 0 0" material="elbow_roll_link_visual_material" size="0.005"/>
              <geom type="box" class="collision" pos="0.01855002 0.01200001 -0.003" quat="-1 0 0 0" size="0.02045 0.02325 0.023" name="left_elbow_roll_link_collision" material="elbow_roll_link_visual_material"/>
              <body name="left_elbow_gear_drive" pos="0.019 0.024 -0.019" quat="1 0 0 0">
                <joint name="left_elbow_yaw_drive" range="-3.141592653589793 3.141592653589793" class="2XL430"/>
                <inertial pos="0 0 -0.00662386" mass="0.004" fullinertia="1.9527e-07 1.9527e-07 2.87762e-07 -2.80555e-15 1.30528e-35 -1.6104e-35"/>
                <geom type="sphere" class="visual" pos="0 0 -0.00662386" quat="-1 0 0 0" material="elbow_gear_drive_visual_material" size="0.005"/>
              </body>
              <body name="left_elbow_yaw_link" pos="0.019 0 -0.025" quat="1 0 0 0">
                <joint axis="0 0 -1" name="left_elbow_yaw_driven" range="-3.141592653589793 3.141592653589793"/>
                <inertial pos="2.3e-07 0.00269789 -0.0333792" mass="0.0302318" fullinertia="2.89867e-05 1.72946e-05 1.38169e-05 3.5729e-10 -4.3313e-10 7.28887e-07"/>
                <geom type="sphere" class="visual" pos="2.3e-07 0.00269789 -0.0333792" quat="-1 0 0 0" material="elbow_yaw_link_visual_material" size="0.005"/>
                <geom type="box" class="collision" pos="0 0.00335 -0.04475" quat="-1 0 0 0" size="0.0129925 0.02965 0.027563" name="left_elbow_yaw_link_collision" material="elbow_yaw_link_visual_material"/>
                <body name="left_wrist_pitch_link" pos="0 0.022 -0.061" quat="1 0 0 0">
                  <joint axis="0 -1 0" name="left_wrist_pitch_driven" range="-2.094395102392591 2.0943951023937997"/>
                  <inertial pos="-0.00041505 -0.0218671 0.011496" mass="0.1276" fullinertia="3.29849e-05 4.15889e-05 3.57355e-05 1.85949e-08 -2.0082e-07 5.35797e-07"/>
                  <geom type="sphere" class="visual" pos="-0.00041505 -0.0218671 0.011496" quat="-1 0 0 0" material="wrist_pitch_link_visual_material" size="0.005"/>
                  <geom type="box" class="collision" pos="-0.00045 -0.02150002 0.01199997" quat="-1 0 0 0" size="0.02045 0.0225 0.02325" name="left_wrist_pitch_link_collision" material="wrist_pitch_link_visual_material"/>
                  <body name="left_wrist_gear_drive" pos="0 -0.003 0.024" quat="1 0 0 0">
                    <joint axis="0 1 0" name="left_wrist_pitch_drive" range="-2.0943951023937997 2.094395102392591" class="2XL430"/>
                    <inertial pos="0 0.00503438 0" mass="0.003" fullinertia="1.33264e-07 1.33264e-07 2.24433e-07 1.59295e-15 1.27162e-37 -6.47459e-39"/>
                    <geom type="sphere" class="visual" pos="0 0.00503438 0" quat="1 0 0 0" material="wrist_gear_drive_visual_material" size="0.005"/>
                  </body>
                  <body name="left_hand" pos="-0.019 -0.022 0" quat="1 0 0 0">
                    <joint axis="-1 0 0" name="left_wrist_roll" range="-1.5707963267948966 1.5707963267948966" class="2XL430"/>
                    <inertial pos="0.0176215 0.00315051 -0.0386545" mass="0.043" fullinertia="2.98315e-05 2.66721e-05 1.70274e-05 -1.04236e-06 -7.6963e-08 -4.66231e-07"/>
                    <geom type="sphere" class="visual" pos="0.0176215 0.00315051 -0.0386545" quat="1 0 0 0" material="hand_visual_material" size="0.005"/>
                    <geom type="box" class="collision" pos="0.0205398 0.0045 -0.047" quat="1 0 0 0" size="0.037 0.025 0.01" name="left_hand_collision" material="hand_visual_material"/>
                    <site name="left_hand_center" pos="0.0205398 0.0045 -0.057" type="sphere" size="0.005" rgba="0.9 0.1 0.1 0.8"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="right_shoulder_pitch_link" pos="-0.0200079 -0.067 0.10175" quat="1 0 0 0">
        <joint axis="0 -1 0" name="right_shoulder_pitch" range="-4.71238898038469 4.71238898038469" class="XC430"/>
        <inertial pos="0 -0.0129132 0" mass="0.015" fullinertia="3.20331e-06 6.13264e-06 6.99606e-06 -3.55756e-22 2.1054e-22 1.71394e-21"/>
        <geom type="sphere" class="visual" pos="0 -0.0129132 0" quat="1 0 0 0" material="shoulder_pitch_link_visual_material" size="0.005"/>
        <body name="right_shoulder_roll_link" pos="0.019 -0.027 0" quat="1 0 0 0">
          <joint axis="-1 0 0" name="right_shoulder_roll" range="-0.4363323129976375 1.5707963267958416" class="2XL430"/>
          <inertial pos="-0.0185402 -0.0117736 -0.00203648" mass="0.1152" fullinertia="2.66052e-05 3.22099e-05 3.47029e-05 -5.25219e-07 3.29206e-08 -6.36632e-07"/>
          <geom type="sphere" class="visual" pos="-0.0185402 -0.0117736 -0.00203648" quat="1 0 0 0" material="shoulder_roll_link_visual_material" size="0.005"/>
          <geom type="box" class="collision" pos="-0.01855002 -0.01200001 -0.003" quat="1 0 0 0" size="0.02045 0.02325 0.023" name="right_shoulder_roll_link_collision" material="shoulder_roll_link_visual_material"/>
          <body name="right_shoulder_gear_drive" pos="-0.019 -0.024 -0.019" quat="1 0 0 0">
            <joint name="right_shoulder_yaw_drive" range="-3.141592653589836 3.14159265358975" class="2XL430"/>
            <inertial pos="0 0 -0.00662386" mass="0.004" fullinertia="1.9527e-07 1.9527e-07 2.87762e-07 -2.80555e-15 -3.83769e-36 4.37929e-35"/>
            <geom type="sphere" class="visual" pos="0 0 -0.00662386" quat="1 0 0 0" material="shoulder_gear_drive_visual_material" size="0.005"/>
          </body>
          <body name="right_shoulder_yaw_link" pos="-0.019 0 -0.025" quat="1 0 0 0">
            <joint axis="0 0 -1" name="right_shoulder_yaw_driven" range="-3.14159265358975 3.141592653589836"/>
            <inertial pos="2.1e-07 -2.4e-07 -0.0257842" mass="0.0247439" fullinertia="1.01509e-05 1.54063e-05 6.98608e-06 1.95305e-11 -9.97e-11 -1.11724e-10"/>
            <geom type="sphere" class="visual" pos="2.1e-07 -2.4e-07 -0.0257842" quat="1 0 0 0" material="shoulder_yaw_link_visual_material" size="0.005"/>
            <geom type="box" class="collision" pos="0 0 -0.04425" quat="1 0 0 0" size="0.023 0.0129925 0.027107" name="right_shoulder_yaw_link_collision" material="shoulder_yaw_link_visual_material"/>
            <body name="right_elbow_roll_link" pos="0.019 0 -0.061" quat="1 0 0 0">
              <joint axis="-1 0 0" name="right_elbow_roll" range="-2.2689280275929393 1.9198621771934514" class="2XL430"/>
              <inertial pos="-0.0185402 -0.0117736 -0.00203648" mass="0.1152" fullinertia="2.66052e-05 3.22099e-05 3.47029e-05 -5.25219e-07 -3.29206e-08 6.36632e-07"/>
              <geom type="sphere" class="visual" pos="-0.0185402 -0.0117736 -0.00203648" quat="1 0 0 0" material="elbow_roll_link_visual_material" size="0.005"/>
              <geom type="box" class="collision" pos="-0.01855002 -0.01200001 -0.003" quat="1 0 0 0" size="0.02045 0.02325 0.023" name="right_elbow_roll_link_collision" material="elbow_roll_link_visual_material"/>
              <body name="right_elbow_gear_drive" pos="-0.019 -0.024 -0.019" quat="1 0 0 0">
                <joint name="right_elbow_yaw_drive" range="-3.1415926535898846 3.1415926535897016" class="2XL430"/>
                <inertial pos="0 0 -0.00662386" mass="0.004" fullinertia="1.9527e-07 1.9527e-07 2.87762e-07 -2.80555e-15 -2.85031e-35 -6.82882e-37"/>
                <geom type="sphere" class="visual" pos="0 0 -0.00662386" quat="1 0 0 0" material="elbow_gear_drive_visual_material" size="0.005"/>
              </body>
              <body name="right_elbow_yaw_link" pos="-0.019 0 -0.025" quat="1 0 0 0">
                <joint axis="0 0 -1" name="right_elbow_yaw_driven" range="-3.1415926535897016 3.1415926535898846"/>
                <inertial pos="-2.3e-07 -0.00269789 -0.0333792" mass="0.0302318" fullinertia="2.89867e-05 1.72946e-05 1.38169e-05 3.5729e-10 -4.3313e-10 7.28887e-07"/>
                <geom type="sphere" class="visual" pos="-2.3e-07 -0.00269789 -0.0333792" quat="1 0 0 0" material="elbow_yaw_link_visual_material" size="0.005"/>
                <geom type="box" class="collision" pos="0 -0.00335 -0.04475" quat="1 0 0 0" size="0.0129925 0.02965 0.027563" name="right_elbow_yaw_link_collision" material="elbow_yaw_link_visual_material"/>
                <body name="right_wrist_pitch_link" pos="0 -0.022 -0.061" quat="1 0 0 0">
                  <joint axis="0 1 0" name="right_wrist_pitch_driven" range="-2.0943951023930802 2.0943951023933103"/>
                  <inertial pos="0.00041505 0.0218671 0.011496" mass="0.1276" fullinertia="3.29849e-05 4.15889e-05 3.57355e-05 1.85949e-08 -2.0082e-07 5.35797e-07"/>
                  <geom type="sphere" class="visual" pos="0.00041505 0.0218671 0.011496" quat="-1 0 0 0" material="wrist_pitch_link_visual_material" size="0.005"/>
                  <geom type="box" class="collision" pos="0.00045 0.02150002 0.01199997" quat="-1 0 0 0" size="0.02045 0.0225 0.02325" name="right_wrist_pitch_link_collision" material="wrist_pitch_link_visual_material"/>
                  <body name="right_wrist_gear_drive" pos="0 0.003 0.024" quat="1 0 0 0">
                    <joint axis="0 -1 0" name="right_wrist_pitch_drive" range="-2.0943951023933103 2.0943951023930802" class="2XL430"/>
                    <inertial pos="0 -0.00503438 0" mass="0.003" fullinertia="1.33264e-07 1.33264e-07 2.24433e-07 1.59295e-15 -4.2934e-39 5.32581e-39"/>
                    <geom type="sphere" class="visual" pos="0 -0.00503438 0" quat="-1 0 0 0" material="wrist_gear_drive_visual_material" size="0.005"/>
                  </body>
                  <body name="right_hand" pos="0.019 0.022 0" quat="1 0 0 0">
                    <joint axis="1 0 0" name="right_wrist_roll" range="-1.5707963267948966 1.5707963267948966" class="2XL430"/>
                    <inertial pos="-0.0203795 -0.00314939 -0.0386553" mass="0.043" fullinertia="2.98333e-05 2.66735e-05 1.70278e-05 -1.04248e-06 -7.75395e-08 -4.66192e-07"/>
                    <geom type="sphere" class="visual" pos="-0.0203795 -0.00314939 -0.0386553" quat="-1 0 0 0" material="hand_visual_material" size="0.005"/>
                    <geom type="box" class="collision" pos="-0.0174602 -0.0045 -0.047" quat="-1 0 0 0" size="0.037 0.025 0.01" name="right_hand_collision" material="hand_visual_material"/>
                    <site name="right_hand_center" pos="-0.0174602 -0.0045 -0.057" type="sphere" size="0.005" rgba="0.9 0.1 0.1 0.8"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <asset>
    <material name="ankle_pitch_link_visual_material" rgba="0.708413 0.627926 0.367392 1"/>
    <material name="ankle_roll_link_visual_material" rgba="0.615686 0.811765 0.929412 1"/>
    <material name="elbow_gear_drive_visual_material" rgba="0.615686 0.811765 0.929412 1"/>
    <material name="elbow_roll_link_visual_material" rgba="0.75922 0.862174 0.917756 1"/>
    <material name="elbow_yaw_link_visual_material" rgba="0.460193 0.637231 0.838972 1"/>
    <material name="hand_visual_material" rgba="0.647059 0.647059 0.647059 1"/>
    <material name="head_visual_material" rgba="0.628184 0.794414 0.875689 1"/>
    <material name="hip_pitch_link_visual_material" rgba="0.516987 0.503478 0.490506 1"/>
    <material name="hip_roll_link_visual_material" rgba="0.615686 0.811765 0.929412 1"/>
    <material name="hip_yaw_gear_drive_visual_material" rgba="0.615686 0.811765 0.929412 1"/>
    <material name="hip_yaw_link_visual_material" rgba="0.801331 0.729185 0.393273 1"/>
    <material name="knee_link_visual_material" rgba="0.615686 0.811765 0.929412 1"/>
    <material name="neck_pitch_plate_visual_material" rgba="0.647059 0.647059 0.647059 1"/>
    <material name="neck_rod_2_visual_material" rgba="0.62596 0.757827 0.836947 1"/>
    <material name="neck_rod_visual_material" rgba="0.62596 0.757827 0.836947 1"/>
    <material name="neck_yaw_gear_drive_visual_material" rgba="0.647059 0.647059 0.647059 1"/>
    <material name="neck_yaw_link_visual_material" rgba="0.231373 0.380392 0.705882 1"/>
    <material name="pelvis_link_visual_material" rgba="0.642812 0.76997 0.800997 1"/>
    <material name="shoulder_gear_drive_visual_material" rgba="0.615686 0.811765 0.929412 1"/>
    <material name="shoulder_pitch_link_visual_material" rgba="0.615686 0.811765 0.929412 1"/>
    <material name="shoulder_roll_link_visual_material" rgba="0.75922 0.862174 0.917756 1"/>
    <material name="shoulder_yaw_link_visual_material" rgba="0.542005 0.729062 0.886557 1"/>
    <material name="torso_visual_material" rgba="0.638217 0.79375 0.902047 1"/>
    <material name="waist_gear_drive_2_visual_material" rgba="0.647059 0.647059 0.647059 1"/>
    <material name="waist_gear_drive_visual_material" rgba="0.647059 0.647059 0.647059 1"/>
    <material name="waist_gears_visual_material" rgba="0.307262 0.428048 0.687761 1"/>
    <material name="wrist_gear_drive_visual_material" rgba="0.615686 0.811765 0.929412 1"/>
    <material name="wrist_pitch_link_visual_material" rgba="0.748702 0.84202 0.892409 1"/>
  </asset>

  <actuator>
    <motor name="neck_yaw_drive" joint="neck_yaw_drive"/>
    <motor name="neck_pitch_act" joint="neck_pitch_act"/>
    <motor name="waist_act_1" joint="waist_act_1"/>
    <motor name="waist_act_2" joint="waist_act_2"/>
    <motor name="left_hip_pitch" joint="left_hip_pitch"/>
    <motor name="left_hip_roll" joint="left_hip_roll"/>
    <motor name="left_hip_yaw_drive" joint="left_hip_yaw_drive"/>
    <motor name="left_knee" joint="left_knee"/>
    <motor name="left_ankle_roll" joint="left_ankle_roll"/>
    <motor name="left_ankle_pitch" joint="left_ankle_pitch"/>
    <motor name="right_hip_pitch" joint="right_hip_pitch"/>
    <motor name="right_hip_roll" joint="right_hip_roll"/>
    <motor name="right_hip_yaw_drive" joint="right_hip_yaw_drive"/>
    <motor name="right_knee" joint="right_knee"/>
    <motor name="right_ankle_roll" joint="right_ankle_roll"/>
    <motor name="right_ankle_pitch" joint="right_ankle_pitch"/>
    <motor name="left_shoulder_pitch" joint="left_shoulder_pitch"/>
    <motor name="left_shoulder_roll" joint="left_shoulder_roll"/>
    <motor name="left_shoulder_yaw_drive" joint="left_shoulder_yaw_drive"/>
    <motor name="left_elbow_roll" joint="left_elbow_roll"/>
    <motor name="left_elbow_yaw_drive" joint="left_elbow_yaw_drive"/>
    <motor name="left_wrist_pitch_drive" joint="left_wrist_pitch_drive"/>
    <motor name="left_wrist_roll" joint="left_wrist_roll"/>
    <motor name="right_shoulder_pitch" joint="right_shoulder_pitch"/>
    <motor name="right_shoulder_roll" joint="right_shoulder_roll"/>
    <motor name="right_shoulder_yaw_drive" joint="right_shoulder_yaw_drive"/>
    <motor name="right_elbow_roll" joint="right_elbow_roll"/>
    <motor name="right_elbow_yaw_drive" joint="right_elbow_yaw_drive"/>
    <motor name="right_wrist_pitch_drive" joint="right_wrist_pitch_drive"/>
    <motor name="right_wrist_roll" joint="right_wrist_roll"/>
  </actuator>

  <equality>
    <connect site1="closing_neck_pitch_front_1" site2="closing_neck_pitch_front_2" solref="0.004 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect site1="closing_neck_pitch_front_1_z" site2="closing_neck_pitch_front_2_z" solref="0.004 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect site1="closing_neck_pitch_back_1" site2="closing_neck_pitch_back_2" solref="0.004 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <connect site1="closing_neck_pitch_back_1_z" site2="closing_neck_pitch_back_2_z" solref="0.004 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
    <joint joint1="neck_yaw_driven" joint2="neck_yaw_drive" polycoef="0 -0.9090909091 0 0 0"/>
    <joint joint1="left_shoulder_yaw_driven" joint2="left_shoulder_yaw_drive" polycoef="0 -1 0 0 0"/>
    <joint joint1="left_elbow_yaw_driven" joint2="left_elbow_yaw_drive" polycoef="0 -1 0 0 0"/>
    <joint joint1="left_wrist_pitch_driven" joint2="left_wrist_pitch_drive" polycoef="0 -1 0 0 0"/>
    <joint joint1="left_hip_yaw_driven" joint2="left_hip_yaw_drive" polycoef="0 -0.8571428571 0 0 0"/>
    <joint joint1="right_shoulder_yaw_driven" joint2="right_shoulder_yaw_drive" polycoef="0 -1 0 0 0"/>
    <joint joint1="right_elbow_yaw_driven" joint2="right_elbow_yaw_drive" polycoef="0 -1 0 0 0"/>
    <joint joint1="right_wrist_pitch_driven" joint2="right_wrist_pitch_drive" polycoef="0 -1 0 0 0"/>
    <joint joint1="right_hip_yaw_driven" joint2="right_hip_yaw_drive" polycoef="0 -0.8571428571 0 0 0"/>
  </equality>

  <tendon>
    <fixed name="waist_roll_coupling" limited="true" range="-0.03 0.03">
      <joint joint="waist_act_1" coef="0.29166667"/>
      <joint joint="waist_act_2" coef="-0.29166667"/>
      <joint joint="waist_roll" coef="1"/>
    </fixed>
    <fixed name="waist_yaw_coupling" limited="true" range="-0.001 0.001">
      <joint joint="waist_act_1" coef="-0.20833333"/>
      <joint joint="waist_act_2" coef="-0.20833333"/>
      <joint joint="waist_yaw" coef="1"/>
    </fixed>
  </tendon>

  <contact>
    <pair geom1="torso_collision_0" geom2="left_shoulder_yaw_link_collision"/>
    <pair geom1="torso_collision_0" geom2="left_elbow_roll_link_collision"/>
    <pair geom1="torso_collision_0" geom2="left_elbow_yaw_link_collision"/>
    <pair geom1="torso_collision_0" geom2="left_wrist_pitch_link_collision"/>
    <pair geom1="torso_collision_0" geom2="left_hand_collision"/>
    <pair geom1="torso_collision_0" geom2="right_shoulder_yaw_link_collision"/>
    <pair geom1="torso_collision_0" geom2="right_elbow_roll_link_collision"/>
    <pair geom1="torso_collision_0" geom2="right_elbow_yaw_link_collision"/>
    <pair geom1="torso_collision_0" geom2="right_wrist_pitch_link_collision"/>
    <pair geom1="torso_collision_0" geom2="right_hand_collision"/>
    <pair geom1="torso_collision_1" geom2="left_elbow_yaw_link_collision"/>
    <pair geom1="torso_collision_1" geom2="left_wrist_pitch_link_collision"/>
    <pair geom1="torso_collision_1" geom2="left_hand_collision"/>
    <pair geom1="torso_collision_1" geom2="right_elbow_yaw_link_collision"/>
    <pair geom1="torso_collision_1" geom2="right_wrist_pitch_link_collision"/>
    <pair geom1="torso_collision_1" geom2="right_hand_collision"/>
    <pair geom1="head_collision" geom2="left_shoulder_yaw_link_collision"/>
    <pair geom1="head_collision" geom2="left_elbow_roll_link_collision"/>
    <pair geom1="head_collision" geom2="left_elbow_yaw_link_collision"/>
    <pair geom1="head_collision" geom2="left_wrist_pitch_link_collision"/>
    <pair geom1="head_collision" geom2="left_hand_collision"/>
    <pair geom1="head_collision" geom2="right_shoulder_yaw_link_collision"/>
    <pair geom1="head_collision" geom2="right_elbow_roll_link_collision"/>
    <pair geom1="head_collision" geom2="right_elbow_yaw_link_collision"/>
    <pair geom1="head_collision" geom2="right_wrist_pitch_link_collision"/>
    <pair geom1="head_collision" geom2="right_hand_collision"/>
    <pair geom1="pelvis_link_collision" geom2="left_elbow_yaw_link_collision"/>
    <pair geom1="pelvis_link_collision" geom2="left_wrist_pitch_link_collision"/>
    <pair geom1="pelvis_link_collision" geom2="left_hand_collision"/>
    <pair geom1="pelvis_link_collision" geom2="right_elbow_yaw_link_collision"/>
    <pair geom1="pelvis_link_collision" geom2="right_wrist_pitch_link_collision"/>
    <pair geom1="pelvis_link_collision" geom2="right_hand_collision"/>
    <pair geom1="left_hip_pitch_link_collision" geom2="left_ankle_pitch_link_collision"/>
    <pair geom1="left_hip_pitch_link_collision" geom2="left_elbow_yaw_link_collision"/>
    <pair geom1="left_hip_pitch_link_collision" geom2="left_wrist_pitch_link_collision"/>
    <pair geom1="left_hip_pitch_link_collision" geom2="left_hand_collision"/>
    <pair geom1="left_hip_yaw_link_collision" geom2="right_hip_yaw_link_collision"/>
    <pair geom1="left_hip_yaw_link_collision" geom2="left_elbow_yaw_link_collision"/>
    <pair geom1="left_hip_yaw_link_collision" geom2="left_wrist_pitch_link_collision"/>
    <pair geom1="left_hip_yaw_link_collision" geom2="left_hand_collision"/>
    <pair geom1="left_knee_link_collision" geom2="right_knee_link_collision"/>
    <pair geom1="left_knee_link_collision" geom2="left_hand_collision"/>
    <pair geom1="left_ankle_pitch_link_collision" geom2="right_ankle_pitch_link_collision"/>
    <pair geom1="left_ankle_pitch_link_collision" geom2="left_hand_collision"/>
    <pair geom1="left_ankle_roll_link_collision" geom2="right_ankle_roll_link_collision"/>
    <pair geom1="left_ankle_roll_link_collision" geom2="left_hand_collision"/>
    <pair geom1="right_hip_pitch_link_collision" geom2="right_ankle_pitch_link_collision"/>
    <pair geom1="right_hip_pitch_link_collision" geom2="right_elbow_yaw_link_collision"/>
    <pair geom1="right_hip_pitch_link_collision" geom2="right_wrist_pitch_link_collision"/>
    <pair geom1="right_hip_pitch_link_collision" geom2="right_hand_collision"/>
    <pair geom1="right_hip_yaw_link_collision" geom2="right_elbow_yaw_link_collision"/>
    <pair geom1="right_hip_yaw_link_collision" geom2="right_wrist_pitch_link_collision"/>
    <pair geom1="right_hip_yaw_link_collision" geom2="right_hand_collision"/>
    <pair geom1="right_knee_link_collision" geom2="right_hand_collision"/>
    <pair geom1="right_ankle_pitch_link_collision" geom2="right_hand_collision"/>
    <pair geom1="right_ankle_roll_link_collision" geom2="right_hand_collision"/>
    <pair geom1="left_elbow_yaw_link_collision" geom2="right_elbow_yaw_link_collision"/>
    <pair geom1="left_elbow_yaw_link_collision" geom2="right_wrist_pitch_link_collision"/>
    <pair geom1="left_elbow_yaw_link_collision" geom2="right_hand_collision"/>
    <pair geom1="left_wrist_pitch_link_collision" geom2="right_elbow_yaw_link_collision"/>
    <pair geom1="left_wrist_pitch_link_collision" geom2="right_wrist_pitch_link_collision"/>
    <pair geom1="left_wrist_pitch_link_collision" geom2="right_hand_collision"/>
    <pair geom1="left_hand_collision" geom2="right_elbow_yaw_link_collision"/>
    <pair geom1="left_hand_collision" geom2="right_wrist_pitch_link_collision"/>
    <pair geom1="left_hand_collision" geom2="right_hand_collision"/>
  </contact>

  <keyframe>
    <key name="home" qpos="0.02020514 0 0.310053 1 0 0 0 0 0 0 0 0 0 0 0 0 0 -0.091312 0 0 0 -0.380812 -0.2895 0 0.091312 0 0 0 0.380812 0.2895 0 0.174533 0.087266 1.570796 -1.570796 -0.523599 -1.570796 1.570796 1.22173 -1.22173 0 -0.174533 0.087266 -1.570796 1.570796 -0.523599 1.570796 -1.570796 -1.22173 1.22173 0" ctrl="0 0 0 0 -0.091312 0 0 -0.380812 0 -0.2895 0.091312 0 0 0.380812 0 0.2895 0.174533 0.087266 1.570796 -0.523599 -1.570796 -1.22173 0 -0.174533 0.087266 -1.570796 -0.523599 1.570796 1.22173 0"/>
  </keyframe>
</mujoco>