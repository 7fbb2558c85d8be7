<mujoco model="Dual_wrist_camera">
  <compiler angle="radian" meshdir="assets" autolimits="true"/>

  <option cone="elliptic" impratio="10"/>

  <asset>

    <material name="metal" rgba="0.58 0.58 0.58 1"/>
    <material name="silicone" rgba="0.1882 0.1882 0.1882 1"/>
    <material name="black" rgba="0.149 0.149 0.149 1"/>

    </asset>


  <default>
    <default class="2f85">
      <mesh scale="0.001 0.001 0.001"/>
      <general biastype="affine"/>

      <joint axis="0 0 1"/>
      <default class="driver">
        <joint range="0 0.9" armature="0.005" damping="0.1" solimplimit="0.95 0.99 0.001" solreflimit="0.005 1"/>
      </default>
      <default class="follower">
        <joint range="-0.872664 0.9" armature="0.001" solimplimit="0.95 0.99 0.001" solreflimit="0.005 1"/>
      </default>
      <default class="spring_link">
        <joint range="-0.29670597283 0.9" armature="0.001" stiffness="0.05" springref="2.62" damping="0.00125"/>
      </default>
      <default class="coupler">
        <joint range="-1.57 0" armature="0.001" solimplimit="0.95 0.99 0.001" solreflimit="0.005 1"/>
      </default>

      <default class="visual">
        <geom type="sphere" contype="0" conaffinity="0" group="2" material="black" size="0.005"/>
      </default>
      <default class="collision">
        <geom type="sphere" group="3" size="0.005"/>
        <default class="pad_box1">
          <geom mass="1e-6" type="box" pos="0.043258  0 0.12" size="0.002 0.011 0.009375" friction="0.7" solimp="0.95 0.99 0.001" solref="0.004 1" priority="1" rgba="0.55 0.55 0.55 1"/>
        </default>
        <default class="pad_box2">
          <geom mass="1e-6" type="box" pos="0.043258 0 0.13875" size="0.002 0.011 0.009375" friction="0.6" solimp="0.95 0.99 0.001" solref="0.004 1" priority="1" rgba="0.45 0.45 0.45 1"/>
        </default>
      </default>
    </default>
  </default>


  <worldbody>
    <body name="base" childclass="2f85">
      <inertial mass="0.777441" pos="7.77116e-05 8.42713e-05 0.0311656" quat="0.704758 -0.00373684 -0.00570287 0.709415" diaginertia="0.000260285 0.000225381 0.000152708"/>
      <geom class="visual" pos="0 0 0.0108" quat="0 0 0 1" type="sphere" size="0.005"/>
      <geom class="visual" pos="0 0 0.004" quat="1 -1 0 0" type="sphere" size="0.005"/>
      <geom class="visual" pos="0 0 0.0108" quat="1 0 0 0" material="metal" type="sphere" size="0.005"/>
      <geom class="collision" type="sphere" size="0.005"/>
      <!-- Left-hand side 4-bar linkage -->
      <body name="left_driver" pos="-0.0306011 0.00475 0.0657045" quat="1 -1 0 0">
        <inertial mass="0.00899563" pos="-0.0175297 0.00165308 -0.00469625" quat="-0.469642 0.469642 -0.528617 0.528617" diaginertia="1.72352e-06 1.60906e-06 3.22006e-07"/>
        <joint name="left_driver_joint" class="driver"/>
        <geom class="visual" pos="0.0306011 0.0549045 -0.0047" quat="1 1 0 0" material="metal" type="sphere" size="0.005"/>
        <geom class="collision" pos="0.0306011 0.0549045 -0.0047" quat="1 1 0 0" type="sphere" size="0.005"/>
        <body name="left_coupler" pos="-0.0314249 0.00453223 -0.0102" quat="0 0 0 1">
          <inertial mass="0.0140974" pos="0.00367747 0.01986 0.0055" quat="0.701447 -0.701447 0.0892884 -0.0892884" diaginertia="4.16206e-06 3.52216e-06 8.88131e-07"/>
          <geom class="visual" pos="-0.062026 -0.0503723 0.0055" quat="1 -1 0 0" type="sphere" size="0.005"/>
          <geom class="collision" pos="-0.062026 -0.0503723 0.0055" quat="1 -1 0 0" type="sphere" size="0.005"/>
        </body>
      </body>
      <body name="left_spring_link" pos="-0.0127 -0.012 0.07222" quat="1 -1 0 0">
        <inertial mass="0.0221642" pos="-0.0183 -0.0205732 0.01205" quat="0.660941 0.660941 -0.251309 -0.251309" diaginertia="8.96853e-06 6.71733e-06 2.63931e-06"/>
        <joint name="left_spring_link_joint" class="spring_link"/>
        <geom class="visual" pos="0.0127 0.06142 0.01205" quat="1 1 0 0" type="sphere" size="0.005"/>
        <geom class="collision" pos="0.0127 0.06142 0.01205" quat="1 1 0 0" type="sphere" size="0.005"/>
        <body name="left_follower" pos="-0.0382079 -0.0425003 0.00295" quat="0 -1 -1.90231e-05 0">
          <inertial mass="0.0125222" pos="-0.00852976 -0.0014822 -0.00910001" quat="0.359439 0.359439 0.608937 0.608937" diaginertia="2.67415e-06 2.4559e-06 6.02031e-07"/>
          <joint name="left_follower" class="follower"/>
          <geom class="visual" pos="0.0509079 -0.10392 -0.0091" quat="1 -1 0 0" type="sphere" size="0.005"/>
          <geom class="visual" pos="0.0509079 -0.10392 -0.0091" quat="1 -1 0 0" type="sphere" material="metal" size="0.005"/>
          <geom class="collision" pos="0.0509079 -0.10392 -0.0091" quat="1 -1 0 0" type="sphere" size="0.005"/>
          <geom class="collision" pos="0.0509079 -0.10392 -0.0091" quat="1 -1 0 0" type="sphere" size="0.005"/>
          <body name="left_pad" pos="-0.0377897 -0.103916 -0.0091" quat="1 -1 0 0">
            <geom class="pad_box1" name="left_pad1"/>
            <geom class="pad_box2" name="left_pad2"/>
          </body>
        </body>
      </body>
      <!-- Right-hand side 4-bar linkage -->
      <body name="right_driver" pos="0.0306011 -0.00475 0.0657045" quat="0 0 -1 1">
        <inertial mass="0.00899563" pos="-0.0175297 0.00165308 -0.00469625" quat="-0.469642 0.469642 -0.528617 0.528617" diaginertia="1.72352e-06 1.60906e-06 3.22006e-07"/>
        <joint name="right_driver_joint" class="driver"/>
        <geom class="visual" pos="0.0306011 0.0549045 -0.0047" quat="1 1 0 0" material="metal" type="sphere" size="0.005"/>
        <geom class="collision" pos="0.0306011 0.0549045 -0.0047" quat="1 1 0 0" type="sphere" size="0.005"/>
        <body name="right_coupler" pos="-0.0314249 0.00453223 -0.0102" quat="0 0 0 1">
          <inertial mass="0.0140974" pos="0.00367747 0.01986 0.0055" quat="0.701447 -0.701447 0.0892884 -0.0892884" diaginertia="4.16206e-06 3.52216e-06 8.88131e-07"/>
          <geom class="visual" pos="-0.062026 -0.0503723 0.0055" quat="1 -1 0 0" type="sphere" size="0.005"/>
          <geom class="collision" pos="-0.062026 -0.0503723 0.0055" quat="1 -1 0 0" type="sphere" size="0.005"/>
        </body>
      </body>
      <body name="right_spring_link" pos="0.0127 0.012 0.07222" quat="0 0 -1 1">
        <inertial mass="0.0221642" pos="-0.0183 -0.0205732 0.01205" quat="0.660941 0.660941 -0.251309 -0.251309" diaginertia="8.96853e-06 6.71733e-06 2.63931e-06"/>
        <joint name="right_spring_link_joint" class="spring_link"/>
        <geom class="visual" pos="0.0127 0.06142 0.01205" quat="1 1 0 0" type="sphere" size="0.005"/>
        <geom class="collision" pos="0.0127 0.06142 0.01205" quat="1 1 0 0" type="sphere" size="0.005"/>
        <body name="right_follower" pos="-0.0382079 -0.0425003 0.00295" quat="0 -1 0 0">
          <inertial mass="0.0125222" pos="-0.00852976 -0.0014822 -0.00910001" quat="0.359439 0.359439 0.608937 0.608937" diaginertia="2.67415e-06 2.4559e-06 6.02031e-07"/>
          <joint name="right_follower_joint" class="follower"/>
          <geom class="visual" pos="0.0509079 -0.10392 -0.0091" quat="1 -1 0 0" material="metal" type="sphere" size="0.005"/>
          <geom class="visual" pos="0.0509079 -0.10392 -0.0091" quat="1 -1 0 0" type="sphere" size="0.005"/>
          <geom class="collision" pos="0.0509079 -0.10392 -0.0091" quat="1 -1 0 0" type="sphere" size="0.005"/>
          <geom class="collision" pos="0.0509079 -0.10392 -0.0091" quat="1 -1 0 0" type="sphere" size="0.005"/>
          <body name="right_pad" pos="-0.0377897 -0.103916 -0.0091" quat="1 -1 0 0">
            <geom class="pad_box1" name="right_pad1"/>
            <geom class="pad_box2" name="right_pad2"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="base" body2="left_driver"/>
    <exclude body1="base" body2="right_driver"/>
    <exclude body1="base" body2="left_spring_link"/>
    <exclude body1="base" body2="right_spring_link"/>
    <exclude body1="right_coupler" body2="right_follower"/>
    <exclude body1="left_coupler" body2="left_follower"/>
  </contact>

  <!--
    This adds stability to the model by having a tendon that distributes the forces between both
    joints, such that the equality constraint doesn't have to do that much work in order to equalize
    both joints. Since both joints share the same sign, we split the force between both equally by
    setting coef=0.485
  -->
  <tendon>
    <fixed name="split">
      <joint joint="right_driver_joint" coef="0.485"/>
      <joint joint="left_driver_joint" coef="0.485"/>
    </fixed>
  </tendon>

  <equality>
    <connect anchor="-0.0179014 -0.00651468 0.0044" body1="right_follower" body2="right_coupler" solimp="0.95 0.99 0.001" solref="0.005 1"/>
    <connect anchor="-0.0179014 -0.00651468 0.0044" body1="left_follower" body2="left_coupler" solimp="0.95 0.99 0.001" solref="0.005 1"/>
    <joint joint1="right_driver_joint" joint2="left_driver_joint" polycoef="0 1 0 0 0" solimp="0.95 0.99 0.001" solref="0.005 1"/>
  </equality>

  <!--
    The general actuator below is a customized position actuator (with some damping) where
    gainprm[0] != kp (see http://mujoco.org/book/modeling.html#position).
    The reason why gainprm[0] != kp is because the control input range has to be re-scaled to
    [0, 255]. The joint range is currently set at [0, 0.8], the control range is [0, 255] and
    kp = 100. Tau = Kp * scale * control_input - Kp * error, max(Kp * scale * control_input) = 0.8,
    hence scale = 0.8 * 100 / 255
  -->
  <actuator>
    <general class="2f85" name="fingers_actuator" tendon="split" forcerange="-5 5" ctrlrange="0 255" gainprm="0.3137255 0 0" biasprm="0 -100 -10"/>
  </actuator>

</mujoco>