closed_loop:
  [
    ["closedloop1_B", "closedloop1_A"],
    ["closedloop2_B", "closedloop2_A"],
    ["closedloop3_B", "closedloop3_A"],
    ["closedloop4_B", "closedloop4_A"],
    ["closedloop5_B", "closedloop5_A"],
    ["closedloop6_B", "closedloop6_A"],
  ]
type: ["6d", "6d", "6d", "6d", "6d", "6d"]
name_mot:
  [
    "motor_hip_x",
    "motor_hip_z",
    "motor_hip_y",
    "motor_knee",
    "motor_shin1",
    "motor_shin2",
    "motor_hip_x_left",
    "motor_hip_z_left",
    "motor_hip_y_left",
    "motor_knee_left",
    "motor_shin1_left",
    "motor_shin2_left",
  ]
joint_name:
  [
    # SPHERICAL
    "spherical_free_hip",
    "spherical_free_hip_left",
    "spherical_free_shin1",
    "spherical_free_shin1_left",
    "spherical_free_shin2",
    "spherical_free_shin2_left",
    # Ujoints
    "spherical_free_knee",
    "spherical_free_knee_left",
    "spherical_free_foot1",
    "spherical_free_foot1_left",
    "spherical_free_foot2",
    "spherical_free_foot2_left",
  ]
joint_type:
  [
    "SPHERICAL",
    "SPHERICAL",
    "SPHERICAL",
    "SPHERICAL",
    "SPHERICAL",
    "SPHERICAL",
    "UJOINT_XY",
    "UJOINT_XY",
    "UJOINT_XY",
    "UJOINT_XY",
    "UJOINT_XY",
    "UJOINT_XY",
  ]
