"""Every import of each package is declared, in package.xml (rosdep) and in setup.cfg (pip).

The sources are read with :mod:`ast` (nothing is imported): every ``import`` and
``from .. import`` counts, at module level and inside functions. Per package of packages/
(except the CMake interface package aostp_msgs_py) the top-level name of each import maps to
the declarations it needs:

* the standard library (``sys.stdlib_module_names``), the package itself, relative imports:
  nothing;
* another package of this repository (aostp_common, aostp_planner, ...): ``<exec_depend>``
  with its name and the same name in ``install_requires``;
* aostp_msgs: ``<exec_depend>aostp_msgs</exec_depend>`` only; it is built by CMake
  (scripts/bootstrap.sh), so it cannot be a pip requirement;
* a ROS package (:data:`ROS`, or any module installed by a ``ros-*`` wheel): ``<exec_depend>``
  with its name, and in ``install_requires`` the ROS 2 wheel that provides the module,
  ``ros-<name>`` with ``_`` as ``-`` (``ros-jazzy-<name>`` is accepted too);
* a third-party library (:data:`THIRD_PARTY`): its pip distribution in ``install_requires``,
  or, for the optional libraries (:data:`OPTIONAL`) imported inside functions, in one of the
  ``[options.extras_require]``; in package.xml ``<exec_depend>`` with its rosdep key or, where
  rosdep has none, a comment ``<!-- X has no rosdep key: pip install X -->`` (a comment counts
  for the dependency elements right before it: exec_depend or test_depend).

The tests of a package (tests/<package>/) need their ROS and third-party imports as
``<exec_depend>`` or ``<test_depend>``, and other packages of this repository as well, unless
that package depends on this one (a test of the estimator drives the simulated cell). An
optional library imported at module level (not under ``try: ... except ImportError``) fails:
installing the package without the extra would break the import. Every declaration must be
needed by an import: a stale one fails too, except the run-time dependencies of
:data:`RUNTIME_DEPENDS` (console scripts started, message types imported by name). Every pip
requirement must be pinned in constraints.txt: scripts/bootstrap.sh installs the packages with
``--no-index``.

Run as a script (``python tests/test_declared_dependencies.py``) it prints the report.
"""

from __future__ import annotations

import ast
import configparser
import re
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from functools import cache
from importlib.metadata import packages_distributions
from itertools import pairwise
from pathlib import Path

import pytest
from packaging.requirements import Requirement

REPO = Path(__file__).resolve().parents[1]
PACKAGES_DIR = REPO / "packages"
TESTS_DIR = REPO / "tests"
CONSTRAINTS = REPO / "constraints.txt"
EXCLUDED = {"aostp_msgs_py"}                 # ament_cmake: no Python sources of its own
NOT_PIP = {"aostp_msgs"}                     # built by CMake, not a pip distribution

#: Import names of ROS 2 packages (import name = ROS package name = rosdep key).
ROS = frozenset({
    "rclpy", "rcl_interfaces", "builtin_interfaces", "std_msgs", "sensor_msgs",
    "geometry_msgs", "trajectory_msgs", "diagnostic_msgs", "rosgraph_msgs", "rosidl_runtime_py",
    "rosbag2_py", "lifecycle_msgs", "action_msgs", "unique_identifier_msgs", "std_srvs",
    "ament_index_python", "aostp_msgs",
})

#: ROS packages without a PyPI wheel, imported only by files for a ROS installation (a launch
#: file, inside ``generate_launch_description``): ``<exec_depend>`` only, no pip requirement,
#: and never at module level (the package must import without them).
ROS_INSTALL_ONLY = frozenset({"launch", "launch_ros"})

#: Import name -> (pip distribution, rosdep key or None where rosdep has none). The keys were
#: checked against ros/rosdistro (rosdep/base.yaml, rosdep/python.yaml, jazzy/distribution.yaml).
THIRD_PARTY: dict[str, tuple[str, str | None]] = {
    "numpy": ("numpy", "python3-numpy"),
    "yaml": ("pyyaml", "python3-yaml"),
    "casadi": ("casadi", "casadi-pip"),
    "pinocchio": ("pin", "pinocchio"),             # the Jazzy release of pinocchio
    "mcap": ("mcap", None),
    "mcap_ros2": ("mcap-ros2-support", "mcap-ros2-support"),
    "zstandard": ("zstandard", None),
    "dask": ("dask", None),
    "distributed": ("distributed", None),
    "toppra": ("toppra", "python3-toppra-pip"),
    "ruckig": ("ruckig", None),                    # the ROS ruckig package is C++ only
    "matplotlib": ("matplotlib", "python3-matplotlib"),
    "psutil": ("psutil", "python3-psutil"),
    "pytest": ("pytest", "python3-pytest"),
    "hypothesis": ("hypothesis", "python3-hypothesis"),
    "rosbags": ("rosbags", "python3-rosbags-pip"),
}

