"""An offline page of the double layer at a tilted pose (open it in a browser).

    python examples/view.py [OUT.html]

writes rsrkit-out/rsr_double.html (the folder is made in the current one) unless given
OUT.html. A path it cannot write (a folder, a read-only place) is reported in one line
(exit code 2).

For a live viewer use ``mech.show(q)`` (Pinocchio's MeshcatVisualizer, on 127.0.0.1) or
``rsrkit explore --mechanism double`` (sliders on the motors).
"""

import sys

import numpy as np

import rsrkit
from rsrkit.viz.html_export import export_html

out = sys.argv[1] if len(sys.argv) > 1 else "rsrkit-out/rsr_double.html"
double = rsrkit.load("rsr_double")
sol = double.forward_kinematics(np.radians([35.0, 55.0, 45.0]))
try:
    path = export_html(double, out, q=sol.q)
except rsrkit.RsrkitError as exc:  # a folder, no permission: one line, not a traceback
    print(f"view.py: error: {exc}", file=sys.stderr)
    sys.exit(2)
print(f"wrote {path}")
