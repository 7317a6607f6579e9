"""glibc malloc settings of a build worker process: keep freed memory for reuse.

A Dask nanny starts its worker with ``MALLOC_TRIM_THRESHOLD_=65536`` (its
``distributed.nanny.pre-spawn-environ``), so that idle workers give memory back to the system.
Setting a threshold switches off glibc's dynamic mmap threshold: every array above 128 KiB
(one constraint Jacobian of the NLP, 2596 x 21 float64, is 436 KiB) is then mmap'ed and
unmapped again, and re-touching it costs page faults. Measured on this project's 2-core
machine (one warm active-set Newton solve, 40 runs): 22.9-26.8 ms user time plus 25 ms
system time and 8791 minor page faults per solve with that variable, 0.1-0.2 ms system time
and no page faults without it or after :func:`keep_freed_memory`. The build's points are
such solves, so a worker spent about half its CPU time in the kernel.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import sys

_M_TRIM_THRESHOLD = -1
_M_MMAP_THRESHOLD = -3
MMAP_THRESHOLD_BYTES = 32 * 1024 * 1024
"""Allocations from this size [bytes] on are mmap'ed (glibc's upper bound on 64-bit)."""
TRIM_THRESHOLD_BYTES = 128 * 1024 * 1024
"""Free memory at the top of the heap is returned to the system above this size [bytes]."""

_done = False


def keep_freed_memory() -> bool:
    """Set this process's malloc thresholds so freed arrays are reused (once per process).

    Returns True if the settings were applied; False where there is no glibc ``mallopt``
    (other C libraries, other systems), in which case nothing changes.
    """
    global _done
    if _done:
        return True
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    ok = (mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES) == 1
          and mallopt(_M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES) == 1)
    _done = ok
    return ok
