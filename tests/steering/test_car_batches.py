"""Batch distances of both car models: equal to single paths, split across threads, zero to self."""

from __future__ import annotations

import numpy as np
import pytest

from car_cases import pose_pairs
from pathviz.steering.dubins import dubins_distance, dubins_path
from pathviz.steering.reeds_shepp import reeds_shepp_distance, reeds_shepp_path

CARS = {"dubins": (dubins_distance, dubins_path), "reeds_shepp": (reeds_shepp_distance,
                                                                  reeds_shepp_path)}


@pytest.mark.parametrize("car", sorted(CARS))
def test_batch_matches_single_path(car: str) -> None:
    distance, path = CARS[car]
    rng = np.random.default_rng(8)
    q0, q1 = pose_pairs(rng, 0.8, 400)
    for start in q0[:5]:
        batch = distance(start, q1, 0.8)
        single = [path(start, g, 0.8).length for g in q1[::7]]
        np.testing.assert_allclose(batch[::7], single, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("car", sorted(CARS))
def test_large_batches_split_across_threads_agree(car: str) -> None:
    distance, _ = CARS[car]
    rng = np.random.default_rng(9)
    q = np.column_stack([rng.uniform(-20, 20, (9000, 2)), rng.uniform(-4, 4, 9000)])
    whole = distance(q[0], q, 0.8)  # above the size where batches are split
    parts = [distance(q[0], q[i : i + 3000], 0.8) for i in range(0, 9000, 3000)]
    np.testing.assert_array_equal(whole, np.concatenate(parts))


@pytest.mark.parametrize("car", sorted(CARS))
def test_distance_to_itself_is_zero(car: str) -> None:
    distance, path = CARS[car]
    rng = np.random.default_rng(4)
    q = np.column_stack([rng.uniform(-50, 50, (500, 2)), rng.uniform(-20, 20, 500)])
    for p in q[:50]:
        assert distance(p, p[None], 0.7)[0] == 0.0
        assert path(p, p, 0.7).segments == ()
    for p in q:
        shifted = p + [0.0, 0.0, 2 * np.pi]
        assert distance(p, shifted[None], 0.7)[0] <= 1e-12
