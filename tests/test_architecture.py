"""Layering rules: planners see only the planning space; the public surface is pinned."""

import ast
from pathlib import Path

import pathviz

SRC = Path(pathviz.__file__).parent
ALLOWED_IN_PLANNERS = {"pathviz.events", "pathviz.params", "pathviz.problem", "pathviz.space",
                       "pathviz.neighbors", "pathviz.steering.base", "pathviz.collision"}


def imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            out.add(node.module)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return out


def test_planners_see_only_the_planning_space():
    for f in (SRC / "planners").glob("*.py"):
        for mod in imports(f):
            if mod.startswith("pathviz.planners") or not mod.startswith("pathviz"):
                assert mod not in ("shapely",), f"{f.name} imports {mod}"
                continue
            if mod.startswith("pathviz.combinatorial."):
                continue  # the combinatorial methods' geometry, built beside the planners
            assert mod in ALLOWED_IN_PLANNERS, f"{f.name} imports {mod}"


def test_core_knows_nothing_of_the_web():
    for f in SRC.rglob("*.py"):
        if "web" in f.relative_to(SRC).parts or f.name == "cli.py":
            continue
        assert not any(m.startswith(("pathviz.web", "fastapi", "starlette")) for m in imports(f)), f


def test_exported_members():
    assert sorted(pathviz.__all__) == [
        "Event", "Finished", "Problem", "Result", "Scenario", "ScenarioError", "SolutionFound",
        "Status", "Termination", "collect", "load_example", "load_scenario", "parse_scenario",
        "plan",
    ]
    for name in pathviz.__all__:
        assert getattr(pathviz, name) is not None
