"""The lookup's fast path against the path it replaces, and the kernel's own sine and cosine.

The fast path (``TrajectoryDatabase.lookup`` with ``FastVerifier.prepare`` / ``check_free``,
the precomputed node arrays of ``predict``) must give the previous answer exactly: the same
method, node and coefficients bit for bit and the same QuickCheck (both run the same compiled
kernel on the same input vector). The kernel's verdict must also be the NumPy reference's
(``check_reference``, whose sine and cosine are NumPy's), its figures equal to rounding.
"""

from __future__ import annotations

import math
import threading
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from aostp_planner.database import lookup as lookup_module
from aostp_planner.database.lookup import TrajectoryDatabase
from aostp_planner.database.storage import default_path
from aostp_planner.fast_verify import FastVerifier, QuickCheck
from aostp_planner.problem import coefficients
from aostp_planner.solve import Solution

SCENARIOS = (2, 4, 5, 6, 7)
#: Random queries per database inside the grid, beyond it (extrapolated by up to 1.4 steps)
#: and inside singularity intervals (both neighbours, both orders are verified there).
INSIDE, OUTSIDE, SINGULAR = 150, 30, 30
FIELDS = ("max_violation", "peak_torque_ratio", "min_beta", "duration", "energy", "objective")
#: Kernel against the NumPy reference: relative agreement of the figures (sine and cosine of
#: the kernel are within 0.78 ulp, NumPy's within 0.52; observed 1e-15) and absolute of the
#: violation (a ratio near 1 minus 1, see test_fast_verify).
REL, VIOLATION_ABS = 1e-9, 1e-13
#: The reason of an answer from an optimum stored inside the interval (after both nodes'
#: candidates failed; not part of the previous lookup), if the module has that step.
INNER = getattr(lookup_module, "INNER_REASON", None)


def previous_lookup(db: TrajectoryDatabase, values: dict[str, float]
                    ) -> tuple[str, int | None, np.ndarray | None, QuickCheck | None]:
    """(method, node, x, check) by the lookup before the fast path: the database indexed per
    call, the coefficient matrices by problem.coefficients, FastVerifier.check (no fallback:
    a query no candidate answers gives method "fallback")."""
    located = db._locate(values)
    if isinstance(located, str):
        return "out_of_range", None, None, None
    idx, frac = located
    inp = db.input_for(values)
    key = db._interval_key(idx)
    left = db._flat(idx)
    right_idx = list(idx)
    right_idx[db._d] += 1
    right = db._flat(right_idx)
    fl, fr = db.first_left[key], db.first_right[key]

    def predict(node: int, flags: np.ndarray) -> np.ndarray:
        c = db.contents
        query = np.array([values[db._axes[k][0]] for k in db._sens_pos])
        dp = query - c.inputs[node, db._sens_pos]
        return c.x[node] + np.where(flags, c.jacobian[node][:, db._sens_cols] @ dp, 0.0)

    def candidate(x: np.ndarray) -> QuickCheck:
        gb, gt = coefficients(db.verifier.basis, x, inp.parameter_vector(*db._k))
        m = inp.mass
        return db.verifier.check(gb, gt, inp.start.s, m.interval, m.mean, m.sigma)

    if not db.singular[key]:
        order = [(left, fl), (right, fr)] if frac <= 0.5 else [(right, fr), (left, fl)]
        for n_try, (node, flags) in enumerate(order):
            x = predict(node, flags)
            check = candidate(x)
            if check.ok:
                method = ("order1" if flags.any() else "order0") if n_try == 0 else "neighbour"
                return method, node, x, check
        return "fallback", None, None, None
    best = None
    for node, flags in ((left, fl), (right, fr)):
        for use in (flags, np.zeros_like(flags)):
            x = predict(node, use)
            check = candidate(x)
            if check.ok and (best is None or check.objective < best[0]):
                best = (check.objective, node, x, check)
    if best is None:
        return "fallback", None, None, None
    method = "approximate_in_singularity" if db.spec.fallback == "approximate" else "neighbour"
    return method, best[1], best[2], best[3]


