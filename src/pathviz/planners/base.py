"""What every planner shares: declared parameters, the event-generator interface, extension."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Generator, Mapping
from enum import Enum
from typing import Any, ClassVar

import numpy as np
from numpy.typing import NDArray

from pathviz.collision import Collision
from pathviz.events import EdgeRejected, Event, NodeAdded, SampleDrawn, SolutionFound, TreeId
from pathviz.params import Param, resolve
from pathviz.planners.propagation import propagate
from pathviz.planners.tree import Tree
from pathviz.problem import Problem, Termination
from pathviz.space import PlanningSpace
from pathviz.steering.base import LocalPath

__all__ = ["Planner", "Extend", "COMMON_PARAMS", "RANGE", "Solve", "STEERED_MODELS",
           "EXACT_ONLY"]

STEERED_MODELS = ("holonomic", "diff_drive", "dubins", "reeds_shepp")
"""The robot models whose local planner joins any two poses exactly."""
EXACT_ONLY = ("it joins poses exactly with the local planner, and a trailer's hitch angle "
              "cannot be steered to a chosen value")
"""Why a planner that needs exact steering does not plan for the car with a trailer."""

COMMON_PARAMS: tuple[Param, ...] = (
    Param("time_limit", float, 10.0, 0.01, 120.0, "Stop after this long", "s"),
    Param("max_nodes", int, 20_000, 2, 200_000,
          "Stop when the trees or roadmap hold this many nodes"),
    Param("max_iterations", int, 200_000, 1, 2_000_000, "Stop after this many iterations"),
    Param("resolution", float, 0.1, 0.005, 5.0,
          "Collision-check step: no point of the robot moves farther between checked poses", "m"),
    Param("shortcut", bool, True, None, None, "Shorten the found path with the local planner"),
    Param("flood_fill", bool, True, None, None,
          "First flood-fill the free space of the robot's inscribed disc: a start or goal walled "
          "off ends the run at once (no path exists)"),
)
RANGE = Param("range", float, 8.0, 0.05, 1000.0,
              "Longest motion added to a tree in one step (a cost: metres for cars)", "m")

Solve = Generator[Event, None, list[LocalPath] | None]
SHORTEN_SHARE, SHORTEN_MAX = 0.025, 0.1
"""An anytime planner's path is shortcut in the last 2.5 % of its time limit (at most 0.1 s)."""


class Extend(Enum):
    TRAPPED = 0
    ADVANCED = 1
    REACHED = 2


