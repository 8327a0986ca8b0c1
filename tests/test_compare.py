"""pathviz.compare: runs as the library runs them, the order of a comparison, stopping it, and
the five-number summary against numpy's percentiles."""

from __future__ import annotations

import threading

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from pathviz import collect, load_example, plan
from pathviz.compare import Entry, RunFigures, compare, five_numbers, one_run, summarize


def test_a_run_has_the_figures_of_the_library_run() -> None:
    scene = load_example("maze_holonomic")
    got = one_run(scene, Entry("rrt-connect", {"range": 3.0}), 5)
    want = collect(plan(scene, "rrt-connect", {"range": 3.0}, seed=5)).finished
    assert (got.status, got.reason) == (want.status.value, want.reason)
    st_ = want.stats
    assert (got.nodes, got.edges, got.iterations, got.collision_checks, got.path_length) == (
        st_.nodes, st_.edges, st_.iterations, st_.collision_checks, st_.path_length)


def test_every_planner_runs_every_seed_in_order() -> None:
    runs = list(compare(load_example("open_holonomic"), [Entry("rrt", {}), Entry("est", {})],
                        [4, 1, 9]))
    assert [(r.planner, r.seed) for r in runs] == [("rrt", 4), ("rrt", 1), ("rrt", 9),
                                                    ("est", 4), ("est", 1), ("est", 9)]


def test_a_cancelled_comparison_stops_and_leaves_out_the_run_it_stopped() -> None:
    cancel = threading.Event()
    seen: list[int] = []

    def pull(events, term):  # type: ignore[no-untyped-def]
        for i, ev in enumerate(events):
            if len(seen) == 1 and i == 3:
                cancel.set()  # half-way through the second run
            yield ev
        seen.append(1)

    runs = list(compare(load_example("open_holonomic"), [Entry("rrt", {})], [1, 2, 3],
                        cancel, pull))
    assert [r.seed for r in runs] == [1]
    assert len(seen) == 2  # the third run never started


def _fig(planner: str, solved: bool, checks: int, length: float | None) -> RunFigures:
    return RunFigures(planner, 0, "solved" if solved else "no_path", "", length, 1, 0, 1,
                      checks, 0.01)


def test_the_summary_counts_solved_runs_and_takes_lengths_of_solved_runs_only() -> None:
    runs = [_fig("a", True, 10, 2.0), _fig("a", False, 30, None), _fig("b", True, 5, 4.0),
            _fig("a", True, 20, 6.0)]
    a, b = summarize(runs)
    assert (a["planner"], a["runs"], a["solved"], a["success_rate"]) == ("a", 3, 2, 2 / 3)
    assert a["path_length"] == five_numbers([2.0, 6.0])
    assert a["collision_checks"]["median"] == 20
    assert (b["runs"], b["success_rate"]) == (1, 1.0)


@given(st.lists(st.floats(-1e9, 1e9, allow_nan=False), min_size=1, max_size=60))
def test_five_numbers_are_numpys_linear_percentiles(values: list[float]) -> None:
    got = five_numbers(values)
    assert got is not None
    want = np.percentile(values, [0, 25, 50, 75, 100])
    assert list(got.values()) == pytest.approx(list(want), rel=1e-9, abs=1e-6)
    assert got["min"] <= got["q1"] <= got["median"] <= got["q3"] <= got["max"]


def test_csv_has_a_row_per_run_and_reads_back() -> None:
    import csv
    import io

    from pathviz.compare import CSV_COLUMNS, to_csv

    runs = [_fig("a", True, 10, 2.5), RunFigures("b", 3, "no_path", 'no path found: "x", y',
                                                 None, 1, 0, 1, 4, 0.5)]
    text = to_csv(runs)
    assert text.endswith("\r\n")
    rows = list(csv.DictReader(io.StringIO(text)))
    assert list(rows[0]) == list(CSV_COLUMNS)
    assert (rows[0]["solved"], rows[0]["path_length"]) == ("true", "2.5")
    assert (rows[1]["solved"], rows[1]["path_length"]) == ("false", "")
    assert rows[1]["reason"] == 'no path found: "x", y'


@pytest.mark.parametrize(("argv", "words"), [
    (["--planner", "rrt", "--planner", "rrt"], "listed once"),
    (["--planner", "bfs"], "unknown planner"),
    (["--seeds", "0"], "--seeds from 1"),
    (["--set", "samples=10", "--planner", "rrt"], "no chosen planner has this parameter"),
    (["--set", "range=-1"], "params.range"),
])
def test_pathviz_compare_refuses_bad_input_with_exit_2(argv: list[str], words: str,
                                                       capsys: pytest.CaptureFixture[str]) -> None:
    from pathviz.cli import main

    assert main(["compare", "open_holonomic", *argv]) == 2
    assert words in capsys.readouterr().err
