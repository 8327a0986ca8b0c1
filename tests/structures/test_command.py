"""``pathviz structures``: the counts of a run's checked poses, as the engine gives them."""

from __future__ import annotations

import json

import numpy as np
import pytest

from pathviz.cli import main
from pathviz.events import EdgeRejected, NodeAdded, SolutionFound
from pathviz.run import collect, run_setup, setup
from pathviz.scenario import load_example
from pathviz.structures import narrow_phase_counts
from pathviz.structures.replay import checked_poses


def test_counts_replay_the_runs_nodes_rejections_and_solution(capsys):
    assert main(["structures", "open_dubins", "--seed", "2", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    sc = load_example("open_dubins")
    s = setup(sc, "rrt-connect", {}, 2)
    events = collect(run_setup(s), keep=True).events
    poses = checked_poses(events, 3)
    want = (sum(isinstance(e, NodeAdded | EdgeRejected) for e in events)
            + sum(len(e.poses) for e in events if isinstance(e, SolutionFound)))
    assert out["poses"] == out["checked"] == len(poses) == want
    model = s.space.model
    per_kind, exact = narrow_phase_counts(model.place(poses), poses, model.cover,
                                          [np.asarray(o, dtype=float) for o in sc.obstacles])
    assert out["exact"] == {"pairs": exact.pairs, "poses": exact.poses}
    assert [(v["kind"], v["pairs"]) for v in out["volumes"]] == [(c.kind, c.pairs)
                                                                  for c in per_kind]
    assert out["partition"]["kind"] == "quadtree" and out["partition"]["visited"] >= 1


def test_a_table_by_default_and_exit_2_on_bad_input(capsys):
    assert main(["structures", "open_holonomic", "--partition", "hgrid"]) == 0
    text = capsys.readouterr().out
    assert "let through" in text and "hgrid of" in text and "exact" in text
    assert main(["structures", "no_such_scene.json"]) == 2
    with pytest.raises(SystemExit) as exc:
        main(["structures", "open_holonomic", "--partition", "octree"])
    assert exc.value.code == 2
