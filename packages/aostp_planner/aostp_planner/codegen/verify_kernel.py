"""The compiled kernel of :meth:`FastVerifier.check <aostp_planner.fast_verify.FastVerifier>`.

What it holds: the SX functions of one point (:func:`point_functions`), the C written from
their instructions (:func:`generate_source`), the plan of the points to evaluate
(:class:`Grids`, :class:`Plan`), the library's cache key (:func:`library_path`), its build
(:func:`kernel_library`) and the loaded kernel (:class:`Kernel`, :func:`compiled_kernel`). It
does not import the verifier: :mod:`aostp_planner.fast_verify` passes its configuration and
its grids.

The check's arithmetic is three CasADi SX functions of one point, built from the same
expressions as the NumPy path (:func:`~aostp_planner.model.dynamics.torque_split`):

* ``state``: theta, thetadot, thetaddot and beta at a point from its basis rows, exactly as
  ``FastVerifier._state``; per spline subinterval only its ``order`` nonzero basis functions
  enter (the others are exactly zero there: 5 instead of 8 multiply-adds per function);
* ``limits``: the ratios |theta|/theta_max, |thetadot|/thetadot_max and the torque ratio at
  the worse chance mass (their maxima over the joints) and a sentinel sum;
* ``quadrature``: dt and dt E[sum u^2] at a quadrature node.

Each is written out as one C loop over the points of a block (structure of arrays), which the
compiler vectorises (``#pragma GCC ivdep``: the rows of a point are distinct array entries, so
no run-time alias checks are needed, which GCC gives up on beyond ten pairs); the
trigonometric functions are computed between ``state`` and the rest by :data:`SINCOS`, a
branch-free sine and cosine that vectorises as well (glibc's scalar sincos took 70 % of the
kernel's time). One C function runs every block of the check grid and of the quadrature nodes
(the basis rows come from the verifier at run time, see :class:`Plan`) and returns
:data:`OUTPUTS`.

The C code is generated from the SX instructions, compiled with the system C compiler and
cached on disk like the solver (:mod:`aostp_planner.codegen.cache`: ``$AOSTP_CACHE_DIR`` or
``~/.cache/aostp``, in ``fast_verify/``; ``AOSTP_SOLVER_BUILD=expand``, no compiler or a
failed build in ``auto`` mode: not compiled). The file name carries a hash of the generated
source, the compiler flags and the source of the generator itself (this module and
:mod:`~aostp_planner.codegen.cache`), so a changed kernel or build is compiled anew. Not
compiled, the verifier keeps its NumPy path: CasADi's virtual machine (an SX function mapped
over the points) is slower than NumPy.
"""

from __future__ import annotations

import ctypes
import functools
import hashlib
import logging
import math
import threading
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, TypeVar

import casadi as ca
import numpy as np

from aostp_planner.codegen import cache
from aostp_planner.model.dynamics import torque_split
from aostp_planner.spline import BSplineBasis

if TYPE_CHECKING:
    from aostp_planner.config import AostpConfig
    from aostp_planner.spline import TimeQuadrature

T = TypeVar("T")

LOG = logging.getLogger(__name__)
FORMAT_VERSION = "2"
NAME = "aostp_fast_verify"
#: -O3 vectorises the point loops; no FMA contraction and IEEE division/sqrt (no fast-math),
#: so every operation rounds as in the NumPy path; -fno-math-errno lets sqrt be one instruction.
COMPILE_FLAGS = ("-O3", "-fno-math-errno", "-ffp-contract=off", "-fPIC", "-shared")
#: Tried first: the point loops also as AVX2 clones, chosen at load time by the CPU (the same
#: operations, 4 instead of 2 points per instruction); without them if the compiler refuses.
CLONE_FLAGS = ("-DAOSTP_FV_CLONES",)
#: Points per block: the work arrays of one block live on the C stack (21 x 256 doubles).
BLOCK = 256

