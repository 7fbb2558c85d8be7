closed_loop: [['right_finger_loop', 'right_inner_knuckle_loop'], ['left_finger_loop', 'left_inner_knuckle_loop']]
type: ['3d', '3d']
name_mot: ['right_driver_joint', 'left_driver_joint']
