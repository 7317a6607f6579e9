"""``ros2 launch baggage_cell_sim cell.launch.py``: the baggage cell's nodes on a ROS installation.

Launch arguments: ``scenario`` (1..8, default 5), ``bags`` (default 12), ``seed`` (default: none,
the nodes' own), ``namespace`` (default: the root; e.g. ``cellA`` for several cells in one
domain), ``use_sim_time`` (default true: the controller drives ``clock`` in lockstep,
docs/lockstep.md; false: real time), ``record`` (a new bag directory: the recorder runs too;
default none).

The nodes, their parameters and remappings are those of ``aostp cell`` with the same options:
both take them from :func:`aostp_common.cell_nodes.cell_node_specs` (checked by
``tests/baggage_cell_sim/test_launch_file.py``, also where ``launch`` is not installed).

What a ``ros2 launch`` user gets, and what only ``aostp cell`` adds: the nodes start at once
instead of in the launcher's order; the controller still takes the first bag only when every
node it waits for is READY (``wait_for_nodes``), so lockstep holds and a scenario-5 run is the
same as with ``aostp cell``. Not here: the launcher's wait before the first bag until the
planner has read every BSM (scenarios 1, 3, 4 and 8, ``wait_for_all_bsms``: without it what
the planner knows at the first pick-ups can depend on how fast the nodes started), the
monitor (live line per bag, summary, exit code, ``summary.json``), fault injection and
restarts. After ``bags`` bags the controller holds and the nodes keep running until Ctrl-C.
``launch`` and ``launch_ros`` are imported inside :func:`generate_launch_description` only, so
this file also imports where they are missing (the pip-installed cell has no ``ros2`` CLI).
"""

from __future__ import annotations

from typing import Any

ARGUMENTS = {
    "scenario": ("5", "scenario 1..8 (8: the mixed flight)"),
    "bags": ("12", "number of bags"),
    "seed": ("", "random seed of the flight and the simulation (empty: the nodes' defaults)"),
    "namespace": ("", "ROS namespace of every node (empty: the root namespace)"),
    "use_sim_time": ("true", "lockstep sim time driven by the controller (false: real time)"),
    "record": ("", "record every topic of the cell to this new bag directory (empty: no "
                   "recorder)"),
}
"""Launch argument -> (default, description)."""


def cell_run(values: dict[str, str]) -> Any:
    """The :class:`aostp_common.cell_nodes.CellRun` of the launch arguments ``values`` (text,
    as launch gives them; missing ones take their default). ValueError on a bad value."""
    from aostp_common.cell_nodes import CellRun
    from baggage_cell_sim.cycle import load_cell_config

    def get(name: str) -> str:
        return str(values.get(name, ARGUMENTS[name][0])).strip()

    sim_time = get("use_sim_time").lower() in ("true", "1", "yes")
    cycle = load_cell_config().cycle
    return CellRun(scenario=int(get("scenario")), bags=int(get("bags")),
                   pickup_dwell_s=float(cycle.pickup_dwell_s), t_1_s=float(cycle.t_1_s),
                   sim_time=sim_time, lockstep=sim_time,
                   seed=int(get("seed")) if get("seed") else None,
                   namespace=get("namespace") or "/", record=get("record") or None)


def launch_nodes(context: Any) -> list[Any]:
    """One ``launch_ros`` Node per entry of the node table (OpaqueFunction body)."""
    from launch_ros.actions import Node

    from aostp_common.cell_nodes import cell_node_specs

    run = cell_run(dict(context.launch_configurations))
    return [Node(package=n.spec.package, executable=n.spec.executable,
                 namespace=n.namespace if n.namespace != "/" else None,
                 parameters=[n.parameters], remappings=list(n.remappings),
                 arguments=list(n.arguments), output="screen")
            for n in cell_node_specs(run)]


def generate_launch_description() -> Any:
    """The launch description: the arguments, then the nodes (built when it runs)."""
    from launch import LaunchDescription
    from launch.actions import DeclareLaunchArgument, OpaqueFunction

    return LaunchDescription(
        [DeclareLaunchArgument(name, default_value=default, description=text)
         for name, (default, text) in ARGUMENTS.items()]
        + [OpaqueFunction(function=launch_nodes)])
