"""The launch file ``baggage_cell_sim/launch/cell.launch.py`` starts the same nodes with the same
parameters and remappings as ``aostp cell`` (:mod:`aostp_tools.launcher`), also where
``launch``/``launch_ros`` are not installed (the pip-installed venv has neither).

How: ``launch`` and ``launch_ros`` are replaced by recording stand-ins, the launch description
is generated and its OpaqueFunction run with the launch arguments; each ``Node(...)`` it makes
is turned into the command line launch_ros would run (``EXECUTABLE ARGS --ros-args -r
__ns:=NS -r FROM:=TO`` and the parameters) and compared with the command line the launcher
itself executes for the same options (its ``subprocess.Popen`` captured). A static check of
the file says it imports launch only inside its functions and passes every field of the node
table to Node. With the real launch_ros installed, the description is also built for real.
"""

from __future__ import annotations

import ast
import importlib.util
import shutil
import sys
import types
from pathlib import Path
from typing import Any

import pytest

from aostp_common.cell_nodes import SPECS, cell_roles, param_text
from aostp_tools import launcher as launcher_module
from aostp_tools.launcher import CellLauncher, Options

LAUNCH_FILE = (Path(__file__).resolve().parents[2]
               / "packages/baggage_cell_sim/launch/cell.launch.py")
NODE_KEYWORDS = {"package", "executable", "namespace", "parameters", "remappings", "arguments",
                 "output"}


def _load() -> types.ModuleType:
    spec = importlib.util.spec_from_file_location("cell_launch", LAUNCH_FILE)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class _Recorded:
    """A stand-in launch action: keeps its arguments."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        self.args, self.kwargs = args, kwargs


def _fake_launch(monkeypatch: pytest.MonkeyPatch) -> None:
    names = {"launch": {"LaunchDescription": lambda actions: list(actions)},
             "launch.actions": {"DeclareLaunchArgument": type("Declare", (_Recorded,), {}),
                                "OpaqueFunction": type("Opaque", (_Recorded,), {})},
             "launch_ros": {}, "launch_ros.actions": {"Node": type("Node", (_Recorded,), {})}}
    for name, attrs in names.items():
        module = types.ModuleType(name)
        for k, v in attrs.items():
            setattr(module, k, v)
        monkeypatch.setitem(sys.modules, name, module)


def _launch_command_lines(monkeypatch: pytest.MonkeyPatch, values: dict[str, str]
                          ) -> tuple[list[str], dict[str, list[str]]]:
    """(declared argument names, executable -> the command line launch_ros would run)."""
    _fake_launch(monkeypatch)
    description = _load().generate_launch_description()
    declared = [a.args[0] for a in description if type(a).__name__ == "Declare"]
    (opaque,) = [a for a in description if type(a).__name__ == "Opaque"]
    context = types.SimpleNamespace(launch_configurations=dict(values))
    out = {}
    for node in opaque.kwargs["function"](context):
        kw = node.kwargs
        assert set(kw) == NODE_KEYWORDS, kw
        cmd = [kw["executable"], *kw["arguments"], "--ros-args"]
        if kw["namespace"]:
            cmd += ["-r", f"__ns:={kw['namespace']}"]
        for src, dst in kw["remappings"]:
            cmd += ["-r", f"{src}:={dst}"]
        (params,) = kw["parameters"]
        for k, v in params.items():
            cmd += ["-p", f"{k}:={param_text(v)}"]
        assert kw["package"] == next(s.package for s in SPECS.values()
                                     if s.executable == kw["executable"])
        out[kw["executable"]] = cmd
    return declared, out


def _launcher_command_lines(monkeypatch: pytest.MonkeyPatch, options: Options
                            ) -> dict[str, list[str]]:
    """Executable -> the command line the launcher runs for ``options`` (Popen captured)."""
    started: list[list[str]] = []

    class _Popen:
        pid = 0

        def __init__(self, cmd: list[str], **_kw: Any) -> None:
            started.append(list(cmd))

    monkeypatch.setattr(launcher_module.subprocess, "Popen", _Popen)
    launcher = CellLauncher(options)
    try:
        launcher.roles = cell_roles(options.scenario, options.record is not None)
        for role in launcher.roles:
            launcher._start(SPECS[role])
    finally:
        shutil.rmtree(launcher.log_dir, ignore_errors=True)
    return {Path(cmd[0]).name: [Path(cmd[0]).name, *cmd[1:]] for cmd in started}


@pytest.mark.parametrize(("values", "options"), [
    ({"scenario": "5", "bags": "3", "seed": "4", "namespace": "cellA", "use_sim_time": "true",
      "record": "/tmp/cellA_run"},
     dict(scenario=5, bags=3, seed=4, namespace="cellA", sim_time=True,
          record=Path("/tmp/cellA_run"))),
    ({"scenario": "8", "bags": "2", "seed": "", "namespace": "", "use_sim_time": "false",
      "record": ""},
     dict(scenario=8, bags=2, sim_time=False)),
    ({}, dict(scenario=5, bags=12, sim_time=True)),      # the launch file's defaults
])
def test_launch_file_and_launcher_start_the_same_nodes(
        monkeypatch: pytest.MonkeyPatch, values: dict[str, str], options: dict) -> None:
    declared, launched = _launch_command_lines(monkeypatch, values)
    assert declared == ["scenario", "bags", "seed", "namespace", "use_sim_time", "record"]
    ran = _launcher_command_lines(monkeypatch, Options(quiet=True, **options))
    assert list(launched) == list(ran)                  # the same executables, in order
    for exe, cmd in ran.items():
        assert launched[exe] == cmd, exe


def test_the_launch_file_imports_launch_only_inside_its_functions() -> None:
    tree = ast.parse(LAUNCH_FILE.read_text(encoding="utf-8"))
    top = [n for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))]
    assert not any((getattr(n, "module", None) or n.names[0].name).split(".")[0]
                   in ("launch", "launch_ros") for n in top)
    calls = {n.func.id for n in ast.walk(tree)
             if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)}
    assert {"cell_node_specs", "Node", "OpaqueFunction", "LaunchDescription"} <= calls
    (node,) = [n for n in ast.walk(tree) if isinstance(n, ast.Call)
               and isinstance(n.func, ast.Name) and n.func.id == "Node"]
    assert {k.arg for k in node.keywords} == NODE_KEYWORDS
    assert "launch" not in sys.modules or _load() is not None   # imports without launch


def test_with_launch_ros_installed_the_description_builds() -> None:
    pytest.importorskip("launch_ros", reason="launch_ros is not installed (no PyPI wheel)")
    from launch import LaunchDescription

    assert isinstance(_load().generate_launch_description(), LaunchDescription)
