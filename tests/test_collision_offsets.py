"""Collision checks in bounds that are not square and do not start at the origin.

The clearance grids are indexed from the bounds' lower-left corner (x from xmin, y from ymin);
with xmin == ymin, as in most scenes, an index taken from the wrong corner goes unnoticed.
"""

import numpy as np
import pytest

from pathviz.collision import CollisionChecker
from pathviz.models.holonomic import Holonomic
from test_collision import FOOTPRINTS, SCENES, reference_hits


def shifted(obstacles, dx, dy):
    return [[[x + dx, y + dy] for x, y in o] for o in obstacles]


@pytest.mark.parametrize("offset", [(0.0, 1.5), (-2.25, -3.7)])
@pytest.mark.parametrize("compiled", [True, False])
def test_offset_bounds_agree_with_brute_force(offset, compiled):
    dx, dy = offset
    bounds = (dx, dy, dx + 10.0, dy + 8.0)
    obstacles = shifted(SCENES["boxes"] + SCENES["u_star"][1:2], dx, dy)
    m = Holonomic(np.array(FOOTPRINTS["ell"], dtype=float))
    c = CollisionChecker(bounds, obstacles, m.place, m.rho, cover=m.cover, compiled=compiled)
    assert c.compiled is compiled
    rng = np.random.default_rng(int(100 * (dx + 7 * dy)) % 1000)
    poses = m.sample_uniform(rng, c.bounds, 4000)
    want = reference_hits(bounds, obstacles, m.place(poses)[0])
    assert 0.1 < np.mean(want == -2) < 0.9          # both free and colliding poses are asked
    assert np.array_equal(c.is_free(poses), want == -2)
    codes = c._hits(poses)
    named = codes >= -1
    assert np.array_equal(codes[named], want[named])
