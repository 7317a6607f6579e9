"""The compiled CasADi functions of the AOSTP NLP: the solver library and the sensitivity library.

Building the symbolic problem and its derivatives costs seconds; IPOPT evaluating CasADi's
virtual machine is slow. So the NLP (objective, constraints, their derivatives, the Hessian
of the Lagrangian) is generated as C once (``aostp_nlp``), and so are the sensitivity
functions and the integrals of :class:`~aostp_planner.problem.AostpProblem` (``aostp_sens``,
used by :mod:`aostp_planner.sensitivity`), compiled with the system C compiler and loaded from
a shared library by every later process (5 ms).

The cache key hashes what the generated code depends on (``codegen_hash``), the CasADi
version and this module's format version; the folder is ``<cache_dir>/<key>`` (see
:mod:`.cache`). Without a C compiler (or with ``AOSTP_SOLVER_BUILD=expand``) the problem is
expanded to SX in memory instead: the same results, a few seconds more per process.

:func:`check` is the bootstrap's skip condition (``python -m aostp_planner.codegen --check``);
it is fast: CasADi is not imported for it.
"""

from __future__ import annotations

import hashlib
import importlib.metadata
import logging
import os
from pathlib import Path
from typing import TYPE_CHECKING

from aostp_planner.codegen.cache import (
    build_libraries,
    build_mode,
    cache_dir,
    find_compiler,
    libraries_present,
)

if TYPE_CHECKING:  # casadi and the problem are imported where used: --check must stay fast
    from aostp_planner.config import AostpConfig
    from aostp_planner.problem import AostpProblem

LOG = logging.getLogger(__name__)
FORMAT_VERSION = "1"
COMPILE_FLAGS = ("-O1", "-fPIC", "-shared")
NLP, SENSITIVITY = "aostp_nlp", "aostp_sens"
LIBRARIES = (f"{NLP}.so", f"{SENSITIVITY}.so")
"""The compiled libraries in a problem's cache folder; the solver is complete with all."""


def _casadi_version() -> str:
    """CasADi's version, from its installed metadata (no import of CasADi: about 0.5 s)."""
    try:
        return importlib.metadata.version("casadi")
    except importlib.metadata.PackageNotFoundError:  # e.g. a source build on sys.path
        import casadi as ca

        return str(ca.__version__)


def config_cache_key(config: AostpConfig) -> str:
    """The cache key of the solver of ``config`` (without building its problem)."""
    text = "|".join([config.codegen_hash(), _casadi_version(), FORMAT_VERSION])
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def cache_key(problem: AostpProblem) -> str:
    """The cache key of the solver of ``problem`` (that of its configuration)."""
    return config_cache_key(problem.config)


def solver_folder(config: AostpConfig | None = None) -> Path:
    """The cache folder of the compiled solver of ``config`` (default: the default
    configuration), whether it is there or not."""
    if config is None:
        from aostp_planner.config import default_config

        config = default_config()
    return cache_dir() / config_cache_key(config)


def _complete(folder: Path) -> bool:
    """True if every library of :data:`LIBRARIES` is in ``folder``."""
    return libraries_present(folder, (NLP, SENSITIVITY))


def solver_is_compiled(config: AostpConfig | None = None) -> bool:
    """True if the compiled solver of ``config`` (default: the default configuration) is in
    the cache, i.e. :func:`library_folder` would load it without compiling."""
    return _complete(solver_folder(config))


def write_nlp_source(problem: AostpProblem) -> None:
    """Write ``aostp_nlp.c`` into the working directory: IPOPT's functions of the NLP."""
    import casadi as ca

    ca.nlpsol(NLP, "ipopt", problem.nlp).generate_dependencies(f"{NLP}.c")


def write_sensitivity_source(problem: AostpProblem) -> None:
    """Write ``aostp_sens.c`` into the working directory: the sensitivity function (KKT
    blocks) and the integrals of the problem."""
    import casadi as ca

    codegen = ca.CodeGenerator(f"{SENSITIVITY}.c")
    codegen.add(problem.sensitivity_function)
    codegen.add(problem.integrals)
    codegen.generate()


def write_sources(problem: AostpProblem, folder: Path) -> None:
    """Write the C sources of both libraries into ``folder`` (CasADi writes into the working
    directory: it is changed to ``folder`` meanwhile)."""
    cwd = os.getcwd()
    os.chdir(folder)
    try:
        write_nlp_source(problem)
        write_sensitivity_source(problem)
    finally:
        os.chdir(cwd)


def library_folder(problem: AostpProblem) -> Path | None:
    """The folder with the compiled libraries, building them if needed; None means expand."""
    mode = build_mode()
    if mode == "expand":
        return None
    folder = cache_dir() / cache_key(problem)
    if _complete(folder):
        return folder
    compiler = find_compiler()
    if compiler is None:
        if mode == "compile":
            raise RuntimeError("AOSTP_SOLVER_BUILD=compile but no C compiler: apt-get install gcc")
        LOG.warning("no C compiler found: expanding the NLP in memory (slower start-up)")
        return None
    build_libraries(folder, (NLP, SENSITIVITY), lambda tmp: write_sources(problem, tmp),
                    compiler, (COMPILE_FLAGS,), "the AOSTP solver", "once, about a minute",
                    level=logging.WARNING)
    return folder


def check() -> int:
    """``--check``: 0 if nothing is to be compiled for the default configuration (its solver
    is in the cache, or the build mode expands it), 1 if the solver is missing; prints the
    folder. Builds nothing."""
    folder = solver_folder()
    if solver_is_compiled():
        print(f"aostp solver: {folder} (compiled)")
        return 0
    if build_mode() == "expand" or (build_mode() == "auto" and find_compiler() is None):
        print("aostp solver: expanded in memory (nothing to compile)")
        return 0
    print(f"aostp solver: {folder} (missing)")
    return 1
