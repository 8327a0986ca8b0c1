"""PRM's parameters refuse values that leave no roadmap to search."""

from __future__ import annotations

import pytest

from pathviz.params import resolve
from pathviz.planners.prm import PRM
from pathviz.scenario import ScenarioError


@pytest.mark.parametrize("name,value", [("neighbors", 0), ("neighbors", -3), ("samples", 1)])
def test_a_roadmap_without_neighbours_or_samples_is_refused(name, value):
    with pytest.raises(ScenarioError) as err:
        resolve(PRM.params, {name: value})
    assert name in str(err.value) and "at least" in str(err.value)


def test_one_neighbour_and_two_samples_are_enough():
    p = resolve(PRM.params, {"neighbors": 1, "samples": 2})
    assert (p["neighbors"], p["samples"]) == (1, 2)
