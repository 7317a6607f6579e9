"""``aostp bench``: the benchmark sections, the tables and the JSON.

Sections (top-level JSON keys): ``machine``, ``solve``, ``lookup``, ``service``, ``db_build``,
``cell``, ``peers``, ``equal_guarantee`` (pure-time plans of AOSTP, TOPP-RA and Ruckig that
all keep the torque limits at both ends of the prior's chance interval, equal_guarantee.py).
Every timing is a median over repeated runs with its quartiles (and
p99 where latencies are concerned). Planner figures (motion time, energy, peak torque) are
deterministic: repeated runs give the same value, so they are reported once. ``--quick``
lowers the repeat counts (and says so in ``machine.mode``) to finish within 3 minutes.
The solve cases are cold, warm (+10 g) and stage 1 from theta_0R, each a median of
repeats. The service section measures, over
DDS between two processes, PlanTrajectory answered by lookup (scenario 2, the main figure),
refused requests (transport only) and online solves, and the wall time from a mass estimate
to the stage-1 reference of a scenario-5 planner (``service.estimate_to_reference``); then the
node's own work of these paths step by step in the bench process (``service.callback_steps``)
and the median round trip split into that work and the rest (``service.breakdown``).
"""

from __future__ import annotations

import json
import os
import platform
import random
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from aostp_bench import peers as P
from aostp_bench.optional import require
from aostp_bench.stats import fmt, summarize, timed
from aostp_common.config_schema import cell_constants
from aostp_common.scenarios import database_scenarios
from aostp_common.verdicts import Cause, Verdict, method_name
from aostp_tools.cell_monitor import enum_name

DATABASE_SCENARIOS = database_scenarios()


@dataclass(frozen=True)
class Settings:
    """Repeat counts of one run (``--quick`` or full)."""

    quick: bool
    cold_repeat: int
    warm_repeat: int
    lookups: int
    service_calls: int
    db_points: int
    cell_bags: int
    cell_repeat: int
    service_solves: int
    masses: tuple[float, ...]
    estimate_bags: int = 50
    principle1_cases: int = 50
    sections: tuple[str, ...] = ("solve", "principle1", "lookup", "service", "db_build", "cell",
                                 "peers", "equal_guarantee")

    @classmethod
    def make(cls, quick: bool, sections: tuple[str, ...] | None = None) -> Settings:
        base = (cls(True, 2, 5, 200, 500, 1, 1, 1, 5, P.QUICK_SWEEP, 15) if quick
                else cls(False, 5, 15, 1000, 2000, 2, 4, 3, 30, P.FULL_SWEEP, 50))
        if sections:
            from dataclasses import replace

            base = replace(base, sections=tuple(sections))
        return base


def _bin(name: str) -> str:
    path = Path(sys.executable).parent / name
    return str(path) if path.exists() else name


def child_env(domain: int | None = None) -> dict[str, str]:
    env = dict(os.environ)
    env.pop("_ROS_WHEELS_BOOTSTRAP_COMPLETE", None)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    env["ROS_DOMAIN_ID"] = str(domain if domain is not None else _domain())
    env["PYTHONUNBUFFERED"] = "1"
    return env


def machine_info(settings: Settings) -> dict[str, Any]:
    load = os.getloadavg() if hasattr(os, "getloadavg") else (None, None, None)
    cpu = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        import psutil

        mem_gb = psutil.virtual_memory().total / 2**30
    except Exception:  # noqa: BLE001
        mem_gb = None
    return {"cpus": os.cpu_count(), "cpu_model": cpu, "memory_gb": mem_gb,
            "platform": platform.platform(), "python": platform.python_version(),
            "load_average_at_start": list(load), "niceness": os.nice(0),
            "mode": "quick (fewer repeats, see each section's runs)" if settings.quick
            else "full", "date": time.strftime("%Y-%m-%d %H:%M:%S %Z")}


# -- solve ----------------------------------------------------------------------------------------
def bench_solve(ctx: dict[str, Any], s: Settings) -> dict[str, Any]:
    solver = ctx["solver"]
    cfg = solver.config
    nominal = cfg.problem.nominal      # the category prior and t_1 (cell_constants.yaml)
    out: dict[str, Any] = {}
    from dataclasses import replace

    from aostp_planner.solve import AostpSolver
    ipm_solver = AostpSolver(cfg.with_problem(
        solver=replace(cfg.problem.solver, cold_method="condensed_ipm")))
    for name, mass in (("stage0_deterministic", cfg.mass_model(nominal.prior_mean)),
                       ("stage0_robust", cfg.mass_model(nominal.prior_mean,
                                                        nominal.prior_sigma))):
        inp = solver.stage0_input(mass)
        cold, sol = timed(lambda inp=inp: solver.solve(inp), s.cold_repeat)
        moved = solver.stage0_input(cfg.mass_model(mass.mean + 0.01, mass.sigma))
        warm, w = timed(lambda m=moved, sol=sol: solver.solve(m, warm=sol), s.warm_repeat)
        ipopt, wi = timed(lambda m=moved, sol=sol: solver.solve(m, warm=sol, newton=False),
                          s.warm_repeat)
        ipm, si = timed(lambda inp=inp: ipm_solver.solve(inp), s.cold_repeat)
        out[name] = {"cold": {**cold, "iterations": sol.iterations, "t_f": sol.t_f,
                              "objective": sol.objective, "verified": sol.verified,
                              "ms_per_iteration": 1e3 * cold["median"] / sol.iterations},
                     "cold_condensed_ipm": {**ipm, "iterations": si.iterations,
                                            "status": si.status, "verified": si.verified,
                                            "objective_rel_to_ipopt":
                                            si.objective / sol.objective - 1.0},
                     "warm_plus_10g": {**warm, "method": w.status},
                     "warm_ipopt_plus_10g": {**ipopt, "iterations": wi.iterations}}
        ctx[name] = sol
    robust = ctx["stage0_robust"]
    inp1 = solver.stage1_input(robust.trajectory, nominal.t_1, cfg.mass_model(7.0, 0.04))
    cold, s1 = timed(lambda: solver.solve(inp1, previous=robust), s.cold_repeat)
    old, s1x = timed(lambda: solver.solve(inp1, x0=robust.x), s.cold_repeat)
    default, s1d = timed(lambda: solver.solve(inp1), s.cold_repeat)
    inp1b = solver.stage1_input(robust.trajectory, nominal.t_1, cfg.mass_model(7.01, 0.04))
    warm, w1 = timed(lambda: solver.solve(inp1b, warm=s1), s.warm_repeat)
    out["stage1"] = {"cold": {**cold, "iterations": s1.iterations, "t_f": s1.t_f,
                              "verified": s1.verified, "objective": s1.objective,
                              "ms_per_iteration": 1e3 * cold["median"] / s1.iterations,
                              "start": f"from theta_0R at t_1 = {nominal.t_1:g} s (remainder "
                                       "of theta_0R and its multipliers)"},
                     "cold_from_stage0_x": {**old, "iterations": s1x.iterations,
                                            "objective": s1x.objective},
                     "cold_default_guess": {**default, "iterations": s1d.iterations,
                                            "objective": s1d.objective},
                     "warm_plus_10g": {**warm, "method": w1.status}}
    return out


