"""Opt-in: ``colcon build`` of packages/ on the venv's ROS 2 wheels, as a ROS user would build it.

Skipped unless ``AOSTP_COLCON_TEST=1`` (``make test-colcon`` sets it and installs colcon, pinned
in ``requirements-colcon.txt``, into ``build/colcon-tools``; another colcon: ``AOSTP_COLCON=``
its executable). What it does, in a temporary workspace:

1. writes the ROS underlay of the venv with ``scripts/write_ros_underlay.sh`` (what
   ``scripts/bootstrap.sh`` writes to ``build/ros_underlay.sh``) and sources it;
2. copies packages/ to ``src/`` (no ``__pycache__``, ``*.egg-info``) and runs ``colcon build``:
   the CMake interface package aostp_msgs with the wheels' rosidl (``-G Ninja``,
   ``-DBUILD_TESTING=OFF``) and the six ament_python packages on top of it;
3. checks ``install/``: every package's ament index entry and ``share/<pkg>/package.xml``,
   every ``console_scripts`` entry point of each ``setup.cfg`` in ``lib/<pkg>/`` (the place
   ``ros2 run`` looks), aostp_msgs' Python module and message definitions;
4. with ``install/setup.sh`` sourced on top of the underlay: the packages import from
   ``install/`` (not from the editable sources or the venv's aostp_msgs), and the built
   ``aostp_planner_node`` answers ``--help`` (exit 0, its ROS parameters listed).

It starts no ROS node (``--help`` runs without ROS). Measured: about 35 s on a quiet 2-core
machine, several minutes under load (the aostp_msgs C/C++ typesupport compile dominates).
"""

from __future__ import annotations

import configparser
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
VENV = Path(sys.prefix)
TOOLS = ROOT / "build" / "colcon-tools"
BUILD_TIMEOUT_S = 1800.0
"""Wall limit of the build, s: generous (a loaded 2-core machine took 5 minutes)."""

if os.environ.get("AOSTP_COLCON_TEST") != "1":
    pytest.skip("opt-in colcon build test: run `make test-colcon` (or set AOSTP_COLCON_TEST=1 "
                "with colcon installed)", allow_module_level=True)


def _colcon() -> tuple[Path, str]:
    """(colcon executable, PYTHONPATH entry for its modules or "")."""
    given = os.environ.get("AOSTP_COLCON", "").strip()
    if given:
        return Path(given), ""
    exe = TOOLS / "bin" / "colcon"
    if not exe.exists():
        pytest.skip(f"colcon is not installed in {TOOLS.relative_to(ROOT)}: run "
                    "`make test-colcon` (installs requirements-colcon.txt there)")
    return exe, str(TOOLS)


def _packages() -> dict[str, Path]:
    """ROS package name -> source directory of every package in packages/."""
    import xml.etree.ElementTree as ET

    out = {}
    for xml in sorted((ROOT / "packages").glob("*/package.xml")):
        name = ET.parse(xml).getroot().findtext("name")
        assert name, xml
        out[name.strip()] = xml.parent
    return out


def _console_scripts(source: Path) -> list[str]:
    cfg = configparser.ConfigParser()
    cfg.read(source / "setup.cfg")
    text = cfg.get("options.entry_points", "console_scripts", fallback="")
    return [line.split("=")[0].strip() for line in text.splitlines() if "=" in line]


def _sh(script: str, cwd: Path, timeout: float) -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items()
           if k not in ("_ROS_WHEELS_BOOTSTRAP_COMPLETE", "PYTHONPATH", "AMENT_PREFIX_PATH",
                        "CMAKE_PREFIX_PATH", "LD_LIBRARY_PATH", "COLCON_PREFIX_PATH")}
    return subprocess.run(["bash", "-c", script], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=timeout)


@pytest.mark.timeout(BUILD_TIMEOUT_S + 300)
def test_colcon_builds_every_package_on_the_venv_wheels(tmp_path: Path) -> None:
    colcon, tools_path = _colcon()
    packages = _packages()
    assert "aostp_msgs" in packages and len(packages) >= 2
    underlay = tmp_path / "ros_underlay.sh"
    made = subprocess.run(["bash", str(ROOT / "scripts" / "write_ros_underlay.sh"), str(VENV),
                           str(underlay)], capture_output=True, text=True, timeout=60)
    assert made.returncode == 0, made.stderr
    ws = tmp_path / "ws"
    shutil.copytree(ROOT / "packages", ws / "src",
                    ignore=shutil.ignore_patterns("__pycache__", "*.egg-info", "build"))
    extra = f'export PYTHONPATH="{tools_path}:$PYTHONPATH"; ' if tools_path else ""
    started = time.monotonic()
    built = _sh(f'. "{underlay}" && {extra}"{colcon}" build --event-handlers '
                "console_cohesion- console_direct- --cmake-args -G Ninja -DBUILD_TESTING=OFF",
                ws, BUILD_TIMEOUT_S)
    wall = time.monotonic() - started
    log = built.stdout + built.stderr
    assert built.returncode == 0, log[-4000:]
    print(f"colcon build of {len(packages)} packages: {wall:.1f} s wall")

    install = ws / "install"
    for name, source in packages.items():
        share = install / name / "share"
        assert (share / "ament_index" / "resource_index" / "packages" / name).exists(), name
        assert (share / name / "package.xml").exists(), name
        for script in _console_scripts(source):
            assert (install / name / "lib" / name / script).exists(), (name, script)
    site = install / "aostp_msgs" / "lib" / f"python{sys.version_info[0]}.{sys.version_info[1]}"
    assert (site / "site-packages" / "aostp_msgs" / "msg" / "__init__.py").exists()
    assert (install / "aostp_msgs" / "share" / "aostp_msgs" / "msg"
            / "PlannerVerdict.msg").exists()

    overlay = f'. "{underlay}" && . "{install / "setup.sh"}" && '
    where = _sh(overlay + 'python3 -c "import aostp_msgs.msg, aostp_planner; '
                'print(aostp_msgs.msg.__file__); print(aostp_planner.__file__)"', ws, 120)
    assert where.returncode == 0, where.stderr[-2000:]
    assert all(line.startswith(str(install)) for line in where.stdout.split()), where.stdout
    node = install / "aostp_planner" / "lib" / "aostp_planner" / "aostp_planner_node"
    helped = _sh(overlay + f'"{node}" --help', ws, 120)
    assert helped.returncode == 0, helped.stderr[-2000:]
    assert "scenario" in helped.stdout