#: Libraries that are extras: imported lazily, inside the functions that need them.
OPTIONAL = frozenset({"dask", "distributed", "toppra", "ruckig", "matplotlib", "psutil"})

#: Submodules whose import needs an extra of their distribution: module -> (dist, extra).
SUBMODULE_EXTRAS = {"dask.distributed": ("dask", "distributed")}

#: Declared run-time dependencies that no import shows: package -> {dependency: why}.
RUNTIME_DEPENDS: dict[str, dict[str, str]] = {
    "aostp_tools": {
        "aostp_estimator": "launcher.NODES starts the console script of "
                           "aostp_estimator.estimator_node",
    },
    "aostp_bench": {
        "sensor_msgs": "report_data.read_run imports /r3/joint_states' type by name",
        "rosgraph_msgs": "report_data.read_run imports /clock's type by name",
    },
}

#: Imports of another package of this repository that cannot be declared: declaring them would
#: make a dependency cycle. (package, imported package) -> where and why. Reported, not required.
CYCLE_IMPORTS: dict[tuple[str, str], str] = {}

DEPEND_TAGS = ("build_depend", "build_export_depend", "buildtool_depend",
               "buildtool_export_depend", "exec_depend", "depend", "doc_depend", "test_depend",
               "conflict", "replace", "group_depend", "member_of_group")
NO_ROSDEP = re.compile(r"no rosdep key:\s*pip install\s+(?P<names>.+?)\s*$", re.S)
REQUIREMENT_WORD = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]*(\[[A-Za-z0-9._,-]+\])?")


def normalize(name: str) -> str:
    """PEP 503 form of a distribution name (``PyYAML`` = ``pyyaml``, ``a_b`` = ``a-b``)."""
    return re.sub(r"[-_.]+", "-", name).lower()


# -- what the sources import ------------------------------------------------------------------
@dataclass(frozen=True)
class Import:
    module: str           # the full dotted name (``dask.distributed``)
    path: Path
    line: int
    lazy: bool            # inside a function (or under ``if TYPE_CHECKING:``)
    guarded: bool         # inside ``try: ... except ImportError`` (or a broader handler)

    @property
    def top(self) -> str:
        return self.module.split(".")[0]

    def where(self) -> str:
        return f"{self.path.relative_to(REPO)}:{self.line}"


def _catches_import_error(node: ast.Try) -> bool:
    for handler in node.handlers:
        if handler.type is None:
            return True
        types = handler.type.elts if isinstance(handler.type, ast.Tuple) else [handler.type]
        for t in types:
            if isinstance(t, ast.Name) and t.id in {"ImportError", "ModuleNotFoundError",
                                                    "Exception", "BaseException"}:
                return True
    return False


