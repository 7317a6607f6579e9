"""Controller gain sets of the control-effort study (Figs. 10.19/10.20).

``cell``: the simulated cell's controller as configured (``baggage_cell_sim/config/cell.yaml``,
K_p = 400 1/s^2, K_d = 40 1/s, critically damped); ``published``: the gains printed in section
5.1.2, (5.25)/(5.26), K_p = 34.08 1/s^2 and K_d = (0.89, 1.12, 1.34) 1/s, from
``config/control_effort.yaml`` (with the watchdog off where that file says so). Both act in the
same correction law (5.24), Delta u = (grad_theta F - M K_p) Delta theta + (grad_thetadot h -
M K_d) Delta thetadot.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from aostp_common.config_schema import POSITIVE, load, setting

CONFIG_FILE = Path(__file__).resolve().parent / "config" / "control_effort.yaml"
GAIN_SETS = ("cell", "published")


@dataclass(frozen=True)
class PublishedGains:
    """The printed PD gains and where they are printed."""

    kp: tuple[float, float, float] = setting("1/s^2", POSITIVE, doc="K_p (5.25)")
    kd: tuple[float, float, float] = setting("1/s", POSITIVE, doc="K_d (5.26)")
    source: str = setting(doc="section / equations of the dissertation")
    protective_stop: bool = setting(doc="keep the cell's watchdog with these gains")


@dataclass(frozen=True)
class PlanSettings:
    """How the study's robust plans are found."""

    sigma_step_kg: float = setting("kg", POSITIVE, doc="continuation step in sigma_0 from the "
                                   "deterministic plan to each printed sigma_0")


@dataclass(frozen=True)
class ControlEffortConfig:
    """``config/control_effort.yaml``."""

    published: PublishedGains = setting()
    plans: PlanSettings = setting()


def load_control_effort_config(path: Path | str | None = None) -> ControlEffortConfig:
    """Load ``config/control_effort.yaml`` (or ``path``); ConfigError names a bad key."""
    return load(ControlEffortConfig, path if path is not None else CONFIG_FILE,
                root="control_effort")


def gain_cell(gain_set: str, cell: Any, config_path: Path | str | None = None
              ) -> tuple[Any, dict[str, Any]]:
    """The cell config with the gains of ``gain_set`` (one of :data:`GAIN_SETS`) and a
    JSON-ready record of them: set, kp [1/s^2], kd [1/s], damping ratios, source, watchdog.
    ValueError for an unknown set."""
    from baggage_cell_sim.controller import Gains

    if gain_set not in GAIN_SETS:
        raise ValueError(f"gain set must be one of {', '.join(GAIN_SETS)}, got {gain_set!r}")
    ctrl = cell.controller
    if gain_set == "published":
        pub = load_control_effort_config(config_path).published
        stop = dataclasses.replace(ctrl.stop, enabled=ctrl.stop.enabled and pub.protective_stop)
        ctrl = dataclasses.replace(ctrl, gains=Gains(tuple(pub.kp), tuple(pub.kd)), stop=stop)
        cell = dataclasses.replace(cell, controller=ctrl)
        source = pub.source
    else:
        source = "baggage_cell_sim/config/cell.yaml controller"
    g = ctrl.gains
    return cell, {"set": gain_set, "kp": list(g.kp), "kd": list(g.kd),
                  "damping_ratio": [float(z) for z in g.damping_ratio()], "source": source,
                  "protective_stop": bool(ctrl.stop.enabled)}
