closed_loop: [['right_follower_loop', 'right_coupler_loop'], ['left_follower_loop', 'left_coupler_loop']]
type: ['3d', '3d']
name_mot: ['right_driver_joint', 'left_driver_joint']
