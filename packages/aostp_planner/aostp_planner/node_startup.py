"""What the planner node needs before it runs: its parameter table and the scenario's database.

Start-up refusals are :class:`StartupError` (exit code 2, one line naming the cause): a
parameter of the wrong type or out of range, a corrupt or mismatching database, or a missing
one while ``require_databases``. No ROS import at module level (``read_parameters`` imports
the rclpy pieces it needs).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, fields
from typing import Any

from aostp_common.config_schema import cell_constants
from aostp_common.scenarios import SCENARIO_TEXT, SCENARIOS
from aostp_planner.config import AostpConfig
from aostp_planner.inputs import ServiceLimits
from aostp_planner.measured_state import MEASURED, REFERENCE
from aostp_planner.measured_state import settings as _measured_state_settings
from aostp_planner.time_optimal import ENERGY_WEIGHTED, PURE_TIME, TIME_MODES
from aostp_planner.uniform_route import (
    BSM_WEIGHT_MODELS,
    BsmWeightSettings,
    load_planner_settings,
)

_BSM_WEIGHT = load_planner_settings().bsm_weight

_STAGE1_START = _measured_state_settings()


class StartupError(Exception):
    """The node cannot start; ``str()`` is the one-line reason (exit code 2)."""


@dataclass(frozen=True)
class PlannerParameters:
    """The planner node's parameters (declared and checked by :func:`read_parameters`)."""

    scenario: int
    pickup_dwell_s: float
    t_1: float
    require_databases: bool
    database_dir: str
    status_period_s: float
    joint_trajectory_points: int
    watchdog_grace_s: float
    max_standard_error_kg: float
    solve_time_limit_s: float
    lockstep: bool
    lockstep_input_timeout_s: float
    stage1_start: str
    solved_cache_file: str
    bsm_weight_model: str
    bsm_weight_resolution_kg: float
    bsm_weight_tolerance_kg: float
    time_mode: str

    @property
    def bsm_weight(self) -> BsmWeightSettings:
        """How a BSM weight is read (:class:`~aostp_planner.uniform_route.BsmWeightSettings`)."""
        return BsmWeightSettings(self.bsm_weight_model, self.bsm_weight_resolution_kg,
                                 self.bsm_weight_tolerance_kg)


def _finite(v: Any) -> bool:
    return isinstance(v, float) and math.isfinite(v)


def _number_in(lo: float, hi: float) -> Callable[[Any], bool]:
    return lambda v: _finite(v) and lo <= v <= hi


@dataclass(frozen=True)
class Parameter:
    """One row of the parameter table: name, default, description, the check of its value
    and how the check's failure is said (``must be <what>``)."""

    name: str
    default: Any
    description: str
    ok: Callable[[Any], bool] | None = None
    what: str = ""