#: The kernel's input vector, in order: name and length as (multiple of K, constant), K the
#: coefficients per spline; gamma_theta joint by joint, c = 1/(1 - s_j).
PARAMETERS: tuple[tuple[str, tuple[int, int]], ...] = (
    ("gamma_beta", (1, 0)), ("gamma_theta", (3, 0)), ("c", (0, 1)),
    ("mass_lo", (0, 1)), ("mass_hi", (0, 1)), ("mass_mean", (0, 1)), ("mass_sigma", (0, 1)),
    ("theta_max", (0, 3)), ("thetadot_max", (0, 3)), ("tau_max", (0, 3)),
)
#: The kernel's outputs: maxima over the check grid of |theta|/theta_max, |thetadot|/
#: thetadot_max and the torque ratio at the worse chance mass; min beta without the end point;
#: duration and energy by the time quadrature; a sentinel: the sum of the inputs and of
#: intermediate values of every grid point, not finite if any of them is not finite.
OUTPUTS = ("theta_ratio", "thetadot_ratio", "peak_torque_ratio", "min_beta", "duration",
           "energy", "sentinel")
_STATE = 11   # theta (3), thetadot (3), thetaddot (3), beta, theta_2 + theta_3
_TRIG = 6     # sin/cos of theta_2, theta_3, theta_2 + theta_3 (the order of dynamics._trig)
_LIMITS = 4   # outputs of the limits function
_GRID, _QUAD = 0, 1  # chunk kinds of the plan

#: C: sine and cosine of x, branch-free (integer bit operations select the quadrant), so the
#: loop over the points vectorises. Reduction x = n pi/2 + y by the two Cody-Waite rounds of
#: fdlibm's e_rem_pio2.c (pi/2 in three parts, good to 118 bits; n pi/2 part 1 is exact for
#: |n| < 2^20), then the kernels of fdlibm's k_sin.c / k_cos.c with the tail of y (FreeBSD
#: msun). Measured against sinl/cosl on 3e6 random x each in [-4, 4] and [-8, 8]: max error
#: 0.78 ulp (glibc: 0.52); about 3 % of results differ from glibc's by one ulp. |x| > 2^19
#: (the reduction is no longer exact) and non-finite x give NaN: the check then falls back to
#: the NumPy path. The constants and kernel formulas are fdlibm's, under its notice (below).
SINCOS = r"""
/* Constants and kernel formulas from fdlibm (e_rem_pio2.c, k_sin.c, k_cos.c):
 * Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
 * Developed at SunPro, a Sun Microsystems, Inc. business.
 * Permission to use, copy, modify, and distribute this software is freely granted,
 * provided that this notice is preserved. */
static inline void fv_sincos(double x, double* s, double* c) {
  const double toint = 6755399441055744.0, invpio2 = 6.36619772367581382433e-01;
  const double pio2_1 = 1.57079632673412561417e+00, pio2_2 = 6.07710050630396597660e-11;
  const double pio2_2t = 2.02226624879595063154e-21;
  const double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
               S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
               S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
               C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
               C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const uint64_t nan_bits = 0x7ff8000000000000ULL;
  /* n = rint(x 2/pi) by the 1.5 2^52 shift: t holds n mod 2^51 in its low mantissa bits */
  double t = x * invpio2 + toint, fn = t - toint;
  double r = x - fn * pio2_1, w = fn * pio2_2, u = r;
  double y0, y1, z, zz, v, rs, ks, rc, hz, one_hz, kc;
  uint64_t q, bs, bc, odd, sin_bits, cos_bits, big;
  r = u - w;
  w = fn * pio2_2t - ((u - r) - w);
  y0 = r - w;
  y1 = (r - y0) - w;
  z = y0 * y0;
  zz = z * z;
  v = z * y0;
  rs = S2 + z * (S3 + z * S4) + z * zz * (S5 + z * S6);
  ks = y0 - ((z * (0.5 * y1 - v * rs) - y1) - v * S1);
  rc = z * (C1 + z * (C2 + z * C3)) + zz * zz * (C4 + z * (C5 + z * C6));
  hz = 0.5 * z;
  one_hz = 1.0 - hz;
  kc = one_hz + (((1.0 - one_hz) - hz) + (z * rc - y0 * y1));
  /* quadrant n mod 4: odd swaps sin and cos; sin < 0 in 2, 3, cos < 0 in 1, 2 */
  memcpy(&q, &t, 8);
  memcpy(&bs, &ks, 8);
  memcpy(&bc, &kc, 8);
  odd = (uint64_t)0 - (q & 1);
  sin_bits = ((bs & ~odd) | (bc & odd)) ^ ((q & 2) << 62);
  cos_bits = ((bc & ~odd) | (bs & odd)) ^ (((q + 1) & 2) << 62);
  big = fabs(x) > 524288.0 ? ~(uint64_t)0 : 0;  /* !(|x| <= 2^19), NaN included */
  sin_bits |= big & nan_bits;
  cos_bits |= big & nan_bits;
  memcpy(s, &sin_bits, 8);
  memcpy(c, &cos_bits, 8);
}

/* one angle per call: the outputs are separate restrict arrays (no alias checks) */
FV_LOOP void fv_sincos_loop(long n, const double* restrict x, double* restrict s,
                           double* restrict c) {
  long k;
  for (k=0; k<n; ++k) fv_sincos(x[k], s+k, c+k);
}
"""


