closed_loop:
  [
    ["closedloop_knee_left_A", "closedloop_knee_left_B"],
    ["closedloop_knee_right_A", "closedloop_knee_right_B"],
    ["closedloop_ankle_right_1A", "closedloop_ankle_right_1B"],
    ["closedloop_ankle_right_2A", "closedloop_ankle_right_2B"],
    ["closedloop_ankle_left_1A", "closedloop_ankle_left_1B"],
    ["closedloop_ankle_left_2A", "closedloop_ankle_left_2B"],
  ]
type: ["6d", "6d", "6d", "6d", "6d", "6d"]
name_mot:
  [
    "hipz_left",
    "hipy_left",
    "hipx_left",
    "motor_knee_left",
    "motor_ankle1_left",
    "motor_ankle2_left",
    "hipz_right",
    "hipy_right",
    "hipx_right",
    "motor_knee_right",
    "motor_ankle1_right",
    "motor_ankle2_right",
  ]
# name_mot: ['left_hip_x', 'left_hip_y', 'left_hip_z', 'left_free_knee', 'left_free_ankle_x', 'left_free_ankle_y','right_hip_x', 'right_hip_y', 'right_hip_z', 'right_free_knee', 'right_free_ankle_x', 'right_free_ankle_y',]

joint_name:
  [
    "left_spherical_ankle_1",
    "left_spherical_ankle_2",
    "right_spherical_ankle_1",
    "right_spherical_ankle_2",
    "free_knee_left",
    "free_knee_right",
    "right_spherical_foot_1",
    "right_spherical_foot_2",
    "left_spherical_foot_1",
    "left_spherical_foot_2",
    "transmission_knee_right",
    "transmission_knee_left",
  ]
joint_type:
  [
    "UJOINT_ZY",
    "UJOINT_ZY",
    "UJOINT_ZY",
    "UJOINT_ZY",
    "UJOINT_YZ",
    "UJOINT_YZ",
    "SPHERICAL",
    "SPHERICAL",
    "SPHERICAL",
    "SPHERICAL",
    "SPHERICAL",
    "SPHERICAL",
  ]
