closed_loop: [[closedloop1_A]]
type: [3d]
name_mot: [crank_joint]
