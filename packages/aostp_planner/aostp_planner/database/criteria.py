"""Criteria on a grid line of optimal coefficients (section 8.2-8.3).

* singularity criterion (8.7): an interval ]p^eta, p^eta+1[ is a singularity interval when
  for some coefficient k
      |(g_k^eta+1 - g_k^eta) / dp| > min(10, 0.05 |g_k^eta| / dp)
  (absolute slope above tan 84.29 deg, or a relative change above 5 %);
* decision criterion (8.27)/(8.28): expanding coefficient k to first order from a node with
  derivative d beats zeroth order at the other node iff d (q - d/2) > 0, q the secant slope;
  the same form holds expanding from the right node with its own derivative;
* active-set change: the fraction of constraint rows whose (strictly active) status differs
  between the two nodes of an interval (the dissertation's 0.8 % observation).
"""

from __future__ import annotations

import numpy as np

ABS_SLOPE = 10.0
REL_CHANGE = 0.05


def singular_intervals(x: np.ndarray, p: np.ndarray) -> np.ndarray:
    """(n-1,) bool: intervals violating (8.7). x: (n, K) coefficients along p: (n,)."""
    dp = np.diff(p)[:, None]
    slope = np.abs(np.diff(x, axis=0) / dp)
    bound = np.minimum(ABS_SLOPE, REL_CHANGE * np.abs(x[:-1]) / dp)
    return np.any(slope > bound, axis=1)


def singular_coefficients(x: np.ndarray, p: np.ndarray) -> np.ndarray:
    """(n-1, K) bool: which coefficients violate (8.7) on each interval."""
    dp = np.diff(p)[:, None]
    return np.abs(np.diff(x, axis=0) / dp) > np.minimum(ABS_SLOPE,
                                                        REL_CHANGE * np.abs(x[:-1]) / dp)


def first_order_flags(x: np.ndarray, d: np.ndarray, p: np.ndarray) -> tuple[np.ndarray,
                                                                            np.ndarray]:
    """Decision flags (n-1, K) for expanding from the left and from the right node.

    x: (n, K) coefficients, d: (n, K) their derivatives along p, p: (n,).
    """
    q = np.diff(x, axis=0) / np.diff(p)[:, None]
    d_left, d_right = d[:-1], d[1:]
    return d_left * (q - 0.5 * d_left) > 0.0, d_right * (q - 0.5 * d_right) > 0.0


def active_set_change(active: np.ndarray) -> np.ndarray:
    """(n-1,) fraction of rows whose active status changes across each interval."""
    return np.mean(active[1:] != active[:-1], axis=1)
