"""Nearest-neighbour search: pruned numpy and compiled car searches agree with brute force."""

import numpy as np
import pytest

from pathviz.models import MODELS
from pathviz.neighbors import LinearNeighbors
from pathviz.scenario import RobotSpec

CAR = [[-0.8, -0.9], [3.2, -0.9], [3.2, 0.9], [-0.8, 0.9]]


@pytest.mark.parametrize("name", ["dubins", "reeds_shepp", "holonomic", "diff_drive"])
@pytest.mark.parametrize("into", [False, True])
@pytest.mark.parametrize("compiled", [False, True])
def test_k_nearest_matches_brute_force(name, into, compiled):
    model = MODELS[name](RobotSpec(model=name, footprint=CAR, turning_radius=3.0))
    rng = np.random.default_rng(5)
    pts = model.sample_uniform(rng, np.array([0.0, 0.0, 60.0, 40.0]), 3000)
    if into:
        metric = lambda q, p: model.distance_to(p, q)  # noqa: E731
    else:
        metric = lambda q, p: model.distance(q, p)  # noqa: E731
    search = model.searcher(into) if compiled else None
    nn = LinearNeighbors(3, metric, model.lower_bound, cheap=False, capacity=16, search=search)
    for p in pts:
        nn.add(p)
    for q in model.sample_uniform(rng, np.array([0.0, 0.0, 60.0, 40.0]), 30):
        for k in (1, 7):
            idx, dist = nn.k_nearest(q, k)
            ref = metric(q, pts)
            assert np.allclose(np.sort(ref)[:k], dist, rtol=1e-12, atol=1e-12)
            assert np.allclose(ref[idx], dist, rtol=1e-12, atol=1e-12)
            if k == 1:  # the one-nearest query of every tree step: the same answer
                assert nn.nearest(q) == (int(idx[0]), float(dist[0]))
