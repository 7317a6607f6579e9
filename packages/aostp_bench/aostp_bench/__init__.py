"""Evidence for users choosing a planner: ``aostp bench``, ``aostp study``, ``aostp report``.

- :mod:`.stats`: medians, spreads and percentiles of repeated measurements;
- :mod:`.peers`: TOPP-RA and Ruckig on the same start/end points, limits and nominal mass,
  wrapped as time-sampled references the simulated controller can execute;
- :mod:`.suite`: the benchmark sections (solve, lookup, service, db_build, cell, peers);
- :mod:`.studies`: the dissertation's studies next to its printed figures;
- :mod:`.report`: PNG plots (matplotlib, Agg) and one self-contained HTML page.
"""
