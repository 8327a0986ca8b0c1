"""A run without its detail events (``setup(..., detail=False)``: REST without the tree, the
command line without a picture, comparisons, benchmarks) is the same search: the same result
events in the same order, the same counts and the same path; only the samples drawn and the
motions rejected are left out, and for the cars those motions' paths are never built."""

from __future__ import annotations

import pytest

from pathviz.events import EdgeRejected, Finished, SampleDrawn
from pathviz.planners import PLANNERS
from pathviz.run import collect, run_setup, setup
from pathviz.scenario import load_example, load_scenario
from pathviz.steering.fused import CarStep

DETAIL = (SampleDrawn, EdgeRejected)
SCENES = ["maze_holonomic", "maze_reeds_shepp", "open_dubins", "trailer_loading_bay"]
BUDGET = {"max_nodes": 250, "time_limit": 30.0}


def cases() -> list[tuple[str, str]]:
    out = []
    for scene in SCENES:
        model = load_example(scene).robot.model
        for name, cls in sorted(PLANNERS.items()):
            models = getattr(cls, "models", None)
            if models is None or model in models:
                out.append((scene, name))
    return out


def comparable(ev: object) -> object:
    if isinstance(ev, Finished):  # the clock differs, nothing else may
        d = ev.to_dict()
        d["stats"].pop("elapsed_s")
        return d
    d = ev.to_dict()  # type: ignore[attr-defined]
    d.pop("elapsed_s", None)
    return d


@pytest.mark.parametrize("scene,planner", cases())
def test_a_run_without_detail_is_the_same_search(scene, planner):
    sc = load_example(scene)
    full = collect(run_setup(setup(sc, planner, BUDGET, 4)), keep=True).events
    lean = collect(run_setup(setup(sc, planner, BUDGET, 4, detail=False)), keep=True).events
    assert not any(isinstance(e, DETAIL) for e in lean)
    assert [comparable(e) for e in lean] == [comparable(e) for e in full
                                             if not isinstance(e, DETAIL)]


def test_the_detail_events_are_there_by_default_and_are_what_is_left_out():
    sc = load_example("maze_reeds_shepp")
    full = collect(run_setup(setup(sc, "rrt-connect", BUDGET, 4)), keep=True).events
    kinds = {type(e) for e in full}
    assert SampleDrawn in kinds and EdgeRejected in kinds


def test_a_car_motion_that_collides_is_not_built_without_detail(monkeypatch):
    """The saving itself: a rejected car step's LocalPath is never made."""
    built: list[int] = []
    step = CarStep.step

    def counting(self, *got):  # type: ignore[no-untyped-def]
        built.append(got[-1].shape[0])
        return step(self, *got)

    monkeypatch.setattr(CarStep, "step", counting)
    sc = load_scenario_corridor()
    full = collect(run_setup(setup(sc, "rrt-connect", BUDGET, 2)))
    with_detail = len(built)
    built.clear()
    lean = collect(run_setup(setup(sc, "rrt-connect", BUDGET, 2, detail=False)))
    assert full.finished.stats.to_dict()["nodes"] == lean.finished.stats.to_dict()["nodes"]
    rejected = with_detail - len(built)
    assert rejected > 0.5 * with_detail  # most steps in the corridor are rejected: not built


def load_scenario_corridor():  # type: ignore[no-untyped-def]
    """A narrow twisting corridor for a Dubins car (benchmarks/scenes has the same one)."""
    from pathlib import Path

    return load_scenario(Path(__file__).parents[2] / "benchmarks" / "scenes"
                         / "corridor_dubins.json")
