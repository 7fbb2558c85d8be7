"""The paper's trajectory on the double layer: inputs by IK, then constrained dynamics.

    python examples/trajectory.py

Simulates the first two seconds (of the height ramp, which runs 0-5 s; the tilt ramp
follows, 5-10 s) and compares with the closed form.
"""

import rsrkit
from rsrkit.core.dynamics.simulation import SimulationSettings
from rsrkit.rsr.experiment import run_experiment

double = rsrkit.load("rsr_double")
result = run_experiment(double, settings=SimulationSettings(dt=2e-3), stop=2.0)
print(
    f"{result.steps} steps, largest |simulation - theory| "
    f"{result.max_position_error * 1e3:.2e} mm, loop drift {result.max_loop_drift:.1e} m, "
    f"largest motor torque {result.max_torque.max() * 1e3:.2f} mN m"
)
