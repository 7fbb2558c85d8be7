"""A closed-loop robot rsrkit did not write: Gepetto's two-legged digit-like model.

    python examples/any_robot.py [FOLDER]

Any folder with robot.urdf + robot.yaml (the extended-URDF sidecar) works the same way.
A folder rsrkit cannot load is reported in one line (exit code 2).
"""

import sys
from pathlib import Path

import numpy as np

import rsrkit

here = Path(__file__).resolve().parent
folder = (
    Path(sys.argv[1]) if len(sys.argv) > 1 else here.parent / "tests/data/robots/digit_like_2legs"
)
try:
    robot = rsrkit.load(folder)
except rsrkit.RsrkitError as exc:  # a missing folder, a broken file: one line, not a traceback
    print(f"any_robot.py: error: {exc}", file=sys.stderr)
    sys.exit(2)
print(robot)
print("motors:", ", ".join(robot.actuation.motors))

# FK near home: every motor 0.02 rad off.
home = robot.motor_values(robot.q0)
sol = robot.forward_kinematics(home + 0.02)
foot = robot.end_effectors[-1]
print(f"{foot} at {np.round(sol.frames[foot].translation, 4)} m, residual {sol.residual:.1e}")

# IK: bring that frame 5 mm lower.
goal = sol.frames[foot].translation - [0.0, 0.0, 0.005]
ik = robot.inverse_kinematics({foot: goal}, q0=sol)
print(f"IK reached it to {ik.position_error:.1e} m with motors {np.round(ik.motors, 4)}")

# The DOF analysis at home.
report = robot.dof()
print(
    f"mobility {report.mobility}, idle motions {report.idle_motions}, "
    f"redundant constraints {report.redundant_constraints}"
)