class _ImportVisitor(ast.NodeVisitor):
    def __init__(self, path: Path) -> None:
        self.path = path
        self.lazy = 0
        self.guarded = 0
        self.found: list[Import] = []

    def _add(self, module: str, node: ast.AST) -> None:
        self.found.append(Import(module, self.path, node.lineno, self.lazy > 0, self.guarded > 0))

    def visit_Import(self, node: ast.Import) -> None:
        for alias in node.names:
            self._add(alias.name, node)

    def visit_ImportFrom(self, node: ast.ImportFrom) -> None:
        if node.level == 0 and node.module:
            self._add(node.module, node)

    def visit_Call(self, node: ast.Call) -> None:
        """``require("toppra", ...)`` (aostp_bench/optional.py) imports its first argument,
        guarded: a missing library is one clear error."""
        func = node.func
        name = func.id if isinstance(func, ast.Name) else getattr(func, "attr", None)
        if name == "require" and node.args and isinstance(node.args[0], ast.Constant) \
                and isinstance(node.args[0].value, str):
            self.guarded += 1
            self._add(node.args[0].value, node)
            self.guarded -= 1
        self.generic_visit(node)

    def _in_function(self, node: ast.AST) -> None:
        self.lazy += 1
        self.generic_visit(node)
        self.lazy -= 1

    visit_FunctionDef = visit_AsyncFunctionDef = visit_Lambda = _in_function

    def visit_If(self, node: ast.If) -> None:
        test = node.test
        name = test.id if isinstance(test, ast.Name) else getattr(test, "attr", None)
        if name == "TYPE_CHECKING":
            self._in_function(node)
        else:
            self.generic_visit(node)

    def visit_Try(self, node: ast.Try) -> None:
        guard = _catches_import_error(node)
        self.guarded += guard
        for stmt in node.body:
            self.visit(stmt)
        self.guarded -= guard
        for stmt in [*node.handlers, *node.orelse, *node.finalbody]:
            self.visit(stmt)

    visit_TryStar = visit_Try


def imports_in(path: Path) -> list[Import]:
    visitor = _ImportVisitor(path)
    visitor.visit(ast.parse(path.read_text(encoding="utf-8"), str(path)))
    return visitor.found


def _is_test_file(path: Path, package_dir: Path) -> bool:
    return bool({"test", "tests"} & set(path.relative_to(package_dir).parts[:-1]))


def package_sources(package_dir: Path) -> list[Path]:
    """The package's own .py files (not the setup.py shim, not its test/ folder)."""
    return [p for p in sorted(package_dir.rglob("*.py"))
            if p != package_dir / "setup.py" and not _is_test_file(p, package_dir)
            and "build" not in p.relative_to(package_dir).parts]


def sources_of_tests(package_dir: Path) -> list[Path]:
    """The package's tests: tests/<package>/ and a test/ folder inside the package, if any."""
    found = [p for p in sorted(package_dir.rglob("*.py")) if _is_test_file(p, package_dir)]
    return found + sorted((TESTS_DIR / package_dir.name).rglob("*.py"))


@cache
def local_test_modules() -> frozenset[str]:
    """Module names of the test helpers (tests/*.py, tests/<dir>/..., conftest, helpers)."""
    names = {p.stem for p in TESTS_DIR.rglob("*.py")}
    names |= {p.name for p in TESTS_DIR.rglob("*") if p.is_dir()}
    return frozenset(names)


# -- what the packages declare ----------------------------------------------------------------
@dataclass
class PackageXml:
    name: str
    exec: set[str] = field(default_factory=set)              # exec_depend and depend
    test: set[str] = field(default_factory=set)
    exec_pip: set[str] = field(default_factory=set)          # "no rosdep key" comments
    test_pip: set[str] = field(default_factory=set)


def read_package_xml(path: Path) -> PackageXml:
    root = ET.parse(path, ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))).getroot()
    xml = PackageXml(name=(root.findtext("name") or "").strip())
    children = list(root)
    for i, el in enumerate(children):
        if el.tag is ET.Comment:
            match = NO_ROSDEP.search(el.text or "")
            if not match:
                continue
            before = [c.tag for c in reversed(children[:i]) if c.tag in DEPEND_TAGS]
            after = [c.tag for c in children[i + 1:] if c.tag in DEPEND_TAGS]
            kind = (before or after or ["exec_depend"])[0]
            names = set()
            for word in match["names"].split():     # up to the first word not a requirement
                word = word.strip("'\"")
                if not REQUIREMENT_WORD.fullmatch(word):
                    break
                names.add(normalize(Requirement(word).name))
            (xml.test_pip if kind == "test_depend" else xml.exec_pip).update(names)
        elif el.tag in ("exec_depend", "depend"):
            xml.exec.add((el.text or "").strip())
        elif el.tag == "test_depend":
            xml.test.add((el.text or "").strip())
    return xml


@dataclass
class SetupCfg:
    name: str
    install_requires: dict[str, Requirement]
    extras: dict[str, dict[str, Requirement]]


def _requirement_list(value: str) -> list[Requirement]:
    """setuptools' reading of a requirement list: one per line, or ';'-separated on one line."""
    items = value.splitlines() if "\n" in value.strip() else value.split(";")
    return [Requirement(item.strip()) for item in items if item.strip()]


