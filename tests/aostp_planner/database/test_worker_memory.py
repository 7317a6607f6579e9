"""A build worker reuses freed arrays although its nanny set MALLOC_TRIM_THRESHOLD_."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

_CHILD = r"""
import resource, sys
import numpy as np
from aostp_planner.database.worker_memory import keep_freed_memory
if sys.argv[1] == "tuned":
    assert keep_freed_memory()
for _ in range(5):                      # warm-up
    np.ones(2596 * 21).sum()
before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
for _ in range(200):                    # one NLP Jacobian (436 KiB) made and freed per step
    np.ones(2596 * 21).sum()
print(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
"""


def _page_faults(mode: str) -> int:
    env = {**os.environ, "MALLOC_TRIM_THRESHOLD_": "65536"}   # what a Dask nanny sets
    out = subprocess.run([sys.executable, "-c", _CHILD, mode], env=env, check=True,
                         capture_output=True, text=True, timeout=120)
    return int(out.stdout.strip())


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc mallopt")
def test_freed_arrays_are_reused_after_keep_freed_memory() -> None:
    plain, tuned = _page_faults("plain"), _page_faults("tuned")
    # plain: every 436 KiB array is mmap'ed afresh, about 107 page faults each
    assert plain > 200 * 50
    assert tuned < plain / 20
