"""The memory estimate of a kept roadmap: above what building it allocates, and not far above."""

from __future__ import annotations

import tracemalloc

import pytest

from pathviz.run import collect, run_setup, setup, warm_up
from pathviz.scenario import load_example
from pathviz.web.roadmaps import roadmap_bytes

pytestmark = pytest.mark.timeout(240)


@pytest.mark.parametrize("name, nodes", [("maze_holonomic", 500), ("maze_holonomic", 2000),
                                         ("open_dubins", 1000)])
def test_the_estimate_bounds_the_memory_a_roadmap_takes(name, nodes):
    sc = load_example(name)
    warm_up([sc.robot.model])
    s = setup(sc, "prm", {"samples": nodes, "max_nodes": nodes + 1, "time_limit": 120}, 1)
    tracemalloc.start()
    try:
        collect(run_setup(s))
        held = tracemalloc.get_traced_memory()[0]  # what the finished run still holds
    finally:
        tracemalloc.stop()
    assert len(s.planner.roadmap) >= nodes
    assert held <= roadmap_bytes(s.planner) <= 2 * held
