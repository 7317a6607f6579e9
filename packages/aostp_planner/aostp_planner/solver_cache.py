"""Compiled CasADi functions of the AOSTP NLP, cached on disk by the problem definition.

Building the symbolic problem and its derivatives costs seconds; IPOPT evaluating CasADi's
virtual machine is slow. So the NLP (objective, constraints, their derivatives, the Hessian
of the Lagrangian) and the sensitivity functions are generated as C once, compiled with the
system C compiler, and loaded from a shared library by every later process (5 ms).

The cache key hashes what the generated code depends on (``codegen_hash``), the CasADi
version and this module's format version. The folder is ``$AOSTP_CACHE_DIR`` or ``~/.cache/aostp``.
Without a C compiler (or with ``AOSTP_SOLVER_BUILD=expand``) the problem is expanded to SX
in memory instead: the same results, a few seconds more per process.

``python -m aostp_planner.solver_cache`` builds (or finds) the solver of the default
configuration; with ``--check`` it only reports whether it is in the cache (the bootstrap's
skip condition; fast: CasADi is not imported for it).
"""

from __future__ import annotations

import argparse
import fcntl
import hashlib
import importlib.metadata
import logging
import os
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # casadi and the problem are imported where used: --check must stay fast
    from aostp_planner.config import AostpConfig
    from aostp_planner.problem import AostpProblem

LOG = logging.getLogger(__name__)
FORMAT_VERSION = "1"
COMPILE_FLAGS = ("-O1", "-fPIC", "-shared")
LIBRARIES = ("aostp_nlp.so", "aostp_sens.so")
"""The compiled libraries in a problem's cache folder; the solver is complete with all."""


def cache_dir() -> Path:
    """Folder of the compiled libraries."""
    root = os.environ.get("AOSTP_CACHE_DIR")
    return Path(root) if root else Path.home() / ".cache" / "aostp"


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
    return config_cache_key(problem.config)


def solver_folder(config: AostpConfig | None = None) -> Path:
    """The cache folder of the compiled solver of ``config`` (default: the default
    configuration), whether it is there or not."""
    if config is None:
        from aostp_planner.config import default_config

        config = default_config()
    return cache_dir() / config_cache_key(config)


def _complete(folder: Path) -> bool:
    return all((folder / name).exists() for name in LIBRARIES)


def solver_is_compiled(config: AostpConfig | None = None) -> bool:
    """True if the compiled solver of ``config`` (default: the default configuration) is in
    the cache, i.e. :func:`library_folder` would load it without compiling."""
    return _complete(solver_folder(config))


def build_mode() -> str:
    """'compile', 'expand' or 'auto' (compile if a C compiler is found), from the environment."""
    mode = os.environ.get("AOSTP_SOLVER_BUILD", "auto")
    if mode not in ("auto", "compile", "expand"):
        raise ValueError(f"AOSTP_SOLVER_BUILD must be auto, compile or expand, got {mode!r}")
    return mode


def _compiler() -> str | None:
    return os.environ.get("CC") or shutil.which("gcc") or shutil.which("cc")


def _compile_all(jobs: list[tuple[Path, Path]], compiler: str) -> None:
    """Compile (source, target) pairs in parallel processes."""
    procs = [
        (src, subprocess.Popen([compiler, *COMPILE_FLAGS, str(src), "-o", str(dst), "-lm"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True))
        for src, dst in jobs
    ]
    failures = []
    for src, proc in procs:
        _, err = proc.communicate()
        if proc.returncode != 0:
            failures.append(f"{src.name}: {err.strip()[-300:]}")
    if failures:
        raise RuntimeError(f"compiling the AOSTP solver failed ({compiler}): {'; '.join(failures)}")


def _generate(problem: AostpProblem, folder: Path, compiler: str) -> None:
    """Generate and compile the NLP library and the sensitivity library into folder."""
    import casadi as ca

    nlp_solver = ca.nlpsol("aostp_nlp", "ipopt", problem.nlp)
    sens = problem.sensitivity_function
    with tempfile.TemporaryDirectory(dir=folder) as tmp:
        tmp_path = Path(tmp)
        cwd = os.getcwd()
        os.chdir(tmp_path)
        try:
            nlp_solver.generate_dependencies("aostp_nlp.c")
            codegen = ca.CodeGenerator("aostp_sens.c")
            codegen.add(sens)
            codegen.add(problem.integrals)
            codegen.generate()
        finally:
            os.chdir(cwd)
        names = ("aostp_nlp", "aostp_sens")
        _compile_all([(tmp_path / f"{n}.c", tmp_path / f"{n}.so") for n in names], compiler)
        for name in ("aostp_nlp", "aostp_sens"):
            os.replace(tmp_path / f"{name}.so", folder / f"{name}.so")


def library_folder(problem: AostpProblem) -> Path | None:
    """The folder with the compiled libraries, building them if needed; None means expand."""
    mode = build_mode()
    if mode == "expand":
        return None
    folder = cache_dir() / cache_key(problem)
    if _complete(folder):
        return folder
    compiler = _compiler()
    if compiler is None:
        if mode == "compile":
            raise RuntimeError("AOSTP_SOLVER_BUILD=compile but no C compiler: apt-get install gcc")
        LOG.warning("no C compiler found: expanding the NLP in memory (slower start-up)")
        return None
    folder.mkdir(parents=True, exist_ok=True)
    with open(folder / ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            if not _complete(folder):
                LOG.warning("compiling the AOSTP solver into %s (once, about a minute)", folder)
                _generate(problem, folder, compiler)
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)
    return folder


def check() -> int:
    """``--check``: 0 if nothing is to be compiled for the default configuration (its solver
    is in the cache, or the build mode expands it), 1 if the solver is missing; prints the
    folder. Builds nothing."""
    folder = solver_folder()
    if solver_is_compiled():
        print(f"aostp solver: {folder} (compiled)")
        return 0
    if build_mode() == "expand" or (build_mode() == "auto" and _compiler() is None):
        print("aostp solver: expanded in memory (nothing to compile)")
        return 0
    print(f"aostp solver: {folder} (missing)")
    return 1


def main(argv: list[str] | None = None) -> int:
    """Build (or find) the compiled solver and the fast verifier's kernel of the default
    configuration (the bootstrap runs this); print where they are. ``--check``: see
    :func:`check`."""
    parser = argparse.ArgumentParser(prog="python -m aostp_planner.solver_cache",
                                     description=main.__doc__.split(";")[0])
    parser.add_argument("--check", action="store_true",
                        help="only report whether the compiled solver is in the cache "
                             "(exit 0) or not (exit 1); build nothing")
    if parser.parse_args(argv).check:
        return check()

    from aostp_planner.config import default_config
    from aostp_planner.problem import AostpProblem
    from aostp_planner.verify_kernel import main as build_verifier

    logging.basicConfig(level=logging.WARNING, format="%(message)s")
    folder = library_folder(AostpProblem(default_config()))
    print(f"aostp solver: {folder if folder is not None else 'expanded in memory (no compiler)'}")
    return build_verifier()


if __name__ == "__main__":
    raise SystemExit(main())
