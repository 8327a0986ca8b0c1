"""A further query on the roadmap of a finished PRM run (seed Algorithm 3.2, the query phase).

:func:`plan` builds the roadmap; :func:`query` takes the run's :class:`~pathviz.run.Setup`
afterwards and asks the same planner, on the same roadmap, for a path between a new start and
goal. Its events are the query's own (the start's and goal's connections, any nodes the roadmap
must grow, the solution) and its :class:`Finished` counts only the query's work, so the two can
be compared. The run's random generator goes on where the run left it: running PRM with a seed
and then querying gives the same answer wherever it is done.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

import numpy as np

from pathviz.events import Event, SolutionFound
from pathviz.planners.prm import PRM
from pathviz.problem import Problem, Termination
from pathviz.run import Setup, _check_pose, _computing, _finished, _solution

__all__ = ["query", "roadmap_size"]


def query(s: Setup, start: Sequence[float], goal: Sequence[float],
          term: Termination | None = None, links: bool = True) -> Iterator[Event]:
    """The events of one query on the roadmap of ``s`` (a PRM setup that has run).

    ``term`` (new if None) gets the run's budgets and becomes ``s.term``; the iteration and node
    budgets count the roadmap's whole life, so a query grows it only up to the run's caps. With
    ``links`` the start's and goal's connections are events (see :meth:`PRM.query`). Raises
    :class:`ScenarioError` at ``start`` or ``goal`` before any event when a pose collides.
    """
    prm = s.planner
    if not isinstance(prm, PRM) or prm.roadmap is None:
        raise TypeError("query needs the setup of a PRM run")
    model = s.space.model
    a = model.normalize(np.array(start, dtype=np.float64))
    b = model.normalize(np.array(goal, dtype=np.float64))
    _check_pose(s.space, a, "start")
    _check_pose(s.space, b, "goal")
    term = term if term is not None else Termination()
    term.max_iterations = prm.p["max_iterations"]
    term.max_nodes = prm.p["max_nodes"]
    term.time_limit_s = prm.p["time_limit"]
    s.term, s.problem = term, Problem(a, b)
    return _events(s, prm, links)


def _events(s: Setup, prm: PRM, links: bool) -> Iterator[Event]:
    before = (prm.iterations, prm.nodes, prm.edges, s.space.checks)
    prm.stop = None
    s.term.begin()
    raw = yield from _computing(prm.query(s.space, s.problem, s.term, links), s.term)
    solution: SolutionFound | None = None
    if raw is not None:
        solution = _solution(s, raw)
        s.term.suspend()
        yield solution
        s.term.resume()
    yield _finished(s, solution, before)


def roadmap_size(prm: PRM) -> tuple[int, int]:
    """Nodes and directed edges of the planner's roadmap (0, 0 before it ran)."""
    rm = prm.roadmap
    if rm is None:
        return 0, 0
    return len(rm), sum(len(out) for out in rm.out.values())
