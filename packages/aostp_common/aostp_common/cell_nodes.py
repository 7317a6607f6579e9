"""The cell's node table: which executables run, with which parameters and remappings (pure).

One table for both ways of starting a cell: ``aostp cell`` (:mod:`aostp_tools.launcher`, one OS
process per node) and ``ros2 launch baggage_cell_sim cell.launch.py`` (``launch_ros`` Node
actions). Both call :func:`cell_node_specs` with a :class:`CellRun` and start what it returns,
so they cannot drift apart (``tests/baggage_cell_sim/test_launch_file.py``). No ROS import.

A cell in a namespace (``CellRun.namespace``, e.g. ``/cellA``) starts every node with
``-r __ns:=/cellA`` and the clock remap :data:`aostp_common.topics.CLOCK_REMAP` (rclpy's time
source subscribes the absolute ``/clock``; the controller publishes the relative ``clock``), so
its topics are ``/cellA/...`` (docs/architecture.md, "Topics and namespaces"). The root
namespace gets no remapping at all: the command lines are those of a cell without namespaces.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from aostp_common import topics
from aostp_common.scenarios import SCENARIOS

ParamValue = bool | int | float | str


@dataclass(frozen=True)
class NodeSpec:
    """One node of the cell: its role, the ROS package and executable (``ros2 run PACKAGE
    EXECUTABLE``, the console script of ``module``) and its ROS node name."""

    role: str
    package: str
    executable: str
    module: str
    node_name: str


NODES = (
    NodeSpec("recorder", "aostp_tools", "aostp_recorder", "aostp_tools.recorder_node",
             "aostp_recorder"),
    NodeSpec("planner", "aostp_planner", "aostp_planner_node", "aostp_planner.planner_node",
             "aostp_planner"),
    NodeSpec("estimator", "aostp_estimator", "aostp_estimator",
             "aostp_estimator.estimator_node", "aostp_estimator"),
    NodeSpec("vision", "baggage_cell_sim", "aostp_vision", "baggage_cell_sim.vision_node",
             "aostp_vision"),
    NodeSpec("checkin", "baggage_cell_sim", "aostp_checkin", "baggage_cell_sim.checkin_node",
             "aostp_checkin"),
    NodeSpec("controller", "baggage_cell_sim", "aostp_controller",
             "baggage_cell_sim.controller_node", "aostp_controller"),
)
"""Every node, in start order (the controller last: it owns the clock in sim time and starts
the bags)."""
SPECS = {s.role: s for s in NODES}
"""Role -> its :class:`NodeSpec`."""
BAG_EVENT_LISTENERS = ("recorder", "planner", "estimator", "vision")
"""Roles that listen to /cell/bag_event: the controller waits for each one that runs."""
CHECKIN_DEFAULT_SEED = 0
"""The check-in node's ``seed`` when the run names none (its parameter default)."""


@dataclass(frozen=True)
class CellRun:
    """What the nodes' parameters depend on. ``lockstep`` is the effective value (False in
    real time); ``pickup_dwell_s`` and ``t_1_s`` [s] come from the cell's cell.yaml (the
    planner and estimator must know them); ``record``: the recorder's output directory (None:
    no recorder); ``cell_config``: an absolute path or None (the packaged one); ``faults``:
    role -> that node's ``faults`` schedule text; ``fault_barriers``: the controller's."""

    scenario: int
    bags: int
    pickup_dwell_s: float
    t_1_s: float
    sim_time: bool = False
    lockstep: bool = False
    seed: int | None = None
    namespace: str = "/"
    record: str | None = None
    require_databases: bool = True
    enforce_wall_deadlines: bool = False
    stage1_start: str | None = None
    cell_config: str | None = None
    mixed_shares: str = ""
    bsm_weight_uniform: bool = False
    bsm_weight_resolution_kg: float | None = None
    bsm_weight_tolerance_kg: float | None = None
    time_mode: str | None = None     # the planner's time_mode; None: its default
    faults: Mapping[str, str] = field(default_factory=dict)
    fault_barriers: str = ""


