closed_loop: [[closedloop1_A, closedloop1_B]]
type: [3d]
name_mot: [crank_joint]
