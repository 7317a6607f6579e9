"""Generated C code of the AOSTP planner, compiled with the system C compiler and cached on disk.

* :mod:`~aostp_planner.codegen.cache`: the cache folder, the build mode, the C compiler, and
  building shared libraries once (a file lock per folder, parallel compiles, atomic replace);
* :mod:`~aostp_planner.codegen.solver`: the NLP solver library and the sensitivity library
  (CasADi's code generation of :class:`~aostp_planner.problem.AostpProblem`), keyed by the
  problem definition; the ``--check`` of the bootstrap;
* :mod:`~aostp_planner.codegen.verify_kernel`: the compiled kernel of
  :class:`~aostp_planner.fast_verify.FastVerifier` (C written from SX instructions), keyed by
  its source.

The direction of the imports is one way: ``cache`` <- ``solver``, ``verify_kernel``; their users
(:mod:`aostp_planner.solve`, :mod:`aostp_planner.fast_verify`) import this package, never the
reverse. ``python -m aostp_planner.codegen`` builds (or finds) both for the default
configuration, ``--check`` reports whether the solver is cached (see :mod:`.__main__`).

This file imports nothing: ``--check`` must not pay CasADi's import.
"""