def parameter_layout(K: int) -> dict[str, slice]:
    """Where each entry of :data:`PARAMETERS` lies in the kernel's input vector."""
    layout, at = {}, 0
    for name, (per_k, const) in PARAMETERS:
        layout[name] = slice(at, at + per_k * K + const)
        at += per_k * K + const
    return layout


def kernel_basis(config: AostpConfig) -> BSplineBasis:
    """The spline basis of ``config``'s problem: the one of its kernel and of its verifier."""
    return BSplineBasis(config.problem.intervals, config.problem.order)


# -- the SX functions of one point --------------------------------------------------------------
def point_functions(config: AostpConfig) -> tuple[ca.Function, ca.Function, ca.Function]:
    """(state, limits, quadrature) as SX functions of one point (see the module docstring)."""
    robot = config.robot
    M = kernel_basis(config).order
    rows, coef, c = ca.SX.sym("rows", 3 * M), ca.SX.sym("coef", 4 * M), ca.SX.sym("c")
    b, b1, b2 = rows[0:M], rows[M:2 * M], rows[2 * M:3 * M]
    gamma_beta = coef[0:M]
    gamma_theta = ca.horzcat(*(coef[(i + 1) * M:(i + 2) * M] for i in range(3))).T  # (3, M)
    th = ca.mtimes(gamma_theta, b)
    d1, d2 = ca.mtimes(gamma_theta, b1), ca.mtimes(gamma_theta, b2)
    beta, dbeta = ca.dot(b, gamma_beta), ca.dot(b1, gamma_beta)
    qd = c * d1 * ca.sqrt(ca.fmax(beta, 0.0))
    qdd = c * c * (d2 * beta + 0.5 * d1 * dbeta)
    state = ca.Function("state", [rows, coef, c], [ca.vertcat(th, qd, qdd, beta, th[1] + th[2])])

    x, trig = ca.SX.sym("x", _STATE - 1), ca.SX.sym("trig", _TRIG)
    th, qd, qdd, beta = x[0:3], x[3:6], x[6:9], x[9]
    tau0, tau1 = torque_split(robot, th, qd, qdd, tuple(trig[i] for i in range(_TRIG)))
    lo, hi = ca.SX.sym("lo"), ca.SX.sym("hi")
    th_max, thd_max, tau_max = (ca.SX.sym(n, 3) for n in ("th_max", "thd_max", "tau_max"))
    ratio = ca.fmax(ca.fabs(tau0 + lo * tau1), ca.fabs(tau0 + hi * tau1)) / tau_max
    sentinel = th[0] + beta + ca.sum1(tau0 + tau1)
    limits = ca.Function(
        "limits", [x, trig, ca.vertcat(lo, hi, th_max, thd_max, tau_max)],
        [ca.vertcat(ca.mmax(ca.fabs(th) / th_max), ca.mmax(ca.fabs(qd) / thd_max),
                    ca.mmax(ratio), sentinel)])

    node, mean, sigma = ca.SX.sym("node", 2), ca.SX.sym("mean"), ca.SX.sym("sigma")
    volt2 = np.asarray(robot.tau_per_volt) ** 2
    expected_u2 = ca.sum1(((tau0 + mean * tau1) ** 2 + sigma**2 * tau1**2) / volt2)
    dt = node[0] / (c * ca.sqrt(beta / node[1]))  # node: quadrature weight, jac2
    quadrature = ca.Function("quadrature", [x, trig, node, ca.vertcat(c, mean, sigma)],
                             [ca.vertcat(dt, dt * expected_u2)])
    return state, limits, quadrature


