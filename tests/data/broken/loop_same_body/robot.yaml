closed_loop: [[closedloop1_A, rocker]]
type: [3d]
name_mot: [crank_joint]
