"""The poses a run checked, as its events tell them: what the narrow-phase counts replay."""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
from numpy.typing import NDArray

from pathviz.events import EdgeRejected, Event, NodeAdded, SolutionFound

__all__ = ["checked_poses", "thinned"]


def checked_poses(events: Iterable[Event], dim: int) -> NDArray[np.float64]:
    """(N, dim) poses: every node's (checked free when added), every rejected motion's first
    colliding pose, and the solution's poses (sampled at the collision resolution), in order.

    The motions' other samples are not in the events; these are the poses a run's events show.
    """
    rows: list[NDArray[np.float64]] = []
    for ev in events:
        if isinstance(ev, NodeAdded):
            rows.append(np.asarray(ev.pose, dtype=np.float64).reshape(1, -1))
        elif isinstance(ev, EdgeRejected) and ev.where is not None:
            rows.append(np.asarray(ev.where, dtype=np.float64).reshape(1, -1))
        elif isinstance(ev, SolutionFound):
            rows.append(np.asarray(ev.poses, dtype=np.float64).reshape(-1, dim))
    return np.vstack(rows)[:, :dim] if rows else np.zeros((0, dim))


def thinned(poses: NDArray[np.float64], most: int) -> NDArray[np.float64]:
    """At most ``most`` of ``poses``, evenly spread over them (as the applet thins them).

    >>> thinned(np.arange(10.0).reshape(-1, 1), 4).ravel().tolist()
    [0.0, 2.0, 5.0, 7.0]
    """
    n = poses.shape[0]
    if n <= most:
        return poses
    return poses[np.floor(np.arange(most) * (n / most)).astype(np.int64)]
