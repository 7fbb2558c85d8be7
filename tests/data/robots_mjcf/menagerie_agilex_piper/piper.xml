<mujoco model="piper_description">
  <compiler angle="radian" meshdir="assets"/>

  <option integrator="implicitfast" cone="elliptic" impratio="10"/>

  <default>
    <default class="piper">
      <joint frictionloss="0.3" armature="0.005"/>
      <position inheritrange="1" forcerange="-100 100"/>
      <default class="finger">
        <joint frictionloss="0" type="slide"/>
        <position forcerange="-10 10"/>
      </default>
      <default class="visual">
        <geom group="2" type="sphere" contype="0" conaffinity="0" density="0" size="0.005"/>
      </default>
      <default class="collision">
        <geom group="3" type="capsule"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="gray_mat" rgba="0.59 0.59 0.59 1"/>
    <material name="light_gray_mat" rgba="0.98 0.98 0.98 1"/>
    <material name="light_medium_gray_mat" rgba="0.85 0.85 0.85 1"/>
    <material name="dark_gray_mat" rgba="0.086 0.086 0.086 1"/>
    <material name="darker_gray_mat" rgba="0.14 0.14 0.14 1"/>
    <material name="white_mat" rgba="1 1 1 1"/>
    <material name="red_mat" rgba="0.82 0.15 0.15 1"/>
    <material name="black_mat" rgba="0 0 0 1"/>
    <material name="light_blue" rgba="0.79 0.82 0.93 1"/>

    </asset>

  <worldbody>
    <light name="spotlight" mode="targetbodycom" target="link8" pos="0 0 1"/>
    <body name="base_link" childclass="piper" gravcomp="1">
      <inertial pos="-0.00979275 1.82906e-06 0.04101" quat="0.692988 -0.137524 -0.137826 0.69416" mass="0.162549" diaginertia="0.000269445 0.000227478 0.000221437"/>
      <geom class="visual" density="0" material="gray_mat" type="sphere" size="0.005"/>
      <geom class="collision" type="sphere" size="0.005"/>
      <body name="link1" pos="0 0 0.123" quat="0.707105 0 0 -0.707108" gravcomp="1">
        <inertial pos="0.00131676 0.000310289 -0.00922875" quat="0.557105 0.432155 0.377373 0.600388" mass="0.097868" diaginertia="9.25942e-05 8.3083e-05 7.69469e-05"/>
        <joint name="joint1" axis="0 0 1" range="-2.618 2.618"/>
        <geom class="visual" density="0" material="gray_mat" type="sphere" size="0.005"/>
        <geom class="collision" type="sphere" size="0.005"/>
        <body name="link2" quat="0.499998 0.5 -0.500002 -0.5" gravcomp="1">
          <inertial pos="0.148794 -0.00242027 0.00175155" quat="-0.0249063 0.70684 0.00803509 0.706889" mass="0.290889" diaginertia="0.00177549 0.00173142 0.00014552"/>
          <joint name="joint2" axis="0 0 1" range="0 3.14"/>
          <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="darker_gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="darker_gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="dark_gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="dark_gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="dark_gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="dark_gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="darker_gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="darker_gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="darker_gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="darker_gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom material="light_medium_gray_mat" class="visual" type="sphere" size="0.005"/>
          <geom class="collision" type="sphere" size="0.005"/>
          <body name="link3" pos="0.28358 0.028726 0" quat="0.998726 0 0 0.0504536" gravcomp="1">
            <inertial pos="-0.0996835 0.0349477 0.000508026" quat="0.0777021 0.702287 -0.0990541 0.700674" mass="0.290848" diaginertia="0.000241946 0.000222224 0.000100384"/>
            <joint name="joint3" pos="0 0 0" axis="0 0 1" range="-2.697 0"/>
            <geom material="darker_gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="darker_gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="white_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="red_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="white_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="white_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="white_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="white_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
            <geom class="collision" type="sphere" size="0.005"/>
            <body name="link4" pos="-0.24221 0.068514 0" quat="0.544767 -0.544769 -0.450809 0.450808" gravcomp="1">
              <inertial pos="0.000276465 -0.00102804 -0.00472831" quat="0.492305 0.505285 0.503294 0.499017" mass="0.127087" diaginertia="4.87057e-05 4.10595e-05 3.82001e-05"/>
              <joint name="joint4" axis="0 0 1" range="-1.832 1.832"/>
              <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
              <geom material="darker_gray_mat" class="visual" type="sphere" size="0.005"/>
              <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
              <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
              <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
              <geom class="collision" type="sphere" size="0.005"/>
              <body name="link5" quat="0.707105 0.707108 0 0" gravcomp="1">
                <inertial pos="8.82262e-05 0.0566829 -0.0019612" quat="0.507447 0.490986 0.506887 0.494466" mass="0.144711" diaginertia="0.001 0.001 0.001"/>
                <joint name="joint5" axis="0 0 1" range="-1.22 1.22"/>
                <geom material="black_mat" class="visual" type="sphere" size="0.005"/>
                <geom material="black_mat" class="visual" type="sphere" size="0.005"/>
                <geom material="darker_gray_mat" class="visual" type="sphere" size="0.005"/>
                <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
                <geom material="light_gray_mat" class="visual" type="sphere" size="0.005"/>
                <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
                <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
                <geom class="collision" type="sphere" size="0.005"/>
                <body name="link6" pos="0 0.091 0.0014165" quat="0 0 -0.707105 -0.707108" gravcomp="1">
                  <inertial pos="0.0010312 0.0121761 0.0315481" quat="0.0230402 0.707091 0.0373344 0.70576" mass="1.2" diaginertia="0.001 0.001 0.001"/>
                  <joint name="joint6" axis="0 0 1" range="-3.14 3.14"/>
                  <geom quat="0.707105 0 0 0.707108" material="gray_mat" class="visual" type="sphere" size="0.005"/>
                  <geom quat="0.707105 0 0 0.707108" class="collision" type="sphere" size="0.005"/>
                  <body name="link7" pos="0 0 0.13503" quat="1.89468e-08 1.89469e-08 0.707108 0.707105" gravcomp="1">
                    <inertial pos="-0.000277778 -0.0467673 -0.00921029" quat="0.46134 0.536174 -0.553273 0.439968" mass="0.0264823" diaginertia="0.001 0.001 0.001"/>
                    <joint name="joint7" axis="0 0 -1" class="finger" range="0 0.035"/>
                    <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
                    <geom type="box" size=".012 .015 .0025" pos="0 -0.015 -0.0025" rgba="1 0 0 .2" class="collision"/>
                    <geom type="box" size=".015 .015 .0025" pos="0 -0.045 -0.0025" rgba="0 0 1 .2" class="collision"/>
                  </body>
                  <body name="link8" pos="0 0 0.13503" quat="1.89468e-08 -1.89469e-08 -0.707108 0.707105" gravcomp="1">
                    <inertial pos="0.000277817 0.0467674 -0.0092103" quat="0.553273 0.439968 -0.46134 0.536174" mass="0.0264822" diaginertia="0.001 0.001 0.001"/>
                    <joint name="joint8" axis="0 0 1" class="finger" range="-0.035 0"/>
                    <geom material="gray_mat" class="visual" type="sphere" size="0.005"/>
                    <geom type="box" size=".012 .015 .0025" pos="0 0.015 -0.0025" rgba="1 0 0 .2" class="collision"/>
                    <geom type="box" size=".015 .015 .0025" pos="0 0.045 -0.0025" rgba="0 0 1 .2" class="collision"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="base_link" body2="link1"/>
  </contact>

  <equality>
    <joint joint1="joint8" joint2="joint7" polycoef="0 -1 0 0 0"/>
  </equality>

  <actuator>
    <position name="joint1" joint="joint1" class="piper" kp="80" kv="5"/>
    <position name="joint2" joint="joint2" class="piper" kp="80" kv="5"/>
    <position name="joint3" joint="joint3" class="piper" kp="80" kv="5"/>
    <position name="joint4" joint="joint4" class="piper" kp="40" kv="5"/>
    <position name="joint5" joint="joint5" class="piper" kp="10" kv="1.5"/>
    <position name="joint6" joint="joint6" class="piper" kp="10" kv="1.5"/>
    <position name="gripper" joint="joint7" class="finger" kp="40" kv="5"/>
  </actuator>

  <keyframe>
    <key name="home" qpos="0 1.57 -1.3485 0 0 0 0 0 " ctrl="0 1.57 -1.3485 0 0 0 0"/>
  </keyframe>
</mujoco>