def queries(db: TrajectoryDatabase, rng: np.random.Generator) -> list[dict[str, float]]:
    """Queries inside the grid, just outside it, and in singularity intervals."""
    axes = db.spec.axes
    out = [{a.name: float(rng.uniform(a.start, a.stop)) for a in axes} for _ in range(INSIDE)]
    for _ in range(OUTSIDE):
        q = {a.name: float(rng.uniform(a.start, a.stop)) for a in axes}
        a = axes[int(rng.integers(len(axes)))]
        side = rng.choice((-1.0, 1.0))
        edge = a.stop if side > 0 else a.start
        q[a.name] = float(edge + side * rng.uniform(0.0, 1.4) * a.step)
        out.append(q)
    keys = np.argwhere(db.singular)
    cross = [k for k in range(len(axes)) if k != db._d]
    for key in keys[rng.permutation(len(keys))[:SINGULAR]]:
        q = {}
        for pos, k in enumerate(cross):
            a = axes[k]
            q[a.name] = float(a.start + a.step * (key[pos] + rng.uniform(-0.4, 0.4)))
        a = axes[db._d]
        q[a.name] = float(a.start + a.step * (key[-1] + rng.uniform(0.01, 0.99)))
        out.append(q)
    return out


def assert_same_check(new: QuickCheck, old: QuickCheck) -> None:
    """Bit for bit (the same kernel on the same input vector)."""
    for name in (*FIELDS, "points"):
        a, b = getattr(new, name), getattr(old, name)
        assert a == b or (math.isnan(a) and math.isnan(b)), f"{name}: {a!r} vs {b!r}"


def assert_as_reference(check: QuickCheck, ref: QuickCheck) -> None:
    """The kernel's QuickCheck against the NumPy reference: the same verdict, figures to
    rounding."""
    assert check.ok == ref.ok
    for name in FIELDS:
        a, b = getattr(check, name), getattr(ref, name)
        if name == "max_violation":
            assert a == pytest.approx(b, rel=REL, abs=VIOLATION_ABS), name
        else:
            assert a == pytest.approx(b, rel=REL, abs=0.0), f"{name}: {a} vs {b}"


@pytest.fixture(scope="module", params=SCENARIOS)
def database(request, solver) -> TrajectoryDatabase:
    scenario = request.param
    if not Path(default_path(scenario)).exists():
        pytest.skip(f"database of scenario {scenario} not built")
    db = TrajectoryDatabase.load(scenario, solver=solver)
    if db.verifier.kernel is None:
        pytest.skip("no compiled kernel: check_free is check of the assembled coefficients")
    return db


def compare_lookups(db: TrajectoryDatabase, qs: list[dict[str, float]]) -> dict[str, int]:
    """Fast and previous lookup agree on every query of ``qs``; the fast path's methods."""
    methods: dict[str, int] = {}
    for q in qs:
        method, node, x, check = previous_lookup(db, q)
        result = db.lookup(q, allow_solve=False)
        methods[result.method] = methods.get(result.method, 0) + 1
        if INNER is not None and result.reason == INNER:
            # an optimum stored inside the interval, nearer than the nodes or where neither
            # node's prediction verifies, answered instead (database/lookup.py _inner_answer)
            assert result.verified and result.method == "neighbour"
            continue
        if method in ("out_of_range", "fallback"):
            assert not result.verified and result.x is None, (q, result.method)
            assert (result.method == "out_of_range") == (method == "out_of_range"), q
            continue
        assert result.method == method, q
        assert result.verified
        assert result._node[1] == node
        np.testing.assert_array_equal(result.x, x)
        assert_same_check(result.check, check)
        inp = result.input
        gb, gt = coefficients(db.verifier.basis, x, inp.parameter_vector(*db._k))
        m = inp.mass
        assert_as_reference(result.check, db.verifier.check_reference(
            gb, gt, inp.start.s, m.interval, m.mean, m.sigma))
    return methods


def test_fast_lookup_gives_the_previous_answer(database) -> None:
    """Same method, node, coefficients (bitwise) and QuickCheck as the previous lookup on
    random queries; the verdict also the NumPy reference's."""
    db = database
    methods = compare_lookups(db, queries(db, np.random.default_rng(100 + db.spec.scenario)))
    assert sum(v for k, v in methods.items() if k not in ("solve", "reference")) > INSIDE // 2


