"""The work behind the handlers: check a plan request, run it to the end, validate a scene."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from pathviz.collision import BOUNDS, CollisionChecker
from pathviz.models import build_model
from pathviz.models.base import RobotModel
from pathviz.models.holonomic import Holonomic
from pathviz.params import resolve
from pathviz.problem import Termination
from pathviz.run import collect, get_planner, plan
from pathviz.scenario import Scenario, ScenarioError, parse_scenario
from pathviz.web.gate import ComputeGate
from pathviz.web.lenient import without_bad_obstacles
from pathviz.web.limits import capped_params
from pathviz.web.schemas import PlanSettings

__all__ = ["InputError", "Job", "prepare", "plan_once", "validate", "error_items"]

_OWN_LOCS = ("planner", "params", "seed", "speed", "paused")


Loc = tuple[str, ...]


def error_items(exc: ScenarioError, prefix: Loc = ("scenario",)) -> list[dict[str, Any]]:
    """ScenarioError's errors with ``loc`` relative to the request body."""
    out = []
    for e in exc.errors:
        loc, msg = list(e["loc"]), str(e["msg"])
        if prefix and not (loc and loc[0] in _OWN_LOCS):
            loc = [*prefix, *loc]
        out.append({"loc": loc, "msg": msg})
    return out


class InputError(Exception):
    """Bad input with errors ``[{loc, msg}]``: status 422, or 413 when something is too large."""

    def __init__(self, errors: list[dict[str, Any]], status: int = 422) -> None:
        super().__init__("; ".join(f"{'.'.join(map(str, e['loc']))}: {e['msg']}" for e in errors))
        self.errors = errors
        self.status = status

    @classmethod
    def from_scenario(cls, exc: ScenarioError, prefix: Loc = ("scenario",)) -> InputError:
        return cls(error_items(exc, prefix), 413 if exc.too_large else 422)


def read_scenario(data: Any) -> Scenario:
    """The request's scenario, or :class:`InputError` at ``scenario`` (422, or 413 if too large)."""
    try:
        return parse_scenario(data)
    except ScenarioError as exc:
        raise InputError.from_scenario(exc) from None


def checked(fn: Any, *args: Any) -> Any:
    """``fn(*args)``, a :class:`ScenarioError` it raises turned into :class:`InputError`."""
    try:
        return fn(*args)
    except ScenarioError as exc:
        raise InputError.from_scenario(exc, ()) from None


@dataclass(frozen=True, slots=True)
class Job:
    """A checked request: the parsed scenario, the planner's name and the capped params."""

    scenario: Scenario
    planner: str
    params: dict[str, Any]
    seed: int

    def events(self, term: Termination | None = None, detail: bool = True) -> Any:
        return plan(self.scenario, self.planner, self.params, self.seed, term, detail)


def prepare(body: PlanSettings, settings: Any, max_seconds: float | None = None) -> Job:
    """Parse the scenario, find the planner and check the params against the server's caps."""
    try:
        scenario = parse_scenario(body.scenario)
        cls = get_planner(body.planner)
        params = capped_params(cls, body.params, settings, max_seconds)
        resolve(cls.params, params)
    except ScenarioError as exc:
        raise InputError.from_scenario(exc) from None
    return Job(scenario, cls.name, params, body.seed)


MAX_TREE_EVENTS = 100_000  # events returned with include_tree: bounds the response's memory


def plan_once(job: Job, term: Termination, include_tree: bool = False,
              gate: ComputeGate | None = None) -> dict[str, Any]:
    """Run ``job`` to its end (blocking) and summarise it as a PlanResponse body."""
    try:
        events = job.events(term, detail=include_tree)  # no tree asked: no search to draw
        pulled = gate.gated(events, stop=term.cancel.is_set) if gate else events
        result = collect(iter(pulled), keep=include_tree,
                         max_kept=MAX_TREE_EVENTS)
    except ScenarioError as exc:
        raise InputError.from_scenario(exc) from None
    fin = result.finished
    solution = None
    if result.solution is not None:
        solution = result.solution.to_dict()
        solution.pop("type")
    return {"solved": result.solved, "status": fin.status.value, "reason": fin.reason,
            "stats": fin.stats.to_dict(), "solution": solution,
            "tree": [ev.to_dict() for ev in result.events] if include_tree else None,
            "tree_truncated": result.truncated}


JACKKNIFE = "has its hitch angle beyond the trailer's max_hitch_angle"


def _reason(checker: CollisionChecker, model: RobotModel, pose: list[float],
            index: list[int] | None = None) -> str | None:
    """Why ``pose`` is not free; ``index``: the file's index of each obstacle checked."""
    q = model.normalize(np.array(pose, dtype=np.float64))[None, :]
    hit = checker.first_collision(q)
    if hit is None:
        beyond = getattr(model, "first_beyond", None)  # the trailer's jack-knife limit
        return None if beyond is None or beyond(q) is None else JACKKNIFE
    if hit.obstacle == BOUNDS:
        return "leaves the bounds"
    return f"collides with obstacle {index[hit.obstacle] if index else hit.obstacle}"


def validate(data: Any) -> dict[str, Any]:
    """Check a scenario and compute what the applet draws: free start/goal, C-space obstacles."""
    errors: list[dict[str, Any]] = []
    index = None
    try:
        sc = parse_scenario(data)
    except ScenarioError as exc:
        if exc.too_large:
            raise InputError.from_scenario(exc, ()) from None
        errors = error_items(exc, ())
        rest, index, more = without_bad_obstacles(data, exc)  # the rest is still checked
        errors += more
        if rest is None:
            return {"valid": False, "errors": errors}
        sc = rest
    try:
        model = build_model(sc.robot)
    except ScenarioError as exc:
        errors += error_items(exc, ())
        if sc.robot.pose_dim != 3:
            return {"valid": False, "errors": errors}
        model = Holonomic(np.array(sc.robot.footprint))  # footprint checks still apply
    checker = CollisionChecker(sc.bounds, sc.obstacles, model.place, model.rho)
    out: dict[str, Any] = {}
    for name in ("start", "goal"):
        reason = _reason(checker, model, getattr(sc, name), index)
        out[f"{name}_free"] = reason is None
        out[f"{name}_reason"] = reason
        if reason == JACKKNIFE:  # the words run.py refuses such a pose with
            errors.append({"loc": [name], "msg": f"the hitch angle of the {name} is beyond the "
                                                 "trailer's max_hitch_angle"})
        elif reason is not None:
            errors.append({"loc": [name], "msg": f"the robot's footprint at the {name} {reason}"})
    return {"valid": not errors, "errors": errors, **out,
            "cspace_obstacles": [o.tolist() for o in checker.cspace_obstacles()],
            "bounding_boxes": checker.bounding_boxes().tolist(), "robot_radius": model.rho}
