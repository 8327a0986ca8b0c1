"""Compare planners on one scenario over many seeds: per-run figures and five-number summaries.

Each run is built exactly as ``pathviz plan`` builds it (:func:`pathviz.run.setup` and
:func:`pathviz.run.run_setup`), so the same scenario, planner, parameters and seed give the same
counts, lengths and status; only the time differs.
"""

from __future__ import annotations

import csv
import io
import math
import threading
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

from pathviz.events import Event, Status
from pathviz.problem import Termination
from pathviz.run import collect, run_setup, setup
from pathviz.scenario import Scenario

__all__ = ["Entry", "RunFigures", "Comparison", "compare", "five_numbers", "summarize",
           "FIGURES", "CSV_COLUMNS", "to_csv", "describe"]

FIGURES = ("elapsed_s", "path_length", "collision_checks", "nodes", "iterations")
"""The per-run figures :func:`summarize` gives five-number summaries of."""

Pull = Callable[[Iterator[Event], Termination], Iterable[Event]]


@dataclass(frozen=True, slots=True)
class Entry:
    """One planner of a comparison with its parameters (defaults for those left out)."""

    planner: str
    params: Mapping[str, Any]


@dataclass(frozen=True, slots=True)
class RunFigures:
    """What one run gave: its status and the statistics of its ``finished`` event."""

    planner: str
    seed: int
    status: str
    reason: str
    path_length: float | None
    nodes: int
    edges: int
    iterations: int
    collision_checks: int
    elapsed_s: float

    @property
    def solved(self) -> bool:
        return self.status == Status.SOLVED.value

    def to_dict(self) -> dict[str, Any]:
        return {**asdict(self), "solved": self.solved}


@dataclass(slots=True)
class Comparison:
    """The runs done, in order (planner by planner, seed by seed); ``complete`` unless stopped."""

    runs: list[RunFigures]
    complete: bool = True
    reason: str = "all runs done"


def one_run(scenario: Scenario, entry: Entry, seed: int, cancel: threading.Event | None = None,
            pull: Pull | None = None) -> RunFigures:
    """Run ``entry`` on ``scenario`` with ``seed`` to its end, as ``pathviz plan`` does."""
    term = Termination(cancel=cancel) if cancel is not None else None
    s = setup(scenario, entry.planner, entry.params, seed, term, detail=False)
    events = run_setup(s)
    result = collect(iter(pull(events, s.term)) if pull else events)
    f = result.finished
    st = f.stats
    return RunFigures(s.planner.name, seed, f.status.value, f.reason, st.path_length, st.nodes,
                      st.edges, st.iterations, st.collision_checks, st.elapsed_s)


def compare(scenario: Scenario, entries: Sequence[Entry], seeds: Sequence[int],
            cancel: threading.Event | None = None,
            pull: Pull | None = None) -> Iterator[RunFigures]:
    """Every entry with every seed, one run after the other.

    Setting ``cancel`` stops the run in progress and ends the iteration; a run it stopped is
    not yielded (its figures would count the stop, not the planner). ``pull`` wraps each run's
    event stream (the web app takes turns at its compute gate there).
    """
    for entry in entries:
        for seed in seeds:
            if cancel is not None and cancel.is_set():
                return
            fig = one_run(scenario, entry, seed, cancel, pull)
            if cancel is not None and cancel.is_set() and fig.status == Status.STOPPED.value:
                return
            yield fig


def five_numbers(values: Iterable[float]) -> dict[str, float] | None:
    """Minimum, quartiles (linear interpolation between order statistics) and maximum.

    >>> five_numbers([4, 1, 3, 2, 5])
    {'min': 1.0, 'q1': 2.0, 'median': 3.0, 'q3': 4.0, 'max': 5.0}
    >>> five_numbers([]) is None
    True
    """
    xs = sorted(float(v) for v in values)
    if not xs:
        return None

    def q(p: float) -> float:
        h = (len(xs) - 1) * p
        lo = math.floor(h)
        hi = min(lo + 1, len(xs) - 1)
        return xs[lo] + (h - lo) * (xs[hi] - xs[lo])

    return {"min": xs[0], "q1": q(0.25), "median": q(0.5), "q3": q(0.75), "max": xs[-1]}


def summarize(runs: Sequence[RunFigures]) -> list[dict[str, Any]]:
    """Per planner (in the order they first appear): runs, solved, success rate and the five
    numbers of each of :data:`FIGURES` (``path_length`` over the solved runs only)."""
    out = []
    for name in dict.fromkeys(r.planner for r in runs):
        mine = [r for r in runs if r.planner == name]
        solved = [r for r in mine if r.solved]
        row: dict[str, Any] = {"planner": name, "runs": len(mine), "solved": len(solved),
                               "success_rate": len(solved) / len(mine)}
        for fig in FIGURES:
            pool = solved if fig == "path_length" else mine
            row[fig] = five_numbers(getattr(r, fig) for r in pool
                                    if getattr(r, fig) is not None)
        out.append(row)
    return out


CSV_COLUMNS = ("planner", "seed", "status", "solved", "path_length", "nodes", "edges",
               "iterations", "collision_checks", "elapsed_s", "reason")
"""The columns of the CSV of a comparison (the comparison page writes the same)."""


def _cell(value: Any) -> Any:
    if isinstance(value, bool):
        return "true" if value else "false"
    return "" if value is None else value


def to_csv(runs: Iterable[RunFigures]) -> str:
    """The runs as CSV (RFC 4180, CRLF line ends), one row per run under :data:`CSV_COLUMNS`."""
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\r\n")
    w.writerow(CSV_COLUMNS)
    for r in runs:
        d = r.to_dict()
        w.writerow([_cell(d[c]) for c in CSV_COLUMNS])
    return out.getvalue()


def _num(v: float) -> str:
    return f"{v:.0f}" if abs(v) >= 100 else f"{v:.3g}"


def _median(five: dict[str, float] | None, scale: float = 1.0) -> str:
    if five is None:
        return "-"
    return f"{_num(five['median'] * scale)} [{_num(five['q1'] * scale)}-{_num(five['q3'] * scale)}]"


def describe(row: dict[str, Any]) -> str:
    """One line of a :func:`summarize` row: medians with the quartiles in brackets.

    >>> describe(summarize([RunFigures("rrt", 1, "solved", "", 2.0, 5, 4, 9, 70, 0.01)])[0])
    'rrt: 1/1 solved, time 10 [10-10] ms, length 2 [2-2] m, collision checks 70 [70-70]'
    """
    return (f"{row['planner']}: {row['solved']}/{row['runs']} solved, "
            f"time {_median(row['elapsed_s'], 1000)} ms, length {_median(row['path_length'])} m, "
            f"collision checks {_median(row['collision_checks'])}")