# -- lookup ---------------------------------------------------------------------------------------
def _queries(db: Any, n: int, rng: np.random.Generator) -> list[dict[str, float]]:
    out = []
    for _ in range(n):
        out.append({a.name: float(rng.uniform(a.start, a.stop)) for a in db.spec.axes})
    return out


def _check_args(db: Any, values: dict[str, float], x: np.ndarray) -> tuple:
    """The arguments of FastVerifier.check for candidate x, as db.lookup builds them."""
    from aostp_planner.problem import coefficients

    inp = db.input_for(values)
    gb, gt = coefficients(db.verifier.basis, x, inp.parameter_vector(*db._k))
    m = inp.mass
    return gb, gt, inp.start.s, m.interval, m.mean, m.sigma


def bench_lookup(ctx: dict[str, Any], s: Settings) -> dict[str, Any]:
    from aostp_planner.database.lookup import TrajectoryDatabase
    from aostp_planner.database.storage import default_path

    out: dict[str, Any] = {}
    rng = np.random.default_rng(1)
    for scenario in DATABASE_SCENARIOS:
        path = default_path(scenario)
        if not Path(path).exists():
            out[f"scenario{scenario}"] = {"available": False,
                                          "note": f"{Path(path).name} not built yet"}
            continue
        db = TrajectoryDatabase.load(scenario, solver=ctx["solver"])
        queries = _queries(db, s.lookups, rng)
        full, predict, verify, candidate, methods = [], [], [], [], {}
        for q in queries:
            t = time.perf_counter()
            idx, _ = db._locate(q)
            key = db._interval_key(idx)
            x = db.predict(db._flat(idx), q, db.first_left[key])
            predict.append(time.perf_counter() - t)
            args = _check_args(db, q, x)
            t = time.perf_counter()
            db.verifier.check(*args)
            verify.append(time.perf_counter() - t)
            inp = db.input_for(q)
            t = time.perf_counter()
            db.verifier.check_free(x, db.verifier.prepare(inp), inp)
            candidate.append(time.perf_counter() - t)
        for q in queries:
            t = time.perf_counter()
            r = db.lookup(q, allow_solve=False)
            full.append(time.perf_counter() - t)
            methods[r.method] = methods.get(r.method, 0) + 1
        out[f"scenario{scenario}"] = {
            "available": True, "grid_points": int(db.spec.size),
            "queries": len(queries),
            "without_verification": summarize(predict),
            "with_verification": summarize(full),
            "verification_only": summarize(verify),
            "assemble_and_verify": summarize(candidate),
            "verifier": "compiled kernel" if db.verifier.kernel is not None else "NumPy",
            "methods": methods,
            "note": "without: locate + first-order prediction (db.predict); with: the full "
                    "db.lookup incl. the fine-grid verification (no online solve); "
                    "verification only: FastVerifier.check of the first candidate (its "
                    "coefficient matrices given); assemble + verify: the lookup's path for "
                    "it, FastVerifier.prepare + check_free (fixed coefficients, chance "
                    "interval, one kernel call)",
        }
    return out


# -- service --------------------------------------------------------------------------------------
#: Planner timing of the estimate-to-reference bench [s] (the shared constants of
#: cell_constants.yaml, passed to the planner explicitly).
PICKUP_DWELL_S = cell_constants().pickup_dwell_s
T_1 = cell_constants().t_1_s
#: After the planner reported the stage-0 reference, this long [s] for it to take PICKED (queued
#: behind AT_PICKUP) before the estimate is published; the estimator publishes at t_1 - delta.
PICKED_SETTLE_S = 0.02
#: Wall time [s] to wait for the stage-1 PlannerVerdict after its reference arrived (the
#: planner publishes both for one decision).
VERDICT_WAIT_S = 0.5


def _domain() -> int:
    """The DDS domain of the bench's node processes: ROS_DOMAIN_ID if set, else a random one."""
    text = os.environ.get("ROS_DOMAIN_ID", "")
    return int(text) if text.isdigit() and int(text) <= 232 else random.randint(1, 200)


def _log_tail(log: Any, chars: int = 400) -> str:
    log.seek(0)
    return log.read()[-chars:]


@contextmanager
def _planner_process(scenario: int, domain: int, **params: Any) -> Iterator[tuple[Any, Any]]:
    """A planner node process of ``scenario`` (with its database if built); (process, log).

    The process is always terminated (killed after 10 s) when the block is left.
    """
    from aostp_planner.database.storage import default_path

    have_db = Path(default_path(scenario)).exists()
    cmd = [_bin("aostp_planner_node"), "--ros-args", "-p", f"scenario:={scenario}",
           "-p", f"require_databases:={'true' if have_db else 'false'}"]
    for name, value in params.items():
        text = ("true" if value else "false") if isinstance(value, bool) else str(value)
        cmd += ["-p", f"{name}:={text}"]
    log = tempfile.TemporaryFile(mode="w+")
    proc = subprocess.Popen(cmd, env=child_env(domain), stdout=log, stderr=subprocess.STDOUT)
    try:
        yield proc, log
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        log.close()


