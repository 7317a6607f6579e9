"""FastVerifier.check (the compiled kernel) against check_reference (the NumPy implementation
it replaces): the same QuickCheck to rounding on real solutions and database candidates, and on
coefficients doctored to violate each limit, to lose beta >= 0 or to be NaN / infinite."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from aostp_planner.codegen.cache import build_mode, find_compiler
from aostp_planner.config import default_config
from aostp_planner.fast_verify import FastVerifier, QuickCheck
from aostp_planner.problem import coefficients
from aostp_planner.solve import AostpSolver, Solution

FIELDS = ("max_violation", "peak_torque_ratio", "min_beta", "duration", "energy", "objective")
#: The kernel and the NumPy path agree only to rounding (other summation order, BLAS vs a C
#: loop): relative agreement of every field (observed: about 1e-15) ...
REL = 1e-9
#: ... but max_violation = ratio - 1 with a ratio near 1: its rounding is that of an O(1)
#: ratio, compared absolutely. Observed 2 ulp of 1; the bound M eps sum|gamma| |B'| of the
#: thetadot ratio on these solutions is up to 5e-14 (derivative terms of size 20 cancel).
VIOLATION_ABS = 1e-13
#: A constant added to every coefficient of joint 1 moves theta_1 only in exact arithmetic:
#: thetadot and thetaddot change by the rounding of shift * sum_k B'_k (observed: 1e-14 and
#: 7e-14 relative), and joint 1's rates enter the torques of every joint.
SHIFT_REL = 1e-12
#: A limit counts as violated above this ratio - 1 (the tolerance of QuickCheck.ok).
VIOLATED = 1e-6
KINDS = ("theta", "thetadot", "tau")

Args = tuple[np.ndarray, np.ndarray, float, tuple[float, float], float, float]


def assert_same(new: QuickCheck, ref: QuickCheck) -> None:
    for name in FIELDS:
        a, b = getattr(new, name), getattr(ref, name)
        if math.isnan(b):
            assert math.isnan(a), f"{name}: {a} vs NaN"
        elif name == "max_violation":
            assert a == pytest.approx(b, rel=REL, abs=VIOLATION_ABS), name
        else:
            assert a == pytest.approx(b, rel=REL, abs=0.0), f"{name}: {a} vs {b}"
    assert new.points == ref.points
    assert new.ok == ref.ok


def fast_check(verifier: FastVerifier, args: Args) -> QuickCheck:
    """check() by the kernel only: a fallback to the NumPy path fails the test."""

    def no_fallback(*_: object) -> QuickCheck:
        raise AssertionError("check() fell back to the NumPy path")

    verifier.check_reference = no_fallback  # type: ignore[method-assign]
    try:
        return verifier.check(*args)
    finally:
        del verifier.check_reference


def compare(verifier: FastVerifier, args: Args, kernel_only: bool = True) -> QuickCheck:
    ref = verifier.check_reference(*args)
    new = fast_check(verifier, args) if kernel_only else verifier.check(*args)
    assert_same(new, ref)
    return ref


def violated_limits(verifier: FastVerifier, args: Args) -> set[str]:
    """The limit kinds above their limit, by the kernel and by the NumPy path: their ratios
    agree to rounding and both paths name the same kinds."""
    gb, gt, s0, *_ = args
    th, qd, _, _ = verifier._state(verifier._B, gb, gt, 1.0 / (1.0 - s0))
    ref = (float((np.abs(th) / verifier._theta_max).max()),
           float((np.abs(qd) / verifier._thetadot_max).max()),
           verifier.check_reference(*args).peak_torque_ratio)
    new = verifier.kernel(verifier.kernel_input(*args))[:3]  # theta, thetadot, torque ratios
    for kind, a, b in zip(KINDS, new, ref, strict=True):
        assert a == pytest.approx(b, rel=REL, abs=VIOLATION_ABS), f"{kind} ratio: {a} vs {b}"
    kinds_new = {k for k, r in zip(KINDS, new, strict=True) if r - 1.0 > VIOLATED}
    kinds_ref = {k for k, r in zip(KINDS, ref, strict=True) if r - 1.0 > VIOLATED}
    assert kinds_new == kinds_ref, (kinds_new, kinds_ref)
    return kinds_ref


def args_of(sol: Solution) -> Args:
    traj, mass = sol.trajectory, sol.input.mass
    return (traj.gamma_beta.copy(), traj.gamma_theta.copy(), traj.s_start, mass.interval,
            mass.mean, mass.sigma)


def require_kernel(v: FastVerifier) -> FastVerifier:
    """Skip without a compiler (check() is then check_reference()); a failed build fails."""
    if v.kernel is None:
        if build_mode() == "expand" or find_compiler() is None:
            pytest.skip("no C compiler or AOSTP_SOLVER_BUILD=expand: no compiled kernel")
        pytest.fail("a C compiler is available but the fast verifier's kernel was not built")
    return v


@pytest.fixture(scope="module")
def verifier() -> FastVerifier:
    return require_kernel(FastVerifier(default_config()))


@pytest.fixture(scope="module")
def stage1(solver: AostpSolver, robust: Solution) -> Solution:
    inp = solver.stage1_input(robust.trajectory, 0.2, solver.config.mass_model(7.0, 0.04))
    return solver.solve(inp, x0=robust.x)


def test_real_solutions_agree(verifier, deterministic, robust, stage1) -> None:
    for sol in (deterministic, robust, stage1):
        assert sol.verified
        ref = compare(verifier, args_of(sol))
        assert ref.ok
        assert ref.duration == pytest.approx(sol.duration, rel=1e-9)
        assert ref.objective == pytest.approx(sol.objective, rel=1e-7)
    assert stage1.trajectory.s_start > 0.0 and robust.input.mass.sigma > 0.0


def test_other_grids_and_points_agree(deterministic, stage1) -> None:
    """Another grid size (blocks of other lengths), same library: the plan is run-time data."""
    base = require_kernel(FastVerifier(default_config()))
    for points in (100, 777, 5000):
        v = FastVerifier(default_config(), points=points)
        assert v.kernel.path == base.kernel.path
        for sol in (deterministic, stage1):
            assert compare(v, args_of(sol)).points == points


@pytest.mark.parametrize(("kind", "factor"),
                         [("theta_max", 0.5), ("thetadot_max", 0.5), ("tau_max", 0.25)])
def test_each_limit_kind_is_checked(kind, factor, deterministic, robust) -> None:
    """Tightened limits of one kind (the others as configured): violated, same figures. The
    limits enter the kernel at run time (one library for every limit set)."""
    config = default_config()
    tight = config.with_limits(**{kind: tuple(factor * x for x in getattr(config.limits, kind))})
    v = require_kernel(FastVerifier(tight))
    assert v.kernel.path == FastVerifier(config).kernel.path
    for sol in (deterministic, robust):
        base = FastVerifier(config).check_reference(*args_of(sol))
        ref = compare(v, args_of(sol))
        assert not ref.ok and ref.max_violation > 0.3
        if kind == "tau_max":
            assert ref.peak_torque_ratio == pytest.approx(base.peak_torque_ratio / factor,
                                                          rel=1e-12)
            assert ref.max_violation == pytest.approx(ref.peak_torque_ratio - 1.0, rel=1e-12)
        else:  # the same NumPy arithmetic on the same input (these limits do not enter it)
            assert ref.peak_torque_ratio == base.peak_torque_ratio


def test_doctored_coefficients_violating_each_limit(verifier, deterministic, robust, stage1
                                                    ) -> None:
    lim = verifier.config.limits
    for sol in (deterministic, robust, stage1):
        gb, gt, s0, interval, mean, sigma = args_of(sol)
        base = verifier.check_reference(gb, gt, s0, interval, mean, sigma)
        # theta only: joint 1 shifted beyond its limit (a constant: velocities, torques
        # unchanged but for rounding, see SHIFT_REL)
        shifted = gt.copy()
        shifted[0] += lim.theta_max[0]
        args = (gb, shifted, s0, interval, mean, sigma)
        ref = compare(verifier, args)
        assert ref.max_violation > 0.5 and not ref.ok
        assert ref.peak_torque_ratio == pytest.approx(base.peak_torque_ratio, rel=SHIFT_REL)
        assert violated_limits(verifier, args) == {"theta"}
        # thetadot (velocity limits are active): the same path 1.5x faster, torques below limits
        args = (1.5 * gb, gt, s0, interval, mean, sigma)
        ref = compare(verifier, args)
        assert ref.max_violation > 0.2 and ref.peak_torque_ratio < 1.0
        assert ref.duration == pytest.approx(base.duration / math.sqrt(1.5), rel=1e-9)
        assert violated_limits(verifier, args) == {"thetadot"}
        # torque only: a 100-120 kg bag on the same trajectory
        args = (gb, gt, s0, (100.0, 120.0), 110.0, 5.0)
        ref = compare(verifier, args)
        assert ref.peak_torque_ratio > 1.1
        assert ref.max_violation == pytest.approx(ref.peak_torque_ratio - 1.0, rel=1e-12)
        assert violated_limits(verifier, args) == {"tau"}
        # everything at once: faster, and joint 2 swings further between its fixed ends
        swung = gt.copy()
        swung[1, 2:-2] *= 1.6
        args = (1.2 * gb, swung, s0, interval, mean, sigma)
        ref = compare(verifier, args)
        assert not ref.ok
        assert "thetadot" in violated_limits(verifier, args)


def test_negative_beta_and_non_finite_values_give_the_numpy_result(verifier, deterministic
                                                                    ) -> None:
    gb, gt, s0, interval, mean, sigma = args_of(deterministic)
    dip = gb.copy()
    dip[3] = -2.0 * abs(dip[3]) - 1.0
    ref = compare(verifier, (dip, gt, s0, interval, mean, sigma), kernel_only=False)
    assert ref.min_beta < 0.0 and not ref.ok
    # the kernel's own min beta agrees as well (its duration is NaN: the check fell back)
    out = verifier.kernel(verifier.kernel_input(dip, gt, s0, interval, mean, sigma))
    assert out[3] == pytest.approx(ref.min_beta, rel=REL) and math.isnan(out[4])
    for bad in (math.nan, math.inf, -math.inf):
        for where in ("beta", "theta", "mass"):
            b, t, lo_hi = gb.copy(), gt.copy(), interval
            if where == "beta":
                b[2] = bad
            elif where == "theta":
                t[1, 4] = bad
            else:
                lo_hi = (interval[0], bad)
            with np.errstate(all="ignore"):
                ref = compare(verifier, (b, t, s0, lo_hi, mean, sigma), kernel_only=False)
            # a non-finite figure anywhere (e.g. a NaN peak ratio from a NaN mass end,
            # which max() alone would let through) fails the check
            assert not ref.ok, (where, bad)


@pytest.mark.parametrize("scenario", [2, 5])
def test_database_candidates_agree(scenario, solver) -> None:
    """The candidates db.lookup verifies (committed databases, stage 0 and stage 1)."""
    from aostp_planner.database.lookup import TrajectoryDatabase
    from aostp_planner.database.storage import default_path

    if not Path(default_path(scenario)).exists():
        pytest.skip(f"database of scenario {scenario} not built")
    db = TrajectoryDatabase.load(scenario, solver=solver)
    require_kernel(db.verifier)
    rng = np.random.default_rng(scenario)
    oks = 0
    for _ in range(40):
        q = {a.name: float(rng.uniform(a.start, a.stop)) for a in db.spec.axes}
        idx, _ = db._locate(q)
        inp = db.input_for(q)
        key = db._interval_key(idx)
        for flags in (db.first_left[key], np.zeros_like(db.first_left[key])):
            x = db.predict(db._flat(idx), q, flags)
            gb, gt = coefficients(db.verifier.basis, x, inp.parameter_vector(*db._k))
            m = inp.mass
            oks += compare(db.verifier, (gb, gt, inp.start.s, m.interval, m.mean, m.sigma)).ok
    assert oks > 40


def test_a_wrong_kernel_would_be_noticed(verifier, deterministic) -> None:
    """The comparison can fail: a verifier whose kernel reads other limits disagrees."""
    v = FastVerifier(default_config())
    v._limit_vector = 0.9 * verifier._limit_vector  # the kernel's limits, not check_reference's
    with pytest.raises(AssertionError):
        compare(v, args_of(deterministic))
