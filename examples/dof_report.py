"""The degrees of freedom of the single and double layer (the paper's section III redone).

python examples/dof_report.py
"""

import rsrkit
from rsrkit.reports import dof_report

for name in ("rsr_single", "rsr_double", "rsr_double_uncoupled"):
    print(dof_report(rsrkit.load(name).dof()))
    print()