@contextmanager
def _ros_node(domain: int, name: str) -> Iterator[tuple[Any, Any]]:
    """(node, executor) in a private rclpy context on ``domain``; shut down on leaving."""
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node

    context = Context()
    rclpy.init(context=context, domain_id=domain)
    node = Node(name, context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    try:
        yield node, executor
    finally:
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        context.try_shutdown()


def _wait(executor: Any, predicate: Any, timeout_s: float, proc: Any = None) -> bool:
    """Spin until ``predicate()`` (True), ``timeout_s`` or the process died (False)."""
    deadline = time.monotonic() + timeout_s
    while not predicate():
        if time.monotonic() > deadline or (proc is not None and proc.poll() is not None):
            return False
        executor.spin_once(timeout_sec=0.02)
    return True


def _count(counts: dict[str, int], key: str) -> None:
    counts[key] = counts.get(key, 0) + 1


def bench_service(ctx: dict[str, Any], s: Settings) -> dict[str, Any]:
    """PlanTrajectory round trips to a planner node in another process (scenario 2 with its
    database) and the estimate-to-stage-1-reference latency of a scenario-5 planner."""
    domain = _domain()
    out: dict[str, Any] = {"scenario": 2, "domain": domain}
    try:
        out.update(_service_calls(s, domain))
    except Exception as exc:  # noqa: BLE001 - keep the other part
        out["error"] = f"{type(exc).__name__}: {exc}"
    try:
        out["estimate_to_reference"] = _estimate_to_reference(s, domain)
    except Exception as exc:  # noqa: BLE001
        out["estimate_to_reference"] = {"error": f"{type(exc).__name__}: {exc}"}
    try:
        out["callback_steps"] = _callback_steps(ctx, s)
    except Exception as exc:  # noqa: BLE001
        out["callback_steps"] = {"error": f"{type(exc).__name__}: {exc}"}
    out["breakdown"] = _breakdown(out)
    return out


def _callback_steps(ctx: dict[str, Any], s: Settings) -> dict[str, Any]:
    """The planner node's work of both DDS figures step by step, in this process (the node's
    code without rclpy's executor and DDS), on the same kind of inputs.

    PlanTrajectory answered by a DB-2 lookup (``lookup``) and refused after validation
    (``refused``): the request's conversion, ``PlannerService.answer_request`` (validation,
    lookup and its verification), the response fill (``conversions.outcome_to_msg``) and its
    serialisation (``rclpy.serialization.serialize_message``, what rclpy does before it sends).
    Stage 1 of scenario 5 (``stage1``): ``PlannerService.plan_stage1`` on an estimate in DB 5's
    range after theta_0R, the SplineTrajectory fill and serialisation (the reference), and the
    JointTrajectory published after the verdict (``conversions.joint_trajectory_msg``, filled
    and serialised).
    """
    from rclpy.serialization import serialize_message

    from aostp_msgs.msg import MassDistribution
    from aostp_msgs.srv import PlanTrajectory
    from aostp_planner import conversions as conv
    from aostp_planner.database.lookup import TrajectoryDatabase
    from aostp_planner.database.spec import default_grids
    from aostp_planner.inputs import MassEstimateInput
    from aostp_planner.planner_service import PlannerService, ServiceLimits

    solver = ctx["solver"]
    cfg = solver.config
    grids = default_grids()
    axis = grids[2].axes[0]
    mass_range = (axis.start, min(axis.stop, ServiceLimits().max_mass_kg))
    rng = np.random.default_rng(2)
    service = PlannerService(cfg, 2, {2: TrajectoryDatabase.load(2, cfg, solver=solver)},
                             solver=solver)
    out: dict[str, Any] = {}
    n = min(s.service_calls, 500)
    for name, scenario in (("lookup", 2), ("refused", 0)):
        steps: dict[str, list[float]] = {"request": [], "answer": [], "fill": [],
                                         "serialise": [], "callback": []}
        methods: dict[str, int] = {}
        for k in range(n):
            req = PlanTrajectory.Request()
            req.scenario, req.stage = scenario, 0
            req.mass_mean_kg = float(rng.uniform(*mass_range)) if scenario else 7.5
            req.distribution = MassDistribution.NORMAL
            res = PlanTrajectory.Response()
            t0 = time.perf_counter()
            checked = conv.plan_request(req)
            t1 = time.perf_counter()
            ans = service.answer_request(checked)
            t2 = time.perf_counter()
            res.success = ans.publishes
            if ans.publishes:
                conv.outcome_to_msg(ans, 0.0, scenario, k + 1, msg=res.trajectory)
                res.message = f"{ans.method}: verified"
            else:
                res.message = ans.reason
            t3 = time.perf_counter()
            serialize_message(res)
            t4 = time.perf_counter()
            _count(methods, ans.method if ans.publishes else "refused")
            if ans.publishes and ans.method == "SOLVE":
                continue        # a lookup without verified answer: solved online, not a step
            for key, a, b in (("request", t0, t1), ("answer", t1, t2), ("fill", t2, t3),
                              ("serialise", t3, t4), ("callback", t0, t4)):
                steps[key].append(b - a)
        out[name] = {**{k: summarize(v) for k, v in steps.items()}, "methods": methods}
    # stage 1 of scenario 5
    if 5 in grids:
        axes = {a.name: a for a in grids[5].axes}
        mean_axis, se_axis = axes["mass_mean"], axes["mass_sigma"]
        service5 = PlannerService(cfg, 5, {5: TrajectoryDatabase.load(5, cfg, solver=solver)},
                                  solver=solver, t_1=T_1)
        steps = {"plan_stage1": [], "reference_fill": [], "reference_serialise": [],
                 "joint_trajectory": []}
        methods = {}
        for k in range(min(s.service_calls, 200)):
            tag = f"05501{k:05d}"
            service5.plan_stage0(tag)
            est = MassEstimateInput(float(rng.uniform(mean_axis.start, mean_axis.stop)),
                                    float(rng.uniform(se_axis.start, se_axis.stop)), True,
                                    False, tag)
            t0 = time.perf_counter()
            ans = service5.plan_stage1(tag, est)
            t1 = time.perf_counter()
            service5.forget(tag)
            if ans is None or not ans.publishes:
                _count(methods, "none")
                continue
            _count(methods, ans.method)
            ref = conv.outcome_to_msg(ans, 1.45, 5, k + 1)
            t2 = time.perf_counter()
            serialize_message(ref)
            t3 = time.perf_counter()
            serialize_message(conv.joint_trajectory_msg(ans.solution.trajectory, 1.45,
                                                        ans.solution.input.mass.mean, 100))
            t4 = time.perf_counter()
            for key, a, b in (("plan_stage1", t0, t1), ("reference_fill", t1, t2),
                              ("reference_serialise", t2, t3), ("joint_trajectory", t3, t4)):
                steps[key].append(b - a)
        out["stage1"] = {**{k: summarize(v) for k, v in steps.items()}, "methods": methods}
    out["note"] = ("the node's work per call in the bench process (its own functions, no "
                   "executor or DDS); lookups answered by an online solve are left out")
    return out


def _breakdown(out: dict[str, Any]) -> dict[str, Any]:
    """Median round trip = the node's callback work + the rest (rclpy executors on both
    sides, DDS and the client's wait), from the DDS figures and :func:`_callback_steps`."""
    steps = out.get("callback_steps", {})
    rows: dict[str, Any] = {}
    for key in ("lookup", "transport"):
        trip = out.get(key, {}).get("round_trip", {}).get("median")
        work = steps.get("lookup" if key == "lookup" else "refused", {})
        cb = work.get("callback", {}).get("median") if isinstance(work, dict) else None
        if trip is None or cb is None:
            continue
        rows[key] = {"round_trip_median_s": trip, "callback_median_s": cb,
                     "serialise_median_s": work["serialise"]["median"],
                     "executor_and_dds_median_s": trip - cb}
    return rows


def _service_calls(s: Settings, domain: int) -> dict[str, Any]:
    """Three figures over DDS between two processes: lookups (main), refused requests
    (transport only) and online solves."""
    from aostp_common import topics
    from aostp_msgs.msg import MassDistribution
    from aostp_msgs.srv import PlanTrajectory
    from aostp_planner.database.spec import default_grids
    from aostp_planner.planner_service import ServiceLimits

    scenario = 2
    axis = default_grids()[scenario].axes[0]  # mass [kg]
    mass_range = (axis.start, min(axis.stop, ServiceLimits().max_mass_kg))
    rng = np.random.default_rng(2)
    started = time.perf_counter()
    with _planner_process(scenario, domain) as (proc, log), \
            _ros_node(domain, "aostp_bench_client") as (node, executor):
        client = node.create_client(PlanTrajectory, topics.PLAN_SERVICE)
        if not _wait(executor, client.service_is_ready, 90.0, proc):
            raise RuntimeError("planner service did not come up: " + _log_tail(log))
        ready_s = time.perf_counter() - started

        def call(req: Any) -> tuple[float, Any]:
            t = time.perf_counter()
            future = client.call_async(req)
            if not _wait(executor, future.done, 60.0, proc):
                raise RuntimeError("PlanTrajectory call: no answer within 60 s (or the planner "
                                   "died): " + _log_tail(log))
            return time.perf_counter() - t, future.result()

        def figure(requests: list[Any]) -> dict[str, Any]:
            times, methods, ok, verified, messages = [], {}, 0, 0, {}
            for req in requests:
                dt, res = call(req)
                times.append(dt)
                if res.success:
                    ok += 1
                    verified += bool(res.trajectory.verified)
                    _count(methods, method_name(res.trajectory.method))
                else:
                    _count(messages, res.message[:120])
            return {"calls": len(times), "successes": ok, "verified": verified,
                    "methods": methods, "refusals": messages, "round_trip": summarize(times),
                    "p50_s": float(np.percentile(times, 50)) if times else None,
                    "p99_s": float(np.percentile(times, 99)) if times else None}

        def request(mean: float, sigma: float, scenario: int = scenario) -> Any:
            req = PlanTrajectory.Request()
            req.scenario, req.stage = scenario, 0
            req.mass_mean_kg, req.mass_stddev_kg = float(mean), float(sigma)
            req.distribution = MassDistribution.NORMAL
            return req

        # 1. main: real stage-0 requests of known masses inside DB 2's range -> lookup
        lookup = figure([request(rng.uniform(*mass_range), 0.0) for _ in range(s.service_calls)])
        lookup["mass_range_kg"] = list(mass_range)
        # 2. transport: requests refused after validation (scenario 0): DDS request and
        #    response between the processes plus the node's callback, no planning
        transport = figure([request(7.5, 0.0, scenario=0) for _ in range(s.service_calls)])
        transport["refused_as_intended"] = transport["calls"] - transport["successes"]
        # 3. online solves: sigma > 0, which database 2 (known masses) does not describe
        solve = figure([request(rng.uniform(4.0, 11.0), rng.uniform(0.2, 1.0))
                        for _ in range(s.service_solves)])
    return {
        "service_ready_after_s": ready_s,
        "lookup": lookup, "transport": transport, "solve": solve,
        "note": ("lookup (the main figure): real stage-0 requests of known masses "
                 f"(uniform in [{mass_range[0]:g}, {mass_range[1]:g}] kg, sigma 0), which the "
                 "planner answers from database 2 with its verification; transport: requests "
                 "refused after validation (DDS round trip + callback, no planning); solve: "
                 "requests with sigma > 0, outside database 2, solved online"
                 + (f"; --quick: {s.service_calls} lookup and transport calls (the full run "
                    "makes 2000 each)" if s.quick else "")),
    }


def _estimate_to_reference(s: Settings, domain: int) -> dict[str, Any]:
    """Wall time from a MassEstimate publication to the arrival of the stage-1 reference.

    This process acts as controller and estimator of a scenario-5 planner (wall clock):
    per bag AT_PICKUP (stamp now) and PICKED (t_0 = now + dwell, so t_0 + t_1 lies ahead),
    the stage-0 reference (theta_0R) and its PlannerVerdict are awaited, then (after
    ``PICKED_SETTLE_S``) an estimate inside DB 5's range is published and the stage-1
    SplineTrajectory (or a NO_CORRECTION verdict) of that tag awaited; DROPPED ends the bag.
    One warm-up bag is not counted. The planner's own wall latency of each stage-1 decision
    (``PlannerVerdict.wall_latency_s``: estimate received -> decision) is reported next to the
    round trip measured here.
    """
    from diagnostic_msgs.msg import DiagnosticArray

    from aostp_common import topics
    from aostp_common.stamps import s_to_stamp, stamp_to_s
    from aostp_msgs.msg import BagEvent, MassEstimate, PlannerVerdict, SplineTrajectory
    from aostp_planner.database.spec import default_grids

    scenario = 5
    axes = {a.name: a for a in default_grids()[scenario].axes}
    mean_range = (axes["mass_mean"].start, axes["mass_mean"].stop)       # kg
    se_range = (axes["mass_sigma"].start, axes["mass_sigma"].stop)       # kg
    rng = np.random.default_rng(5)
    arrived: dict[tuple[str, int], tuple[float, Any]] = {}
    no_correction: dict[str, str] = {}   # tag -> the verdict's cause and reason
    stage0_reported: set[str] = set()
    decided_s: dict[str, float] = {}      # tag -> the planner's stage-1 wall latency, s
    warnings: dict[str, list[str]] = {}
    started = time.perf_counter()
    with _planner_process(scenario, domain, use_sim_time=False, pickup_dwell_s=PICKUP_DWELL_S,
                          t_1=T_1) as (proc, log), \
            _ros_node(domain, "aostp_bench_cell") as (node, executor):
        pub_event = node.create_publisher(BagEvent, topics.BAG_EVENT, topics.bag_event_qos())
        pub_estimate = node.create_publisher(MassEstimate, topics.MASS_ESTIMATE,
                                             topics.mass_estimate_qos())

        def on_reference(msg: Any) -> None:
            arrived.setdefault((msg.tag_number, int(msg.stage)), (time.perf_counter(), msg))

        def on_verdict(msg: Any) -> None:
            if msg.stage == SplineTrajectory.STAGE_0 and msg.verdict == Verdict.REFERENCE:
                stage0_reported.add(msg.tag_number)
            elif msg.stage == SplineTrajectory.STAGE_1:
                decided_s.setdefault(msg.tag_number, float(msg.wall_latency_s))
                if msg.verdict == Verdict.NO_CORRECTION:
                    no_correction.setdefault(msg.tag_number,
                                             f"{enum_name(Cause, msg.cause)}: {msg.reason}")

        def on_diagnostics(msg: Any) -> None:
            for st in msg.status:
                tag = next((kv.value for kv in st.values if kv.key == "tag"), None)
                if tag is not None:
                    warnings.setdefault(tag, []).append(st.message[:200])

        node.create_subscription(SplineTrajectory, topics.REFERENCE, on_reference,
                                 topics.reference_qos())
        node.create_subscription(PlannerVerdict, topics.PLANNER_VERDICT, on_verdict,
                                 topics.planner_verdict_qos())
        node.create_subscription(DiagnosticArray, topics.DIAGNOSTICS, on_diagnostics,
                                 topics.diagnostics_qos())
        if not _wait(executor, lambda: pub_event.get_subscription_count() > 0
                     and pub_estimate.get_subscription_count() > 0
                     and node.count_publishers(topics.REFERENCE) > 0, 90.0, proc):
            raise RuntimeError("scenario-5 planner did not come up: " + _log_tail(log))
        ready_s = time.perf_counter() - started

        def event(tag: str, kind: int, stamp_s: float) -> None:
            msg = BagEvent()
            msg.header.stamp = s_to_stamp(time.time())
            msg.tag_number, msg.event, msg.stamp = tag, kind, s_to_stamp(stamp_s)
            pub_event.publish(msg)

        def gone() -> str:
            code = proc.poll()
            return "" if code is None else f"planner process exited (code {code})"

        def bag(tag: str) -> dict[str, Any]:
            """One bag; its latency [s] or what went wrong."""
            t_pickup = time.time()
            t_0 = t_pickup + PICKUP_DWELL_S
            event(tag, BagEvent.AT_PICKUP, t_pickup)
            event(tag, BagEvent.PICKED, t_0)
            try:
                if not _wait(executor, lambda: (tag, 0) in arrived, 10.0, proc):
                    return {"failure": gone() or "no stage-0 reference within 10 s"}
                _wait(executor, lambda: tag in stage0_reported, 2.0, proc)
                settle = time.monotonic() + PICKED_SETTLE_S
                _wait(executor, lambda: time.monotonic() > settle, 1.0)
                est = MassEstimate()
                est.header.stamp = s_to_stamp(time.time())
                est.tag_number = tag
                est.mean_kg = float(rng.uniform(*mean_range))
                est.standard_error_kg = float(rng.uniform(*se_range))
                est.estimate_time = s_to_stamp(t_0 + T_1)
                est.elapsed_since_t0_s = T_1
                est.sample_count = 50
                est.valid = True
                t = time.perf_counter()
                pub_estimate.publish(est)
                if not _wait(executor, lambda: (tag, 1) in arrived or tag in no_correction,
                             5.0, proc):
                    return {"failure": gone() or "no stage-1 reference within 5 s",
                            "detail": f"tag {tag}: " + "; ".join(warnings.get(tag, []))}
                if (tag, 1) not in arrived:
                    return {"failure": "planner: no correction",
                            "detail": f"tag {tag}: {no_correction[tag][:200]}"
                            + "".join(f"; {w}" for w in warnings.get(tag, []))}
                when, msg = arrived[(tag, 1)]
                start = stamp_to_s(msg.start_time)
                _wait(executor, lambda: tag in decided_s, VERDICT_WAIT_S, proc)
                return {"latency_s": when - t, "verified": bool(msg.verified),
                        "method": method_name(msg.method),
                        "planner_wall_latency_s": decided_s.get(tag),
                        "starts_at_t0_plus_t1": abs(start - (t_0 + T_1)) < 1e-3}
            finally:
                event(tag, BagEvent.DROPPED, time.time())

        warm = bag("0550000000")
        results = [bag(f"0550{k:06d}") for k in range(1, s.estimate_bags + 1)]
    times = [r["latency_s"] for r in results if "latency_s" in r]
    decided = [r["planner_wall_latency_s"] for r in results
               if r.get("planner_wall_latency_s") is not None
               and np.isfinite(r["planner_wall_latency_s"])]
    methods: dict[str, int] = {}
    failures: dict[str, int] = {}
    details: list[str] = []
    for r in results:
        if "latency_s" in r:
            _count(methods, r["method"])
        else:
            _count(failures, r["failure"])
            details.append(r.get("detail", r["failure"]))
    return {
        "scenario": scenario, "bags": len(results), "arrived": len(times),
        "missing": len(results) - len(times), "failures": failures,
        "failure_details": details[:10], "methods": methods,
        "verified": sum(bool(r.get("verified")) for r in results),
        "starts_at_t0_plus_t1": sum(bool(r.get("starts_at_t0_plus_t1")) for r in results),
        "latency": summarize(times),
        "p50_s": float(np.percentile(times, 50)) if times else None,
        "p99_s": float(np.percentile(times, 99)) if times else None,
        "planner_wall_latency": summarize(decided),
        "warm_up": warm, "planner_ready_after_s": ready_s,
        "estimate_ranges_kg": {"mean": list(mean_range), "standard_error": list(se_range)},
        "note": ("wall time from publishing a MassEstimate (inside DB 5's range) to the "
                 "arrival of that tag's stage-1 SplineTrajectory, planner on the wall clock in "
                 f"another process; t_0 = AT_PICKUP + {PICKUP_DWELL_S:g} s, t_1 = {T_1:g} s; "
                 "one warm-up bag not counted; planner_wall_latency: the planner's own "
                 "PlannerVerdict.wall_latency_s of the stage-1 decisions"),
    }


# -- db build -------------------------------------------------------------------------------------
def tiny_spec(points: int):
    """Scenario 2's grid cut to ``points`` masses from 7.0 kg (as tests/planner_db_helpers),
    with one anchor and one chunk per two points, so two workers have work in parallel."""
    import dataclasses

    from aostp_planner.database.spec import default_grids

    spec = default_grids()[2]
    step = spec.axes[0].step
    axis = dataclasses.replace(spec.axes[0], start=7.0, stop=7.0 + step * (points - 1))
    half = max(1, points // 2)
    build = dataclasses.replace(spec.build, chunk=half, anchor_spacing=half, anchor_lines=1,
                                best_of_rounds=1)
    return dataclasses.replace(spec, axes=(axis, *spec.axes[1:]), build=build)


def bench_db_build(ctx: dict[str, Any], s: Settings) -> dict[str, Any]:
    from aostp_planner.database.distributed import (
        Checkpoint,
        Progress,
        build_with_dask,
        local_client,
    )

    # one anchor + chunk per worker and point pair: the same work per worker for 1 and 2
    out: dict[str, Any] = {}
    for workers in (1, 2):
        spec = tiny_spec(s.db_points * workers)
        out[f"grid_points_{workers}"] = int(spec.size)
        client, n = local_client(workers)
        try:
            rates, cpu = [], []
            for _ in range(1 if s.quick else 2):
                with tempfile.TemporaryDirectory() as folder:
                    _, stats = build_with_dask(spec, ctx["solver"].config, client,
                                               Checkpoint(Path(folder)),
                                               Progress(spec.size, quiet=True))
                rates.append(spec.size / stats["build_seconds"] / n)
                cpu.append(sum(stats["cpu_seconds"].values()) / spec.size)
        finally:
            client.close()
            client.cluster.close()
        # CPU time of the work units per point: what the build costs, whatever else runs
        out[f"workers_{workers}"] = {"points_per_s_per_worker": summarize(rates, "1/s"),
                                     "cpu_per_point": summarize(cpu), "workers": n}
    r1 = out["workers_1"]["points_per_s_per_worker"]["median"]
    r2 = out["workers_2"]["points_per_s_per_worker"]["median"]
    out["scaling_ratio"] = (2 * r2) / r1 if r1 else None
    out["note"] = ("scaling ratio = total throughput with 2 workers / with 1 (ideal 2); "
                   f"{os.cpu_count()} cores, shared with whatever else runs")
    return out


# -- cell -----------------------------------------------------------------------------------------
def _cell_cmd(scenario: int, bags: int, json_out: Path, sim_time: bool, have_db: bool) -> list:
    cmd = [_bin("aostp"), "cell", "--scenario", str(scenario), "--bags", str(bags),
           "--seed", "7", "--json", str(json_out)]
    if sim_time:
        cmd.append("--sim-time")
    if not have_db:
        cmd.append("--allow-missing-databases")
    return cmd


def bench_cell(ctx: dict[str, Any], s: Settings) -> dict[str, Any]:
    psutil = require("psutil", "the cell benchmark", "monitor")

    from aostp_planner.database.storage import default_path

    scenario = 2
    have_db = Path(default_path(scenario)).exists()
    out: dict[str, Any] = {"scenario": scenario, "bags": s.cell_bags}
    rtf, wall = [], []
    with tempfile.TemporaryDirectory() as folder:
        for k in range(s.cell_repeat):
            js = Path(folder) / f"sim{k}.json"
            subprocess.run(_cell_cmd(scenario, s.cell_bags, js, True, have_db),
                           env=child_env(), capture_output=True, text=True, timeout=600)
            if js.exists():
                summary = json.loads(js.read_text())
                if summary.get("cell_time_s") and summary.get("wall_time_s"):
                    rtf.append(summary["cell_time_s"] / summary["wall_time_s"])
                    wall.append(summary["wall_time_s"])
        out["sim_time"] = {"real_time_factor": summarize(rtf, "1"), "wall": summarize(wall),
                           "note": "simulated cell time / wall time of `aostp cell --sim-time`"
                                   " (incl. node start-up)"}
        js = Path(folder) / "rt.json"
        proc = subprocess.Popen(_cell_cmd(scenario, s.cell_bags, js, False, have_db),
                                env=child_env(),
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        parent = psutil.Process(proc.pid)
        seen: dict[int, dict[str, Any]] = {}
        while proc.poll() is None:
            try:
                kids = parent.children(recursive=True)
            except psutil.Error:
                break
            now = time.time()
            for c in kids:
                try:
                    with c.oneshot():
                        ct = c.cpu_times()
                        entry = seen.setdefault(c.pid, {"name": _role(c), "start": c.create_time(),
                                                        "samples": []})
                        entry["cpu"] = ct.user + ct.system
                        entry["last"] = now
                        entry["samples"].append(c.cpu_percent(interval=None))
                except psutil.Error:
                    continue
            time.sleep(0.5)
        nodes = {}
        for e in seen.values():
            span = max(e.get("last", e["start"]) - e["start"], 1e-6)
            if e["name"] is None:
                continue
            nodes[e["name"]] = {"cpu_percent_mean": 100.0 * e["cpu"] / span,
                                "cpu_percent_samples": summarize(e["samples"][1:], "%")}
        out["real_time_cpu"] = {"bags": s.cell_bags, "nodes": nodes,
                                "note": "psutil on the node processes of a real-time "
                                        "`aostp cell` run; mean = CPU time / lifetime"}
    return out


def _role(proc: Any) -> str | None:
    try:
        cmd = " ".join(proc.cmdline())
    except Exception:  # noqa: BLE001
        return None
    for role in ("recorder", "planner", "estimator", "vision", "checkin", "controller"):
        if f"{role}_node" in cmd or f"aostp_{role}" in cmd:
            return role
    return None


# -- peers ----------------------------------------------------------------------------------------
def bench_peers(ctx: dict[str, Any], s: Settings) -> list[dict[str, Any]]:
    from aostp_planner.solve import AostpSolver

    solver = ctx["solver"]
    config = solver.config
    m0, s0 = config.problem.nominal.prior_mean, config.problem.nominal.prior_sigma
    if "stage0_deterministic" not in ctx:
        ctx["stage0_deterministic"] = solver.solve(solver.stage0_input(config.mass_model(m0)))
        ctx["stage0_robust"] = solver.solve(solver.stage0_input(config.mass_model(m0, s0)))
    det, rob = ctx["stage0_deterministic"], ctx["stage0_robust"]
    t_rob, t_det = rob.duration, det.duration
    rows = []
    rows.append({**P.peer_row(f"AOSTP deterministic {m0:g} kg", det.trajectory, config,
                              s.masses, t_rob), "kind": "aostp", "aostp_over_peer": t_rob / t_det})
    rows.append({**P.peer_row(f"AOSTP robust {m0:g}/{s0:g} kg (alpha "
                              f"{config.problem.alpha_tau:g})", rob.trajectory, config,
                              s.masses, t_rob), "kind": "aostp", "aostp_over_peer": 1.0})
    repeat = 3 if s.quick else 7
    pt, straight = timed(lambda: P.toppra_reference("TOPP-RA straight", P.straight_path(config),
                                                    config), repeat)
    rows.append({**P.peer_row("TOPP-RA straight joint path", straight, config, s.masses,
                              t_rob, pt), "kind": "peer"})
    pt, own = timed(lambda: P.toppra_reference("TOPP-RA AOSTP path",
                                               P.TrajectoryPath(rob.trajectory), config), repeat)
    rows.append({**P.peer_row("TOPP-RA on the AOSTP robust path", own, config, s.masses,
                              t_rob, pt), "kind": "peer"})
    a_max, j_max = P.kinematic_peaks(det.trajectory)
    pt, rk = timed(lambda: P.ruckig_reference("Ruckig", config, a_max, j_max), repeat)
    rows.append({**P.peer_row("Ruckig (kinematic limits)", rk, config, s.masses, t_rob, pt),
                 "kind": "peer",
                 "note": "v_max from limits.yaml; a_max, j_max = per-joint peaks of the "
                         "deterministic AOSTP trajectory: a_max "
                         + ", ".join(f"{v:.2f}" for v in a_max) + " rad/s^2, j_max "
                         + ", ".join(f"{v:.1f}" for v in j_max) + " rad/s^3"})
    for r in rows:
        r["aostp_det_over_peer"] = t_det / r["t_motion_s"]
    # k_t = 1 cross-check: AOSTP time-optimal vs TOPP-RA's optimum on the same path
    s1 = AostpSolver(config.with_problem(k_t=1.0, k_e=0.0))
    kt1 = s1.solve(s1.stage0_input(s1.config.mass_model(m0)), x0=det.x)
    same = P.toppra_reference("TOPP-RA on AOSTP k_t=1 path", P.TrajectoryPath(kt1.trajectory),
                              config, gridpoints=1000)
    fig = P.plan_figures(same, config)
    rows.append({"name": "k_t=1 cross-check: TOPP-RA on AOSTP(k_t=1, k_e=0) path", **fig,
                 "kind": "crosscheck", "torque_violations": None, "control_effort": None,
                 "aostp_over_peer": kt1.duration / fig["t_motion_s"],
                 "aostp_kt1_t_motion_s": kt1.duration, "aostp_kt1_verified": kt1.verified,
                 "note": "AOSTP with k_t = 1, k_e = 0 (7.5 kg deterministic) vs TOPP-RA "
                         "(1000 grid points) on its own path theta_e(s)"})
    return rows


def bench_equal_guarantee(ctx: dict[str, Any], s: Settings) -> list[dict[str, Any]]:
    """The equal-guarantee rows (equal_guarantee.py) for both limit sets, executed over the
    sweep ``s.masses``; each row's ``plan_wall_s`` (in ``details``) is one run, not a median.
    ``--quick`` solves AOSTP's pure-time NLP without multistart (cold, then from the other
    limit set's solution; a few minutes less, possibly a slower local optimum)."""
    from dataclasses import replace

    from aostp_bench.equal_guarantee import equal_guarantee_rows, load_equal_guarantee_config

    settings = load_equal_guarantee_config()
    if s.quick:
        settings = replace(settings, aostp=replace(settings.aostp, multistart=False))
    return equal_guarantee_rows(ctx["solver"].config, s.masses, settings)


# -- principle 1 ----------------------------------------------------------------------------------
def bench_principle1(ctx: dict[str, Any], s: Settings) -> dict[str, Any]:
    """Online solves as the planner runs them when their input arrives (principle 1): scenario
    1's deterministic solve per BSM weight, scenario 3's robust solve per flight distribution,
    each with the node's warm-start databases loaded (node_startup.load_seed_databases), on
    ``s.principle1_cases`` random inputs (seed 0); time of ``PlannerService.deterministic`` /
    ``robust`` and how each was answered (Newton from a database point, IPOPT, fallback)."""
    from aostp_planner.node_startup import load_seed_databases
    from aostp_planner.planner_service import PlannerService

    solver = ctx["solver"]
    cfg = solver.config
    rng = np.random.default_rng(0)
    out: dict[str, Any] = {}
    for scenario, name in ((1, "deterministic_at_bsm"), (3, "robust_at_flight_stats")):
        databases, notes = load_seed_databases(scenario, cfg, "")
        service = PlannerService(cfg, scenario, databases, solver=solver)
        times, answers = [], {}
        for i in range(s.principle1_cases):
            if scenario == 1:
                weight = float(rng.uniform(0.2, 15.0))
                t = time.perf_counter()
                res = service.deterministic(f"b{i}", weight, "bench")
                times.append(time.perf_counter() - t)
                sol = res.solution if res.method == "SOLVE" else None
                key = res.method if sol is None else sol.status
            else:
                mean, sigma = float(rng.uniform(6.0, 9.0)), float(rng.uniform(1.6, 4.5))
                t = time.perf_counter()
                sol, method = service.robust(mean, sigma)
                times.append(time.perf_counter() - t)
                key = "FAILED" if sol is None else sol.status
            _count(answers, key)
        out[name] = {"latency": summarize(times), "answers": answers,
                     "databases": sorted(databases), "notes": notes}
    return out


# -- driver ---------------------------------------------------------------------------------------
SECTIONS = {"solve": bench_solve, "principle1": bench_principle1, "lookup": bench_lookup,
            "service": bench_service,
            "db_build": bench_db_build, "cell": bench_cell, "peers": bench_peers,
            "equal_guarantee": bench_equal_guarantee}
LIST_SECTIONS = ("peers", "equal_guarantee")
"""Sections whose JSON is a list of rows (skipped: [], failed: one row with ``error``)."""


def run(settings: Settings, log=print) -> dict[str, Any]:
    from aostp_planner.solve import AostpSolver

    started = time.perf_counter()
    result: dict[str, Any] = {"machine": machine_info(settings)}
    t = time.perf_counter()
    ctx: dict[str, Any] = {"solver": AostpSolver()}
    result["machine"]["solver_load_s"] = time.perf_counter() - t
    for name in SECTIONS:
        if name not in settings.sections:
            result[name] = {"skipped": True} if name not in LIST_SECTIONS else []
            continue
        t = time.perf_counter()
        try:
            result[name] = SECTIONS[name](ctx, settings)
        except Exception as exc:  # noqa: BLE001 - one broken section must not lose the rest
            result[name] = ({"error": f"{type(exc).__name__}: {exc}"}
                            if name not in LIST_SECTIONS else
                            [{"name": "error", "error": f"{type(exc).__name__}: {exc}"}])
        log(f"bench: {name} done in {time.perf_counter() - t:.1f} s")
    result["machine"]["total_wall_s"] = time.perf_counter() - started
    return result


def _ms(x: Any) -> str:
    return fmt(x, 1e3, 2)


def _counts(counts: dict[str, int]) -> str:
    return ", ".join(f"{k} {v}" for k, v in sorted(counts.items())) or "none"


def format_tables(r: dict[str, Any]) -> str:
    """The benchmark table and the peer table as text."""
    lines = []
    m = r["machine"]
    lines.append(f"machine: {m['cpus']} x {m.get('cpu_model', '')}, {m['platform']}, "
                 f"Python {m['python']}, load {m['load_average_at_start'][0]:.2f} at start, "
                 f"mode {m['mode']}, {m.get('total_wall_s', 0):.0f} s")
    lines.append("")
    lines.append(f"{'benchmark':<52} {'median [q1, q3] or p50 / p99':>34} {'runs':>6}")
    lines.append("-" * 94)

    def row(label: str, value: str, runs: Any = "") -> None:
        lines.append(f"{label:<52} {value:>34} {runs!s:>6}")

    solve = r.get("solve", {})
    for kind in ("stage0_deterministic", "stage0_robust", "stage1"):
        k = solve.get(kind)
        if not k:
            continue
        row(f"solve {kind} cold [ms] ({k['cold']['iterations']} it)", _ms(k["cold"]),
            k["cold"]["runs"])
        for extra in ("cold_condensed_ipm", "cold_from_stage0_x", "cold_default_guess"):
            if extra in k:
                row(f"  {extra} [ms] ({k[extra]['iterations']} it)", _ms(k[extra]),
                    k[extra]["runs"])
        row(f"solve {kind} warm +10 g [ms] ({k['warm_plus_10g'].get('method', '')})",
            _ms(k["warm_plus_10g"]), k["warm_plus_10g"]["runs"])
    if "error" in solve:
        row("solve", solve["error"][:34])
    for key, v in r.get("principle1", {}).items():
        if isinstance(v, dict) and "latency" in v:
            row(f"principle 1 {key} p50/p99 [ms]", fmt(v["latency"], 1e3, 1, p99=True),
                v["latency"]["runs"])
            lines.append(f"  (warm-start databases {v['databases']}; answers "
                         f"{_counts(v['answers'])})")
        elif key == "error":
            row("principle 1", str(v)[:34])
    for key, v in r.get("lookup", {}).items():
        if isinstance(v, dict) and v.get("available"):
            row(f"lookup {key} without verification p50/p99 [ms]",
                fmt(v["without_verification"], 1e3, 3, p99=True), v["queries"])
            row(f"lookup {key} with verification p50/p99 [ms]",
                fmt(v["with_verification"], 1e3, 3, p99=True), v["queries"])
            if "verification_only" in v:
                row(f"lookup {key} verification alone p50/p99 [ms]",
                    fmt(v["verification_only"], 1e3, 3, p99=True), v["queries"])
            if "assemble_and_verify" in v:
                row(f"lookup {key} assemble + verify p50/p99 [ms]",
                    fmt(v["assemble_and_verify"], 1e3, 3, p99=True), v["queries"])
        elif isinstance(v, dict):
            row(f"lookup {key}", v.get("note", v.get("error", "n/a"))[:34])
    sv = r.get("service", {})
    for key, label, digits in (("lookup", "by lookup (DB 2)", 2),
                               ("transport", "refused, transport only", 2),
                               ("solve", "online solve (sigma > 0)", 0)):
        v = sv.get(key)
        if v:
            row(f"service {label} p50/p99 [ms]",
                fmt(v["round_trip"], 1e3, digits, p99=True), v["calls"])
            if key != "transport":
                lines.append(f"  ({v['successes']}/{v['calls']} answered, methods "
                             f"{_counts(v['methods'])})")
    if sv.get("note"):
        lines.append(f"  ({sv['note']})")
    steps = sv.get("callback_steps", {})
    for key, label in (("lookup", "DB 2 lookup"), ("refused", "refused")):
        v = steps.get(key)
        if v and v.get("callback", {}).get("runs"):
            row(f"service node work, {label}, p50/p99 [ms]",
                fmt(v["callback"], 1e3, 3, p99=True), v["callback"]["runs"])
            lines.append("  (request " + fmt(v["request"], 1e3, 3, p99=True)
                         + ", answer_request " + fmt(v["answer"], 1e3, 3, p99=True)
                         + ", response fill " + fmt(v["fill"], 1e3, 3, p99=True)
                         + ", serialisation " + fmt(v["serialise"], 1e3, 3, p99=True) + " ms)")
    v = steps.get("stage1")
    if v and v.get("plan_stage1", {}).get("runs"):
        row("service node work, stage 1 (sc. 5) p50/p99 [ms]",
            fmt(v["plan_stage1"], 1e3, 3, p99=True), v["plan_stage1"]["runs"])
        lines.append("  (plan_stage1 as above; reference fill "
                     + fmt(v["reference_fill"], 1e3, 3, p99=True) + ", serialisation "
                     + fmt(v["reference_serialise"], 1e3, 3, p99=True)
                     + "; after the verdict: JointTrajectory of 100 points sampled and "
                     "serialised " + fmt(v["joint_trajectory"], 1e3, 3, p99=True) + " ms)")
    for key, b in sv.get("breakdown", {}).items():
        lines.append(f"  ({key}: median round trip {1e3 * b['round_trip_median_s']:.2f} ms = "
                     f"node work {1e3 * b['callback_median_s']:.2f} ms (serialisation "
                     f"{1e3 * b['serialise_median_s']:.2f}) + executors, DDS and client "
                     f"{1e3 * b['executor_and_dds_median_s']:.2f} ms)")
    if isinstance(steps, dict) and steps.get("error"):
        lines.append(f"  (node work: {steps['error'][:200]})")
    e2r = sv.get("estimate_to_reference")
    if e2r and "latency" in e2r:
        row("service estimate -> stage-1 ref. (sc. 5) p50/p99 [ms]",
            fmt(e2r["latency"], 1e3, 2, p99=True), e2r["arrived"])
        lines.append(f"  ({e2r['arrived']}/{e2r['bags']} arrived, methods "
                     f"{_counts(e2r['methods'])}"
                     + (f"; missing: {_counts(e2r['failures'])}" if e2r["missing"] else "")
                     + f"; {e2r['note']})")
    elif e2r:
        row("service estimate -> stage-1 reference", str(e2r.get("error", "n/a"))[:34])
    if sv and not any(k in sv for k in ("lookup", "estimate_to_reference")):
        row("service", str(sv.get("error", "skipped"))[:34])
    elif sv.get("error"):
        lines.append(f"  (service calls: {sv['error'][:200]})")
    db = r.get("db_build", {})
    if "workers_1" in db:
        for w in (1, 2):
            v = db[f"workers_{w}"]["points_per_s_per_worker"]
            row(f"db build {w} worker(s), points/s per worker", fmt(v, 1.0, 3), v["runs"])
        row("db build scaling ratio (2 workers / 1, ideal 2)", f"{db['scaling_ratio']:.2f}")
    elif db:
        row("db build", str(db.get("error", "skipped"))[:34])
    cell = r.get("cell", {})
    if "sim_time" in cell:
        v = cell["sim_time"]["real_time_factor"]
        row(f"cell sim-time real-time factor ({cell['bags']} bags)", fmt(v, 1.0, 2), v["runs"])
        for name, n in cell.get("real_time_cpu", {}).get("nodes", {}).items():
            row(f"cell real-time CPU {name} [%]", f"{n['cpu_percent_mean']:.1f}")
    elif cell:
        row("cell", str(cell.get("error", "skipped"))[:34])
    lines.append("")
    peers = r.get("peers", [])
    if peers:
        lines.append(format_peer_table(peers))
    equal = r.get("equal_guarantee", [])
    if equal:
        from aostp_bench.equal_guarantee import format_equal_guarantee_table

        lines.append("")
        lines.append(format_equal_guarantee_table(equal))
    return "\n".join(lines)


def format_peer_table(peers: list[dict[str, Any]]) -> str:
    lines = []
    lines.append(f"{'planner (7.5 kg nominal)':<44} {'t_motion':>8} {'energy':>8} "
                 f"{'peak':>6} {'viol.':>6} {'effort':>8} {'AOSTP_R/':>8} {'AOSTP_D/':>8}")
    lines.append(f"{'':<44} {'[s]':>8} {'[V^2 s]':>8} {'tau':>6} {'/sweep':>6} "
                 f"{'[V^2 s]':>8} {'peer t':>8} {'peer t':>8}")
    lines.append("-" * 104)
    n_sweep = None
    for p in peers:
        if "error" in p:
            lines.append(f"{p['name']}: {p['error']}")
            continue
        sweep = p.get("sweep")
        if sweep:
            n_sweep = len(sweep["masses"])
            masses = sweep["masses"]
        viol = "" if p.get("torque_violations") is None else f"{p['torque_violations']}/{n_sweep}"
        effort = "" if p.get("control_effort") is None else f"{p['control_effort']:.3f}"
        det = f"{p['aostp_det_over_peer']:.3f}" if "aostp_det_over_peer" in p else ""
        lines.append(f"{p['name'][:44]:<44} {p['t_motion_s']:8.3f} {p['energy']:8.2f} "
                     f"{p['peak_torque_ratio']:6.3f} {viol:>6} {effort:>8} "
                     f"{p['aostp_over_peer']:8.3f} {det:>8}")
    if n_sweep:
        lines.append(f"viol. = true masses of {', '.join(f'{m:g}' for m in masses)} kg at which "
                     "the simulated actuator saturated (feed-forward at 7.5 kg); effort = mean "
                     "control effort over the sweep; peak tau = max |tau|/tau_max at 7.5 kg; "
                     "ratio < 1: AOSTP is faster, > 1: the peer is faster.")
    for p in peers:
        if p.get("kind") == "crosscheck":
            lines.append(f"k_t = 1 cross-check: AOSTP {p['aostp_kt1_t_motion_s']:.4f} s vs "
                         f"TOPP-RA on the same path {p['t_motion_s']:.4f} s: ratio "
                         f"{p['aostp_over_peer']:.4f}")
        elif p.get("note") and p.get("kind") == "peer":
            lines.append(f"{p['name']}: {p['note']}")
    return "\n".join(lines)


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "bench", help="benchmark: solver, lookups, DDS service, database build, cell, peers",
        description="Measure the planner and its peers (TOPP-RA, Ruckig) on this machine; "
        "prints a table, writes JSON with --json. --quick finishes within about 3 minutes.")
    p.add_argument("--quick", action="store_true", help="fewer repeats (within 3 minutes)")
    p.add_argument("--json", dest="json_out", type=Path, metavar="OUT", help="write JSON here")
    p.add_argument("--only", nargs="+", choices=tuple(SECTIONS), metavar="SECTION",
                   help="run only these sections (" + ", ".join(SECTIONS) + ")")
    p.set_defaults(func=main)


def main(args: Any) -> int:
    settings = Settings.make(args.quick, tuple(args.only) if args.only else None)
    result = run(settings, log=lambda m: print(m, file=sys.stderr, flush=True))
    print(format_tables(result))
    if args.json_out:
        args.json_out.parent.mkdir(parents=True, exist_ok=True)
        args.json_out.write_text(json.dumps(result, indent=2, default=_jsonable))
        print(f"bench: JSON written to {args.json_out}")
    return 0


def _jsonable(x: Any) -> Any:
    if isinstance(x, (np.floating, np.integer)):
        return x.item()
    if isinstance(x, np.ndarray):
        return x.tolist()
    return str(x)


__all__ = ["Settings", "run", "format_tables", "register"]
