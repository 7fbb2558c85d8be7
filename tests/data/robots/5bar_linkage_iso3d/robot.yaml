closed_loop: [['closedloop3D_1B', 'closedloop3D_1A']]
type: ['3d']
name_mot: ['mot2', 'mot1']
