"""The cache of built collision set-ups: keys, hits, misses, LRU eviction by bytes, and that a
cached set-up plans exactly as a fresh one, through the library, the CLI and REST alike."""

from __future__ import annotations

import json

import numpy as np
import pytest

from pathviz.cli import main
from pathviz.collision import CollisionChecker
from pathviz.collision_setup import CollisionSetup
from pathviz.models.holonomic import Holonomic
from pathviz.run import collect, plan, warm_up
from pathviz.scenario import load_example
from pathviz.setup_cache import SETUP_CACHE, SetupCache

SQUARE = np.array([[-0.3, -0.3], [0.3, -0.3], [0.3, 0.3], [-0.3, 0.3]])
BLOCK = [[[4.0, 4.0], [6.0, 4.0], [6.0, 6.0], [4.0, 6.0]]]


def checker(cache, obstacles=BLOCK, bounds=(0, 0, 10, 10), footprint=SQUARE, **kw):
    m = Holonomic(np.asarray(footprint, dtype=float))
    return CollisionChecker(bounds, obstacles, m.place, m.rho, cover=m.cover, cache=cache, **kw)


def test_the_same_scene_hits_and_shares_one_setup():
    cache = SetupCache()
    a, b = checker(cache), checker(cache)
    s = cache.stats()
    assert (s.misses, s.hits, s.entries) == (1, 1, 1)
    assert a.setup is b.setup and isinstance(a.setup, CollisionSetup)
    assert s.nbytes == a.setup.nbytes > a.safe.nbytes + a.doomed.nbytes


@pytest.mark.parametrize("change", [
    {"obstacles": [[[4.0, 4.0], [6.0, 4.0], [6.0, 6.0], [4.0, 6.001]]]},  # one vertex moved
    {"obstacles": [[[6.0, 4.0], [6.0, 6.0], [4.0, 6.0], [4.0, 4.0]]]},  # same square, other start
    {"obstacles": []},
    {"bounds": (0, 0, 10, 11)},
    {"footprint": SQUARE * 1.01},
    {"compiled": False},
    {"cell": 0.05},
])
def test_any_change_of_geometry_robot_or_grid_misses(change):
    cache = SetupCache()
    first = checker(cache)
    other = checker(cache, **change)
    assert cache.stats().misses == 2 and other.setup is not first.setup


def test_negative_zero_is_the_same_coordinate():
    cache = SetupCache()
    checker(cache, obstacles=[[[0.0, 4.0], [2.0, 4.0], [1.0, 6.0]]])
    checker(cache, obstacles=[[[-0.0, 4.0], [2.0, 4.0], [1.0, 6.0]]])
    assert cache.stats().hits == 1


def test_least_recently_used_goes_first_when_the_bytes_run_out():
    size = checker(SetupCache()).setup.nbytes
    cache = SetupCache(limit=int(2.5 * size))
    scenes = [[[[x, 4.0], [x + 1, 4.0], [x + 1, 5.0], [x, 5.0]]] for x in (1.0, 3.0, 5.0)]
    checker(cache, obstacles=scenes[0])
    checker(cache, obstacles=scenes[1])
    checker(cache, obstacles=scenes[0])  # now scenes[1] is the least recently used
    checker(cache, obstacles=scenes[2])  # three do not fit: scenes[1] goes
    s = cache.stats()
    assert (s.entries, s.evictions, s.hits, s.misses) == (2, 1, 1, 3)
    assert s.nbytes <= s.limit
    checker(cache, obstacles=scenes[0])
    assert cache.stats().hits == 2  # kept
    checker(cache, obstacles=scenes[1])
    assert cache.stats().misses == 4  # was evicted, built again


def test_a_setup_larger_than_the_limit_is_built_but_not_kept():
    cache = SetupCache(limit=0)
    a, b = checker(cache), checker(cache)
    s = cache.stats()
    assert a.compiled and (s.entries, s.nbytes, s.misses, s.hits) == (0, 0, 2, 0)
    assert a.setup is not b.setup


def test_clear_empties_the_cache():
    cache = SetupCache()
    checker(cache)
    cache.clear()
    checker(cache)
    assert cache.stats().misses == 2 and cache.stats().entries == 1


def test_checks_are_counted_per_checker_not_per_setup():
    cache = SetupCache()
    a, b = checker(cache), checker(cache)
    a.is_free(np.zeros((5, 3)) + [1.0, 1.0, 0.0])
    assert (a.checks, b.checks) == (5, 0)


@pytest.mark.parametrize("name", ["maze_holonomic", "open_reeds_shepp"])
def test_a_cached_setup_plans_exactly_as_a_fresh_one(name):
    sc = load_example(name)

    def run():
        r = collect(plan(sc, "rrt-connect", {"max_nodes": 400}, seed=3), keep=True)
        return [e.to_dict() for e in r.events if type(e).__name__ != "Finished"], r.finished

    warm_up([sc.robot.model])  # its tiny scenes go through the cache too
    SETUP_CACHE.clear()
    before = SETUP_CACHE.stats()
    fresh, fin_fresh = run()
    cached, fin_cached = run()
    after = SETUP_CACHE.stats()
    assert after.misses == before.misses + 1 and after.hits == before.hits + 1
    assert fresh == cached
    assert fin_fresh.status == fin_cached.status
    assert fin_fresh.stats.collision_checks == fin_cached.stats.collision_checks


def test_the_cli_and_the_library_share_the_cache(capsys):
    warm_up(["holonomic"])
    SETUP_CACHE.clear()
    hits = SETUP_CACHE.stats().hits
    assert main(["plan", "open_holonomic", "--seed", "2", "--json"]) == 0
    first = json.loads(capsys.readouterr().out)
    collect(plan(load_example("open_holonomic"), "rrt-connect", seed=2))
    assert main(["plan", "open_holonomic", "--seed", "2", "--json"]) == 0
    again = json.loads(capsys.readouterr().out)
    assert SETUP_CACHE.stats().hits >= hits + 2
    assert first["solution"] == again["solution"]


def test_threads_asking_at_once_get_equal_setups_and_one_entry():
    from concurrent.futures import ThreadPoolExecutor

    cache = SetupCache()
    with ThreadPoolExecutor(6) as pool:
        got = list(pool.map(lambda _: checker(cache), range(12)))
    s = cache.stats()
    assert s.entries == 1 and s.hits + s.misses == 12
    kept = got[-1].setup
    for c in got:
        assert np.array_equal(c.safe, kept.safe) and np.array_equal(c.doomed, kept.doomed)
        assert c.compiled
