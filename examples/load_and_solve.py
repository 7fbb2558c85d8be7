"""Load the paper's double layer, close its loops from the motors, and go back by IK.

python examples/load_and_solve.py
"""

import numpy as np
import pinocchio as pin

import rsrkit

double = rsrkit.load("rsr_double")  # a Stack: Pinocchio model + loops + coupling
print(double)

# Forward kinematics: the motors at 40, 45, 50 deg, the loops closed, the answer checked.
sol = double.forward_kinematics(np.radians([40.0, 45.0, 50.0]))
top = sol.top
print(
    f"top platform at {np.round(top.translation * 1e3, 3)} mm, mode {sol.mode}, "
    f"residual {sol.residual:.1e} m after {sol.iterations} iterations"
)

# Inverse kinematics to the same height and tilt: the inputs come back.
z, (rx, ry, _) = top.translation[2], pin.log3(top.rotation)
ik = double.height_tilt_ik(z, rx, ry)
print(f"IK inputs {np.round(np.degrees(ik.beta), 6)} deg, task error {ik.task_error:.1e}")
