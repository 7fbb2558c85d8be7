closed_loop: [['closedloop6D_1B', 'closedloop6D_1A']]
type: ['6d']
name_mot: ['mot2', 'mot1']
