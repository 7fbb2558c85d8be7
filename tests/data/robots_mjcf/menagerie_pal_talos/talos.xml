<mujoco model="talos">
  <compiler angle="radian" meshdir="assets" autolimits="true"/>

  <option timestep="0.001" integrator="implicitfast"/>

  <asset>
    <material name="black" rgba="0.1 0.1 0.1 1"/>
    <material name="orange" rgba="1 0.5 0 1"/>
    <material name="white" rgba="0.9 0.9 0.9 1"/>

    </asset>

  <default>
    <default class="talos">
      <site rgba="1 0 0 1" size="0.01" group="5"/>
      <joint frictionloss="1" damping="1"/>
      <geom type="sphere" solref="0.001 1" size="0.005"/>
      <default class="visual">
        <geom group="2" contype="0" conaffinity="0" density="0"/>
      </default>
      <default class="collision">
        <geom group="3"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base_link" pos="0 0 1.1" childclass="talos">
      <freejoint name="reference"/>
      <inertial pos="-0.05709419 0.00153054 -0.0762521" mass="15.36284" fullinertia="0.20105075811 0.08411496729 0.2318908414 0.00023244734 0.0040167728 -0.00087206649"/>
      <geom class="visual" material="white" type="sphere" size="0.005"/>
      <geom material="white" class="collision" type="sphere" size="0.005"/>
      <body name="torso_1_link" pos="0 0 0.0722">
        <inertial pos="0.00078223 3.528e-05 -0.0178246" quat="0.703744 0.704233 0.0663452 -0.0663278" mass="2.29466" diaginertia="0.00639091 0.00622386 0.00410256"/>
        <joint name="torso_1_joint" axis="0 0 1" range="-1.25664 1.25664" frictionloss="2" actuatorfrcrange="-200 200"/>
        <geom class="visual" material="white" type="sphere" size="0.005"/>
        <geom class="collision" material="white" type="sphere" size="0.005"/>
        <body name="torso_2_link">
          <inertial pos="-0.0463 -0.000989647 0.145241" quat="0.704021 0.708473 0.0363665 -0.0331367" mass="16.984" diaginertia="0.444971 0.320913 0.299991"/>
          <joint name="torso_2_joint" axis="0 1 0" range="-0.226893 0.733038" frictionloss="2" actuatorfrcrange="-200 200"/>
          <geom class="visual" material="white" type="sphere" size="0.005"/>
          <geom material="white" class="collision" type="sphere" size="0.005"/>
          <geom size="0.005 0.005 0.005" pos="0.04925 0 0.078" quat="0 1 1 0" type="box" class="visual" density="0" material="black"/>
          <body name="head_1_link" pos="0 0 0.316">
            <inertial pos="-0.00157211 -0.00157919 0.0217577" quat="0.679576 0.71147 -0.126684 0.126246" mass="0.73746" diaginertia="0.0022809 0.00202202 0.00110971"/>
            <joint name="head_1_joint" axis="0 1 0" range="-0.20944 0.785398" damping="0.5" actuatorfrcrange="-8 8"/>
            <geom class="visual" material="black" type="sphere" size="0.005"/>
            <geom class="collision" material="black" type="sphere" size="0.005"/>
            <body name="head_2_link">
              <site name="head" pos="0 0 0.2"/>
              <inertial pos="0.0108233 0.000630364 0.142045" quat="0.584927 -0.0294601 -0.0201927 0.810299" mass="1.46795" diaginertia="0.0110721 0.0109715 0.00581517"/>
              <joint name="head_2_joint" axis="0 0 1" range="-1.309 1.309" damping="0.5" actuatorfrcrange="-4 4"/>
              <geom class="visual" material="white" type="sphere" size="0.005"/>
              <geom material="white" class="collision" type="sphere" size="0.005"/>
              <geom pos="0.0621 0.0375 0.1832" class="visual" material="black" type="sphere" size="0.005"/>
            </body>
          </body>
          <body name="arm_left_1_link" pos="0 0.1575 0.232">
            <inertial pos="-0.0002762 0.100602 0.0443742" quat="0.509187 0.520076 -0.492016 0.477671" mass="2.71457" diaginertia="0.0135919 0.012374 0.00418528"/>
            <joint name="arm_left_1_joint" axis="0 0 1" range="-1.5708 0.785398" actuatorfrcrange="-100 100"/>
            <geom class="visual" material="black" type="sphere" size="0.005"/>
            <geom class="collision" material="black" type="sphere" size="0.005"/>
            <body name="arm_left_2_link" pos="0.00493 0.1365 0.04673">
              <inertial pos="0.0143883 0.00092938 -0.0868427" quat="0.981914 0.00964503 0.164999 0.0923476" mass="2.42509" diaginertia="0.0140925 0.0138001 0.00368288"/>
              <joint name="arm_left_2_joint" axis="1 0 0" range="0.00872665 2.87107" actuatorfrcrange="-100 100"/>
              <geom class="visual" material="black" type="sphere" size="0.005"/>
              <geom class="collision" material="black" type="sphere" size="0.005"/>
              <body name="arm_left_3_link">
                <inertial pos="0.0136084 0.0124162 -0.2499" quat="0.991718 0.0691072 -0.105592 -0.0238848" mass="2.20874" diaginertia="0.00735601 0.00699198 0.0036592"/>
                <joint name="arm_left_3_joint" axis="0 0 1" range="-2.42601 2.42601" actuatorfrcrange="-70 70"/>
                <geom class="visual" material="black" type="sphere" size="0.005"/>
                <geom class="collision" material="black" type="sphere" size="0.005"/>
                <body name="arm_left_4_link" pos="0.02 0 -0.2782">
                  <inertial pos="-0.00810404 -0.0194433 -0.0332924" quat="0.428586 -0.11894 0.057285 0.893804" mass="0.815675" diaginertia="0.00326211 0.002924 0.00111543"/>
                  <joint name="arm_left_4_joint" axis="0 1 0" range="-2.23402 -0.00349066" actuatorfrcrange="-70 70"/>
                  <geom class="visual" material="black" type="sphere" size="0.005"/>
                  <geom class="collision" material="black" type="sphere" size="0.005"/>
                  <body name="arm_left_5_link" pos="-0.02 0 -0.2643">
                    <inertial pos="-6e-05 0.003262 0.079625" quat="0.711712 -0.019748 0.0131536 0.70207" mass="1.87792" diaginertia="0.004373 0.003495 0.002278"/>
                    <joint name="arm_left_5_joint" axis="0 0 1" range="-2.51327 2.51327" actuatorfrcrange="-20 20"/>
                    <geom class="visual" material="white" type="sphere" size="0.005"/>
                    <geom material="white" class="collision" type="sphere" size="0.005"/>
                    <body name="arm_left_6_link">
                      <inertial pos="2.1e-05 -0.001965 -0.000591" quat="0.0104356 0.706678 0.0122672 0.707352" mass="0.40931" diaginertia="0.000154 0.000141 0.000107"/>
                      <joint name="arm_left_6_joint" axis="1 0 0" range="-1.37008 1.37008" actuatorfrcrange="-8 8"/>
                      <geom class="visual" material="white" type="sphere" size="0.005"/>
                      <geom material="white" class="collision" type="sphere" size="0.005"/>
                      <body name="arm_left_7_link">
                        <inertial pos="0.00215393 0.00361697 -0.0837948" quat="0.966304 0.0192407 0.0500561 -0.251755" mass="1.04198" diaginertia="0.00273016 0.00272405 0.0010495"/>
                        <joint name="arm_left_7_joint" axis="0 1 0" range="-0.680678 0.680678" actuatorfrcrange="-8 8"/>
                        <geom class="visual" material="black" type="sphere" size="0.005"/>
                        <geom class="collision" material="black" type="sphere" size="0.005"/>
                        <geom size="0.0225 0.00785" pos="0 0 -0.051" quat="-1 0 0 -1" type="cylinder" class="visual" material="white"/>
                        <geom size="0.0225 0.00785" pos="0 0 -0.051" quat="-1 0 0 -1" type="cylinder" material="white" class="collision"/>
                        <geom size="0.025 0.004875" pos="0 0 -0.063725" type="cylinder" class="visual" material="black"/>
                        <geom size="0.025 0.004875" pos="0 0 -0.063725" type="cylinder" class="collision" material="black"/>
                        <geom pos="0 0 -0.092475" class="visual" material="black" type="sphere" size="0.005"/>
                        <geom pos="0 0 -0.092475" class="collision" material="black" type="sphere" size="0.005"/>
                        <body name="gripper_left_motor_double_link" pos="0 0.02025 -0.122475">
                          <inertial pos="0.019654 0.018572 -0.011998" quat="0.434706 0.588708 -0.0217956 0.68116" mass="0.134356" diaginertia="0.000272 0.000221 8e-05"/>
                          <joint name="gripper_left_joint" axis="1 0 0" range="-0.959931 0"/>
                          <geom class="visual" material="orange" type="sphere" size="0.005"/>
                          <geom material="orange" class="collision" type="sphere" size="0.005"/>
                        </body>
                        <body name="gripper_left_inner_double_link" pos="0 0.00525 -0.148455">
                          <inertial pos="-0.013283 0.036852 -0.023153" quat="0.312568 0.633813 0.365244 0.605953" mass="0.087986" diaginertia="0.000144 8.89999e-05 7.4e-05"/>
                          <joint name="gripper_left_inner_double_joint" axis="1 0 0" range="-1.0472 0"/>
                          <geom class="visual" material="orange" type="sphere" size="0.005"/>
                          <geom material="orange" class="collision" type="sphere" size="0.005"/>
                          <body name="gripper_left_fingertip_1_link" pos="0.032 0.04589 -0.06553">
                            <inertial pos="0 0.004604 -0.002537" quat="0.70316 -0.074603 0.074603 0.70316" mass="0.026301" diaginertia="8.99999e-06 8e-06 2e-06"/>
                            <joint name="gripper_left_fingertip_1_joint" axis="1 0 0" range="0 1.0472"/>
                            <geom class="visual" material="black" type="sphere" size="0.005"/>
                            <geom class="collision" material="black" type="sphere" size="0.005"/>
                          </body>
                          <body name="gripper_left_fingertip_2_link" pos="-0.032 0.04589 -0.06553">
                            <inertial pos="0 0.004604 -0.002537" quat="0.70316 -0.074603 0.074603 0.70316" mass="0.026301" diaginertia="8.99999e-06 8e-06 2e-06"/>
                            <joint name="gripper_left_fingertip_2_joint" axis="1 0 0" range="0 1.0472"/>
                            <geom class="visual" material="black" type="sphere" size="0.005"/>
                            <geom class="collision" material="black" type="sphere" size="0.005"/>
                          </body>
                        </body>
                        <body name="gripper_left_motor_single_link" pos="0 -0.02025 -0.122475">
                          <inertial pos="0.025237 -0.011231 -0.008158" quat="-0.429079 0.588757 0.0530926 0.682962" mass="0.107923" diaginertia="0.000171 0.000142 5.1e-05"/>
                          <joint name="gripper_left_motor_single_joint" axis="1 0 0" range="0 1.0472"/>
                          <geom class="visual" material="orange" type="sphere" size="0.005"/>
                          <geom material="orange" class="collision" type="sphere" size="0.005"/>
                        </body>
                        <body name="gripper_left_inner_single_link" pos="0 -0.00525 -0.148455">
                          <inertial pos="0 -0.034565 -0.021412" quat="0.672196 -0.216723 0.212111 0.67542" mass="0.047177" diaginertia="4.3e-05 4.2e-05 1.1e-05"/>
                          <joint name="gripper_left_inner_single_joint" axis="1 0 0" range="0 1.0472"/>
                          <geom class="visual" material="orange" type="sphere" size="0.005"/>
                          <geom material="orange" class="collision" type="sphere" size="0.005"/>
                          <body name="gripper_left_fingertip_3_link" pos="0 -0.04589 -0.06553" quat="0 0 0 1">
                            <inertial pos="0 0.004604 -0.002537" quat="0.70316 -0.074603 0.074603 0.70316" mass="0.026301" diaginertia="8.99999e-06 8e-06 2e-06"/>
                            <joint name="gripper_left_fingertip_3_joint" axis="1 0 0" range="0 1.0472"/>
                            <geom class="visual" material="black" type="sphere" size="0.005"/>
                            <geom class="collision" material="black" type="sphere" size="0.005"/>
                            <site name="left_palm" pos="0 -0.05 0"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
          <body name="arm_right_1_link" pos="0 -0.1575 0.232">
            <inertial pos="-0.0002762 -0.100602 0.0443742" quat="0.520076 0.509187 -0.477671 0.492016" mass="2.71457" diaginertia="0.0135919 0.012374 0.00418528"/>
            <joint name="arm_right_1_joint" axis="0 0 1" range="-0.785398 1.5708" actuatorfrcrange="-100 100"/>
            <geom class="visual" material="black" type="sphere" size="0.005"/>
            <geom class="collision" material="black" type="sphere" size="0.005"/>
            <body name="arm_right_2_link" pos="0.00493 -0.1365 0.04673">
              <inertial pos="0.0143883 -0.00092938 -0.0868427" quat="0.981914 -0.00964503 0.164999 -0.0923476" mass="2.42509" diaginertia="0.0140925 0.0138001 0.00368288"/>
              <joint name="arm_right_2_joint" axis="1 0 0" range="-2.87107 -0.00872665" actuatorfrcrange="-100 100"/>
              <geom class="visual" material="black" type="sphere" size="0.005"/>
              <geom class="collision" material="black" type="sphere" size="0.005"/>
              <body name="arm_right_3_link">
                <inertial pos="0.0136084 -0.0124162 -0.2499" quat="0.991718 -0.0691072 -0.105592 0.0238848" mass="2.20874" diaginertia="0.00735601 0.00699198 0.0036592"/>
                <joint name="arm_right_3_joint" axis="0 0 1" range="-2.42601 2.42601" actuatorfrcrange="-70 70"/>
                <geom class="visual" material="black" type="sphere" size="0.005"/>
                <geom class="collision" material="black" type="sphere" size="0.005"/>
                <body name="arm_right_4_link" pos="0.02 0 -0.2782">
                  <inertial pos="-0.00810404 -0.0194433 -0.0332924" quat="0.428586 -0.11894 0.057285 0.893804" mass="0.815675" diaginertia="0.00326211 0.002924 0.00111543"/>
                  <joint name="arm_right_4_joint" axis="0 1 0" range="-2.23402 -0.00349066" actuatorfrcrange="-70 70"/>
                  <geom class="visual" material="black" type="sphere" size="0.005"/>
                  <geom class="collision" material="black" type="sphere" size="0.005"/>
                  <body name="arm_right_5_link" pos="-0.02 0 -0.2643">
                    <inertial pos="-6e-05 -0.003262 0.079625" quat="0.70207 0.0131536 -0.019748 0.711712" mass="1.87792" diaginertia="0.004373 0.003495 0.002278"/>
                    <joint name="arm_right_5_joint" axis="0 0 1" range="-2.51327 2.51327" actuatorfrcrange="-20 20"/>
                    <geom class="visual" material="white" type="sphere" size="0.005"/>
                    <geom material="white" class="collision" type="sphere" size="0.005"/>
                    <body name="arm_right_6_link">
                      <inertial pos="2.1e-05 0.001965 -0.000591" quat="-0.0104356 0.706678 -0.0122672 0.707352" mass="0.40931" diaginertia="0.000154 0.000141 0.000107"/>
                      <joint name="arm_right_6_joint" axis="1 0 0" range="-1.37008 1.37008" actuatorfrcrange="-8 8"/>
                      <geom class="visual" material="white" type="sphere" size="0.005"/>
                      <geom material="white" class="collision" type="sphere" size="0.005"/>
                      <body name="arm_right_7_link">
                        <inertial pos="0.0023011 -0.00361697 -0.0837948" quat="0.927123 -0.0149278 0.0465372 0.371557" mass="1.04198" diaginertia="0.00273231 0.00271796 0.00105208"/>
                        <joint name="arm_right_7_joint" axis="0 1 0" range="-0.680678 0.680678" actuatorfrcrange="-8 8"/>
                        <geom class="visual" material="black" type="sphere" size="0.005"/>
                        <geom class="collision" material="black" type="sphere" size="0.005"/>
                        <geom size="0.0225 0.00785" pos="0 0 -0.051" quat="1 0 0 -1" type="cylinder" class="visual" material="white"/>
                        <geom size="0.0225 0.00785" pos="0 0 -0.051" quat="1 0 0 -1" type="cylinder" material="white" class="collision"/>
                        <geom size="0.025 0.004875" pos="0 0 -0.063725" quat="0 0 0 -1" type="cylinder" class="visual" material="black"/>
                        <geom size="0.025 0.004875" pos="0 0 -0.063725" quat="0 0 0 -1" type="cylinder" material="black" class="collision"/>
                        <geom pos="0 0 -0.092475" quat="0 0 0 -1" class="visual" material="black" type="sphere" size="0.005"/>
                        <geom pos="0 0 -0.092475" quat="0 0 0 -1" class="collision" material="black" type="sphere" size="0.005"/>
                        <body name="gripper_right_motor_double_link" pos="0 -0.02025 -0.122475" quat="0 0 0 -1">
                          <inertial pos="0.019654 0.018572 -0.011998" quat="0.434706 0.588708 -0.0217956 0.68116" mass="0.134356" diaginertia="0.000272 0.000221 8e-05"/>
                          <joint name="gripper_right_joint" axis="1 0 0" range="-0.959931 0"/>
                          <geom class="visual" material="orange" type="sphere" size="0.005"/>
                          <geom material="orange" class="collision" type="sphere" size="0.005"/>
                        </body>
                        <body name="gripper_right_inner_double_link" pos="0 -0.00525 -0.148455" quat="0 0 0 -1">
                          <inertial pos="-0.013283 0.036852 -0.023153" quat="0.312568 0.633813 0.365244 0.605953" mass="0.087986" diaginertia="0.000144 8.89999e-05 7.4e-05"/>
                          <joint name="gripper_right_inner_double_joint" axis="1 0 0" range="-1.0472 0"/>
                          <geom class="visual" material="orange" type="sphere" size="0.005"/>
                          <geom material="orange" class="collision" type="sphere" size="0.005"/>
                          <body name="gripper_right_fingertip_1_link" pos="0.032 0.04589 -0.06553">
                            <inertial pos="0 0.004604 -0.002537" quat="0.70316 -0.074603 0.074603 0.70316" mass="0.026301" diaginertia="8.99999e-06 8e-06 2e-06"/>
                            <joint name="gripper_right_fingertip_1_joint" axis="1 0 0" range="0 1.0472"/>
                            <geom class="visual" material="black" type="sphere" size="0.005"/>
                            <geom class="collision" material="black" type="sphere" size="0.005"/>
                          </body>
                          <body name="gripper_right_fingertip_2_link" pos="-0.032 0.04589 -0.06553">
                            <inertial pos="0 0.004604 -0.002537" quat="0.70316 -0.074603 0.074603 0.70316" mass="0.026301" diaginertia="8.99999e-06 8e-06 2e-06"/>
                            <joint name="gripper_right_fingertip_2_joint" axis="1 0 0" range="0 1.0472"/>
                            <geom class="visual" material="black" type="sphere" size="0.005"/>
                            <geom class="collision" material="black" type="sphere" size="0.005"/>
                            <site name="right_palm" pos="0 -0.05 0"/>
                          </body>
                        </body>
                        <body name="gripper_right_motor_single_link" pos="0 0.02025 -0.122475" quat="0 0 0 -1">
                          <inertial pos="0.025237 -0.011231 -0.008158" quat="-0.429079 0.588757 0.0530926 0.682962" mass="0.107923" diaginertia="0.000171 0.000142 5.1e-05"/>
                          <joint name="gripper_right_motor_single_joint" axis="1 0 0" range="0 1.0472"/>
                          <geom class="visual" material="orange" type="sphere" size="0.005"/>
                          <geom material="orange" class="collision" type="sphere" size="0.005"/>
                        </body>
                        <body name="gripper_right_inner_single_link" pos="0 0.00525 -0.148455" quat="0 0 0 -1">
                          <inertial pos="0 -0.034565 -0.021412" quat="0.672196 -0.216723 0.212111 0.67542" mass="0.047177" diaginertia="4.3e-05 4.2e-05 1.1e-05"/>
                          <joint name="gripper_right_inner_single_joint" axis="1 0 0" range="0 1.0472"/>
                          <geom class="visual" material="orange" type="sphere" size="0.005"/>
                          <geom material="orange" class="collision" type="sphere" size="0.005"/>
                          <body name="gripper_right_fingertip_3_link" pos="0 -0.04589 -0.06553" quat="0 0 0 1">
                            <inertial pos="0 0.004604 -0.002537" quat="0.70316 -0.074603 0.074603 0.70316" mass="0.026301" diaginertia="8.99999e-06 8e-06 2e-06"/>
                            <joint name="gripper_right_fingertip_3_joint" axis="1 0 0" range="0 1.0472"/>
                            <geom class="visual" material="black" type="sphere" size="0.005"/>
                            <geom class="collision" material="black" type="sphere" size="0.005"/>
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
      <body name="leg_left_1_link" pos="-0.02 0.085 -0.27105">
         <inertial pos="0.0847284 0.109974 0.017059" quat="0.522748 -0.852371 -0.00673577 0.012351" mass="2.23501" diaginertia="0.0105013 0.0076913 0.00473271"/>
        <joint name="leg_left_1_joint" axis="0 0 1" range="-0.349066 1.5708" actuatorfrcrange="-100 100"/>
        <geom class="visual" material="black" type="sphere" size="0.005"/>
        <geom class="collision" material="black" type="sphere" size="0.005"/>
        <body name="leg_left_2_link">
          <inertial pos="-0.00704703 0.0259266 0.00273385" quat="0.712294 0.701399 -0.00472331 -0.0255805" mass="1.49095" diaginertia="0.00497732 0.00474343 0.00189918"/>
          <joint name="leg_left_2_joint" axis="1 0 0" range="-0.5236 0.5236" actuatorfrcrange="-160 160"/>
          <geom class="visual" material="black" type="sphere" size="0.005"/>
          <geom class="collision" material="black" type="sphere" size="0.005"/>
          <body name="leg_left_3_link">
            <inertial pos="0.0058523 0.0636967 -0.183396" quat="0.995121 -0.0974306 -0.00559068 0.0145098" mass="6.23987" diaginertia="0.153409 0.140791 0.0256712"/>
            <joint name="leg_left_3_joint" axis="0 1 0" range="-2.095 0.7" actuatorfrcrange="-160 160"/>
            <geom class="visual" material="black" type="sphere" size="0.005"/>
            <geom class="collision" material="black" type="sphere" size="0.005"/>
            <body name="leg_left_4_link" pos="0 0 -0.38">
              <inertial pos="0.0131772 0.0291751 -0.115946" quat="0.999357 0.00773677 -0.0135107 0.0322952" mass="3.75995" diaginertia="0.0429266 0.0359662 0.013621"/>
              <joint name="leg_left_4_joint" axis="0 1 0" range="0 2.618" actuatorfrcrange="-400 400"/>
              <geom class="visual" material="black" type="sphere" size="0.005"/>
              <geom class="collision" material="black" type="sphere" size="0.005"/>
              <body name="leg_left_5_link" pos="0 0 -0.325">
                <inertial pos="-0.0140084 0.0418006 0.0382019" quat="0.94386 -0.249123 0.00319491 0.216924" mass="1.29096" diaginertia="0.0118206 0.010046 0.00352112"/>
                <joint name="leg_left_5_joint" axis="0 1 0" range="-1.27 0.68" actuatorfrcrange="-160 160"/>
                <geom class="visual" rgba="0.7 0.7 0.7 1" type="sphere" size="0.005"/>
                <geom rgba="0.7 0.7 0.7 1" class="collision" type="sphere" size="0.005"/>
                <body name="leg_left_6_link">
                  <inertial pos="-0.0201699 -0.000510665 -0.0602836" quat="0.343485 0.610901 0.618186 0.3559" mass="1.61177" diaginertia="0.00773279 0.006503 0.00387932"/>
                  <joint name="leg_left_6_joint" axis="1 0 0" range="-0.5236 0.5236" actuatorfrcrange="-100 100"/>
                  <geom class="visual" rgba="0.7 0.7 0.7 1" type="sphere" size="0.005"/>
                  <geom class="collision" contype="6" type="box" size=".1 .06 .006" pos="-0.005 0 -.1"/>
                  <site name="left_foot" pos="0 0 -0.1"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="leg_right_1_link" pos="-0.02 -0.085 -0.27105">
        <inertial pos="0.0847284 -0.109974 0.017059" quat="0.522748 0.852371 -0.00673577 0.012351" mass="2.23501" diaginertia="0.0105013 0.0076913 0.00473271"/>
        <joint name="leg_right_1_joint" axis="0 0 1" range="-1.5708 0.349066" actuatorfrcrange="-100 100"/>
        <geom class="visual" material="black" type="sphere" size="0.005"/>
        <geom class="collision" material="black" type="sphere" size="0.005"/>
        <body name="leg_right_2_link">
          <inertial pos="-0.00704703 -0.0259266 0.00273385" quat="0.701399 0.712294 0.0255805 0.00472331" mass="1.49095" diaginertia="0.00497732 0.00474343 0.00189918"/>
          <joint name="leg_right_2_joint" axis="1 0 0" range="-0.5236 0.5236" actuatorfrcrange="-160 160"/>
          <geom class="visual" material="black" type="sphere" size="0.005"/>
          <geom class="collision" material="black" type="sphere" size="0.005"/>
          <body name="leg_right_3_link">
            <inertial pos="0.0058523 -0.0636967 -0.183396" quat="0.995121 0.0974306 -0.00559068 -0.0145098" mass="6.23987" diaginertia="0.153409 0.140791 0.0256712"/>
            <joint name="leg_right_3_joint" axis="0 1 0" range="-2.095 0.7" actuatorfrcrange="-160 160"/>
            <geom class="visual" material="black" type="sphere" size="0.005"/>
            <geom class="collision" material="black" type="sphere" size="0.005"/>
            <body name="leg_right_4_link" pos="0 0 -0.38">
              <inertial pos="0.0131772 -0.0291751 -0.115946" quat="0.999357 -0.00773677 -0.0135107 -0.0322952" mass="3.75995" diaginertia="0.0429266 0.0359662 0.013621"/>
              <joint name="leg_right_4_joint" axis="0 1 0" range="0 2.618" actuatorfrcrange="-400 400"/>
              <geom class="visual" material="black" type="sphere" size="0.005"/>
              <geom class="collision" material="black" type="sphere" size="0.005"/>
              <body name="leg_right_5_link" pos="0 0 -0.325">
                <inertial pos="-0.0140084 -0.0418006 0.0382019" quat="0.94386 0.249123 0.00319491 -0.216924" mass="1.29096" diaginertia="0.0118206 0.010046 0.00352112"/>
                <joint name="leg_right_5_joint" axis="0 1 0" range="-1.27 0.68" actuatorfrcrange="-160 160"/>
                <geom class="visual" rgba="0.7 0.7 0.7 1" type="sphere" size="0.005"/>
                <geom rgba="0.7 0.7 0.7 1" class="collision" type="sphere" size="0.005"/>
                <body name="leg_right_6_link">
                  <inertial pos="-0.0201699 0.000510665 -0.0602836" quat="0.3559 0.618186 0.610901 0.343485" mass="1.61177" diaginertia="0.00773279 0.006503 0.00387932"/>
                  <joint name="leg_right_6_joint" axis="1 0 0" range="-0.5236 0.5236" actuatorfrcrange="-100 100"/>
                  <geom class="visual" rgba="0.7 0.7 0.7 1" type="sphere" size="0.005"/>
                  <geom class="collision" contype="6" type="box" size=".1 .06 .006" pos="-0.005 0 -.1"/>
                  <site name="right_foot" pos="0 0 -0.1"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude body1="torso_2_link" body2="base_link"/>
    <exclude body1="arm_left_7_link" body2="arm_left_4_link"/>
    <exclude body1="arm_right_7_link" body2="arm_right_4_link"/>
    <exclude body1="arm_left_7_link" body2="arm_left_6_link"/>
    <exclude body1="arm_right_7_link" body2="arm_right_6_link"/>
    <exclude body1="arm_left_7_link" body2="arm_left_5_link"/>
    <exclude body1="arm_right_7_link" body2="arm_right_5_link"/>
    <exclude body1="leg_left_3_link" body2="leg_left_4_link"/>
    <exclude body1="leg_right_3_link" body2="leg_right_4_link"/>
    <exclude body1="leg_left_3_link" body2="leg_left_2_link"/>
    <exclude body1="leg_right_3_link" body2="leg_right_2_link"/>
    <exclude body1="leg_left_3_link" body2="leg_left_1_link"/>
    <exclude body1="leg_right_3_link" body2="leg_right_1_link"/>
    <exclude body1="leg_left_3_link" body2="base_link"/>
    <exclude body1="leg_right_3_link" body2="base_link"/>
    <exclude body1="leg_left_6_link" body2="leg_left_4_link"/>
    <exclude body1="leg_right_6_link" body2="leg_right_4_link"/>
    <!-- Gripper excludes -->
    <!-- left gripper -->
    <exclude body1="arm_left_7_link" body2="gripper_left_inner_double_link"/>
    <exclude body1="leg_left_4_link" body2="gripper_left_motor_single_link"/>
    <exclude body1="arm_left_7_link" body2="gripper_left_motor_single_link"/>
    <exclude body1="arm_left_7_link" body2="gripper_left_motor_double_link"/>
    <exclude body1="arm_left_7_link" body2="gripper_left_inner_single_link"/>
    <exclude body1="gripper_left_motor_single_link" body2="gripper_left_motor_double_link"/>
    <exclude body1="gripper_left_motor_single_link" body2="gripper_left_inner_double_link"/>
    <exclude body1="gripper_left_motor_single_link" body2="gripper_left_inner_single_link"/>
    <exclude body1="gripper_left_motor_double_link" body2="gripper_left_inner_single_link"/>
    <exclude body1="gripper_left_motor_double_link" body2="gripper_left_inner_double_link"/>
    <exclude body1="gripper_left_motor_double_link" body2="gripper_left_fingertip_2_link"/>
    <exclude body1="gripper_left_motor_single_link" body2="gripper_left_fingertip_3_link"/>
    <exclude body1="gripper_left_fingertip_3_link" body2="gripper_left_fingertip_2_link"/>
    <exclude body1="gripper_left_fingertip_2_link" body2="gripper_left_fingertip_1_link"/>
    <exclude body1="gripper_left_fingertip_3_link" body2="gripper_left_fingertip_1_link"/>
    <!-- right gripper -->
    <exclude body1="arm_right_7_link" body2="gripper_right_inner_double_link"/>
    <exclude body1="leg_right_4_link" body2="gripper_right_motor_single_link"/>
    <exclude body1="arm_right_7_link" body2="gripper_right_motor_single_link"/>
    <exclude body1="arm_right_7_link" body2="gripper_right_motor_double_link"/>
    <exclude body1="arm_right_7_link" body2="gripper_right_inner_single_link"/>
    <exclude body1="gripper_right_motor_single_link" body2="gripper_right_motor_double_link"/>
    <exclude body1="gripper_right_motor_single_link" body2="gripper_right_inner_double_link"/>
    <exclude body1="gripper_right_motor_single_link" body2="gripper_right_inner_single_link"/>
    <exclude body1="gripper_right_motor_double_link" body2="gripper_right_inner_single_link"/>
    <exclude body1="gripper_right_motor_double_link" body2="gripper_right_inner_double_link"/>
    <exclude body1="gripper_right_motor_double_link" body2="gripper_right_fingertip_2_link"/>
    <exclude body1="gripper_right_motor_single_link" body2="gripper_right_fingertip_3_link"/>
    <exclude body1="gripper_right_fingertip_3_link" body2="gripper_right_fingertip_2_link"/>
    <exclude body1="gripper_right_fingertip_2_link" body2="gripper_right_fingertip_1_link"/>
    <exclude body1="gripper_right_fingertip_3_link" body2="gripper_right_fingertip_1_link"/>
  </contact>

  <equality>
    <!-- Joint constraints for left gripper -->
    <joint joint1="gripper_left_motor_single_joint" joint2="gripper_left_joint" solref="0.01 1" polycoef="0 -1 0 0 0"/>
    <joint joint1="gripper_left_joint" joint2="gripper_left_inner_double_joint" solref="0.01 1" polycoef="0 1 0 0 0"/>
    <joint joint1="gripper_left_inner_single_joint" joint2="gripper_left_inner_double_joint" solref="0.01 1" polycoef="0 -1 0 0 0"/>
    <!-- Joint constraints for right gripper -->
    <joint joint1="gripper_right_motor_single_joint" joint2="gripper_right_joint" solref="0.01 1" polycoef="0 -1 0 0 0"/>
    <joint joint1="gripper_right_joint" joint2="gripper_right_inner_double_joint" solref="0.01 1" polycoef="0 1 0 0 0"/>
    <joint joint1="gripper_right_inner_single_joint" joint2="gripper_right_inner_double_joint" solref="0.01 1" polycoef="0 -1 0 0 0"/>
  </equality>
</mujoco>