@dataclass(frozen=True)
class CellNode:
    """One node to start: spec, namespace, parameters, remappings (from, to) and the arguments
    before ``--ros-args`` (the recorder's ``-o DIR``)."""

    spec: NodeSpec
    namespace: str
    parameters: dict[str, ParamValue]
    remappings: tuple[tuple[str, str], ...] = ()
    arguments: tuple[str, ...] = ()

    def ros_args(self) -> list[str]:
        """``--ros-args`` with ``-r __ns:=NS`` (not in the root namespace), ``-r FROM:=TO`` and
        ``-p NAME:=VALUE`` (booleans as ``true``/``false``)."""
        out = ["--ros-args"]
        if self.namespace != "/":
            out += ["-r", f"__ns:={self.namespace}"]
        for src, dst in self.remappings:
            out += ["-r", f"{src}:={dst}"]
        for k, v in self.parameters.items():
            out += ["-p", f"{k}:={param_text(v)}"]
        return out


def param_text(value: ParamValue) -> str:
    """A parameter value as ``-p`` takes it: ``true``/``false`` for a bool, else ``str``."""
    return ("true" if value else "false") if isinstance(value, bool) else str(value)


def cell_roles(scenario: int, record: bool) -> list[str]:
    """The roles that run, in start order: recorder (if ``record``), planner, estimator, vision
    (scenarios whose row needs it), check-in, controller."""
    roles = ["recorder"] if record else []
    roles += ["planner", "estimator"]
    if SCENARIOS[scenario].needs_vision:
        roles.append("vision")
    return roles + ["checkin", "controller"]


def controller_waits_for(scenario: int, roles: list[str]) -> list[str]:
    """The controller's ``wait_for_nodes``: every started role that listens to the bag events
    and, in a per-bag scenario, the check-in node (it publishes a LATE bag's BSM at the bag's
    AT_PICKUP, so it must hear the first one)."""
    names = [SPECS[r].node_name for r in roles if r in BAG_EVENT_LISTENERS]
    if SCENARIOS[scenario].per_bag and "checkin" in roles:
        names.append(SPECS["checkin"].node_name)
    return names


def node_parameters(role: str, run: CellRun, roles: list[str]) -> dict[str, ParamValue]:
    """The ROS parameters of ``role`` in ``run`` (``roles``: every role that runs)."""
    params: dict[str, ParamValue] = {"scenario": run.scenario}
    if role not in ("controller", "recorder"):
        params["use_sim_time"] = run.sim_time
    if role == "planner":
        params.update(pickup_dwell_s=float(run.pickup_dwell_s), t_1=float(run.t_1_s),
                      require_databases=run.require_databases, lockstep=bool(run.lockstep))
        if run.bsm_weight_uniform:
            params["bsm_weight_model"] = "uniform"
        for name in ("bsm_weight_resolution_kg", "bsm_weight_tolerance_kg"):
            if getattr(run, name) is not None:
                params[name] = float(getattr(run, name))
    if role == "estimator":
        params["t_1"] = float(run.t_1_s)
    if role == "checkin":
        params["bags"] = run.bags
    if role == "controller":
        params.update(sim_time=run.sim_time, lockstep=bool(run.lockstep), bags=run.bags,
                      enforce_wall_deadlines=run.enforce_wall_deadlines,
                      wait_for_nodes=",".join(controller_waits_for(run.scenario, roles)))
        if run.record is not None and run.sim_time and run.lockstep:
            params["pace_on_recorder"] = True   # a recording without lost joint states
        if run.fault_barriers:  # an empty string is no valid -p value
            params["fault_barriers"] = run.fault_barriers
    if role == "planner" and run.stage1_start:
        params["stage1_start"] = run.stage1_start
    if role == "planner" and run.time_mode:
        params["time_mode"] = run.time_mode
    if role == "controller" and run.cell_config is not None:
        params["cell_config"] = run.cell_config
    if run.mixed_shares and role in ("checkin", "vision"):
        params["mixed_shares"] = run.mixed_shares
    if run.seed is not None and role in ("checkin", "controller", "vision", "estimator"):
        params["seed"] = int(run.seed)
    if run.faults.get(role):
        params["faults"] = run.faults[role]
    return params


def cell_node_specs(run: CellRun) -> list[CellNode]:
    """Every node of ``run`` in start order, with its namespace, parameters, remappings and
    arguments. ValueError for a bad namespace (:func:`aostp_common.topics.namespace`)."""
    ns = topics.namespace(run.namespace)
    remaps = () if ns == "/" else (topics.CLOCK_REMAP,)
    roles = cell_roles(run.scenario, run.record is not None)
    return [CellNode(SPECS[role], ns, node_parameters(role, run, roles), remaps,
                     ("-o", str(run.record)) if role == "recorder" else ())
            for role in roles]
