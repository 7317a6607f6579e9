"""Argument types shared by the ``aostp`` subcommands."""

from __future__ import annotations

import argparse
import math


def finite_float(text: str) -> float:
    """An argparse type: a finite number, refused with a one-line message otherwise."""
    try:
        value = float(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from exc
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"not a finite number: {text!r}")
    return value
