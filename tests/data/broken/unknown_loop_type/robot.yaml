closed_loop: [[closedloop1_A, closedloop1_B]]
type: [4d]
name_mot: [crank_joint]
