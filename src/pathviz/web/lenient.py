"""A scene refused for some of its obstacles, read again without them so the rest is still checked.

Validation reports every problem of a scene at once: a self-intersecting obstacle must not hide that
the start is outside the bounds (a check the scenario model makes only once its fields are good),
or the user fixes one problem only to be told of the next.
"""

from __future__ import annotations

from typing import Any

from pathviz.scenario import Scenario, ScenarioError, parse_scenario

__all__ = ["without_bad_obstacles"]


def _obstacle_indices(exc: ScenarioError) -> set[int] | None:
    """The obstacles ``exc`` refuses; None when it refuses anything else."""
    bad: set[int] = set()
    for e in exc.errors:
        loc = list(e["loc"])
        if len(loc) < 2 or loc[0] != "obstacles" or not isinstance(loc[1], int):
            return None
        bad.add(loc[1])
    return bad


def without_bad_obstacles(data: Any, exc: ScenarioError
                          ) -> tuple[Scenario | None, list[int], list[dict[str, Any]]]:
    """Read ``data`` again without the obstacles ``exc`` refuses.

    Returns the scenario (None when it is refused for more than obstacles), the file's index of
    each obstacle kept, and the errors of the second reading (``[{loc, msg}]``).

    >>> bow_tie = [[0, 0], [1, 1], [1, 0], [0, 1]]
    >>> scene = {"bounds": [0, 0, 10, 10], "obstacles": [bow_tie, [[5, 5], [6, 5], [6, 6]]],
    ...          "robot": {"model": "holonomic", "footprint": [[0.2, 0], [0, 0.2], [-0.2, 0]]},
    ...          "start": [-1, 1, 0], "goal": [9, 9, 0]}
    >>> try:
    ...     parse_scenario(scene)
    ... except ScenarioError as exc:
    ...     sc, kept, more = without_bad_obstacles(scene, exc)
    >>> sc, kept, more
    (None, [1], [{'loc': ['start'], 'msg': 'position is outside the bounds'}])
    """
    bad = _obstacle_indices(exc)
    obstacles = data.get("obstacles") if isinstance(data, dict) else None
    if bad is None or not isinstance(obstacles, list):
        return None, [], []
    kept = [i for i in range(len(obstacles)) if i not in bad]
    try:
        scenario = parse_scenario({**data, "obstacles": [obstacles[i] for i in kept]})
    except ScenarioError as again:
        more = [{"loc": list(e["loc"]), "msg": str(e["msg"])} for e in again.errors]
        return None, kept, [e for e in more if e["loc"][:1] != ["obstacles"]]
    return scenario, kept, []