# -- C from SX instructions ------------------------------------------------------------------------
_BINARY = {ca.OP_ADD: "{0}+{1}", ca.OP_SUB: "{0}-{1}", ca.OP_MUL: "{0}*{1}",
           ca.OP_DIV: "{0}/{1}", ca.OP_FMAX: "({0}>{1}?{0}:{1})",
           ca.OP_FMIN: "({0}<{1}?{0}:{1})"}
_UNARY = {ca.OP_NEG: "-{0}", ca.OP_SQ: "{0}*{0}", ca.OP_TWICE: "{0}+{0}",
          ca.OP_SQRT: "sqrt({0})", ca.OP_FABS: "fabs({0})", ca.OP_ASSIGN: "{0}"}
_OP_NAMES = {getattr(ca, n): n for n in dir(ca) if n.startswith("OP_")}


def _literal(value: float) -> str:
    """A double constant as C source (NaN and infinities by the macros of math.h)."""
    if math.isnan(value):
        return "NAN"
    if math.isinf(value):
        return "INFINITY" if value > 0 else "-INFINITY"
    return repr(float(value))


def emit_loop(name: str, f: ca.Function, mapped: tuple[bool, ...]) -> str:
    """A C function ``name(n, i0, i1, .., o0, ..)`` evaluating ``f`` at n points: a mapped
    input or output is a structure of arrays (entry r of point k at [r*n + k]), the others
    are the same for every point. fmax/fmin are comparisons, which vectorise; their NaN
    behaviour does not matter (a non-finite value sends the check to the NumPy path)."""
    args = ["long n"] + [f"const double* restrict i{i}" for i in range(f.n_in())]
    args += [f"double* restrict o{i}" for i in range(f.n_out())]
    lines = []
    for k in range(f.n_instructions()):
        op, ins, outs = f.instruction_id(k), f.instruction_input(k), f.instruction_output(k)
        if op == ca.OP_INPUT:
            at = f"{ins[1]}*n+k" if mapped[ins[0]] else f"{ins[1]}"
            lines.append(f"w{outs[0]}=i{ins[0]}[{at}];")
        elif op == ca.OP_OUTPUT:
            lines.append(f"o{outs[0]}[{outs[1]}*n+k]=w{ins[0]};")
        elif op == ca.OP_CONST:
            lines.append(f"w{outs[0]}={_literal(f.instruction_constant(k))};")
        elif op in _BINARY:
            lines.append(f"w{outs[0]}=" + _BINARY[op].format(f"w{ins[0]}", f"w{ins[1]}") + ";")
        elif op in _UNARY:
            lines.append(f"w{outs[0]}=" + _UNARY[op].format(f"w{ins[0]}") + ";")
        else:
            raise ValueError(f"{name}: SX operation {_OP_NAMES.get(op, op)} not supported")
    work = ", ".join(f"w{i}" for i in range(max(f.sz_w(), 1)))
    body = "\n    ".join(lines)
    return (f"FV_LOOP void {name}({', '.join(args)}) {{\n  long k;\n#pragma GCC ivdep\n"
            f"  for (k=0; k<n; ++k) {{\n"
            f"    double {work};\n    {body}\n  }}\n}}\n")