def test_fast_lookup_in_singularity_intervals(database) -> None:
    """Every interval marked singular (few are): both neighbours, with and without the first
    order, the lower verified objective; the same answers as before."""
    db = database
    saved = db.singular
    try:
        db.singular = np.ones_like(saved)
        rng = np.random.default_rng(300 + db.spec.scenario)
        methods = compare_lookups(db, queries(db, rng)[:40])
    finally:
        db.singular = saved
    assert sum(v for k, v in methods.items()
               if k in ("neighbour", "approximate_in_singularity")) > 20


def test_prepared_input_is_the_assembled_one(database) -> None:
    """prepare + the free coefficients = kernel_input of problem.coefficients, bit for bit,
    for both candidates of every query (also first order off), and check_free = check."""
    db = database
    v = db.verifier
    rng = np.random.default_rng(200 + db.spec.scenario)
    for q in queries(db, rng)[:60]:
        located = db._locate(q)
        if isinstance(located, str):
            continue
        idx, _ = located
        inp = db.input_for(q)
        prepared = v.prepare(inp)
        before = prepared.copy()
        key = db._interval_key(idx)
        for flags in (db.first_left[key], np.zeros_like(db.first_left[key])):
            x = db.predict(db._flat(idx), q, flags)
            gb, gt = coefficients(v.basis, x, inp.parameter_vector(*db._k))
            m = inp.mass
            args = (gb, gt, inp.start.s, m.interval, m.mean, m.sigma)
            filled = prepared.copy()
            filled[v._free_index] = x
            np.testing.assert_array_equal(filled, v.kernel_input(*args))
            assert_same_check(v.check_free(x, prepared, inp), v.check(*args))
        np.testing.assert_array_equal(prepared, before)  # not modified by check_free