def read_setup_cfg(path: Path) -> SetupCfg:
    cfg = configparser.ConfigParser()
    cfg.read(path, encoding="utf-8")
    install = {normalize(r.name): r
               for r in _requirement_list(cfg.get("options", "install_requires", fallback=""))}
    extras = {}
    if cfg.has_section("options.extras_require"):
        for extra, value in cfg.items("options.extras_require"):
            extras[extra] = {normalize(r.name): r for r in _requirement_list(value)}
    return SetupCfg(cfg.get("metadata", "name", fallback=""), install, extras)


@cache
def pinned() -> frozenset[str]:
    names = set()
    for line in CONSTRAINTS.read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            names.add(normalize(Requirement(line).name))
    return frozenset(names)


@cache
def own_packages() -> dict[str, Path]:
    """ROS package name -> folder of every ament_python package of this repository."""
    found = {}
    for xml in sorted(PACKAGES_DIR.glob("*/package.xml")):
        if xml.parent.name not in EXCLUDED and (xml.parent / "setup.cfg").exists():
            found[read_package_xml(xml).name] = xml.parent
    return found


@cache
def _ros_wheel_modules() -> frozenset[str]:
    return frozenset(m for m, dists in packages_distributions().items()
                     if any(normalize(d).startswith("ros-") for d in dists))


def is_ros(name: str) -> bool:
    return name in ROS or name in _ros_wheel_modules()


def ros_pip_name(name: str) -> str:
    """The ROS 2 wheel that installs the module of ROS package ``name`` (``ros-std-msgs``)."""
    return "ros-" + name.replace("_", "-")


def alternatives(pip_name: str) -> set[str]:
    """Requirement names that satisfy ``pip_name``: a ROS wheel also as ``ros-jazzy-*``."""
    if pip_name.startswith("ros-") and not pip_name.startswith("ros-jazzy-"):
        return {pip_name, "ros-jazzy-" + pip_name[4:]}
    return {pip_name}


def declared_graph() -> dict[str, set[str]]:
    """Own package -> the own packages its package.xml declares as exec_depend/depend."""
    names = own_packages()
    return {n: {d for d in read_package_xml(p / "package.xml").exec if d in names}
            for n, p in names.items()}


def depends_on(graph: dict[str, set[str]], start: str, target: str) -> bool:
    seen, todo = set(), [start]
    while todo:
        n = todo.pop()
        if n == target:
            return True
        if n not in seen:
            seen.add(n)
            todo.extend(graph.get(n, ()))
    return False