def generate_source(config: AostpConfig) -> str:
    """The C source of the kernel of ``config`` (its signature: the comment above
    ``aostp_fast_verify`` in it)."""
    state, limits, quadrature = point_functions(config)
    basis = kernel_basis(config)
    K, M = basis.size, basis.order
    at = parameter_layout(K)
    n_par = at["tau_max"].stop
    c_at, lo_at, hi_at = at["c"].start, at["mass_lo"].start, at["mass_hi"].start
    mean_at, sigma_at, lim_at = at["mass_mean"].start, at["mass_sigma"].start, at["theta_max"].start
    gb_at, gt_at = at["gamma_beta"].start, at["gamma_theta"].start
    n_lim = n_par - lim_at  # theta_max, thetadot_max, tau_max: the inputs of limits after lo, hi
    b = BLOCK
    return f"""/* FastVerifier kernel by aostp_planner.codegen, format {FORMAT_VERSION}. */
#include <math.h>
#include <stdint.h>
#include <string.h>
#ifdef AOSTP_FV_CLONES
#define FV_LOOP __attribute__((target_clones("avx2", "default"))) static
#else
#define FV_LOOP static
#endif
{SINCOS}
{emit_loop("fv_state", state, (True, False, False))}
{emit_loop("fv_limits", limits, (True, True, False))}
{emit_loop("fv_quadrature", quadrature, (True, True, True, False))}
static void fv_trig(long n, const double* x, double* t) {{
  fv_sincos_loop(n, x + 1*n, t + 0*n, t + 1*n);
  fv_sincos_loop(n, x + 2*n, t + 2*n, t + 3*n);
  fv_sincos_loop(n, x + {_STATE - 1}*n, t + 4*n, t + 5*n);
}}

/* p[{n_par}]: the parameters; out[{len(OUTPUTS)}]; plan: n_chunks, then per chunk kind (0 grid,
   1 quadrature), first basis column j, points n (<= {b}), offset of the basis rows in data,
   grid: 1 if the chunk counts for min beta / quadrature: offset of its nodes in data.
   Returns 0, or 1 if the plan is invalid. */
int {NAME}(const double* p, double* out, const double* data, const long long* plan) {{
  double coef[{4 * M}], lim[{2 + n_lim}], quad[3];
  double x[{_STATE * b}], t[{_TRIG * b}], r[{_LIMITS * b}];
  double th_r = -INFINITY, thd_r = -INFINITY, peak = -INFINITY, min_beta = INFINITY;
  double duration = 0.0, energy = 0.0, sentinel = 0.0;
  long long c, nc = plan[0];
  long i, k, j, n;
  for (i = 0; i < {n_par}; ++i) sentinel += p[i];
  lim[0] = p[{lo_at}]; lim[1] = p[{hi_at}];
  for (i = 0; i < {n_lim}; ++i) lim[2 + i] = p[{lim_at} + i];
  quad[0] = p[{c_at}]; quad[1] = p[{mean_at}]; quad[2] = p[{sigma_at}];
  for (c = 0; c < nc; ++c) {{
    const long long* ch = plan + 1 + 5 * c;
    j = (long)ch[1];
    n = (long)ch[2];
    if (n < 1 || n > {b} || j < 0 || j > {K - M}) return 1;
    for (i = 0; i < {M}; ++i) {{
      coef[i] = p[{gb_at} + j + i];
      coef[{M} + i] = p[{gt_at} + j + i];
      coef[{2 * M} + i] = p[{gt_at + K} + j + i];
      coef[{3 * M} + i] = p[{gt_at + 2 * K} + j + i];
    }}
    fv_state(n, data + ch[3], coef, p + {c_at}, x);
    fv_trig(n, x, t);
    if (ch[0] == {_GRID}) {{
      fv_limits(n, x, t, lim, r);
      for (k = 0; k < n; ++k) {{
        if (r[k] > th_r) th_r = r[k];
        if (r[n + k] > thd_r) thd_r = r[n + k];
        if (r[2 * n + k] > peak) peak = r[2 * n + k];
        sentinel += r[3 * n + k];
      }}
      if (ch[4]) for (k = 0; k < n; ++k) if (x[9 * n + k] < min_beta) min_beta = x[9 * n + k];
    }} else {{
      fv_quadrature(n, x, t, data + ch[4], quad, r);
      for (k = 0; k < n; ++k) {{
        duration += r[k];
        energy += r[n + k];
      }}
    }}
  }}
  out[0] = th_r; out[1] = thd_r; out[2] = peak; out[3] = min_beta;
  out[4] = duration; out[5] = energy; out[6] = sentinel;
  return 0;
}}
"""


