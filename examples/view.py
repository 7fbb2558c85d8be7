"""An offline page of the double layer at a tilted pose (open it in a browser).

    python examples/view.py [OUT.html]

For a live viewer use ``mech.show(q)`` (Pinocchio's MeshcatVisualizer, on 127.0.0.1) or
``rsrkit explore --mechanism double`` (sliders on the motors).
"""

import sys

import numpy as np

import rsrkit
from rsrkit.viz.html_export import export_html

out = sys.argv[1] if len(sys.argv) > 1 else "rsr_double.html"
double = rsrkit.load("rsr_double")
sol = double.forward_kinematics(np.radians([35.0, 55.0, 45.0]))
path = export_html(double, out, q=sol.q)
print(f"wrote {path}")