# -- the check ----------------------------------------------------------------------------
def problems_of(package: str) -> list[str]:
    """What ``package`` lacks or declares without need, one line each (empty: all declared)."""
    folder = own_packages()[package]
    xml = read_package_xml(folder / "package.xml")
    cfg = read_setup_cfg(folder / "setup.cfg")
    own = set(own_packages())
    out: list[str] = []

    # needs: declaration -> the imports that need it
    exec_need: dict[str, list[str]] = {}        # rosdep key / ROS package
    exec_pip_need: dict[str, list[str]] = {}    # pip name, for a "no rosdep key" comment
    pip_need: dict[str, list[str]] = {}         # install_requires
    extra_need: dict[str, list[str]] = {}       # an extra (or install_requires)
    pip_extras_need: dict[str, set[str]] = {}   # dist -> extras its requirement must have

    for imp in (i for p in package_sources(folder) for i in imports_in(p)):
        top = imp.top
        if top in sys.stdlib_module_names or top == package:
            continue
        why = f"{imp.module} ({imp.where()})"
        if top in own:
            if (package, top) in CYCLE_IMPORTS:
                continue
            exec_need.setdefault(top, []).append(why)
            pip_need.setdefault(normalize(top), []).append(why)
        elif top in ROS_INSTALL_ONLY:
            exec_need.setdefault(top, []).append(why)
            if not imp.lazy:
                out.append(f"{package}: {top} (no PyPI wheel) imported at module level: {why}")
        elif is_ros(top):
            exec_need.setdefault(top, []).append(why)
            if top not in NOT_PIP:
                pip_need.setdefault(ros_pip_name(top), []).append(why)
        elif top in THIRD_PARTY:
            dist, key = THIRD_PARTY[top]
            if key:
                exec_need.setdefault(key, []).append(why)
            else:
                exec_pip_need.setdefault(normalize(dist), []).append(why)
            if top in OPTIONAL:
                extra_need.setdefault(normalize(dist), []).append(why)
                if not imp.lazy and not imp.guarded:
                    out.append(f"{package}: optional {top} imported at module level: {why}; "
                               "import it inside the function that needs it")
            else:
                pip_need.setdefault(normalize(dist), []).append(why)
            for module, (sub_dist, sub_extra) in SUBMODULE_EXTRAS.items():
                if imp.module == module or imp.module.startswith(module + "."):
                    pip_extras_need.setdefault(normalize(sub_dist), set()).add(sub_extra)
        else:
            out.append(f"{package}: unknown import {imp.module} ({imp.where()}): add it to "
                       "THIRD_PARTY (pip name, rosdep key) in tests/test_declared_dependencies.py")

    for dep, reason in RUNTIME_DEPENDS.get(package, {}).items():
        if dep in exec_need:
            out.append(f"{package}: RUNTIME_DEPENDS[{dep!r}] is redundant: it is imported "
                       f"({exec_need[dep][0]})")
        exec_need.setdefault(dep, []).append(f"run time: {reason}")
        if dep in own:
            pip_need.setdefault(normalize(dep), []).append(f"run time: {reason}")
        elif is_ros(dep) and dep not in NOT_PIP:
            pip_need.setdefault(ros_pip_name(dep), []).append(f"run time: {reason}")

    # package.xml <exec_depend>
    for key, whys in sorted(exec_need.items()):
        if key not in xml.exec:
            out.append(f"{package}: package.xml lacks <exec_depend>{key}</exec_depend> "
                       f"for {whys[0]}")
    for dist, whys in sorted(exec_pip_need.items()):
        if dist not in xml.exec_pip:
            out.append(f"{package}: package.xml lacks <!-- {dist} has no rosdep key: "
                       f"pip install {dist} --> for {whys[0]}")
    for key in sorted(xml.exec):
        if key not in exec_need:
            out.append(f"{package}: package.xml declares <exec_depend>{key}</exec_depend> "
                       "but no module imports it (stale)")
    for dist in sorted(xml.exec_pip - set(exec_pip_need)):
        out.append(f"{package}: package.xml comments that {dist} has no rosdep key, but no "
                   "module imports it (stale)")

    # setup.cfg install_requires and extras
    all_extras = {n: r for reqs in cfg.extras.values() for n, r in reqs.items()}
    for name, whys in sorted(pip_need.items()):
        if not alternatives(name) & cfg.install_requires.keys():
            out.append(f"{package}: setup.cfg install_requires lacks {name} for {whys[0]}")
    for name, whys in sorted(extra_need.items()):
        if name in cfg.install_requires:
            out.append(f"{package}: setup.cfg lists optional {name} in install_requires: make "
                       f"it an extra ([options.extras_require]; imported by {whys[0]})")
        elif name not in all_extras:
            out.append(f"{package}: setup.cfg [options.extras_require] lacks {name} for "
                       f"{whys[0]}")
    for name, extras in sorted(pip_extras_need.items()):
        req = cfg.install_requires.get(name) or all_extras.get(name)
        if req is not None and not extras <= req.extras:
            out.append(f"{package}: setup.cfg requirement {req} lacks the extra(s) "
                       f"[{','.join(sorted(extras - req.extras))}]")
    wanted = {n for p in pip_need for n in alternatives(p)}
    for name, req in sorted(cfg.install_requires.items()):
        if name in NOT_PIP or name.replace("-", "_") in NOT_PIP:
            out.append(f"{package}: setup.cfg install_requires lists {req}, which is built by "
                       "CMake and cannot be a pip requirement")
        elif name not in wanted and name not in extra_need:
            out.append(f"{package}: setup.cfg install_requires lists {req} but no module "
                       "imports it (stale)")
    for extra, reqs in sorted(cfg.extras.items()):
        for name, req in sorted(reqs.items()):
            if name not in extra_need:
                out.append(f"{package}: setup.cfg extra {extra!r} lists {req} but no module "
                           "imports it lazily as an optional library (stale)")
    own_pip = {normalize(n) for n in own}
    for name, req in sorted([*cfg.install_requires.items(), *all_extras.items()]):
        if name not in own_pip and name not in pinned():
            out.append(f"{package}: setup.cfg requires {req}, which constraints.txt does not "
                       "pin (scripts/bootstrap.sh installs with --no-index)")

    out.extend(_test_problems(package, folder, xml, exec_need))
    return out