class Planner(ABC):
    """A sampling-based planner: ``solve`` yields events and returns the raw path (or None).

    Subclasses declare ``name``, ``label``, ``summary``, ``params`` and implement ``solve``;
    iteration counting goes through ``self.iterations`` and budgets through :meth:`stop_reason`.
    ``description`` is a paragraph for the student: what it does, when to use it, its parameters.
    """

    name: ClassVar[str]
    label: ClassVar[str]
    summary: ClassVar[str]
    description: ClassVar[str] = ""
    params: ClassVar[tuple[Param, ...]] = COMMON_PARAMS
    multi_query: ClassVar[bool] = False
    models: ClassVar[tuple[str, ...] | None] = None  # the robot models it plans for (None: all)
    why_not: ClassVar[str] = ""  # why it does not plan for the others
    exact_only: ClassVar[bool] = False  # needs exact steering: models and why_not set from it
    detail: bool = True
    """Whether ``solve`` yields the search's detail events: the samples drawn (SampleDrawn) and
    the motions rejected (EdgeRejected), which the applet draws and no result needs. A run whose
    events nobody reads (REST without the tree, the command line without a picture, benchmarks)
    turns it off and does not build them; the search, its counts and its result are the same."""

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if cls.exact_only:
            cls.models, cls.why_not = STEERED_MODELS, EXACT_ONLY

    def __init__(self, values: Mapping[str, Any] | None = None) -> None:
        """``values``: resolved for the run's robot (:func:`pathviz.params.resolve`) where a
        parameter is chosen for it."""
        self.p = resolve(self.params, values)
        unset = [p.name for p in self.params if self.p[p.name] is None]
        if unset:
            raise ValueError(f"{', '.join(unset)}: chosen for the robot; resolve it first")
        self.iterations = 0
        self.nodes = 0
        self.edges = 0
        self.stop: str | None = None

    @classmethod
    def describe(cls) -> dict[str, Any]:
        out = {"name": cls.name, "label": cls.label, "summary": cls.summary,
               "description": cls.description, "multi_query": cls.multi_query,
               "params": [p.to_dict() for p in cls.params]}
        if cls.models is not None:
            out.update(models=list(cls.models), why_not=cls.why_not)
        return out

    def in_goal(self, space: PlanningSpace, pose: NDArray[np.float64],
                goal: NDArray[np.float64]) -> bool:
        """Whether ``pose`` lies in the goal region (never for robots that steer exactly)."""
        if space.exact_steering:
            return False
        p = self.p
        tol = (p["goal_position_tolerance"], p["goal_heading_tolerance"],
               p["goal_hitch_tolerance"])
        return all(e <= t for e, t in zip(space.goal_error(pose, goal), tol, strict=True))

    def stop_reason(self, term: Termination) -> str | None:
        self.stop = term.reason(self.iterations, self.nodes)
        return self.stop

    def time_to_shorten(self, term: Termination) -> bool:
        """Whether an anytime planner with a path should stop improving it now, leaving the rest
        of its time (:data:`SHORTEN_SHARE` of the limit, at most :data:`SHORTEN_MAX` s) to
        shortcutting, which shares the run's budget (``shortcut`` on)."""
        if not self.p.get("shortcut"):
            return False
        keep = min(SHORTEN_SHARE * term.time_limit_s, SHORTEN_MAX)
        if term.elapsed() < term.time_limit_s - keep:
            return False
        self.stop = (f"time limit of {term.time_limit_s:g} s reached (the last {keep * 1e3:.0f} ms "
                     f"kept to shorten the path)")
        return True

    @abstractmethod
    def solve(self, space: PlanningSpace, problem: Problem, term: Termination) -> Solve:
        """Yield events; return the local paths from start to goal, or None."""

    # -- helpers shared by the tree planners ------------------------------------------------
    def extend(self, space: PlanningSpace, tree: Tree, q: NDArray[np.float64],
               near: int | None = None) -> Generator[Event, None, tuple[Extend, int]]:
        """Grow ``tree`` from its nearest node towards ``q`` by at most ``range``.

        Returns REACHED (with the new node, now at ``q``), ADVANCED (a node part way) or TRAPPED.
        A robot that cannot steer exactly grows by the best of a few random controls
        (:func:`~pathviz.planners.propagation.propagate`): never REACHED.
        """
        if near is None:
            near, _ = tree.nearest(q)
        if not space.exact_steering:
            new = yield from propagate(self, space, tree, near, q)
            return (Extend.TRAPPED, -1) if new < 0 else (Extend.ADVANCED, new)
        node = tree.pose(near)
        # A goal tree's motion starts at the new pose: that pose is checked, the node is known.
        step = space.extend_motion(*((node, q) if tree.forward else (q, node)), self.p["range"],
                                   tree.forward, hit_path=self.detail)
        if step is None:
            return Extend.TRAPPED, -1
        path, reached, hit = step
        if hit is not None:
            yield from self.reject(space, tree.id, near, path, hit)
            return Extend.TRAPPED, -1
        assert path is not None
        new_pose = path.end if tree.forward else path.start
        new = tree.add(new_pose, near, path)
        self.nodes += 1
        self.edges += 1
        yield NodeAdded(tree.id, new, new_pose, near, path)
        return (Extend.REACHED if reached else Extend.ADVANCED), new

    @staticmethod
    def steer_from(space: PlanningSpace, tree: Tree, node: int, q: NDArray) -> LocalPath | None:
        """The local path between ``node`` and ``q`` in the direction ``tree`` grows."""
        return space.steer(tree.pose(node), q) if tree.forward else space.steer(q, tree.pose(node))

    def drawn(self, q: NDArray[np.float64], free: bool | None = None
              ) -> Generator[Event, None, None]:
        """This iteration's sample as an event, when the run shows its :attr:`detail`."""
        if self.detail:
            yield SampleDrawn(self.iterations, q, free)

    def reject(self, space: PlanningSpace, tree: TreeId, a: int, path: LocalPath | None,
               hit: Collision, b: int | None = None) -> Generator[Event, None, None]:
        """The motion from node ``a`` that collided at ``hit`` as an event, when the run shows
        its :attr:`detail` (``path`` is then built; without detail it may be None)."""
        if self.detail:
            assert path is not None
            yield rejection(space, tree, a, path, hit, b)


