"""Every Dubins and Reeds-Shepp word between two poses, not only the shortest (for teaching).

:func:`~pathviz.steering.dubins.dubins_path` and
:func:`~pathviz.steering.reeds_shepp.reeds_shepp_path` keep only the shortest word and skip the
others as early as they can. Here each word is solved on its own, in closed form, so a lesson can
show all six Dubins words and all 48 Reeds-Shepp words with their lengths. The formulas are those
of Reeds and Shepp (1990), section 8 (8.1-8.11), in the goal frame scaled to radius 1
(:mod:`pathviz.steering._rs_formulas`); the other
words follow by the paper's symmetries: *time flip* (goal (-x, y, -phi), every length negated),
*reflection* (goal (x, -y, -phi), L and R swapped) and *backwards* (goal (x cos phi + y sin phi, x
sin phi - y cos phi, phi), segments reversed). A word's name spells each segment's letter and
driving direction, as the library's paths do (``"L+R-L+"``); Dubins words are plain letters
(``"LSR"``). Each word keeps the shortest of its solutions; a word with none is infeasible for this
pose pair, and so is one whose segments would not arrive at the goal
(:meth:`~pathviz.steering.base.LocalPath.reaches_end`, at radii floating point cannot hold).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from pathviz.steering._jit import as_pose, check_radius, local_goal
from pathviz.steering._rs_formulas import BASES, Values, polar, pos_wrap
from pathviz.steering.base import Kind, LocalPath, Segment, arc, reaching, straight

__all__ = ["Word", "DUBINS_FAMILIES", "RS_FAMILIES", "dubins_words", "reeds_shepp_words"]

DUBINS_FAMILIES = ("CSC", "CCC")
RS_FAMILIES = ("C|C|C", "CC|C", "C|CC", "CSC", "CC_b|C_bC", "C|C_bC_b|C", "C|C_pi/2SC",
               "CSC_pi/2|C", "C|C_pi/2SC_pi/2|C")
"""The nine groups of Reeds and Shepp (1990) as the seed lists them (3.3.2)."""

_DROP = 1e-14
_SWAP = {"L": "R", "R": "L", "S": "S"}


@dataclass(frozen=True, slots=True)
class Word:
    """One word: its ``name``, ``family`` and shortest ``path`` (None: no path of this word)."""

    name: str
    family: str
    path: LocalPath | None

    @property
    def length(self) -> float:
        return math.inf if self.path is None else self.path.length

    @property
    def cusps(self) -> int:
        return 0 if self.path is None else self.path.cusps


def _ccc_family(signs: tuple[int, ...]) -> str:
    a, b, c = signs
    if a != b and b != c:
        return "C|C|C"
    return "C|CC" if a != b else "CC|C"


def _variants() -> Iterator[tuple[int, bool, bool, bool, str, tuple[int, ...], str]]:
    """Every (base, backwards, flipped, reflected) with its letters, directions and family."""
    for k, (_, letters, signs, family, backwards) in enumerate(BASES):
        for back in (False, True) if backwards else (False,):
            for flip in (False, True):
                for mirror in (False, True):
                    word = "".join(_SWAP[c] for c in letters) if mirror else letters
                    dirs = tuple(-s for s in signs) if flip else signs
                    if back:
                        word, dirs = word[::-1], dirs[::-1]
                    fam = "CSC_pi/2|C" if back and family == "C|C_pi/2SC" else family
                    yield k, back, flip, mirror, word, dirs, fam


def _name(letters: str, dirs: tuple[int, ...]) -> str:
    return "".join(c + ("+" if d > 0 else "-") for c, d in zip(letters, dirs, strict=True))


def _rs_catalogue() -> tuple[tuple[str, str], ...]:
    """The 48 word names with their families, grouped by family in the seed's order."""
    names: dict[str, str] = {}
    for _, _, _, _, letters, dirs, family in _variants():
        options = [dirs] if 0 not in dirs else [
            tuple(1 if d == 0 else d for d in dirs), tuple(-1 if d == 0 else d for d in dirs)]
        for ds in options:
            fam = family or _ccc_family(ds)
            names.setdefault(_name(letters, ds), fam)
    order = {f: i for i, f in enumerate(RS_FAMILIES)}
    return tuple(sorted(names.items(), key=lambda kv: order[kv[1]]))


RS_NAMES = _rs_catalogue()


def _segments(letters: str, values: Values, dirs: tuple[int, ...], r: float) -> list[Segment]:
    out: list[Segment] = []
    for c, val, d in zip(letters, values, dirs, strict=True):
        length = abs(val) * r
        if abs(val) <= _DROP:
            continue
        direction = 1 if val > 0 else -1 if val < 0 else d
        if c == "S":
            out.append(straight(length, direction))
        else:
            out.append(arc(Kind.LEFT if c == "L" else Kind.RIGHT, length, direction, r))
    return out