PARAMETERS: tuple[Parameter, ...] = (
    Parameter("scenario", 5, f"scenario {SCENARIO_TEXT}", lambda v: v in tuple(SCENARIOS),
              f"an integer {SCENARIO_TEXT}"),
    Parameter("pickup_dwell_s", cell_constants().pickup_dwell_s, "pick-up dwell (strapping) "
              "[s], default cell_constants.yaml", _number_in(0.0, 60.0), "a number in [0, 60] s"),
    Parameter("t_1", cell_constants().t_1_s, "stage-1 correction time after t_0 [s], default "
              "cell_constants.yaml",
              lambda v: _finite(v) and 0.0 < v < 1.0, "a number in (0, 1) s"),
    Parameter("require_databases", True, "refuse to start if the scenario's database is missing"),
    Parameter("database_dir", "", "folder of the databases (empty: the package's default)"),
    Parameter("status_period_s", 1.0, "period of /planner/status [s] (steady clock)",
              _number_in(0.01, 60.0), "a number in [0.01, 60] s"),
    Parameter("joint_trajectory_points", 100, "samples per /planner/joint_trajectory message",
              lambda v: 2 <= v <= 10000, "an integer in [2, 10000]"),
    Parameter("watchdog_grace_s", 0.1, "ROS time after t_0 + t_1 before a missing estimate is "
              "reported", _number_in(0.0, 10.0), "a number in [0, 10] s"),
    Parameter("max_standard_error_kg", ServiceLimits.max_standard_error_kg,
              "estimates with a larger standard error are refused [kg]",
              lambda v: _finite(v) and 0.0 < v <= 10.0, "a number in (0, 10] kg"),
    Parameter("solve_time_limit_s", ServiceLimits.solve_time_limit_s,
              "wall-time limit of each online IPOPT run [s]; past it the bag's fallback applies "
              "(a service request is refused); a solve holds the node",
              _number_in(0.1, 600.0), "a number in [0.1, 600] s"),
    Parameter("lockstep", False, "sim time: wait for inputs other nodes owe (vision correction, "
              "estimate) by wall-clock timeouts instead of ROS-time deadlines",
              lambda v: isinstance(v, bool), "a boolean"),
    Parameter("lockstep_input_timeout_s", 10.0, "lockstep: wall time [s] from the triggering bag "
              "event (AT_PICKUP in scenario 7, PICKED in 5 and 6) before an owed input is given "
              "up (INPUT_MISSING, docs/lockstep.md)", _number_in(0.1, 600.0),
              "a number in [0.1, 600] s"),
    Parameter("stage1_start", _STAGE1_START.stage1_start, "where stage 1 starts at t_1: "
              "'measured' (the arm's state from /r3/joint_states, (8.64)-(8.66)) or "
              "'reference' (theta_0R(t_1)); default config/measured_state.yaml",
              lambda v: v in (MEASURED, REFERENCE), f"one of {MEASURED}, {REFERENCE}"),
    Parameter("solved_cache_file", "", "file the verified online solves are written to at "
              "shutdown, for aostp db merge (empty: none)"),
    Parameter("bsm_weight_model", _BSM_WEIGHT.model, "how a BSM weight is read in scenarios 1 "
              "and 2: exact (deterministic at it) or uniform (robust for the scale's interval "
              "w -+ (resolution/2 + tolerance)); default config/planner.yaml",
              lambda v: v in BSM_WEIGHT_MODELS, "one of " + ", ".join(BSM_WEIGHT_MODELS)),
    Parameter("bsm_weight_resolution_kg", _BSM_WEIGHT.resolution_kg, "resolution of the "
              "check-in scale [kg], default config/planner.yaml", _number_in(1e-6, 15.0),
              "a number in [1e-06, 15] kg"),
    Parameter("bsm_weight_tolerance_kg", _BSM_WEIGHT.tolerance_kg, "error bound of the check-in "
              "scale beyond its resolution [kg], default config/planner.yaml",
              _number_in(0.0, 15.0), "a number in [0, 15] kg"),
    Parameter("time_mode", ENERGY_WEIGHTED, f"'{ENERGY_WEIGHTED}' (the weights of "
              f"config/problem.yaml, k_t 0.9) or '{PURE_TIME}' (every published answer retimed "
              "time-optimally along its path, aostp_planner/time_optimal.py)",
              lambda v: v in TIME_MODES, "one of " + ", ".join(TIME_MODES)),
)
"""The parameter table, in declaration order (the fields of :class:`PlannerParameters`)."""

assert [p.name for p in PARAMETERS] == [f.name for f in fields(PlannerParameters)]


def read_parameters(node: Any) -> PlannerParameters:
    """Declare and check the parameters of :data:`PARAMETERS`; StartupError names the
    offending one."""
    from rcl_interfaces.msg import ParameterDescriptor
    from rclpy.exceptions import InvalidParameterTypeException, ParameterException

    values: dict[str, Any] = {}
    for p in PARAMETERS:
        try:
            node.declare_parameter(p.name, p.default,
                                   ParameterDescriptor(description=p.description))
        except InvalidParameterTypeException as exc:
            raise StartupError(f"parameter '{p.name}' must be of type "
                               f"{type(p.default).__name__} ({p.description})") from exc
        except ParameterException as exc:
            raise StartupError(f"parameter '{p.name}': {exc}") from exc
        values[p.name] = node.get_parameter(p.name).value
    for p in PARAMETERS:
        if p.ok is not None and not p.ok(values[p.name]):
            raise StartupError(f"parameter '{p.name}' must be {p.what}, got {values[p.name]!r}")
    return PlannerParameters(**values)


