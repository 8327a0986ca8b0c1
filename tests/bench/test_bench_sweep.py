"""Sweeps: every combination stored once, resumed where stopped, equal on a Dask cluster."""

from __future__ import annotations

import sqlite3
from pathlib import Path

import pytest

from pathviz.bench import Sweep, sweep
from pathviz.bench.ompl_db import ResultsDb
from pathviz.compare import Entry
from pathviz.scenario import load_example

SCENES = [(name, load_example(name).model_dump(mode="json", exclude_none=True))
          for name in ("open_holonomic", "open_reeds_shepp")]
ENTRIES = [Entry("rrt-connect", {"max_iterations": 3000}),
           Entry("rrt-star", {"max_iterations": 150})]
PLAN = Sweep(SCENES, ENTRIES, range(3, 6), time_limit=60.0)
HOLONOMIC = Sweep(SCENES[:1], ENTRIES, PLAN.seeds, PLAN.time_limit)


def keys(records):  # type: ignore[no-untyped-def]
    return {(r.job.experiment, r.job.planner, r.job.seed): r.key() for r in records}


def stored(db: Path) -> list[tuple[str, str, int]]:
    conn = sqlite3.connect(db)
    rows = conn.execute("SELECT e.name, p.name, r.seed FROM runs r JOIN experiments e ON "
                        "r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id")
    out = sorted(rows)
    conn.close()
    return out


@pytest.fixture(scope="module")
def straight(tmp_path_factory: pytest.TempPathFactory):  # type: ignore[no-untyped-def]
    """The whole sweep in one go, here."""
    path = tmp_path_factory.mktemp("straight") / "r.db"
    db = ResultsDb(path)
    records = sweep(PLAN, db)
    db.close()
    return path, records


def test_every_combination_stored_once(straight) -> None:  # type: ignore[no-untyped-def]
    path, records = straight
    expected = sorted((s, f"pathviz_{e.planner}", seed) for s, _ in SCENES for e in ENTRIES
                      for seed in PLAN.seeds)
    assert stored(path) == expected
    assert len(records) == len(expected)
    assert all(r.solved for r in records if r.job.planner == "rrt-connect")


def test_anytime_runs_store_their_progress(straight) -> None:  # type: ignore[no-untyped-def]
    path, records = straight
    conn = sqlite3.connect(path)
    rows = conn.execute("SELECT p.runid, p.time, p.best_cost FROM progress p JOIN runs r ON "
                        "p.runid = r.id JOIN plannerConfigs c ON r.plannerid = c.id "
                        "WHERE c.name = 'pathviz_rrt-star' ORDER BY p.runid, p.time").fetchall()
    conn.close()
    star = [r for r in records if r.job.planner == "rrt-star" and r.solved]
    assert star and len(rows) == sum(len(r.progress) for r in star)
    by_run: dict[int, list[float]] = {}
    for run, _, cost in rows:
        by_run.setdefault(run, []).append(cost)
    for costs in by_run.values():  # an anytime planner's best cost only goes down
        assert costs == sorted(costs, reverse=True)


def test_a_stopped_sweep_resumes_where_it_stopped(tmp_path: Path, straight) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "r.db"
    db = ResultsDb(path)
    first = sweep(PLAN, db, max_runs=5)
    db.close()
    assert len(first) == 5
    db = ResultsDb(path)  # reopened, as a new command would
    rest = sweep(PLAN, db)
    again = sweep(PLAN, db)
    db.close()
    assert len(rest) == len(straight[1]) - 5 and again == []
    assert stored(path) == stored(straight[0])
    assert keys(first + rest) == keys(straight[1])  # seed for seed what one go gave


def test_a_changed_parameter_is_a_new_configuration(tmp_path: Path) -> None:
    path = tmp_path / "r.db"
    db = ResultsDb(path)
    one = Sweep(SCENES[:1], [Entry("rrt-connect", {"max_iterations": 3000})], range(1), 60.0)
    two = Sweep(SCENES[:1], [Entry("rrt-connect", {"max_iterations": 401})], range(1), 60.0)
    assert len(sweep(one, db)) == 1 and len(sweep(two, db)) == 1 and sweep(one, db) == []
    db.close()
    conn = sqlite3.connect(path)
    assert conn.execute("SELECT COUNT(*) FROM plannerConfigs").fetchone()[0] == 2
    conn.close()


def test_a_dask_cluster_gives_the_local_results(tmp_path: Path, straight) -> None:  # type: ignore[no-untyped-def]
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None, silence_logs=40) as cluster:
        db = ResultsDb(tmp_path / "r.db")
        records = sweep(HOLONOMIC, db, dask=cluster.scheduler_address)
        db.close()
    local = [r for r in straight[1] if r.job.experiment == "open_holonomic"]
    assert len(records) == len(local) and keys(records) == keys(local)