def _test_problems(package: str, folder: Path, xml: PackageXml,
                   exec_need: dict[str, list[str]]) -> list[str]:
    """The tests' imports against <exec_depend> + <test_depend> (and the stale test_depends)."""
    out: list[str] = []
    own = set(own_packages())
    graph = declared_graph()
    need: dict[str, list[str]] = {}
    pip_need: dict[str, list[str]] = {}
    for imp in (i for p in sources_of_tests(folder) for i in imports_in(p)):
        top = imp.top
        if (top in sys.stdlib_module_names or top == package
                or (top in local_test_modules() and top not in own)):
            continue
        why = f"{imp.module} ({imp.where()})"
        if top in own:
            if not depends_on(graph, top, package):
                need.setdefault(top, []).append(why)
        elif is_ros(top) or top in ROS_INSTALL_ONLY:
            need.setdefault(top, []).append(why)
        elif top in THIRD_PARTY:
            dist, key = THIRD_PARTY[top]
            if key:
                need.setdefault(key, []).append(why)
            else:
                pip_need.setdefault(normalize(dist), []).append(why)
        else:
            out.append(f"{package}: unknown import {imp.module} in a test ({imp.where()}): add "
                       "it to THIRD_PARTY in tests/test_declared_dependencies.py")
    for key, whys in sorted(need.items()):
        if key not in xml.exec and key not in xml.test:
            out.append(f"{package}: package.xml lacks <test_depend>{key}</test_depend> "
                       f"for {whys[0]}")
    for dist, whys in sorted(pip_need.items()):
        if dist not in xml.exec_pip and dist not in xml.test_pip:
            out.append(f"{package}: package.xml lacks <!-- {dist} has no rosdep key: "
                       f"pip install {dist} --> among the test_depends for {whys[0]}")
    for key in sorted(xml.test):
        if key in xml.exec:
            out.append(f"{package}: package.xml declares {key} as exec_depend and "
                       "test_depend: drop the test_depend")
        elif key not in need:
            out.append(f"{package}: package.xml declares <test_depend>{key}</test_depend> "
                       "but no test imports it (stale)")
    for dist in sorted(xml.test_pip - set(pip_need)):
        out.append(f"{package}: package.xml comments that {dist} (tests) has no rosdep key, "
                   "but no test imports it (stale)")
    return out


# -- package.xml structure (REP 149, format 3) ------------------------------------------------
HEAD = ("name", "version", "description")
PEOPLE = ("maintainer", "license", "url", "author")


def structure_problems(path: Path) -> list[str]:
    """Format 3 order: name, version, description, maintainer+, license+, url*, author*, the
    dependencies, export (last, at most one)."""
    where = path.relative_to(REPO)
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        return [f"{where}: not well-formed XML: {exc}"]
    out = []
    if root.tag != "package" or root.get("format") != "3":
        out.append(f"{where}: root must be <package format=\"3\">")
    tags = [el.tag for el in root]
    known = set(HEAD) | set(PEOPLE) | set(DEPEND_TAGS) | {"export"}
    out += [f"{where}: unknown element <{t}>" for t in tags if t not in known]
    if tags[:3] != list(HEAD):
        out.append(f"{where}: must start with name, version, description (has {tags[:3]})")
    for t in HEAD:
        if tags.count(t) != 1:
            out.append(f"{where}: exactly one <{t}> (has {tags.count(t)})")
    for t in ("maintainer", "license"):
        if t not in tags:
            out.append(f"{where}: at least one <{t}>")
    rank = {t: i for i, t in enumerate(HEAD)}
    rank |= {t: 3 + i for i, t in enumerate(PEOPLE)}
    rank |= {t: 10 for t in DEPEND_TAGS} | {"export": 11}
    ranked = [(t, rank[t]) for t in tags if t in rank]
    for (a, ra), (b, rb) in pairwise(ranked):
        if rb < ra:
            out.append(f"{where}: <{b}> after <{a}>: order is name, version, description, "
                       "maintainer, license, url, author, dependencies, export")
    if tags.count("export") > 1:
        out.append(f"{where}: at most one <export>")
    for el in root:
        if el.tag in DEPEND_TAGS and not (el.text or "").strip():
            out.append(f"{where}: empty <{el.tag}>")
    seen: dict[tuple[str, str], int] = {}
    for el in root:
        if el.tag in DEPEND_TAGS:
            k = (el.tag, (el.text or "").strip())
            seen[k] = seen.get(k, 0) + 1
    out += [f"{where}: <{t}>{n}</{t}> twice" for (t, n), c in seen.items() if c > 1]
    return out


