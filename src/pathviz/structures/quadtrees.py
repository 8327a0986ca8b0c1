"""A region quadtree over the scene's bounds (seed 2.2, "rozdělení do stromu").

The whole scene is the root cell. A cell holding more than ``max_objects`` obstacles (those whose
polygon meets it) is split into four of half the side, down to ``max_depth``; an obstacle meeting
several cells is held by each. A query box descends into every cell it meets and collects the
obstacles of the leaves it reaches. Samet 1984; Ericson 2005, 7.3.
"""

from __future__ import annotations

import numpy as np
import shapely
from numpy.typing import NDArray

from pathviz.structures.cells import MAX_CELLS, Cells, TooManyCells, Visit, polygons_of

__all__ = ["quadtree", "MAX_DEPTH"]

MAX_DEPTH = 10


def _children(b: NDArray[np.float64]) -> NDArray[np.float64]:
    mx, my = (b[0] + b[2]) / 2, (b[1] + b[3]) / 2
    return np.array([[b[0], b[1], mx, my], [mx, b[1], b[2], my],
                     [b[0], my, mx, b[3]], [mx, my, b[2], b[3]]])


def quadtree(bounds: NDArray[np.float64], obstacles: list[NDArray[np.float64]],
             max_objects: int, max_depth: int) -> Cells:
    """Split cells holding more than ``max_objects`` obstacles, at most ``max_depth`` times.

    Cell 0 is the root; every inner cell's four children follow it in the list in the order
    lower-left, lower-right, upper-left, upper-right (``children`` gives their indices).

    Examples
    --------
    >>> tri = lambda x, y: np.array([[x, y], [x + 0.5, y], [x, y + 0.5]])
    >>> q = quadtree(np.array([0, 0, 4, 4.0]), [tri(0.2, 0.2), tri(3, 3), tri(3.2, 0.4)], 1, 3)
    >>> leaves = np.flatnonzero(q.leaf)
    >>> [int(q.level[i]) for i in leaves], [q.members[i].tolist() for i in leaves]
    ([1, 1, 1, 1], [[0], [2], [], [1]])
    """
    bounds = np.asarray(bounds, dtype=np.float64)
    polys = polygons_of(obstacles)
    boxes: list[NDArray[np.float64]] = [bounds]
    depth, members, kids = [0], [np.arange(len(polys), dtype=np.int64)], [-1]
    root = shapely.box(*bounds)
    members[0] = members[0][shapely.intersects(polys, root)] if len(polys) else members[0]
    todo = [0]
    while todo:
        i = todo.pop()
        if len(members[i]) <= max_objects or depth[i] >= max_depth:
            continue
        if len(boxes) + 4 > MAX_CELLS:
            raise TooManyCells(f"more than {MAX_CELLS} cells: a higher split threshold or a "
                               "smaller depth")
        kids[i] = len(boxes)
        for cb in _children(boxes[i]):
            held = members[i][shapely.intersects(polys[members[i]], shapely.box(*cb))]
            boxes.append(cb)
            depth.append(depth[i] + 1)
            members.append(held)
            kids.append(-1)
            todo.append(len(boxes) - 1)
    box_arr = np.array(boxes, dtype=np.float64)
    child = np.array(kids, dtype=np.int64)
    leaf = child < 0
    held_by = tuple(m if leaf[i] else np.zeros(0, dtype=np.int64) for i, m in enumerate(members))

    rows, first = box_arr.tolist(), child.tolist()
    held = [m.tolist() for m in held_by]
    depths = np.asarray(depth, dtype=np.int64)

    def query(box: NDArray[np.float64]) -> Visit:
        qx0, qy0, qx1, qy1 = (float(v) for v in box)
        reached: list[int] = []
        cand: set[int] = set()
        stack = [0]
        while stack:
            i = stack.pop()
            b = rows[i]
            if not (b[0] <= qx1 and qx0 <= b[2] and b[1] <= qy1 and qy0 <= b[3]):
                continue
            if first[i] < 0:
                reached.append(i)
                cand.update(held[i])
            else:
                stack.extend(range(first[i], first[i] + 4))
        cells = np.array(sorted(reached), dtype=np.int64)
        return Visit(box_arr[cells].reshape(-1, 4), depths[cells],
                     np.array(sorted(cand), dtype=np.int64))

    return Cells("quadtree", box_arr, np.array(depth, dtype=np.int64), leaf, held_by, query)