def load_databases(scenario: int, config: AostpConfig, directory: str, require: bool
                   ) -> tuple[dict[int, Any], str]:
    """({DB id: TrajectoryDatabase} of every database the scenario loads (the scenario
    table's ``databases``: one, or those of the mixed flight), the notes joined): a missing
    one that is not required is left out with a note (solve-only mode for its answers).

    Raises StartupError for a corrupt/mismatching file, or a missing one while required.
    """
    out: dict[int, Any] = {}
    notes = []
    for db_id in SCENARIOS[scenario].databases:
        db, note = load_database(db_id, config, directory, require)
        if db is not None:
            out[db_id] = db
        if note:
            notes.append(note)
    return out, "; ".join(notes)


def load_database(db_id: int | None, config: AostpConfig, directory: str, require: bool
                  ) -> tuple[Any | None, str]:
    """(TrajectoryDatabase ``db_id`` or None, a note): None with the note when ``db_id`` is
    None, or (solve-only mode) when its file is missing and not required.

    Raises StartupError for a corrupt/mismatching file, or a missing one while required.
    """
    if db_id is None:
        return None, ""
    try:
        from aostp_planner.database.lookup import DatabaseError, TrajectoryDatabase
        from aostp_planner.database.storage import DatabaseMissing, default_path
    except ImportError as exc:
        if require:
            raise StartupError(f"database {db_id} required but the database module is not "
                               f"available ({exc}); set require_databases:=false for "
                               "solve-only mode") from exc
        return None, "database module not available: solve-only mode"
    kwargs: dict[str, Any] = {"path": default_path(db_id, directory)} if directory else {}
    try:
        return TrajectoryDatabase.load(db_id, config, **kwargs), ""
    except DatabaseError as exc:
        text = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        if isinstance(exc, DatabaseMissing) and not require:
            return None, f"database {db_id} missing ({text}): solve-only mode"
        raise StartupError(f"database {db_id}: {text}") from exc


SEED_DATABASES: dict[int, tuple[int, ...]] = {1: (2,), 3: (4,)}
"""Databases a scenario without its own loads only as warm starts for its online solves
(principle 1, :mod:`aostp_planner.warm_seeds`): scenario 1's deterministic solves at BSM
arrival from database 2 (mass), scenario 3's robust solves at new flight statistics from
database 4 (mean, sigma). A scenario's own database seeds its solves anyway."""


def load_seed_databases(scenario: int, config: AostpConfig, directory: str
                        ) -> tuple[dict[int, Any], list[str]]:
    """({DB id: TrajectoryDatabase} of :data:`SEED_DATABASES`, notes).

    A seed database is optional: a missing, corrupt or mismatching one is left out with a
    note (the solves then start from cached solutions and theta_0R, as before), never a
    start-up refusal.
    """
    out: dict[int, Any] = {}
    notes: list[str] = []
    wanted = SEED_DATABASES.get(scenario, ())
    if not wanted:
        return out, notes
    try:
        from aostp_planner.database.lookup import DatabaseError, TrajectoryDatabase
        from aostp_planner.database.storage import default_path
    except ImportError as exc:
        return out, [f"warm-start databases not available ({exc})"]
    for db_id in wanted:
        kwargs: dict[str, Any] = {"path": default_path(db_id, directory)} if directory else {}
        try:
            out[db_id] = TrajectoryDatabase.load(db_id, config, **kwargs)
        except DatabaseError as exc:
            text = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            notes.append(f"warm-start database {db_id} not loaded ({text})")
    return out, notes
