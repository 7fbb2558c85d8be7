closed_loop: [['panto_tool0', 'panto_right_tip']]
type: ['3d']
name_mot: ['panto_a1', 'panto_a5']
