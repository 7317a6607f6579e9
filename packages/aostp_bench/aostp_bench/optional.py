"""Optional libraries of the bench (extras of aostp_bench's setup.cfg), imported on first use."""

from __future__ import annotations

import importlib
from types import ModuleType


def require(module: str, needed_for: str, extra: str) -> ModuleType:
    """Import ``module``; if it is not installed, one clear error naming the pip extra."""
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        top = module.split(".")[0]
        raise ModuleNotFoundError(f"{needed_for} needs {top}, which is not installed: "
                                  f"pip install 'aostp_bench[{extra}]'", name=top) from exc
