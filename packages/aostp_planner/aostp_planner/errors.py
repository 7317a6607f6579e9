"""Exception hierarchy of the AOSTP planner.

Every error the planner raises on purpose derives from :class:`AostpError`. Errors caused
by invalid user input additionally derive from :class:`ValueError`, so callers that only
know the standard library can still catch them.
"""

from __future__ import annotations


class AostpError(Exception):
    """Base class of all deliberate AOSTP planner errors."""


class InputError(AostpError, ValueError):
    """Invalid user input (wrong shape, NaN/inf, out of range)."""


class UnreachableError(InputError):
    """A Cartesian target lies outside the reachable workspace of the robot."""


class JointLimitError(InputError):
    """A target is reachable, but only by configurations that violate the joint limits."""