# -- tests ----------------------------------------------------------------------------------
ALL = sorted(own_packages())


def test_the_packages_are_found() -> None:
    assert {"aostp_common", "aostp_planner", "aostp_tools"} <= set(ALL)
    assert "aostp_msgs" not in ALL


def test_imports_are_read(tmp_path: Path) -> None:
    source = tmp_path / "m.py"
    source.write_text("import numpy\n\ndef f():\n    import psutil\n    from dask.distributed"
                      " import Client\n", encoding="utf-8")
    found = imports_in(source)
    assert [(i.module, i.lazy) for i in found] == [("numpy", False), ("psutil", True),
                                                   ("dask.distributed", True)]


def test_a_no_rosdep_comment_is_read(tmp_path: Path) -> None:
    xml = tmp_path / "package.xml"
    xml.write_text('<package format="3"><name>x</name><exec_depend>rclpy</exec_depend>\n'
                   "<!-- mcap and zstandard have no rosdep key: pip install mcap zstandard -->"
                   "<test_depend>python3-pytest</test_depend>"
                   "<!-- rosbags has no rosdep key: pip install rosbags --></package>",
                   encoding="utf-8")
    got = read_package_xml(xml)
    assert got.exec_pip == {"mcap", "zstandard"} and got.test_pip == {"rosbags"}
    assert set(got.exec) == {"rclpy"} and set(got.test) == {"python3-pytest"}


@pytest.mark.parametrize("package", ALL)
def test_every_import_is_declared(package: str) -> None:
    problems = problems_of(package)
    for line in problems:
        print(line)
    assert not problems, f"{len(problems)} problem(s):\n" + "\n".join(problems)


@pytest.mark.parametrize("package", ALL)
def test_package_xml_format_3_structure(package: str) -> None:
    folder = own_packages()[package]
    problems = structure_problems(folder / "package.xml")
    cfg = read_setup_cfg(folder / "setup.cfg")
    if cfg.name != package:
        problems.append(f"{package}: setup.cfg name is {cfg.name!r}, package.xml {package!r}")
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("package", [*ALL, "aostp_msgs"])
def test_package_xml_validates_with_catkin_pkg(package: str) -> None:
    """What rosdep and colcon read: catkin_pkg parses and validates each manifest."""
    from catkin_pkg.package import parse_package

    folder = own_packages().get(package) or PACKAGES_DIR / "aostp_msgs_py"
    manifest = parse_package(folder / "package.xml")
    manifest.validate()
    assert manifest.name == package and manifest.package_format == 3


def test_no_dependency_cycle() -> None:
    graph = declared_graph()
    cyclic = [n for n in graph for d in graph[n] if depends_on(graph, d, n)]
    assert not cyclic, f"declared exec_depends form a cycle through {sorted(set(cyclic))}"


def test_the_allowlists_are_current() -> None:
    """A CYCLE_IMPORTS entry whose import is gone (fixed) must be removed."""
    stale = []
    for (package, imported), why in CYCLE_IMPORTS.items():
        folder = own_packages()[package]
        if not any(i.top == imported for p in package_sources(folder) for i in imports_in(p)):
            stale.append(f"CYCLE_IMPORTS[({package!r}, {imported!r})]: no such import any "
                         f"more ({why})")
        else:
            print(f"note: {package} imports {imported} without declaring it: {why}")
    assert not stale, "\n".join(stale)


if __name__ == "__main__":
    lines = [line for p in ALL for line in problems_of(p)]
    lines += [line for p in ALL for line in structure_problems(own_packages()[p] / "package.xml")]
    print("\n".join(lines) or "every import is declared")
    sys.exit(1 if lines else 0)