def _frame(q0: ArrayLike, q1: ArrayLike, radius: float
           ) -> tuple[float, np.ndarray, np.ndarray, tuple[float, float, float]]:
    r = check_radius(radius)
    start, goal = as_pose(q0), as_pose(q1)
    local = local_goal(start[0], start[1], math.cos(start[2]), math.sin(start[2]), start[2],
                       goal[0], goal[1], goal[2], 1.0 / r)
    end = goal.copy()
    end[2] = (end[2] + math.pi) % (2 * math.pi) - math.pi
    return r, start, end, local


def reeds_shepp_words(q0: ArrayLike, q1: ArrayLike, radius: float) -> list[Word]:
    """All 48 Reeds-Shepp words from ``q0`` to ``q1``, grouped by family (:data:`RS_FAMILIES`).

    Examples
    --------
    >>> words = reeds_shepp_words([0, 0, 0], [1, 2, 3], 1.0)
    >>> best = min(words, key=lambda w: w.length)
    >>> len(words), best.name, best.family, round(best.length, 9), best.cusps
    (48, 'L+S+L+R-', 'CSC_pi/2|C', 3.293954012, 1)
    """
    r, start, end, (x, y, phi) = _frame(q0, q1, radius)
    best: dict[str, LocalPath] = {}
    xb, yb = x * math.cos(phi) + y * math.sin(phi), x * math.sin(phi) - y * math.cos(phi)
    for k, back, flip, mirror, letters, dirs, _ in _variants():
        gx, gy = (xb, yb) if back else (x, y)
        gp = -phi if flip != mirror else phi
        vals = BASES[k][0](-gx if flip else gx, -gy if mirror else gy, gp)
        if vals is None:
            continue
        if flip:
            vals = tuple(-v for v in vals)
        if back:
            vals = vals[::-1]
        signed = tuple(d if d != 0 else (1 if vals[i] >= 0 else -1) for i, d in enumerate(dirs))
        name = _name(letters, signed)
        segs = _segments(letters, vals, signed, r)
        path = reaching(LocalPath(start, end, tuple(segs), radius=r, word=name))
        if path is not None and (name not in best or path.length < best[name].length):
            best[name] = path
    return [Word(name, fam, best.get(name)) for name, fam in RS_NAMES]


def _dubins_left(x: float, y: float, phi: float) -> dict[str, Values]:
    """The left-first Dubins words LSL, LSR, LRL in the goal frame (radius 1), when feasible."""
    s, c = math.sin(phi), math.cos(phi)
    out: dict[str, Values] = {}
    rho_a, th_a = polar(x - s, y - 1 + c)
    t = pos_wrap(th_a)
    out["LSL"] = (t, rho_a, pos_wrap(phi - t))
    rho_b, th_b = polar(x + s, y - 1 - c)
    if rho_b >= 2:
        u = math.sqrt(max(0.0, rho_b * rho_b - 4))
        t = pos_wrap(th_b + math.atan2(2, u))
        out["LSR"] = (t, u, pos_wrap(t - phi))
    if rho_a <= 4:
        half = math.asin(rho_a / 4)
        tries = []
        for u in (2 * half, 2 * math.pi - 2 * half):
            t = pos_wrap(th_a + u / 2)
            tries.append((t, u, pos_wrap(phi - t + u)))
        out["LRL"] = min(tries, key=sum)
    return out


def dubins_words(q0: ArrayLike, q1: ArrayLike, radius: float) -> list[Word]:
    """The six Dubins words from ``q0`` to ``q1`` (LSL, RSR, LSR, RSL, LRL, RLR), driven forwards.

    Examples
    --------
    >>> [(w.name, round(w.length, 6)) for w in dubins_words([0, 0, 0], [4, 0, 0], 1.0)][:2]
    [('LSL', 4.0), ('RSR', 4.0)]
    """
    r, start, end, (x, y, phi) = _frame(q0, q1, radius)
    found = _dubins_left(x, y, phi)
    mirrored = {"".join(_SWAP[ch] for ch in k): v for k, v in _dubins_left(x, -y, -phi).items()}
    found.update(mirrored)
    out = []
    for name in ("LSL", "RSR", "LSR", "RSL", "LRL", "RLR"):
        vals = found.get(name)
        path = None
        if vals is not None:
            path = reaching(LocalPath(start, end, tuple(_segments(name, vals, (1, 1, 1), r)),
                                      radius=r, word=name))
        out.append(Word(name, "CCC" if name[1] != "S" else "CSC", path))
    return out
