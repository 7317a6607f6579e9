"""``python -m aostp_planner.codegen``: build (or find) the compiled code of the default
configuration, the solver (:mod:`.solver`) and the fast verifier's kernel
(:mod:`.verify_kernel`), and print where they are (the bootstrap runs this). ``--check``: only
report whether the solver is in the cache (:func:`.solver.check`; the bootstrap's skip
condition, fast: CasADi is not imported for it).
"""

from __future__ import annotations

import argparse
import logging

from aostp_planner.codegen.solver import check


def build() -> int:
    """Build (or find) the solver and the kernel of the default configuration; print both."""
    from aostp_planner.codegen.solver import library_folder
    from aostp_planner.codegen.verify_kernel import kernel_library
    from aostp_planner.config import default_config
    from aostp_planner.problem import AostpProblem

    logging.basicConfig(level=logging.WARNING, format="%(message)s")
    config = default_config()
    folder = library_folder(AostpProblem(config))
    print(f"aostp solver: {folder if folder is not None else 'expanded in memory (no compiler)'}")
    kernel = kernel_library(config)
    print(f"aostp fast verifier: {kernel if kernel is not None else 'NumPy (not compiled)'}")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Build (or find) the compiled solver and the fast verifier's kernel of the default
    configuration; print where they are. ``--check``: see :func:`.solver.check`."""
    parser = argparse.ArgumentParser(prog="python -m aostp_planner.codegen",
                                     description=main.__doc__.split(";")[0])
    parser.add_argument("--check", action="store_true",
                        help="only report whether the compiled solver is in the cache "
                             "(exit 0) or not (exit 1); build nothing")
    return check() if parser.parse_args(argv).check else build()


if __name__ == "__main__":
    raise SystemExit(main())
