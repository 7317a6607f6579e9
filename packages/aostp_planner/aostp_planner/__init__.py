"""AOSTP planner: MANUTEC r3 model, B-spline NLP, sensitivities, databases, planner node."""

import os as _os

# IPOPT's MUMPS and OpenBLAS threads only contend on this small problem (measured: a cold
# solve takes 2.8 s CPU with the default threads and 1.1 s with one). Users may override.
for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
    _os.environ.setdefault(_name, "1")

__version__ = "0.1.0"