# -- the plan: basis rows of the verifier's grids, by block ---------------------------------------
@dataclass(frozen=True)
class Grids:
    """The points a kernel evaluates (those of a FastVerifier): the check grid ``s`` with the
    basis rows ``rows`` = (B, B', B'') at it, and the time quadrature with the rows
    ``quadrature_rows`` at its nodes."""

    basis: BSplineBasis
    s: np.ndarray
    rows: tuple[np.ndarray, ...]
    quadrature: TimeQuadrature
    quadrature_rows: tuple[np.ndarray, ...]


@dataclass(frozen=True)
class Plan:
    """The kernel's ``data`` (basis rows and quadrature nodes) and ``plan`` arrays."""

    data: np.ndarray
    chunks: np.ndarray

    @classmethod
    def of(cls, grids: Grids) -> Plan:
        """The plan of ``grids``: per subinterval the nonzero basis rows, in blocks of
        :data:`BLOCK` points (a RuntimeError if a row is not zero outside its support)."""
        basis = grids.basis
        L, M = basis.intervals, basis.order
        q = grids.quadrature
        pieces: list[np.ndarray] = []
        chunks: list[tuple[int, int, int, int, int]] = []
        offset = 0

        def add(values: np.ndarray) -> int:
            """Append ``values`` to the data; their offset in it."""
            nonlocal offset
            pieces.append(np.ascontiguousarray(values, dtype=float).ravel())
            offset += values.size
            return offset - values.size

        last = len(grids.s) - 1
        for kind, s, mats in ((_GRID, grids.s, grids.rows),
                              (_QUAD, q.nodes, grids.quadrature_rows)):
            interval = np.minimum((np.clip(s, 0.0, 1.0) * L).astype(int), L - 1)  # evaluate()
            for j in range(L):
                idx = np.flatnonzero(interval == j)
                for mat in mats:
                    if np.any(np.delete(mat[idx], np.s_[j:j + M], axis=1) != 0.0):
                        raise RuntimeError(f"basis rows outside their support on subinterval {j}")
                if kind == _GRID and idx.size and idx[-1] == last:  # the end point: no min beta
                    groups = [idx[:-1], idx[-1:]]
                else:
                    groups = [idx]
                for group in groups:
                    for start in range(0, group.size, BLOCK):
                        part = group[start:start + BLOCK]
                        rows = add(np.hstack([mat[part, j:j + M] for mat in mats]).T)
                        if kind == _GRID:
                            extra = int(part[-1] != last)
                        else:
                            extra = add(np.vstack([q.weights[part], q.jac2[part]]))
                        chunks.append((kind, j, part.size, rows, extra))
        flat = np.array([len(chunks), *np.ravel(chunks)], dtype=np.int64)
        return cls(np.concatenate(pieces), flat)


# -- compile, cache, load --------------------------------------------------------------------------
@functools.cache
def generator_digest() -> str:
    """Hash of the code that writes and builds the kernel: this module and codegen.cache."""
    return cache.file_digest(Path(__file__), Path(cache.__file__))


def library_path(source: str) -> Path:
    """Where the library of ``source`` is cached: the name hashes the source, the compiler
    flags and the generator (:func:`generator_digest`)."""
    text = "\0".join([source, *COMPILE_FLAGS, *CLONE_FLAGS, generator_digest()])
    digest = hashlib.sha256(text.encode()).hexdigest()[:16]
    return cache.cache_dir() / "fast_verify" / f"{NAME}_{digest}.so"


def compiled_library(source: str, compiler: str) -> Path:
    """The shared library of ``source``, compiled at first use (one process at a time): with
    the AVX2 clones if the compiler takes them, else without."""
    target = library_path(source)
    cache.build_libraries(target.parent, (target.stem,),
                          lambda tmp: (tmp / f"{target.stem}.c").write_text(source), compiler,
                          ((*COMPILE_FLAGS, *CLONE_FLAGS), COMPILE_FLAGS), "the fast verifier",
                          "once, a few seconds")
    return target


