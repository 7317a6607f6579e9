"""The launcher's fault schedule (``--faults``): items per role, kills and the controller's
fault barriers (docs/reliability.md; scripts/soak.py draws such schedules)."""

from __future__ import annotations

from aostp_common.cell_nodes import BAG_EVENT_LISTENERS, SPECS
from aostp_tools.errors import LaunchError

FAULT_ROLES = ("checkin", "estimator", "vision")
"""Roles whose faults become the node's ``faults`` parameter."""
KILLABLE = ("planner", "estimator", "vision")
"""Roles a ``kill:BAG:ROLE`` item may SIGKILL."""
RESPAWNABLE = ("planner", "estimator", "vision", "recorder")
"""Roles the launcher restarts with ``respawn``."""
NODE_NAMES = {role: SPECS[role].node_name for role in BAG_EVENT_LISTENERS}
"""ROS node names of the roles that listen to /cell/bag_event (the controller waits for them)."""


def parse_faults(spec: str) -> tuple[dict[str, dict[int, str]], dict[int, list[tuple[str, str]]]]:
    """(per-role node schedules {role: {bag: kind}}, kills {bag: [(role, event)]}).

    LaunchError on a malformed item; the kinds of node faults are checked by the node itself
    (it refuses to start naming its ``faults`` parameter).
    """
    node: dict[str, dict[int, str]] = {}
    kills: dict[int, list[tuple[str, str]]] = {}
    for item in (part.strip() for part in spec.split(",")):
        if not item:
            continue
        parts = item.split(":")
        if len(parts) != 3 or not parts[1].isdigit() or int(parts[1]) < 1:
            raise LaunchError(f"--faults item {item!r} must be ROLE:BAG:KIND with BAG >= 1")
        role, bag, kind = parts[0], int(parts[1]), parts[2]
        if role == "kill":
            target, _, event = kind.partition("@")
            event = event or "picked"
            if target not in KILLABLE or event not in ("picked", "pickup"):
                raise LaunchError(f"--faults item {item!r}: kill:BAG:ROLE[@pickup] with ROLE "
                                  f"one of {list(KILLABLE)}")
            kills.setdefault(bag, []).append((target, event))
        elif role in FAULT_ROLES:
            if bag in node.setdefault(role, {}):
                raise LaunchError(f"--faults: bag {bag} has two {role} faults")
            node[role][bag] = kind
        else:
            raise LaunchError(f"--faults item {item!r}: ROLE must be one of "
                              f"{[*FAULT_ROLES, 'kill']}")
    return node, kills


def _schedule_text(schedule: dict[int, str], shift: int = 0) -> str:
    return ",".join(f"{b - shift}:{k}" for b, k in sorted(schedule.items()) if b > shift)


def fault_barriers(kills: dict[int, list[tuple[str, str]]]) -> str:
    """The controller's ``fault_barriers`` parameter: ``"BAG:NODE_NAME@EVENT,..."``, one item
    per kill fault (``kill:2:planner`` -> ``"2:aostp_planner@picked"``); docs/lockstep.md."""
    return ",".join(f"{bag}:{NODE_NAMES[role]}@{event}"
                    for bag in sorted(kills) for role, event in kills[bag])
