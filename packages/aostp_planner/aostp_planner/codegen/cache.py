"""The on-disk cache of the compiled AOSTP code and how a library gets into it.

Shared by the solver (:mod:`.solver`) and the fast verifier's kernel (:mod:`.verify_kernel`):

* the folder: ``$AOSTP_CACHE_DIR`` or ``~/.cache/aostp`` (:func:`cache_dir`);
* the build mode ``AOSTP_SOLVER_BUILD``: ``auto`` (compile if a C compiler is found),
  ``compile`` (a missing compiler or a failed build is an error) or ``expand`` (compile
  nothing) (:func:`build_mode`), and the C compiler: ``$CC``, ``gcc`` or ``cc``
  (:func:`find_compiler`);
* :func:`build_libraries`: shared libraries built once, by one process at a time: a file lock
  per folder, the C sources written into a temporary folder beside the targets, compiled in
  parallel processes, moved into place with ``os.replace`` (atomic: a process loading a
  library sees all of it or nothing);
* :func:`file_digest`: a hash of source files, for cache keys that must change with the code
  that generates a library.

Imports nothing of CasADi or of the rest of the planner (the bootstrap's ``--check`` is fast).
"""

from __future__ import annotations

import fcntl
import hashlib
import logging
import os
import shutil
import subprocess
import tempfile
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path

LOG = logging.getLogger(__name__)
BUILD_MODES = ("auto", "compile", "expand")


def cache_dir() -> Path:
    """The root folder of the compiled libraries: ``$AOSTP_CACHE_DIR`` or ``~/.cache/aostp``."""
    root = os.environ.get("AOSTP_CACHE_DIR")
    return Path(root) if root else Path.home() / ".cache" / "aostp"


def build_mode() -> str:
    """'compile', 'expand' or 'auto' (compile if a C compiler is found), from the environment."""
    mode = os.environ.get("AOSTP_SOLVER_BUILD", "auto")
    if mode not in BUILD_MODES:
        raise ValueError(f"AOSTP_SOLVER_BUILD must be auto, compile or expand, got {mode!r}")
    return mode


def find_compiler() -> str | None:
    """The C compiler: ``$CC``, else ``gcc`` or ``cc`` on the PATH; None if there is none."""
    return os.environ.get("CC") or shutil.which("gcc") or shutil.which("cc")


def file_digest(*paths: Path) -> str:
    """SHA-256 (hex) over the names and contents of ``paths``, in order."""
    digest = hashlib.sha256()
    for path in paths:
        digest.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return digest.hexdigest()


def libraries_present(folder: Path, names: Sequence[str]) -> bool:
    """True if ``folder/<name>.so`` exists for every name."""
    return all((folder / f"{name}.so").exists() for name in names)


@contextmanager
def folder_lock(folder: Path) -> Iterator[None]:
    """Hold the exclusive lock of ``folder`` (``flock`` on ``folder/.lock``; the folder must
    exist): one process at a time builds into it."""
    with open(folder / ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


def compile_libraries(jobs: Sequence[tuple[Path, Path]], compiler: str, flags: Sequence[str],
                      what: str) -> None:
    """Compile (C source, shared library) pairs with ``flags``, in parallel processes; a
    RuntimeError naming ``what`` and the compiler's last words if any of them fails."""
    procs = [
        (src, subprocess.Popen([compiler, *flags, str(src), "-o", str(dst), "-lm"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True))
        for src, dst in jobs
    ]
    failures = []
    for src, proc in procs:
        _, err = proc.communicate()
        if proc.returncode != 0:
            failures.append(f"{src.name}: {err.strip()[-300:]}")
    if failures:
        raise RuntimeError(f"compiling {what} failed ({compiler}): {'; '.join(failures)}")


def build_libraries(folder: Path, names: Sequence[str], write_sources: Callable[[Path], None],
                    compiler: str, flag_sets: Sequence[Sequence[str]], what: str,
                    duration: str, level: int = logging.INFO) -> None:
    """Make ``folder/<name>.so`` for every name of ``names`` unless they are all there.

    Under the folder's lock (:func:`folder_lock`; the presence is checked again once it is
    held, so concurrent processes build once): ``write_sources(tmp)`` writes ``<name>.c`` for
    every name into a temporary folder inside ``folder``; they are compiled in parallel with
    the first of ``flag_sets`` that compiles all of them (a RuntimeError if none does) and
    moved into ``folder`` with ``os.replace``. Logged at ``level`` as "compiling ``what`` into
    ``folder`` (``duration``)" when it compiles.
    """
    if libraries_present(folder, names):
        return
    if not flag_sets:
        raise ValueError("build_libraries needs at least one set of compiler flags")
    folder.mkdir(parents=True, exist_ok=True)
    with folder_lock(folder):
        if libraries_present(folder, names):
            return
        LOG.log(level, "compiling %s into %s (%s)", what, folder, duration)
        with tempfile.TemporaryDirectory(dir=folder) as tmp:
            tmp_path = Path(tmp)
            write_sources(tmp_path)
            jobs = [(tmp_path / f"{name}.c", tmp_path / f"{name}.so") for name in names]
            for attempt, flags in enumerate(flag_sets, start=1):
                try:
                    compile_libraries(jobs, compiler, flags, what)
                    break
                except RuntimeError:
                    if attempt == len(flag_sets):
                        raise
            for name in names:
                os.replace(tmp_path / f"{name}.so", folder / f"{name}.so")