def rejection(space: PlanningSpace, tree: TreeId, a: int, path: LocalPath, hit: Collision,
              b: int | None = None) -> EdgeRejected:
    """The :class:`EdgeRejected` of ``path`` from node ``a`` (to ``b``): ``where`` is the
    colliding sample of the space's last checked motion."""
    where = space.last_motion[hit.index] if space.last_motion is not None else path.end
    return EdgeRejected(tree, a, path, where, hit.obstacle, b)


def shortcut(space: PlanningSpace, paths: list[LocalPath], max_tries: int = 300,
             stop: Callable[[], bool] = lambda: False) -> list[LocalPath]:
    """Greedy shortcutting: from each waypoint jump to the farthest later one reachable for less.

    At most ``max_tries`` candidate motions are checked, and none once ``stop()`` is true.
    """
    if len(paths) < 2 or not space.exact_steering:
        # A shorter car path changes the hitch angle along all that follows it: the trailer's
        # paths are kept as found.
        return paths
    points = [paths[0].start] + [p.end for p in paths]
    costs = np.concatenate(([0.0], np.cumsum([p.cost for p in paths])))
    out: list[LocalPath] = []
    i, tries, last = 0, 0, len(points) - 1
    while i < last:
        j_next, best = i + 1, paths[i]
        for j in range(last, i + 1, -1):
            if tries >= max_tries or stop():
                break
            tries += 1
            got = space.steer_checked(points[i], points[j])  # a car's: one compiled call
            if got is None or got[0].cost >= costs[j] - costs[i] - 1e-9:
                continue
            if got[1] is None:
                j_next, best = j, got[0]
                break
        out.append(best)
        i = j_next
    return out


def solution_event(space: PlanningSpace, raw: list[LocalPath], do_shortcut: bool,
                   stop: Callable[[], bool] = lambda: False,
                   goal: NDArray[np.float64] | None = None) -> SolutionFound:
    """The solution event of the raw path (shortcut if asked); ``goal`` for robots with a goal
    region, whose distance from the path's end is reported."""
    raw_len = float(sum(p.length for p in raw))
    paths = shortcut(space, raw, stop=stop) if do_shortcut else raw
    poses = [space.sample_path(p) for p in paths]
    sampled = (np.concatenate([poses[0]] + [s[1:] for s in poses[1:]]) if poses
               else np.empty((0, 3)))
    error = (None if space.exact_steering or goal is None or not len(sampled)
             else tuple(float(e) for e in space.goal_error(sampled[-1], goal)))
    return SolutionFound(tuple(paths), sampled, float(sum(p.length for p in paths)),
                         float(sum(p.cost for p in paths)), raw_len, error)


def add_root(tree: Tree) -> NodeAdded:
    return NodeAdded(tree.id, 0, tree.pose(0), None, None)


def tree_for(space: PlanningSpace, root: NDArray[np.float64], tree_id: TreeId) -> Tree:
    return Tree(space, root, tree_id)
