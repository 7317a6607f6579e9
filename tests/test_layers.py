"""The layer rules of docs/architecture.md, checked on the source (every import, also lazy ones).

- a package imports only packages of its own layer or below (``ALLOWED``);
- pure computation imports no ROS: only the node adapter modules listed in ``ROS_MODULES``
  import rclpy or a message package.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGES = Path(__file__).resolve().parents[1] / "packages"

ALLOWED: dict[str, set[str]] = {
    "aostp_common": set(),
    "aostp_planner": {"aostp_common"},
    "aostp_estimator": {"aostp_common", "aostp_planner"},
    "baggage_cell_sim": {"aostp_common", "aostp_planner", "aostp_estimator"},
    "aostp_tools": {"aostp_common", "aostp_planner", "aostp_estimator", "baggage_cell_sim"},
    "aostp_bench": {"aostp_common", "aostp_planner", "aostp_estimator", "baggage_cell_sim",
                    "aostp_tools"},
}
"""Project packages each package may import (docs/architecture.md, "Layers")."""

ROS = {"rclpy", "rcl_interfaces", "builtin_interfaces", "std_msgs", "sensor_msgs",
       "geometry_msgs", "trajectory_msgs", "diagnostic_msgs", "rosgraph_msgs", "aostp_msgs",
       "rosidl_runtime_py", "rosbag2_py", "mcap_ros2"}
"""Top-level names that are ROS (or decode ROS messages)."""

ROS_MODULES: dict[str, set[str] | None] = {
    "aostp_common": {"topics", "node_params", "readiness", "stamps", "diagnostics"},
    "aostp_planner": {"planner_node", "conversions", "node_startup"},
    "aostp_estimator": {"estimator_node"},
    "baggage_cell_sim": {"controller_node", "checkin_node", "vision_node"},
    "aostp_tools": None,   # tooling: every module may
    "aostp_bench": None,
}
"""Modules (path below the package, dots, without .py) allowed to import ROS; None: all."""


def _imports(path: Path) -> set[str]:
    """Top-level names of every absolute import in ``path`` (module level and lazy)."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def _modules(package: str) -> list[tuple[str, Path]]:
    root = PACKAGES / package / package
    return [(".".join(p.relative_to(root).with_suffix("").parts), p)
            for p in sorted(root.rglob("*.py"))]


@pytest.mark.parametrize("package", sorted(ALLOWED))
def test_package_imports_only_lower_layers(package: str) -> None:
    project = set(ALLOWED)
    wrong = {f"{name}: {sorted((_imports(path) & project) - ALLOWED[package] - {package})}"
             for name, path in _modules(package)
             if (_imports(path) & project) - ALLOWED[package] - {package}}
    assert not wrong, f"{package} imports a package above its layer: {sorted(wrong)}"


@pytest.mark.parametrize("package", sorted(ROS_MODULES))
def test_pure_modules_import_no_ros(package: str) -> None:
    allowed = ROS_MODULES[package]
    if allowed is None:
        return
    wrong = sorted(name for name, path in _modules(package)
                   if _imports(path) & ROS and name not in allowed)
    assert not wrong, f"{package}: modules of the pure layer import ROS: {wrong}"


def test_every_package_is_classified() -> None:
    """A new Python package under packages/ must get its layer here (aostp_msgs is rosidl)."""
    found = {p.name for p in PACKAGES.iterdir() if (p / p.name).is_dir()}
    assert found == set(ALLOWED) == set(ROS_MODULES)
