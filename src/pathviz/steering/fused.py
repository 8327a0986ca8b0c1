"""One tree-extension step of a Dubins or Reeds-Shepp car, from one compiled call.

:meth:`CarStep.checked` returns what ``steer`` then ``prefix`` (or ``suffix``) then ``sample``
then the collision check return, from :func:`pathviz._motion.step_first_hit` (the compiled
``car_motion`` of :mod:`pathviz.steering._fused` and the collision kernel): the
:class:`~pathviz.steering.base.LocalPath` (with its segment starts already in place), its
sampled poses and the first hit. Where the
kernel cannot decide bit for bit what the Python code would (a heading miss at the edge of
``reaches_end``'s tolerance) it answers :data:`UNDECIDED` and the caller takes the Python route.
"""

from __future__ import annotations

import math
from functools import cache
from typing import Any

import numpy as np
from numpy.typing import NDArray

from pathviz._collide import BOUNDS
from pathviz.steering._dubins_words import WORDS
from pathviz.steering._fused import DUBINS, NO_PATH, OK, REEDS_SHEPP, UNSURE
from pathviz.steering._rs_words import PATTERNS, SIGNS
from pathviz.steering.base import Kind, LocalPath, Segment

__all__ = ["CarStep", "UNDECIDED", "step_for"]

UNDECIDED = object()
"""What :meth:`CarStep.step` returns when the Python route must decide."""
_KINDS = (Kind.LEFT, Kind.RIGHT, Kind.STRAIGHT)
_MODELS = {"dubins": DUBINS, "reeds_shepp": REEDS_SHEPP}
_SWAP = {"L": "R", "R": "L", "S": "S"}

Step = tuple[LocalPath, bool, NDArray[np.float64]]


@cache
def _rs_word(code: int, v_pos: bool) -> str:
    """The Reeds-Shepp word of ``code`` as ``reeds_shepp_path`` spells it."""
    base, mirrored, flipped = code >> 2, (code >> 1) & 1, code & 1
    out = []
    for (letter, _), sign in zip(PATTERNS[base], SIGNS[base], strict=True):
        if sign == 0:
            sign = 1 if v_pos else -1
        if flipped:
            sign = -sign
        out.append((_SWAP[letter] if mirrored else letter) + ("+" if sign > 0 else "-"))
    return "".join(out)


class CarStep:
    """Steer, cut, sample and check in one compiled call for one car model (``model`` a
    :data:`~pathviz.steering._fused.DUBINS` or ``REEDS_SHEPP`` code)."""

    def __init__(self, model: int, radius: float, resolution: float, rho: float) -> None:
        self.model = model
        self.r = float(radius)
        self.resolution = float(resolution)
        self.rho = float(rho)
        self._hit: Any = None

    def checked(self, a: NDArray[np.float64], b: NDArray[np.float64], limit: float,
                keep_start: bool, first: int, whole: bool, kernel: tuple[Any, ...],
                hit_path: bool = True) -> tuple[Step, int, int] | None | Any:
        """The step from ``a`` to ``b`` (None where steering gives none), cut to its first
        ``limit`` of cost (``keep_start``) or its last: its path, whether it was not cut and its
        samples; with the collision kernel's first hit on the poses to check (its index from
        ``first``, and its code), in one compiled call (:func:`pathviz._motion.step_first_hit`;
        ``kernel`` is the checker's arguments). Without ``hit_path`` the step of a motion that
        hits something has None for its path (not built).

        ``a`` and ``b`` are contiguous (3,) float arrays (a tree's rows, a sample), passed as
        they are: this is the tree planners' inner loop, and a conversion costs a microsecond."""
        if self._hit is None:
            from pathviz._motion import step_first_hit  # not at import: _motion needs steering

            self._hit = step_first_hit
        got = self._hit(self.model, a, b, self.r, limit, keep_start, self.resolution, self.rho,
                        first, whole, *kernel)
        if not hit_path and got[11] >= BOUNDS and got[0] == OK:  # an obstacle or the bounds
            return (None, got[3], got[9]), got[10], got[11]
        step = self.step(*got[:10])
        return step if step is None or step is UNDECIDED else (step, got[10], got[11])

    def step(self, status: int, code: int, v_pos: bool, reached: bool, segs: NDArray[np.float64],
             _k: int, start: NDArray[np.float64], end: NDArray[np.float64],
             starts: NDArray[np.float64], poses: NDArray[np.float64]) -> Step | None | Any:
        """The step ``car_motion``'s answer describes (None: no path; :data:`UNDECIDED`:
        the Python route decides)."""
        if status == UNSURE:
            return UNDECIDED
        if status == NO_PATH:
            return None
        word = WORDS[code] if self.model == DUBINS else _rs_word(code, bool(v_pos))
        parts = tuple([Segment(_KINDS[int(k)], length, int(d), turn)
                       for k, length, d, turn in segs.tolist()])
        path = LocalPath(start, end, parts, 0.0, self.r, word)
        object.__setattr__(path, "_cache", starts)
        return path, bool(reached), poses


def step_for(model: Any, resolution: float) -> CarStep | None:
    """The compiled step of ``model`` when it is a plain Dubins or Reeds-Shepp car, else None."""
    code = _MODELS.get(getattr(model, "name", ""))
    radius = getattr(model, "r", None)
    if code is None or radius is None or not math.isfinite(radius):
        return None
    return CarStep(code, radius, resolution, model.rho)
