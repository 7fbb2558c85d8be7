closed_loop: [['B_loop', 'C_loop']]
type: ['3d']
name_mot: ['joint_WA']
