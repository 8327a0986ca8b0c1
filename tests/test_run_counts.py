"""A run's collision-check count is the planner's own: the set-up's start and goal checks are
not in it."""

from __future__ import annotations

from helpers import box, scene
from pathviz.run import collect, run_setup, setup


def test_the_count_starts_at_zero_after_the_start_and_goal_are_checked():
    s = setup(scene([box(4, 0, 5, 6)]), "rrt", {"max_nodes": 50, "range": 1.0}, seed=2)
    assert s.space.checks == 0                     # two poses were checked, none counted
    fin = collect(run_setup(s)).finished
    assert fin.stats.collision_checks == s.space.checks > 0
