"""No import circle among the modules of aostp_planner.

The imports are read with :mod:`ast` from the source (nothing is imported): every ``import``
and ``from .. import`` counts, also one inside a function or under ``if TYPE_CHECKING:``, so a
circle that is harmless at run time today (a late import) is still reported. Importing
``a.b.c`` runs the packages ``a`` and ``a.b`` as well: those are edges too.

Run as a script (``python tests/aostp_planner/test_import_graph.py``) it prints the circles.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

PACKAGE = "aostp_planner"
ROOT = Path(__file__).resolve().parents[2] / "packages" / PACKAGE / PACKAGE


def module_files(root: Path = ROOT, package: str = PACKAGE) -> dict[str, Path]:
    """Module name -> source file of every module of the package (a package: its __init__)."""
    modules = {}
    for path in sorted(root.rglob("*.py")):
        parts = list(path.relative_to(root.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        if parts[0] == package:
            modules[".".join(parts)] = path
    return modules


def _with_parents(name: str, modules: dict[str, Path]) -> set[str]:
    """The modules an import of ``name`` runs: it and its parent packages, if they are ours."""
    parts = name.split(".")
    return {".".join(parts[:i]) for i in range(1, len(parts) + 1)} & modules.keys()


def imports_of(name: str, path: Path, modules: dict[str, Path]) -> set[str]:
    """The package's modules that module ``name`` (file ``path``) imports, anywhere in it."""
    is_package = path.name == "__init__.py"
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                found |= _with_parents(alias.name, modules)
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: from the module's package, one level up per extra dot
                base = name.split(".")
                drop = node.level - 1 if is_package else node.level
                base = base[:len(base) - drop] if drop else base
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            found |= _with_parents(target, modules)
            for alias in node.names:  # `from pkg import module`
                if f"{target}.{alias.name}" in modules:
                    found.add(f"{target}.{alias.name}")
    found.discard(name)
    return found


def import_graph(root: Path = ROOT, package: str = PACKAGE) -> dict[str, set[str]]:
    """Module -> the package's modules it imports."""
    modules = module_files(root, package)
    return {name: imports_of(name, path, modules) for name, path in modules.items()}


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan), each sorted:
    every import circle lies in one of them."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return sorted(found)


def describe(component: list[str], graph: dict[str, set[str]]) -> str:
    """The component's members and a shortest circle through its first module."""
    members, start = set(component), component[0]
    parent: dict[str, str] = {}
    queue = [start]
    while queue:  # breadth first from start, inside the component, back to start
        v = queue.pop(0)
        for w in sorted(graph[v] & members):
            if w == start:
                path = [v]
                while path[-1] != start:
                    path.append(parent[path[-1]])
                circle = " -> ".join([*reversed(path), start])
                return f"{circle}   (all of: {', '.join(component)})"
            if w not in parent:
                parent[w] = v
                queue.append(w)
    raise AssertionError(f"no circle through {start}")


def test_the_graph_is_read() -> None:
    graph = import_graph()
    assert f"{PACKAGE}.fast_verify" in graph
    assert f"{PACKAGE}.codegen.verify_kernel" in graph["aostp_planner.fast_verify"]
    assert f"{PACKAGE}.codegen.cache" in graph["aostp_planner.codegen.solver"]
    assert f"{PACKAGE}.codegen" in graph["aostp_planner.codegen.solver"], "parent package"


def test_a_circle_is_found() -> None:
    graph = {"p.a": {"p.b"}, "p.b": {"p.c"}, "p.c": {"p.a"}, "p.d": {"p.a"}}
    assert cycles(graph) == [["p.a", "p.b", "p.c"]]
    assert describe(["p.a", "p.b", "p.c"], graph).startswith("p.a -> p.b -> p.c -> p.a ")
    assert cycles({"p.a": {"p.b"}, "p.b": set()}) == []


def test_no_import_circle() -> None:
    graph = import_graph()
    found = [describe(component, graph) for component in cycles(graph)]
    assert not found, "import circles among aostp_planner modules:\n" + "\n".join(found)


def test_codegen_does_not_import_the_rest() -> None:
    """codegen (generated and cached C) is below the verifier and the solver: it imports
    only the problem definition (config, model, spline, problem), never a user of it."""
    allowed = {f"{PACKAGE}.{m}" for m in ("config", "model", "model.dynamics", "spline",
                                          "problem")} | {PACKAGE}
    graph = import_graph()
    for name, targets in graph.items():
        if name.startswith(f"{PACKAGE}.codegen"):
            outside = {t for t in targets if not t.startswith(f"{PACKAGE}.codegen")}
            assert outside <= allowed, f"{name} imports {sorted(outside - allowed)}"


if __name__ == "__main__":
    graph = import_graph()
    circles = cycles(graph)
    for component in circles:
        print(describe(component, graph))
    print(f"{len(graph)} modules, {len(circles)} import circle(s)")
    sys.exit(1 if circles else 0)
