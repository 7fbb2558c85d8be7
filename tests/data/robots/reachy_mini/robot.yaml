# The five closing pairs of the upstream URDF, as point constraints: the same pairs
# as the <connect> constraints of the upstream MJCF (mjcf/reachy_mini.xml) and the
# relative-position tasks of src/reachy_mini/kinematics/placo_kinematics.py.
closed_loop: [[closing_1_1, closing_1_2], [closing_2_1, closing_2_2], [closing_3_1, closing_3_2], [closing_4_1, closing_4_2], [closing_5_1, closing_5_2]]
type: [3d, 3d, 3d, 3d, 3d]
name_mot: [yaw_body, stewart_1, stewart_2, stewart_3, stewart_4, stewart_5, stewart_6, left_antenna, right_antenna]
