"""EST's node densities: neighbour counts as a brute force gives them, past the first 1024 nodes."""

from __future__ import annotations

import numpy as np

from pathviz.events import TreeId
from pathviz.planners.est import _Density
from pathviz.planners.tree import Tree
from pathviz.run import setup
from pathviz.scenario import load_example


def test_counts_match_brute_force_as_the_tree_outgrows_its_first_arrays():
    space = setup(load_example("open_holonomic"), "est").space
    tree = Tree(space, space.sample(), TreeId.START)
    dens = _Density(1.5)
    dens.add(tree, 0)
    n = 1300                                       # the counts start with room for 1024
    for i in range(1, n):
        dens.add(tree, tree.add(space.sample(), i - 1, None))
    xy = np.array([tree.pose(i)[:2] for i in range(n)])
    near = np.hypot(*(xy[:, None, :] - xy[None, :, :]).transpose(2, 0, 1)) <= 1.5
    want = near.sum(axis=1) - 1                    # the other nodes within the radius
    assert dens.size == n and want.max() > 3
    assert np.array_equal(dens.counts[:n], want)
    # the choice weights follow: 1 / (1 + count), normalised
    i, weight = dens.choose(np.random.default_rng(3))
    assert np.isclose(weight, (1 / (1 + want[i])) / np.sum(1 / (1 + want)))
