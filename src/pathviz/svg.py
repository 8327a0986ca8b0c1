"""A self-contained SVG picture of a scenario, the planner's tree or roadmap, and the path."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from xml.sax.saxutils import escape

import numpy as np
from numpy.typing import NDArray

from pathviz.events import (
    EdgeAdded,
    EdgeRejected,
    Event,
    NodeAdded,
    Rewired,
    SolutionFound,
    TreeId,
)
from pathviz.geometry.se2 import transform_points
from pathviz.scenario import Scenario
from pathviz.steering.base import LocalPath

__all__ = ["render_svg"]

# Okabe-Ito colours (safe for colour-blind readers).
TREE_COLOURS = {TreeId.START: "#0072B2", TreeId.GOAL: "#E69F00", TreeId.ROADMAP: "#009E73"}
PATH, REJECT, START, GOAL = "#D55E00", "#CC79A7", "#0072B2", "#E69F00"


Place = Callable[[NDArray[np.float64]], list[NDArray[np.float64]]]
"""World outlines of every body at each pose: (N, M, 2) arrays, one per body."""

def _poly(pts: NDArray[np.float64], **attrs: str) -> str:
    p = " ".join(f"{x:.3f},{y:.3f}" for x, y in pts)
    a = " ".join(f'{k.replace("_", "-")}="{v}"' for k, v in attrs.items())
    return f'<polyline points="{p}" {a}/>'


def _path(path: LocalPath, colour: str, width: float, step: float) -> list[str]:
    out = []
    for direction, pts in path.pieces(step):
        dash = {} if direction > 0 else {"stroke_dasharray": f"{3 * width:.3f},{2 * width:.3f}"}
        out.append(_poly(pts, fill="none", stroke=colour, stroke_width=f"{width:.3f}", **dash))
    return out


def _cusps(paths: Iterable[LocalPath]) -> NDArray[np.float64]:
    """Where the driving direction changes, within a local path or where two meet (a turn on
    the spot has no driving direction: it neither makes nor breaks a cusp)."""
    pts = []
    pieces = [(d, p) for path in paths
              for seg, (d, p) in zip(path.segments, path.pieces(1e9), strict=True)
              if seg.length > 0]
    for (d0, p0), (d1, _) in zip(pieces, pieces[1:], strict=False):
        if d0 != d1:
            pts.append(p0[-1])
    return np.array(pts).reshape(-1, 2)


def render_svg(scenario: Scenario, events: Iterable[Event], footprints: list[NDArray[np.float64]],
               cspace: list[NDArray[np.float64]] | None = None, width_px: int = 900,
               place: Place | None = None) -> str:
    """The scene (y up), every tree or roadmap edge, rejected motions, and the solution on top.

    Reverse driving is dashed; cusps are marked with rings. ``place`` puts every body at a pose
    (the model's own: a trailer's body sits behind the hitch at its angle); without it each
    footprint is placed rigidly at the pose.
    """
    xmin, ymin, xmax, ymax = scenario.bounds
    w, h = xmax - xmin, ymax - ymin
    u = max(w, h) / 300.0  # one "pixel" in metres at the default size
    step = max(w, h) / 400.0
    height_px = int(width_px * h / w)
    body: list[str] = [f'<rect x="{xmin}" y="{ymin}" width="{w}" height="{h}" fill="#ffffff" '
                       f'stroke="#333" stroke-width="{2 * u:.3f}"/>']
    for poly in cspace or []:
        closed = np.vstack([poly, poly[:1]])
        body.append(_poly(closed, fill="#f0e0a0", fill_opacity="0.5", stroke="none"))
    for obstacle in scenario.obstacles:
        pts = " ".join(f"{x},{y}" for x, y in obstacle)
        body.append(f'<polygon points="{pts}" fill="#555" stroke="#222" stroke-width="{u:.3f}"/>')
    solution: SolutionFound | None = None
    # The tree as it ends: a rewired node's edge replaces the one it had (RRT*).
    edges: dict[tuple[int, int], tuple[LocalPath, TreeId]] = {}
    for ev in events:
        if isinstance(ev, NodeAdded) and ev.path is not None:
            edges[int(ev.tree), ev.id] = (ev.path, ev.tree)
        elif isinstance(ev, Rewired):
            edges[int(ev.tree), ev.id] = (ev.path, ev.tree)
        elif isinstance(ev, EdgeAdded):
            edges[int(ev.tree), -1 - len(edges)] = (ev.path, ev.tree)
        elif isinstance(ev, EdgeRejected):
            body.append(f'<circle cx="{ev.where[0]:.3f}" cy="{ev.where[1]:.3f}" r="{1.5 * u:.3f}" '
                        f'fill="{REJECT}" fill-opacity="0.6"/>')
        elif isinstance(ev, SolutionFound):
            solution = ev
    for path, tree in edges.values():
        body += _path(path, TREE_COLOURS[tree], u, step)
    reach = max(float(np.max(np.abs(fp))) for fp in footprints) * 1.3
    def rigid(poses: NDArray[np.float64]) -> list[NDArray[np.float64]]:
        return [transform_points(poses, fp) for fp in footprints]

    for pose, colour in ((scenario.start, START), (scenario.goal, GOAL)):
        for placed in (place or rigid)(np.array([pose], dtype=float)):
            pts = placed[0]
            body.append(_poly(np.vstack([pts, pts[:1]]), fill=colour, fill_opacity="0.35",
                              stroke=colour, stroke_width=f"{1.5 * u:.3f}"))
        tip = (pose[0] + reach * np.cos(pose[2]), pose[1] + reach * np.sin(pose[2]))
        body.append(_poly(np.array([pose[:2], tip]), fill="none", stroke=colour,
                          stroke_width=f"{2 * u:.3f}"))  # heading
        body.append(f'<circle cx="{tip[0]:.3f}" cy="{tip[1]:.3f}" r="{2.5 * u:.3f}" '
                    f'fill="{colour}"/>')
    if solution is not None:
        for p in solution.paths:
            body += _path(p, PATH, 3 * u, step)
        for c in _cusps(solution.paths):
            body.append(f'<circle cx="{c[0]:.3f}" cy="{c[1]:.3f}" r="{5 * u:.3f}" fill="none" '
                        f'stroke="#000" stroke-width="{1.5 * u:.3f}"/>')
    title = escape(f"{scenario.name}: {scenario.description}")
    px = w / width_px  # metres per pixel
    strip = _LEGEND_PX * px
    return (f'<svg xmlns="http://www.w3.org/2000/svg" width="{width_px + _LEGEND_PX}" '
            f'height="{height_px}" viewBox="{xmin} {-ymax} {w + strip} {h}">\n'
            f'<title>{title}</title>\n<g transform="scale(1,-1)">\n' + "\n".join(body)
            + "\n</g>\n" + _legend(xmax, -ymax, px) + "</svg>\n")


_LEGEND_PX = 120


def _legend(x: float, y: float, u: float) -> str:
    """Key in a strip right of the scene, ``u`` metres per pixel (outside the flipped group, so
    the text reads upright)."""
    rows = [(TREE_COLOURS[TreeId.START], "start tree", ""), (TREE_COLOURS[TreeId.GOAL],
            "goal tree", ""), (TREE_COLOURS[TreeId.ROADMAP], "roadmap", ""),
            (PATH, "path", ""), (PATH, "reverse", f"{9 * u:.3f},{6 * u:.3f}")]
    size, out = 12 * u, [f'<rect x="{x:.3f}" y="{y:.3f}" width="{_LEGEND_PX * u:.3f}" '
                         f'height="100%" fill="#fff"/>']
    for i, (colour, label, dash) in enumerate(rows):
        yy = y + (14 + 16 * i) * u
        dashes = f' stroke-dasharray="{dash}"' if dash else ""
        out.append(f'<line x1="{x + 8 * u:.3f}" y1="{yy:.3f}" x2="{x + 26 * u:.3f}" '
                   f'y2="{yy:.3f}" stroke="{colour}" stroke-width="{3 * u:.3f}"{dashes}/>')  # noqa: E501
        out.append(f'<text x="{x + 30 * u:.3f}" y="{yy + 3 * u:.3f}" font-size="{size:.3f}" '
                   f'font-family="sans-serif">{label}</text>')
    yy = y + (14 + 16 * len(rows)) * u
    out.append(f'<circle cx="{x + 17 * u:.3f}" cy="{yy:.3f}" r="{4 * u:.3f}" fill="none" '
               f'stroke="#000" stroke-width="{1.5 * u:.3f}"/>')
    out.append(f'<text x="{x + 30 * u:.3f}" y="{yy + 3 * u:.3f}" font-size="{size:.3f}" '
               f'font-family="sans-serif">cusp</text>')
    return "\n".join(out) + "\n"
