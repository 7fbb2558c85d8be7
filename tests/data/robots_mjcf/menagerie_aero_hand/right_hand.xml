<mujoco model="Tetheria_Aero_Hand_Open_RightHand">
  <compiler angle="radian" meshdir="assets/"/>

  <option timestep="0.01" integrator="Euler" iterations="5" ls_iterations="8">
    <flag eulerdamp="disable"/>
  </option>

  <custom>
    <numeric data="30" name="max_contact_points"/>
    <numeric data="12" name="max_geom_pairs"/>
  </custom>

  <asset>
    <material name="black" rgba="0.2 0.2 0.2 1"/>
    <material name="gray" rgba="0.5 0.5 0.5 1"/>
    <material name="white" rgba="0.7 0.7 0.7 1"/>

    </asset>


  <default>
    <default class="tetheria_rh">
      <geom group="3" friction="0.2" solref="0.02 1.5" solimp="0.9 0.99 0.001"/>
      <default class="visual">
        <geom group="2" type="sphere" contype="0" conaffinity="0" density="0" material="white" size="0.005"/>
      </default>
      <default class="tip">
        <geom size="0.01 0.012 0.016" pos="-0.0012969 -0.0335524 0.0145207" quat="0.703552 0.709596 -0.0292107 -0.0252203" type="box" friction="0.7 0.05 0.0002" rgba=".5 .5 .5 .3"/>
      </default>
      <default class="thumb_tip">
        <geom size="0.01 0.012 0.016" pos="-0.00127744 -0.0455619 -0.0144774" quat="0.708101 0.705072 -0.0294902 -0.024426" type="box" friction="0.7 0.05 0.0002" rgba=".5 .5 .5 .3"/>
      </default>

      <!-- armature = rotor inertia * gear ratio^2 = 0.371* 1e-7 * 205*205 = 0.001559127 -->
      <joint axis="0 0 -1" damping="0.02" armature="0.001559127" frictionloss="0.02"/>

      <default class="rot">
        <joint range="0 1.5708" damping="0.1"/>
        <position ctrlrange="-0.1 1.58"/>
      </default>
      <default class="pip">
        <joint range="0 1.5708" damping="0.05"/>
        <position ctrlrange="-0.1 1.58"/>
      </default>
      <default class="dip">
        <joint range="0 1.5708" damping="0.05"/>
        <position ctrlrange="-0.1 1.58"/>
      </default>
      <default class="thumb_cmc">
        <joint range="0 1.7453"/>
        <position ctrlrange="-0.1 1.75"/>
      </default>
      <default class="thumb_axl">
        <joint range="0 1.4"/>
        <position ctrlrange="-0.1 1.5"/>
      </default>
      <default class="thumb_mcp">
        <joint range="0 1.2217"/>
        <position ctrlrange="-0.1 1.3"/>
      </default>
      <default class="thumb_ipl">
        <joint range="0 1.2217"/>
        <position ctrlrange="-0.1 1.3"/>
      </default>

      <!-- spring tendon -->
      <default class="cmc_spring">
        <tendon stiffness="1897" springlength="0.013" width="0.001" rgba="0 0.5 0.5 1" group="2"/>
      </default>

      <default class="distal_spring">
        <tendon stiffness="4000" springlength="0.021336" width="0.001" rgba="0.5 0.5 0 1" group="2"/>
      </default>

      <default class="mcp_spring">
        <tendon stiffness="352" springlength="0.011376" width="0.001" rgba="0 0.5 0.5 1" group="2"/>
      </default>

      <default class="mcp_tendon">
        <tendon width="0.001" rgba="1 0 0 1" group="2"/>
      </default>

      <default class="flex_tendon">
        <tendon width="0.001" rgba="0 0 1 1" group="2"/>
      </default>

    </default>
  </default>

  <contact>
    <!-- filter the palm from all other finger bodies except the tips -->
    <exclude body1="palm" body2="right_t_link"/>
    <exclude body1="palm" body2="right_index_f_link"/>
    <exclude body1="palm" body2="right_middle_f_link"/>
    <exclude body1="palm" body2="right_ring_f_link"/>
    <exclude body1="palm" body2="right_pinky_f_link"/>

    <exclude body1="palm" body2="right_thumb_mcp_link"/>
    <exclude body1="palm" body2="right_index_proximal_link"/>
    <exclude body1="palm" body2="right_middle_proximal_link"/>
    <exclude body1="palm" body2="right_ring_proximal_link"/>
    <exclude body1="palm" body2="right_pinky_proximal_link"/>

    <exclude body1="palm" body2="right_thumb_proximal_link"/>
    <exclude body1="palm" body2="right_index_middle_link"/>
    <exclude body1="palm" body2="right_middle_middle_link"/>
    <exclude body1="palm" body2="right_ring_middle_link"/>
    <exclude body1="palm" body2="right_pinky_middle_link"/>

    <!-- filter the mount from all finger bodies except the tips -->

    <exclude body1="tetheria_mount" body2="palm"/>

    <exclude body1="tetheria_mount" body2="right_t_link"/>
    <exclude body1="tetheria_mount" body2="right_index_f_link"/>
    <exclude body1="tetheria_mount" body2="right_middle_f_link"/>
    <exclude body1="tetheria_mount" body2="right_ring_f_link"/>
    <exclude body1="tetheria_mount" body2="right_pinky_f_link"/>

    <exclude body1="tetheria_mount" body2="right_thumb_mcp_link"/>
    <exclude body1="tetheria_mount" body2="right_index_proximal_link"/>
    <exclude body1="tetheria_mount" body2="right_middle_proximal_link"/>
    <exclude body1="tetheria_mount" body2="right_ring_proximal_link"/>
    <exclude body1="tetheria_mount" body2="right_pinky_proximal_link"/>

    <exclude body1="tetheria_mount" body2="right_thumb_proximal_link"/>
    <exclude body1="tetheria_mount" body2="right_index_middle_link"/>
    <exclude body1="tetheria_mount" body2="right_middle_middle_link"/>
    <exclude body1="tetheria_mount" body2="right_ring_middle_link"/>
    <exclude body1="tetheria_mount" body2="right_pinky_middle_link"/>

    <exclude body1="tetheria_mount" body2="right_thumb_distal_link"/>
    <exclude body1="tetheria_mount" body2="right_index_distal_link"/>
    <exclude body1="tetheria_mount" body2="right_middle_distal_link"/>
    <exclude body1="tetheria_mount" body2="right_ring_distal_link"/>
    <exclude body1="tetheria_mount" body2="right_pinky_distal_link"/>

    <!-- none of the base fingertip geoms can touch each other -->
    <exclude body1="right_t_link" body2="right_index_f_link"/>
    <exclude body1="right_t_link" body2="right_middle_f_link"/>
    <exclude body1="right_t_link" body2="right_ring_f_link"/>
    <exclude body1="right_t_link" body2="right_pinky_f_link"/>

    <exclude body1="right_index_f_link" body2="right_middle_f_link"/>
    <exclude body1="right_index_f_link" body2="right_ring_f_link"/>
    <exclude body1="right_index_f_link" body2="right_pinky_f_link"/>

    <exclude body1="right_middle_f_link" body2="right_ring_f_link"/>
    <exclude body1="right_middle_f_link" body2="right_pinky_f_link"/>

    <exclude body1="right_ring_f_link" body2="right_pinky_f_link"/>

  </contact>


  <worldbody>
    <light name="spotlight" mode="targetbodycom" target="palm" pos="3 0 4"/>
    <body name="tetheria_mount" pos="0 0 -0.03" quat="1 0 0 0" childclass="tetheria_rh">
      <geom name="tetheria_mount_visual" pos="0.04 0.01 -0.012" quat="0.4085 -0.5730 0.5730 -0.4085" class="visual" type="sphere" size="0.005"/>
      <geom name="tetheria_mount_collision_0" size="0.002 0.025 0.005" pos="0.0405 0.02 0.009" quat="0.57346234 0 0.81923192 0" type="box"/>
      <geom name="tetheria_mount_collision_1" size="0.005 0.010 0.005" pos="0.045 0.053 0.002" quat="0.4987168 0.64994038 -0.34910175 0.45495826" type="box"/>
      <site name="grasp_site" pos="0.11 0.0 0.03" group="4"/>
      <body name="palm" pos="0.04 0.01 -0.015" quat="0.4056 -0.5792 0.5792 -0.4056">
        <geom type="sphere" class="visual" size="0.005"/>
        <geom name="palm_collision_1" size="0.006 0.006 0.006" pos="0.031 -0.0045 0.096" quat="-0.5 -0.5 -0.5 0.5" type="box"/>
        <site name="palm_collision_1" pos="0.031 -0.0170 0.076" group="3" size="0.0001"/>
        <geom name="palm_collision_2" size="0.006 0.006 0.006" pos="0.009 -0.0045 0.096" quat="-0.5 -0.5 -0.5 0.5" type="box"/>
        <site name="palm_collision_2" pos="0.009 -0.0170 0.076" group="3" size="0.0001"/>
        <geom name="palm_collision_3" size="0.006 0.006 0.006" pos="-0.014 -0.0045 0.096" quat="-0.5 -0.5 -0.5 0.5" type="box"/>
        <site name="palm_collision_3" pos="-0.014 -0.0170 0.076" group="3" size="0.0001"/>
        <geom name="palm_collision_4" size="0.006 0.006 0.006" pos="-0.036 -0.0045 0.081" quat="-0.5 -0.5 -0.5 0.5" type="box"/>
        <site name="palm_collision_4" pos="-0.036 -0.0170 0.061" group="3" size="0.0001"/>

        <geom name="palm_collision_5" size="0.029 0.01 0.023" pos="-0.028 -0.0015 0.034" quat="0.420605 -0.420605 -0.568411 -0.568411" type="box" group="3"/>
        <geom name="palm_collision_6" size="0.016 0.044 0.015" pos="0.0 0.007 0.07" quat="-0.5 -0.5 -0.5 0.5" type="box" group="3"/>
        <geom name="palm_collision_7" size="0.0071 0.042 0.013" pos="0.002 -0.014 0.0745" quat="0.700443 -0.092458 -0.092458 -0.700443" type="box" group="3"/>
        <geom name="palm_collision_8" size="0.012 0.042 0.023" pos="0.002 -0.0015 0.052" quat="-0.5 -0.5 -0.5 0.5" type="box" group="3"/>
        <geom name="palm_collision_9" size="0.022 0.020 0.023" pos="-0.003 -0.0015 0.022" quat="-0.5 -0.5 -0.5 0.5" type="box" group="3"/>
        <geom name="palm_collision_10" size="0.002 0.018 0.017" pos="0.041 0.004 0.002" quat="-0.5 -0.5 -0.5 0.5" type="box" group="3"/>
        <geom name="palm_collision_11" size="0.022 0.028 0.002" pos="0.047 0.02 0.022" quat="-0.5 -0.5 -0.5 0.5" type="box" group="3"/>


        <body name="right_index_f_link" pos="0.031448 -0.004172 0.10003" quat="0.999505 0.000456857 0.026173 -0.0174466">
          <inertial pos="0 0 0.0017" mass="0.000169697" diaginertia="1.29009e-09 1.29009e-09 7.6801e-10"/>
          <geom type="sphere" class="visual" size="0.005"/>

          <!-- Spring 1 first link part -->
          <site name="if_f_spring1_s1" pos="0 0.005 0.0" group="4" size="0.0005"/>
          <geom name="if_f_spring1_g0" rgba="0 1 0 1" size="0.003 0.005" pos="0 0 0.0029" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>

          <body name="right_index_proximal_link" pos="0 0 0.0034">
            <inertial pos="-6.14568e-08 -0.00357858 0.0205176" quat="0.706858 0.0179374 -0.0179385 0.7069" mass="0.00600337" diaginertia="8.89988e-07 8.65278e-07 2.05352e-07"/>
            <joint name="right_index_mcp_flex" pos="0 0 0" axis="1 0 0" range="0 1.5708" class="rot"/>
            <geom type="sphere" class="visual" size="0.005"/>
            <geom size="0.006 0.006 0.013" pos="0 -0.003 0.019" type="box"/>

            <!-- Tendon 0 proximal part -->
            <site name="if_proximal_tendon0_s0" pos="0 -0.0110 0.0095" group="4" size="0.0001"/>
            <geom name="if_proximal_tendon0_g0" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.0075 0.0095" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="if_proximal_tendon0_s1" pos="0 -0.0063 0.0135" group="4" size="0.0001"/>
            <geom name="if_proximal_tendon2" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.0057 0.0173" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="if_proximal_tendon0_s2" pos="0 -0.0022 0.0173" group="4" size="0.0001"/>
            <geom name="if_proximal_tendon3" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.0057 0.0323" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="if_proximal_tendon0_s3" pos="0 -0.0025 0.03" group="4" size="0.0001"/>
            <site name="if_proximal_tendon0_s4" pos="0 -0.0025 0.0333" group="4" size="0.0001"/>

            <!-- Tendon 1 proximal part -->
            <geom name="if_proximal_tendon1_g0" rgba="0 1 0 1" size="0.003 0.005" pos="0 -0.0018 0.043" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="if_proximal_tendon1_s0" pos="0 -0.0048 0.040" group="4" size="0.0001"/>
            <site name="if_proximal_tendon1_s1" pos="0 0.0012 0.035" group="4" size="0.0001"/>

            <!-- Spring 0 proximal part -->
            <site name="if_proximal_spring0_s0" pos="0 0.0012 0.011" group="4" size="0.0005"/>
            <site name="if_proximal_spring0_s1" pos="0 0.0012 0.04" group="4" size="0.0005"/>

            <!-- Spring 1 proximal part -->
            <site name="if_proximal_spring1_s0" pos="0 0.003 0.004" group="4" size="0.0005"/>

            <body name="right_index_middle_link" pos="0 -0.0014554 0.043" quat="0.999962 0.00872639 0 0">
              <inertial pos="2.38785e-08 -0.00110516 0.00939619" quat="0.706833 -0.0191908 0.0192032 0.70686" mass="0.0023759" diaginertia="1.62521e-07 1.35575e-07 7.42871e-08"/>
              <joint name="right_index_pip" pos="0 0 0" axis="1 0 0" range="0 1.5708" class="pip"/>
              <geom type="sphere" class="visual" size="0.005"/>
              <geom size="0.006 0.005 0.010" pos="0 -0.001 0.006" type="box"/>

              <!-- Spring 0 middle part -->
              <site name="if_middle_spring0_s0" pos="0 0.004 0.003" group="4" size="0.0005"/>

              <body name="right_index_distal_link" pos="0 0.00036966 0.021997" quat="1 0.00052935 0 0">
                <inertial pos="-0.00184412 0.000358323 0.0107277" quat="0.696253 -0.184428 0.0500635 0.69189" mass="0.00309312" diaginertia="1.89064e-07 1.75544e-07 6.39413e-08"/>
                <joint name="right_index_dip" pos="0 0 0" axis="1 0 0" range="0 1.5708" class="dip"/>
                <geom type="sphere" class="visual" size="0.005"/>
                <geom pos="0 0.0033789 0.024944" quat="0.999999 -0.0015829 0 0" type="sphere" class="visual" size="0.005"/>
                <geom name="if_tip" size="0.005 0.005 0.01" pos="0 -0.003 0.014" type="box"/>
                <site name="if_tip" pos="0 -0.003 0.023" group="4"/>

                <!-- Tendon 0 distal part -->
                <site name="if_dip_tendon0_s0" pos="0 -0.0086 0.003" group="4" size="0.0001"/>
                <geom name="if_dip_tendon0_g0" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.006 0.002" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
                <site name="if_dip_tendon0_s2" pos="0 -0.0015 0.0075" group="4" size="0.0001"/>

                <!-- Tendon 1 distal part -->
                <site name="if_dip_tendon1_s0" pos="0 0.0025 0.015" group="4" size="0.0001"/>
                <geom name="if_dip_tendon1_g0" rgba="0 1 0 1" size="0.0025 0.005" pos="0 0 0" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
                <site name="if_dip_tendon1_s1" pos="0 0.0025 -0.002" group="4" size="0.0001"/>
              </body>
            </body>
          </body>
        </body>

        <body name="right_middle_f_link" pos="0.0085 -0.003 0.10061">
          <inertial pos="0 0 0.0017" mass="0.000169697" diaginertia="1.29009e-09 1.29009e-09 7.6801e-10"/>
          <geom type="sphere" class="visual" size="0.005"/>

          <!-- Spring 1 first link part -->
          <site name="mf_f_spring1_s1" pos="0 0.005 0.0" group="4" size="0.0005"/>
          <geom name="mf_f_spring1_g0" rgba="0 1 0 1" size="0.003 0.005" pos="0 0 0.0029" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
          <body name="right_middle_proximal_link" pos="0 0 0.0034">
            <inertial pos="-5.79907e-08 -0.00357858 0.0205176" quat="0.706861 0.0179374 -0.0179384 0.706897" mass="0.00600338" diaginertia="8.89988e-07 8.65279e-07 2.05352e-07"/>
            <joint name="right_middle_mcp_flex" pos="0 0 0" axis="1 0 0" range="0 1.5708" class="rot"/>
            <geom type="sphere" class="visual" size="0.005"/>
            <geom size="0.006 0.006 0.013" pos="0 -0.003 0.019" type="box"/>

            <!-- Tendon 0 proximal part -->
            <site name="mf_proximal_tendon0_s0" pos="0 -0.0110 0.0125" group="4" size="0.0001"/>
            <geom name="mf_proximal_tendon0_g0" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.0075 0.0095" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="mf_proximal_tendon0_s1" pos="0 -0.0063 0.0135" group="4" size="0.0001"/>
            <geom name="mf_proximal_tendon2" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.0057 0.0173" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="mf_proximal_tendon0_s2" pos="0 -0.0022 0.0173" group="4" size="0.0001"/>
            <geom name="mf_proximal_tendon3" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.0057 0.0323" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="mf_proximal_tendon0_s3" pos="0 -0.0025 0.0333" group="4" size="0.0001"/>
            <site name="mf_proximal_tendon0_s4" pos="0 -0.0025 0.0333" group="4" size="0.0001"/>
            <!-- Tendon 1 proximal part -->
            <geom name="mf_proximal_tendon1_g0" rgba="0 1 0 1" size="0.003 0.005" pos="0 -0.0018 0.043" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="mf_proximal_tendon1_s0" pos="0 -0.0048 0.040" group="4" size="0.0001"/>
            <site name="mf_proximal_tendon1_s1" pos="0 0.0012 0.035" group="4" size="0.0001"/>

            <!-- Spring 0 proximal part -->
            <site name="mf_proximal_spring0_s0" pos="0 0.0012 0.011" group="4" size="0.0005"/>
            <site name="mf_proximal_spring0_s1" pos="0 0.0012 0.04" group="4" size="0.0005"/>

            <!-- Spring 1 proximal part -->
            <site name="mf_proximal_spring1_s0" pos="0 0.003 0.004" group="4" size="0.0005"/>
            <body name="right_middle_middle_link" pos="0 -0.0014554 0.043" quat="0.999962 0.00872639 0 0">
              <inertial pos="9.42153e-09 -0.00110516 0.00939618" quat="0.706832 -0.0191899 0.0192034 0.706861" mass="0.0023759" diaginertia="1.62521e-07 1.35575e-07 7.42872e-08"/>
              <joint name="right_middle_pip" pos="0 0 0" axis="1 0 0" range="0 1.5708" class="pip"/>
              <geom type="sphere" class="visual" size="0.005"/>
              <geom size="0.006 0.005 0.010" pos="0 -0.001 0.006" type="box"/>

              <!-- Spring 0 middle part -->
              <site name="mf_middle_spring0_s0" pos="0 0.004 0.003" group="4" size="0.0005"/>

              <body name="right_middle_distal_link" pos="0 0.00036966 0.021997" quat="1 0.00052935 0 0">
                <inertial pos="-0.00184407 0.000358307 0.0107282" quat="0.696243 -0.184422 0.0500631 0.691902" mass="0.00309312" diaginertia="1.89075e-07 1.75556e-07 6.39407e-08"/>
                <joint name="right_middle_dip" pos="0 0 0" axis="1 0 0" range="0 1.5708" class="dip"/>
                <geom type="sphere" class="visual" size="0.005"/>
                <geom pos="0 0.0033789 0.024944" quat="0.999999 -0.0015829 0 0" type="sphere" class="visual" size="0.005"/>
                <geom name="mf_tip" size="0.005 0.005 0.01" pos="0 -0.003 0.014" type="box"/>
                <site name="mf_tip" pos="0 -0.003 0.023" group="4"/>

                <!-- Tendon 0 distal part -->
                <site name="mf_dip_tendon0_s0" pos="0 -0.0086 0.003" group="4" size="0.0001"/>
                <geom name="mf_dip_tendon0_g0" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.006 0.002" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
                <site name="mf_dip_tendon0_s2" pos="0 -0.0015 0.0075" group="4" size="0.0001"/>

                <!-- Tendon 1 distal part -->
                <site name="mf_dip_tendon1_s0" pos="0 0.0025 0.015" group="4" size="0.0001"/>
                <geom name="mf_dip_tendon1_g0" rgba="0 1 0 1" size="0.0025 0.005" pos="0 0 0" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
                <site name="mf_dip_tendon1_s1" pos="0 0.0025 -0.002" group="4" size="0.0001"/>
              </body>
            </body>
          </body>
        </body>

        <body name="right_ring_f_link" pos="-0.014448 -0.004172 0.10003" quat="0.999505 0.000456857 -0.026173 0.0174466">
          <inertial pos="0 0 0.0017" mass="0.000169697" diaginertia="1.29009e-09 1.29009e-09 7.6801e-10"/>
          <geom type="sphere" class="visual" size="0.005"/>

          <!-- Spring 1 first link part -->
          <site name="rf_f_spring1_s1" pos="0 0.005 0.0" group="4" size="0.0005"/>
          <geom name="rf_f_spring1_g0" rgba="0 1 0 1" size="0.003 0.005" pos="0 0 0.0029" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
          <body name="right_ring_proximal_link" pos="0 0 0.0034">
            <inertial pos="-4.27735e-08 -0.00357857 0.0205176" quat="0.706879 0.0179383 -0.0179383 0.706879" mass="0.00600337" diaginertia="8.89987e-07 8.65277e-07 2.05351e-07"/>
            <joint name="right_ring_mcp_flex" pos="0 0 0" axis="1 0 0" range="0 1.5708" class="rot"/>
            <geom type="sphere" class="visual" size="0.005"/>
            <geom size="0.006 0.006 0.013" pos="0 -0.003 0.019" type="box"/>

            <!-- Tendon 0 proximal part -->
            <site name="rf_proximal_tendon0_s0" pos="0 -0.0110 0.0095" group="4" size="0.0001"/>
            <geom name="rf_proximal_tendon0_g0" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.0075 0.0095" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="rf_proximal_tendon0_s1" pos="0 -0.0063 0.0135" group="4" size="0.0001"/>
            <geom name="rf_proximal_tendon2" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.0057 0.0173" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="rf_proximal_tendon0_s2" pos="0 -0.0022 0.0173" group="4" size="0.0001"/>
            <geom name="rf_proximal_tendon3" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.0057 0.0323" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="rf_proximal_tendon0_s3" pos="0 -0.0025 0.0333" group="4" size="0.0001"/>
            <site name="rf_proximal_tendon0_s4" pos="0 -0.0025 0.0333" group="4" size="0.0001"/>

            <!-- Tendon 1 proximal part -->
            <geom name="rf_proximal_tendon1_g0" rgba="0 1 0 1" size="0.003 0.005" pos="0 -0.0018 0.043" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="rf_proximal_tendon1_s0" pos="0 -0.0048 0.040" group="4" size="0.0001"/>
            <site name="rf_proximal_tendon1_s1" pos="0 0.0012 0.035" group="4" size="0.0001"/>

            <!-- Spring 0 proximal part -->
            <site name="rf_proximal_spring0_s0" pos="0 0.0012 0.011" group="4" size="0.0005"/>
            <site name="rf_proximal_spring0_s1" pos="0 0.0012 0.04" group="4" size="0.0005"/>

            <!-- Spring 1 proximal part -->
            <site name="rf_proximal_spring1_s0" pos="0 0.003 0.004" group="4" size="0.0005"/>

            <body name="right_ring_middle_link" pos="0 -0.0014554 0.043" quat="0.999962 0.00872639 0 0">
              <inertial pos="5.2917e-09 -0.00110519 0.0093962" quat="0.706846 -0.0191893 0.019202 0.706846" mass="0.00237591" diaginertia="1.62521e-07 1.35575e-07 7.42877e-08"/>
              <joint name="right_ring_pip" pos="0 0 0" axis="1 0 0" range="0 1.5708" class="pip"/>
              <geom type="sphere" class="visual" size="0.005"/>
              <geom size="0.006 0.005 0.010" pos="0 -0.001 0.006" type="box"/>

              <!-- Spring 0 middle part -->
              <site name="rf_middle_spring0_s0" pos="0 0.004 0.003" group="4" size="0.0005"/>

              <body name="right_ring_distal_link" pos="0 0.00036966 0.021997" quat="1 0.00052935 0 0">
                <inertial pos="-0.00184407 0.000358289 0.0107282" quat="0.696244 -0.184422 0.050064 0.691901" mass="0.00309314" diaginertia="1.89076e-07 1.75558e-07 6.39409e-08"/>
                <joint name="right_ring_dip" pos="0 0 0" axis="1 0 0" range="0 1.5708" class="dip"/>
                <geom type="sphere" class="visual" size="0.005"/>
                <geom pos="0 0.0033789 0.024944" quat="0.999999 -0.0015829 0 0" type="sphere" class="visual" size="0.005"/>
                <geom name="rf_tip" size="0.005 0.005 0.01" pos="0 -0.003 0.014" type="box"/>
                <site name="rf_tip" pos="0 -0.003 0.023" group="4"/>

                <!-- Tendon 0 distal part -->
                <site name="rf_dip_tendon0_s0" pos="0 -0.0086 0.003" group="4" size="0.0001"/>
                <geom name="rf_dip_tendon0_g0" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.006 0.002" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
                <site name="rf_dip_tendon0_s2" pos="0 -0.0015 0.0075" group="4" size="0.0001"/>

                <!-- Tendon 1 distal part -->
                <site name="rf_dip_tendon1_s0" pos="0 0.0025 0.015" group="4" size="0.0001"/>
                <geom name="rf_dip_tendon1_g0" rgba="0 1 0 1" size="0.0025 0.005" pos="0 0 0" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
                <site name="rf_dip_tendon1_s1" pos="0 0.0025 -0.002" group="4" size="0.0001"/>
              </body>
            </body>
          </body>
        </body>

        <body name="right_pinky_f_link" pos="-0.036912 -0.0066167 0.087021" quat="0.998019 0.00182998 -0.0523041 0.034918">
          <inertial pos="0 0 0.0017" mass="0.000169697" diaginertia="1.29009e-09 1.29009e-09 7.6801e-10"/>
          <geom type="sphere" class="visual" size="0.005"/>

          <!-- Spring 1 first link part -->
          <site name="pf_f_spring1_s1" pos="0 0.005 0.0" group="4" size="0.0001"/>
          <geom name="pf_f_spring1_g0" rgba="0 1 0 1" size="0.003 0.005" pos="0 0 0.0029" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
          <body name="right_pinky_proximal_link" pos="0 0 0.0034">
            <inertial pos="-4.24866e-08 -0.00357857 0.0205176" quat="0.706879 0.0179383 -0.0179383 0.706879" mass="0.00600337" diaginertia="8.89987e-07 8.65277e-07 2.05351e-07"/>
            <joint name="right_pinky_mcp_flex" pos="0 0 0" axis="1 0 0" range="0 1.5708" class="rot"/>
            <geom type="sphere" class="visual" size="0.005"/>
            <geom size="0.006 0.006 0.013" pos="0 -0.003 0.019" type="box"/>

            <!-- Tendon 0 proximal part -->
            <site name="pf_proximal_tendon0_s0" pos="0 -0.0110 0.0095" group="4" size="0.0001"/>
            <geom name="pf_proximal_tendon0_g0" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.0075 0.0095" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="pf_proximal_tendon0_s1" pos="0 -0.0063 0.0135" group="4" size="0.0001"/>
            <geom name="pf_proximal_tendon2" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.0057 0.0173" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="pf_proximal_tendon0_s2" pos="0 -0.0022 0.0173" group="4" size="0.0001"/>
            <geom name="pf_proximal_tendon3" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.0057 0.0323" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="pf_proximal_tendon0_s3" pos="0 -0.0025 0.0333" group="4" size="0.0001"/>
            <site name="pf_proximal_tendon0_s4" pos="0 -0.0025 0.0333" group="4" size="0.0001"/>

            <!-- Tendon 1 proximal part -->
            <geom name="pf_proximal_tendon1_g0" rgba="0 1 0 1" size="0.003 0.005" pos="0 -0.0018 0.043" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="pf_proximal_tendon1_s0" pos="0 -0.0048 0.040" group="4" size="0.0001"/>
            <site name="pf_proximal_tendon1_s1" pos="0 0.0012 0.035" group="4" size="0.0001"/>

            <!-- Spring 0 proximal part -->
            <site name="pf_proximal_spring0_s0" pos="0 0.0012 0.011" group="4" size="0.0005"/>
            <site name="pf_proximal_spring0_s1" pos="0 0.0012 0.04" group="4" size="0.0005"/>

            <!-- Spring 1 proximal part -->
            <site name="pf_proximal_spring1_s0" pos="0 0.003 0.004" group="4" size="0.0005"/>

            <body name="right_pinky_middle_link" pos="0 -0.0014554 0.043" quat="0.999962 0.00872639 0 0">
              <inertial pos="1.1729e-08 -0.00110519 0.0093962" quat="0.706846 -0.0191898 0.019202 0.706846" mass="0.00237591" diaginertia="1.6252e-07 1.35575e-07 7.42876e-08"/>
              <joint name="right_pinky_pip" pos="0 0 0" axis="1 0 0" range="0 1.5708" class="pip"/>
              <geom type="sphere" class="visual" size="0.005"/>
              <geom size="0.006 0.005 0.010" pos="0 -0.001 0.006" type="box"/>

              <!-- Spring 0 middle part -->
              <site name="pf_middle_spring0_s0" pos="0 0.004 0.003" group="4" size="0.0005"/>
              <body name="right_pinky_distal_link" pos="0 0.00036966 0.021997" quat="1 0.00052935 0 0">
                <inertial pos="-0.00184407 0.000358264 0.0107282" quat="0.696242 -0.184421 0.0500633 0.691903" mass="0.00309314" diaginertia="1.89076e-07 1.75557e-07 6.3941e-08"/>
                <joint name="right_pinky_dip" pos="0 0 0" axis="1 0 0" range="0 1.5708" class="dip"/>
                <geom type="sphere" class="visual" size="0.005"/>
                <geom pos="0 0.0033789 0.024944" quat="0.999999 -0.0015829 0 0" type="sphere" class="visual" size="0.005"/>
                <geom name="pf_tip" size="0.005 0.005 0.01" pos="0 -0.003 0.014" type="box"/>
                <site name="pf_tip" pos="0 -0.003 0.023" group="4"/>

                <!-- Tendon 0 distal part -->
                <site name="pf_dip_tendon0_s0" pos="0 -0.0086 0.003" group="4" size="0.002"/>
                <geom name="pf_dip_tendon0_g0" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.006 0.002" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
                <site name="pf_dip_tendon0_s2" pos="0 -0.0015 0.0075" group="4" size="0.0001"/>

                <!-- Tendon 1 distal part -->
                <site name="pf_dip_tendon1_s0" pos="0 0.0025 0.015" group="4" size="0.0001"/>
                <geom name="pf_dip_tendon1_g0" rgba="0 1 0 1" size="0.0025 0.005" pos="0 0 0" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
                <site name="pf_dip_tendon1_s1" pos="0 0.0025 -0.002" group="4" size="0.0001"/>
              </body>
            </body>
          </body>
        </body>

        <body name="right_t_link" pos="0.026317 -0.0175 0.02956" quat="0.579233 -0.40557 0.405572 -0.579235">
          <inertial pos="-0.000792597 0.00920489 0.00837042" quat="0.968785 -0.231969 -0.0564922 0.066746" mass="0.00893482" diaginertia="1.11708e-06 8.42419e-07 4.36164e-07"/>
          <joint name="right_thumb_cmc_abd" pos="0 0 0" axis="0 1 0" range="0 1.7453" class="thumb_cmc"/>
          <geom type="sphere" class="visual" size="0.005"/>
          <geom name="th_mp_collision" size="0.015 0.008 0.008" pos="-0.01 0.015 0.005" type="box"/>

          <!-- Tendon 0 first link part -->
          <site name="th_t_tendon0_s0" pos="0 0.0018 -0.0030" group="4" size="0.0001"/>
          <geom name="th_t_tendon0_g0" rgba="0 1 0 1" size="0.0025 0.0012" pos="0 0.0018 0" quat="0.707 -0.707 0 0" type="cylinder" class="visual" group="2"/>
          <site name="th_t_tendon0_s1" pos="0.00185 0.0018 0.00275" group="4" size="0.0001"/>
          <geom name="th_t_tendon0_g1" rgba="0 1 0 1" size="0.0025 0.0012" pos="0.0037 0.0018 0.0055" quat="0.707 -0.707 0 0" type="cylinder" class="visual" group="2"/>
          <site name="th_t_tendon0_s2" pos="0.00185 0.0018 0.0083" group="4" size="0.0001"/>
          <geom name="th_t_tendon0_g2" rgba="0 1 0 1" size="0.0017 0.0015" pos="0.001 0.0004 0.0108" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
          <site name="th_t_tendon0_s3" pos="0.00185 0.0018 0.0125" group="4" size="0.0001"/>

          <!-- Tendon 1 first link part -->
          <site name="th_t_tendon1_s0" pos="0 0.0145 -0.0030" group="4" size="0.0001"/>
          <geom name="th_t_tendon1_g0" rgba="0 1 0 1" size="0.0025 0.0012" pos="0 0.0145 0" quat="0.707 -0.707 0 0" type="cylinder" class="visual" group="2"/>
          <site name="th_t_tendon1_s1" pos="0.00085 0.0145 0.00345" group="4" size="0.0001"/>
          <geom name="th_t_tendon1_g1" rgba="0 1 0 1" size="0.0025 0.0012" pos="0.0017 0.0145 0.0069" quat="0.707 -0.707 0 0" type="cylinder" class="visual" group="2"/>
          <site name="th_t_tendon1_s2" pos="0.00035 0.0145 0.011" group="4" size="0.0001"/>
          <geom name="th_t_tendon1_g2" rgba="0 1 0 1" size="0.0025 0.0025" pos="0.0017 0.0135 0.0203" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
          <site name="th_t_tendon1_s3" pos="0.0017 0.0165 0.0203" group="4" size="0.001"/>

          <!-- Spring 0 first link part -->
          <site name="th_t_spring0_s0" pos="-0.0038 0.021 0.0125" group="4" size="0.001"/>

          <body name="right_thumb_mcp_link" pos="-0.0024625 0.011988 0.019805" quat="0.988119 0.0527639 -0.058289 0.132056">
            <inertial pos="-3.98621e-09 -0.0014303 0.0147562" quat="0.706814 0.0205256 -0.020536 0.706804" mass="0.0102694" diaginertia="1.58158e-06 1.39018e-06 6.7267e-07"/>
            <joint name="right_thumb_cmc_flex" pos="0 0 0" axis="1 0 0" range="0 0.9559" class="thumb_axl"/>
            <geom type="sphere" class="visual" size="0.005"/>
            <geom name="th_bs_collision_1" size="0.008 0.01 0.016" pos="0 0.0 00.014" type="box"/>

            <!-- Tendon 0 MCP part -->
            <site name="th_mcp_tendon0_s0" pos="0 -0.012 0.015" group="4" size="0.0001"/>

            <!--Tendon 1 MCP part  -->
            <geom name="th_mcp_tendon1_g0" rgba="0 1 0 1" size="0.0025 0.0025" pos="0 -0.005 0.024" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
            <site name="th_mcp_tendon1_s0" pos="0 -0.002 0.028" group="4" size="0.002"/>

            <!-- Spring 0 MCP part -->
            <site name="th_mcp_spring0_s0" pos="0 0.011 0.0045" group="4" size="0.001"/>

            <!-- Spring 1 MCP part -->
            <site name="th_mcp_spring1_s0" pos="0 0.004 0.009" group="4" size="0.001"/>

            <body name="right_thumb_proximal_link" pos="0 0.0013652 0.035982">
              <inertial pos="-9.60413e-08 -0.00147723 0.0133935" quat="0.707028 -0.010773 0.0107885 0.707021" mass="0.00574573" diaginertia="6.77924e-07 5.00351e-07 3.51862e-07"/>
              <joint name="right_thumb_mcp" pos="0 0 0" axis="1 0 0" range="0 1.5708" class="thumb_mcp"/>
              <geom type="sphere" class="visual" size="0.005"/>
              <geom name="th_px_collision_1" size="0.008 0.006 0.012" pos="0 -0.002 0.012" type="box"/>

              <!-- Spring 1 proximal part -->
              <site name="th_proximal_spring1_s0" pos="0 0.005 -0.0015" group="4" size="0.0005"/>
              <geom name="th_proximal_spring1_g0" rgba="0 1 0 1" size="0.0045 0.005" pos="0 0 0" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
              <site name="th_proximal_spring1_s1" pos="0 0.005 0.006" group="4" size="0.0005"/>

              <body name="right_thumb_distal_link" pos="0 0.00052357 0.029995">
                <inertial pos="-0.00113926 -0.00130909 0.0133464" quat="0.698666 -0.140008 0.0513212 0.699736" mass="0.00692863" diaginertia="6.65186e-07 5.66522e-07 2.78338e-07"/>
                <joint name="right_thumb_ip" pos="0 0 0" axis="1 0 0" range="0 1.5708" class="thumb_ipl"/>
                <geom type="sphere" class="visual" size="0.005"/>
                <geom pos="0 0.0024685 0.029987" quat="0.999982 0.00592597 0 0" type="sphere" class="visual" size="0.005"/>
                <geom name="th_tip" size="0.008 0.006 0.012" pos="0 -0.002 0.015" type="box"/>
                <site name="th_tip" pos="0 -0.005 0.027" group="4"/>
                <!-- Tendon 1 ip part -->
                <site name="th_tendon1_ip_s0" pos="0 -0.0106 0.002" group="4" size="0.001"/>
                <geom name="th_tendon1_ip_g0" rgba="0 1 0 1" size="0.0025 0.005" pos="0 -0.008 0.002" quat="0.707 0 -0.707 0" type="cylinder" class="visual" group="2"/>
                <site name="th_tendon1_ip_s1" pos="0 -0.0003 0.0115" group="4" size="0.0001"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <spatial name="if_tendon0" class="mcp_tendon">
      <site site="palm_collision_1"/>
      <geom geom="if_proximal_tendon0_g0" sidesite="if_proximal_tendon0_s0"/>
      <site site="if_proximal_tendon0_s1"/>
      <geom geom="if_proximal_tendon2" sidesite="if_proximal_tendon0_s2"/>
      <site site="if_proximal_tendon0_s3"/>
      <geom geom="if_proximal_tendon3" sidesite="if_proximal_tendon0_s4"/>
      <site site="if_proximal_tendon0_s4"/>
      <geom geom="if_dip_tendon0_g0" sidesite="if_dip_tendon0_s0"/>
      <site site="if_dip_tendon0_s2"/>
    </spatial>

    <spatial name="if_tendon1" class="flex_tendon">
      <site site="if_dip_tendon1_s0"/>
      <geom geom="if_dip_tendon1_g0" sidesite="if_dip_tendon1_s1"/>
      <site site="if_dip_tendon1_s1"/>
      <geom geom="if_proximal_tendon1_g0" sidesite="if_proximal_tendon1_s0"/>
      <site site="if_proximal_tendon1_s1"/>
    </spatial>

    <spatial name="if_spring0" class="distal_spring">
      <site site="if_proximal_spring0_s0"/>
      <site site="if_proximal_spring0_s1"/>
      <geom geom="if_proximal_tendon1_g0"/>
      <site site="if_middle_spring0_s0"/>
    </spatial>

    <spatial name="if_spring1" class="mcp_spring">
      <site site="if_f_spring1_s1"/>
      <geom geom="if_f_spring1_g0"/>
      <site site="if_proximal_spring1_s0"/>
    </spatial>

    <spatial name="mf_tendon0" class="mcp_tendon">
      <site site="palm_collision_2"/>
      <geom geom="mf_proximal_tendon0_g0" sidesite="mf_proximal_tendon0_s0"/>
      <site site="mf_proximal_tendon0_s1"/>
      <geom geom="mf_proximal_tendon2" sidesite="mf_proximal_tendon0_s2"/>
      <site site="mf_proximal_tendon0_s3"/>
      <geom geom="mf_proximal_tendon3" sidesite="mf_proximal_tendon0_s4"/>
      <site site="mf_proximal_tendon0_s4"/>
      <geom geom="mf_dip_tendon0_g0" sidesite="mf_dip_tendon0_s0"/>
      <site site="mf_dip_tendon0_s2"/>
    </spatial>
    <!-- springlength="0.044283" -->
    <spatial name="mf_tendon1" class="flex_tendon">
      <site site="mf_dip_tendon1_s0"/>
      <geom geom="mf_dip_tendon1_g0" sidesite="mf_dip_tendon1_s1"/>
      <site site="mf_dip_tendon1_s1"/>
      <geom geom="mf_proximal_tendon1_g0" sidesite="mf_proximal_tendon1_s0"/>
      <site site="mf_proximal_tendon1_s1"/>
    </spatial>

    <spatial name="mf_spring0" class="distal_spring">
      <site site="mf_proximal_spring0_s0"/>
      <site site="mf_proximal_spring0_s1"/>
      <geom geom="mf_proximal_tendon1_g0"/>
      <site site="mf_middle_spring0_s0"/>
    </spatial>

    <spatial name="mf_spring1" class="mcp_spring">
      <site site="mf_f_spring1_s1"/>
      <geom geom="mf_f_spring1_g0"/>
      <site site="mf_proximal_spring1_s0"/>
    </spatial>

    <spatial name="rf_tendon0" class="mcp_tendon">
      <site site="palm_collision_3"/>
      <geom geom="rf_proximal_tendon0_g0" sidesite="rf_proximal_tendon0_s0"/>
      <site site="rf_proximal_tendon0_s1"/>
      <geom geom="rf_proximal_tendon2" sidesite="rf_proximal_tendon0_s2"/>
      <site site="rf_proximal_tendon0_s3"/>
      <geom geom="rf_proximal_tendon3" sidesite="rf_proximal_tendon0_s4"/>
      <site site="rf_proximal_tendon0_s4"/>
      <geom geom="rf_dip_tendon0_g0" sidesite="rf_dip_tendon0_s0"/>
      <site site="rf_dip_tendon0_s2"/>
    </spatial>

    <spatial name="rf_tendon1" class="flex_tendon">
      <site site="rf_dip_tendon1_s0"/>
      <geom geom="rf_dip_tendon1_g0" sidesite="rf_dip_tendon1_s1"/>
      <site site="rf_dip_tendon1_s1"/>
      <geom geom="rf_proximal_tendon1_g0" sidesite="rf_proximal_tendon1_s0"/>
      <site site="rf_proximal_tendon1_s1"/>
    </spatial>

    <spatial name="rf_spring0" class="distal_spring">
      <site site="rf_proximal_spring0_s0"/>
      <site site="rf_proximal_spring0_s1"/>
      <geom geom="rf_proximal_tendon1_g0"/>
      <site site="rf_middle_spring0_s0"/>
    </spatial>

    <spatial name="rf_spring1" class="mcp_spring">
      <site site="rf_f_spring1_s1"/>
      <geom geom="rf_f_spring1_g0"/>
      <site site="rf_proximal_spring1_s0"/>
    </spatial>

    <spatial name="pf_tendon0" class="mcp_tendon">
      <site site="palm_collision_4"/>
      <geom geom="pf_proximal_tendon0_g0" sidesite="pf_proximal_tendon0_s0"/>
      <site site="pf_proximal_tendon0_s1"/>
      <geom geom="pf_proximal_tendon2" sidesite="pf_proximal_tendon0_s2"/>
      <site site="pf_proximal_tendon0_s3"/>
      <geom geom="pf_proximal_tendon3" sidesite="pf_proximal_tendon0_s4"/>
      <site site="pf_proximal_tendon0_s4"/>
      <geom geom="pf_dip_tendon0_g0" sidesite="pf_dip_tendon0_s0"/>
      <site site="pf_dip_tendon0_s2"/>
    </spatial>

    <spatial name="pf_tendon1" class="flex_tendon">
      <site site="pf_dip_tendon1_s0"/>
      <geom geom="pf_dip_tendon1_g0" sidesite="pf_dip_tendon1_s1"/>
      <site site="pf_dip_tendon1_s1"/>
      <geom geom="pf_proximal_tendon1_g0" sidesite="pf_proximal_tendon1_s0"/>
      <site site="pf_proximal_tendon1_s1"/>
    </spatial>

    <spatial name="pf_spring0" class="distal_spring">
      <site site="pf_proximal_spring0_s0"/>
      <site site="pf_proximal_spring0_s1"/>
      <geom geom="pf_proximal_tendon1_g0"/>
      <site site="pf_middle_spring0_s0"/>
    </spatial>

    <spatial name="pf_spring1" class="mcp_spring">
      <site site="pf_f_spring1_s1"/>
      <geom geom="pf_f_spring1_g0"/>
      <site site="pf_proximal_spring1_s0"/>
    </spatial>

    <spatial name="th_tendon1" class="mcp_tendon">
      <site site="th_t_tendon0_s0"/>
      <geom geom="th_t_tendon0_g0"/>
      <site site="th_t_tendon0_s1"/>
      <geom geom="th_t_tendon0_g1"/>
      <site site="th_t_tendon0_s2"/>
      <geom geom="th_t_tendon0_g2"/>
      <site site="th_t_tendon0_s3"/>
      <site site="th_mcp_tendon0_s0"/>
    </spatial>

    <spatial name="th_tendon2" class="flex_tendon">
      <site site="th_t_tendon1_s0"/>
      <geom geom="th_t_tendon1_g0"/>
      <site site="th_t_tendon1_s1"/>
      <geom geom="th_t_tendon1_g1"/>
      <site site="th_t_tendon1_s2"/>
      <geom geom="th_t_tendon1_g2"/>
      <site site="th_t_tendon1_s3"/>
      <geom geom="th_t_tendon1_g2" sidesite="th_t_tendon1_s3"/>
      <site site="th_mcp_tendon1_s0"/>
      <geom geom="th_tendon1_ip_g0" sidesite="th_tendon1_ip_s0"/>
      <site site="th_tendon1_ip_s1"/>
    </spatial>

    <spatial name="th_spring0" class="cmc_spring">
      <site site="th_t_spring0_s0"/>
      <site site="th_mcp_spring0_s0"/>
    </spatial>

    <spatial name="th_spring1" class="distal_spring">
      <site site="th_mcp_spring1_s0"/>
      <geom geom="th_proximal_spring1_g0"/>
      <site site="th_proximal_spring1_s0"/>
      <geom geom="th_proximal_spring1_g0"/>
      <site site="th_proximal_spring1_s1"/>
    </spatial>

  </tendon>

  <actuator>
    <position name="right_index_A_tendon" tendon="if_tendon0" ctrlrange="0.058520 0.110387" kp="10000"/>
    <position name="right_middle_A_tendon" tendon="mf_tendon0" ctrlrange="0.058520 0.110387" kp="10000"/>
    <position name="right_ring_A_tendon" tendon="rf_tendon0" ctrlrange="0.058520 0.110387" kp="10000"/>
    <position name="right_pinky_A_tendon" tendon="pf_tendon0" ctrlrange="0.058520 0.110387" kp="10000"/>
    <position name="right_thumb_A_cmc_abd" joint="right_thumb_cmc_abd" class="thumb_cmc" kp="1"/>
    <position name="right_th1_A_tendon" tendon="th_tendon1" ctrlrange="0.026152 0.038389" kp="10000"/>
    <position name="right_th2_A_tendon" tendon="th_tendon2" ctrlrange="0.081568 0.112138" kp="10000"/>
  </actuator>


  <sensor>
    <tendonpos name="len_if" tendon="if_tendon0"/>
    <tendonpos name="len_mf" tendon="mf_tendon0"/>
    <tendonpos name="len_rf" tendon="rf_tendon0"/>
    <tendonpos name="len_pf" tendon="pf_tendon0"/>
    <tendonpos name="len_th1" tendon="th_tendon1"/>
    <tendonpos name="len_th2" tendon="th_tendon2"/>
    <jointpos name="len_th_abd" joint="right_thumb_cmc_abd"/>
  </sensor>

  <equality>
    <joint joint1="right_index_pip" joint2="right_index_dip"/>
    <joint joint1="right_middle_pip" joint2="right_middle_dip"/>
    <joint joint1="right_ring_pip" joint2="right_ring_dip"/>
    <joint joint1="right_pinky_pip" joint2="right_pinky_dip"/>
    <joint joint1="right_thumb_mcp" joint2="right_thumb_ip"/>
  </equality>

</mujoco>