class Kernel:
    """The compiled kernel bound to one verifier's plan: ``kernel(p) -> outputs`` (7 floats).
    Thread-safe: the C work arrays are on the C stack, the input and output buffers are per
    thread (ctypes releases the GIL during the call)."""

    def __init__(self, path: Path, library: ctypes.CDLL, plan: Plan, n_parameters: int) -> None:
        """Bind the function of the loaded ``library`` (from ``path``) to ``plan``."""
        self.path = path
        self._function = getattr(library, NAME)
        self._function.restype = ctypes.c_int
        self._function.argtypes = [ctypes.c_void_p] * 4
        self.plan = plan  # keeps the arrays alive: the kernel reads them by address
        self._data = plan.data.ctypes.data
        self._chunks = plan.chunks.ctypes.data
        self.n_parameters = n_parameters
        self._local = threading.local()

    def _buffers(self) -> tuple[np.ndarray, int, ctypes.Array, int]:
        """This thread's input buffer (as an array and its address) and output buffer: made
        once per thread, so a call creates no array (numpy's ``.ctypes`` costs 3 us)."""
        buffers = getattr(self._local, "buffers", None)
        if buffers is None:
            p_buf = (ctypes.c_double * self.n_parameters)()
            out = (ctypes.c_double * len(OUTPUTS))()
            buffers = (np.frombuffer(p_buf), ctypes.addressof(p_buf), out, ctypes.addressof(out))
            self._local.buffers = buffers
        return buffers

    def __call__(self, p: np.ndarray, index: np.ndarray | None = None,
                 values: np.ndarray | None = None) -> list[float]:
        """The kernel's :data:`OUTPUTS` for the input vector ``p`` (see :data:`PARAMETERS`),
        with ``values`` in place of its entries at ``index`` if given (``p`` is not changed)."""
        if p.shape != (self.n_parameters,) or p.dtype != np.float64 or not p.flags.c_contiguous:
            raise ValueError(f"kernel parameters must be {self.n_parameters} contiguous floats")
        view, p_at, out, out_at = self._buffers()
        view[:] = p
        if index is not None:
            view[index] = values
        if self._function(p_at, out_at, self._data, self._chunks) != 0:
            raise RuntimeError("fast verifier kernel: invalid plan")
        return out[:]


_SOURCES: dict[str, str] = {}
_LOADED: dict[Path, ctypes.CDLL] = {}
_LOCK = threading.Lock()


def _unless_failed(build: Callable[[], T]) -> T | None:
    """``build()`` in the terms of the build mode: None in ``expand`` mode; a missing compiler
    or a failed build is a warning and None in ``auto`` mode and raises in ``compile`` mode."""
    mode = cache.build_mode()
    if mode == "expand":
        return None
    try:
        return build()
    except (RuntimeError, ValueError, OSError) as exc:
        if mode == "compile":
            raise
        LOG.warning("fast verifier not compiled, it uses NumPy (several times slower): %s",
                    exc)
        return None


def _library(config: AostpConfig) -> Path:
    """The library of ``config``'s kernel, generated (once per process) and compiled (once)."""
    compiler = cache.find_compiler()
    if compiler is None:
        raise RuntimeError("no C compiler found (apt-get install gcc)")
    with _LOCK:
        key = config.codegen_hash()
        if key not in _SOURCES:
            _SOURCES[key] = generate_source(config)
        return compiled_library(_SOURCES[key], compiler)


def kernel_library(config: AostpConfig) -> Path | None:
    """The shared library of ``config``'s kernel, compiled if it is not in the cache; None if
    it is not compiled (see :func:`compiled_kernel`)."""
    return _unless_failed(lambda: _library(config))


def compiled_kernel(config: AostpConfig, grids: Grids) -> Kernel | None:
    """The compiled kernel of ``config`` bound to ``grids`` (generated, compiled and loaded
    once), or None: ``AOSTP_SOLVER_BUILD=expand``, or no compiler / a failed build in ``auto``
    mode (a warning; ``compile`` mode raises instead)."""

    def build() -> Kernel:
        """Generate, compile and load the library; bind it to the plan of ``grids``."""
        if grids.basis != kernel_basis(config):
            raise ValueError(f"grids of {grids.basis}, the kernel has {kernel_basis(config)}")
        path = _library(config)
        with _LOCK:
            if path not in _LOADED:
                _LOADED[path] = ctypes.CDLL(str(path))
            library = _LOADED[path]
        n_parameters = parameter_layout(grids.basis.size)["tau_max"].stop
        return Kernel(path, library, Plan.of(grids), n_parameters)

    return _unless_failed(build)
