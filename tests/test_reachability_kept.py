"""The free-space parts of the last scenes are remembered: the same answer, recomputed only when
the scene changes, and only the last KEPT scenes held."""

from __future__ import annotations

import numpy as np

from pathviz import reachability as rc


def wall(x: float) -> np.ndarray:
    return np.array([[x, 0.0], [x + 0.2, 0.0], [x + 0.2, 10.0], [x, 10.0]])


def test_a_scene_seen_again_gets_its_parts_without_recomputing(monkeypatch) -> None:
    built = []
    real = rc._free_space
    monkeypatch.setattr(rc, "_free_space", lambda *a: built.append(a) or real(*a))
    rc._kept.clear()
    first = rc.free_space([0, 0, 10, 10], [wall(4.0)], 0.3)
    again = rc.free_space([0, 0, 10, 10], [wall(4.0).copy()], 0.3)
    assert again is first and len(built) == 1 and len(first) == 2
    moved = rc.free_space([0, 0, 10, 10], [wall(4.5)], 0.3)  # one coordinate changed
    wider = rc.free_space([0, 0, 10, 10], [wall(4.0)], 0.35)  # another disc
    assert len(built) == 3 and moved is not first and wider is not first
    assert rc.reachability([0, 0, 10, 10], [wall(4.0)], np.array(
        [[0.3, 0.3], [-0.3, 0.3], [-0.3, -0.3], [0.3, -0.3]]), (1, 1, 0), (8, 8, 0)).closed


def test_only_the_last_scenes_are_kept() -> None:
    rc._kept.clear()
    for i in range(rc.KEPT + 5):
        rc.free_space([0, 0, 10, 10], [wall(1.0 + 0.1 * i)], 0.3)
    assert len(rc._kept) == rc.KEPT
    # the oldest went first: the first scene is computed anew, a recent one is not
    recent = rc.free_space([0, 0, 10, 10], [wall(1.0 + 0.1 * (rc.KEPT + 4))], 0.3)
    assert recent is rc._kept[next(reversed(rc._kept))]