def test_a_wrong_assembly_would_be_noticed(database) -> None:
    """The comparison can fail: the free coefficients of joint 3 written one place off, or
    (stage 1, thetadot_j != 0) B'_2(0) one part in 1e15 off in gamma_2theta."""
    db = database
    v = db.verifier
    q = {a.name: float(a.values[len(a.values) // 2]) + 0.3 * a.step for a in db.spec.axes}
    inp = db.input_for(q)
    x = db.predict(0, q, np.zeros(21, dtype=bool))
    gb, gt = coefficients(v.basis, x, inp.parameter_vector(*db._k))
    m = inp.mass
    good = v.kernel_input(gb, gt, inp.start.s, m.interval, m.mean, m.sigma)
    shifted = v._free_index.copy()
    shifted[-5:] -= 1
    wrong = [v.prepare(inp)]
    wrong[0][shifted] = x
    slope = v._start_slope
    if np.any(np.asarray(inp.start.thetadot) != 0.0):
        try:
            v._start_slope = slope * (1.0 + 1e-15)
            wrong.append(v.prepare(inp))
        finally:
            v._start_slope = slope
        wrong[1][v._free_index] = x
    assert db.spec.stage == 0 or len(wrong) == 2
    for filled in wrong:
        with pytest.raises(AssertionError):
            np.testing.assert_array_equal(filled, good)


def test_prepare_edge_cases_and_non_finite_candidates(database) -> None:
    """beta_j <= 0 (NumPy's inf / NaN, as problem.coefficients gives them), s_j = 1 (a
    ZeroDivisionError) and a NaN or infinite free coefficient (check_free falls back to the
    NumPy path): the previous results."""
    db = database
    v = db.verifier
    q = {a.name: float(a.values[len(a.values) // 2]) + 0.3 * a.step for a in db.spec.axes}
    inp = db.input_for(q)
    x = db.predict(0, q, np.zeros(21, dtype=bool))
    st = inp.start
    for start in (replace(st, beta=0.0), replace(st, beta=-0.5),
                  replace(st, thetadot=(1.0, -2.0, 0.5), beta=0.0)):
        edge = replace(inp, start=start)
        with np.errstate(all="ignore"):
            gb, gt = coefficients(v.basis, x, edge.parameter_vector(*db._k))
            m = edge.mass
            expected = v.kernel_input(gb, gt, start.s, m.interval, m.mean, m.sigma)
            filled = v.prepare(edge)
        filled[v._free_index] = x
        np.testing.assert_array_equal(filled, expected)
    # s_j = 1 (a stage that starts at its end): c = 1/(1 - s_j) raised before and still does
    end = replace(inp, start=replace(st, s=1.0))
    with np.errstate(all="ignore"), pytest.raises(ZeroDivisionError):
        v.check_free(x, v.prepare(end), end)
    for bad in (math.nan, math.inf):
        broken = x.copy()
        broken[3] = bad
        gb, gt = coefficients(v.basis, broken, inp.parameter_vector(*db._k))
        m = inp.mass
        with np.errstate(all="ignore"):
            ref = v.check_reference(gb, gt, inp.start.s, m.interval, m.mean, m.sigma)
            assert_same_check(v.check_free(broken, v.prepare(inp), inp), ref)
        assert not ref.ok


def test_check_free_without_a_kernel_is_the_numpy_path(deterministic, robust) -> None:
    """No compiled kernel (no compiler, AOSTP_SOLVER_BUILD=expand): check_free is
    check_reference of the assembled coefficients, exactly."""
    v = FastVerifier()
    v.kernel = None
    for sol in (deterministic, robust):
        inp = sol.input
        gb, gt = coefficients(v.basis, sol.x, inp.parameter_vector(*v._k))
        m = inp.mass
        ref = v.check_reference(gb, gt, inp.start.s, m.interval, m.mean, m.sigma)
        assert_same_check(v.check_free(sol.x, v.prepare(inp), inp), ref)
        assert ref.ok


# -- the kernel's sine and cosine, all quadrants ---------------------------------------------------
@pytest.fixture(scope="module")
def verifier() -> FastVerifier:
    v = FastVerifier()
    if v.kernel is None:
        pytest.skip("no compiled kernel")
    return v


def args_of(sol: Solution) -> tuple:
    traj, mass = sol.trajectory, sol.input.mass
    return (traj.gamma_beta.copy(), traj.gamma_theta.copy(), traj.s_start, mass.interval,
            mass.mean, mass.sigma)


def test_every_quadrant_of_theta_2_and_3(verifier, deterministic, robust) -> None:
    """Joints 2 and 3 shifted by k pi/4 (k = -12..12, with and without a small offset): the
    angles cover [-3 pi, 3 pi] and sit on and next to the multiples of pi/2 where the
    reduction changes quadrant. Kernel (no fallback) = NumPy reference to rounding."""
    reference = verifier.check_reference
    for sol in (deterministic, robust):
        gb, gt, s0, interval, mean, sigma = args_of(sol)
        for k in range(-12, 13):
            for offset in (0.0, 1e-9, -3e-6):
                shifted = gt.copy()
                shifted[1] += k * math.pi / 4 + offset
                shifted[2] -= k * math.pi / 8 + offset
                args = (gb, shifted, s0, interval, mean, sigma)
                out = verifier.kernel(verifier.kernel_input(*args))
                assert math.isfinite(sum(out)), (k, offset)  # no fallback to NumPy
                assert_as_reference(verifier.check(*args), reference(*args))


def test_angles_beyond_the_exact_reduction_fall_back_to_numpy(verifier, deterministic) -> None:
    """|theta| > 2^19 rad: the kernel's sine is NaN (its reduction is no longer exact), so
    check() gives the NumPy result exactly, a failed check (far beyond theta_max)."""
    gb, gt, s0, interval, mean, sigma = args_of(deterministic)
    for shift in (6e5, -1e7, 1e300):
        shifted = gt.copy()
        shifted[2] += shift
        args = (gb, shifted, s0, interval, mean, sigma)
        assert not math.isfinite(sum(verifier.kernel(verifier.kernel_input(*args))))
        with np.errstate(all="ignore"):
            ref = verifier.check_reference(*args)
            assert_same_check(verifier.check(*args), ref)
        assert not ref.ok


def test_kernel_calls_from_threads_agree(verifier, deterministic, robust) -> None:
    """The per-thread buffers: concurrent calls give each thread its own answers."""
    inputs = []
    for sol in (deterministic, robust):
        gb, gt, s0, interval, mean, sigma = args_of(sol)
        for scale in np.linspace(0.8, 1.3, 6):
            inputs.append(verifier.kernel_input(scale * gb, gt, s0, interval, mean, sigma))
    expected = [verifier.kernel(p) for p in inputs]
    errors: list[str] = []

    def work(order: list[int]) -> None:
        for _ in range(30):
            for i in order:
                if verifier.kernel(inputs[i]) != expected[i]:
                    errors.append(f"input {i}")

    threads = [threading.Thread(target=work, args=(list(range(len(inputs)))[::step],))
               for step in (1, -1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
