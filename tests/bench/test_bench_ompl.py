"""pathviz's results database is one of OMPL's: same tables and columns, read by OMPL's scripts.

The reference is made by OMPL itself: ``ompl.tools.Benchmark`` runs RRTConnect on a bundled
scenario, writes its log, and OMPL's ``readBenchmarkLog`` (the code of
``ompl_benchmark_statistics.py``) turns it into a database.
"""

from __future__ import annotations

import os
import sqlite3
import sys
from pathlib import Path

import pytest

from pathviz.bench import Sweep, sweep
from pathviz.bench.jobs import STATUS_ENUM
from pathviz.bench.ompl_db import ResultsDb
from pathviz.compare import Entry
from pathviz.scenario import load_example

ot = pytest.importorskip("ompl.tools")
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "benchmarks"))
from ompl_harness import OmplScene  # noqa: E402

SCENE = load_example("open_holonomic")


def columns(conn: sqlite3.Connection, table: str) -> dict[str, str]:
    return {r[1]: r[2] for r in conn.execute(f"PRAGMA table_info({table})")}


@pytest.fixture(scope="module")
def ompl_log(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """OMPL's own benchmark log of two RRTConnect runs on the scene."""
    from ompl import geometric as og

    o = OmplScene(SCENE)
    ss = og.SimpleSetup(o.space)
    ss.setStateValidityChecker(o.is_valid)
    start, goal = o.space.allocState(), o.space.allocState()
    for st, pose in ((start, SCENE.start), (goal, SCENE.goal)):
        st.setX(pose[0])
        st.setY(pose[1])
        st.setYaw(pose[2])
    ss.setStartAndGoalStates(start, goal)
    b = ot.Benchmark(ss, SCENE.name)
    b.addPlanner(og.RRTConnect(ss.getSpaceInformation()))
    req = ot.Request()
    req.maxTime, req.runCount, req.displayProgress = 1.0, 2, False
    folder = tmp_path_factory.mktemp("ompl")
    here = os.getcwd()
    os.chdir(folder)  # OMPL writes a console log into the working folder
    try:
        b.benchmark(req)
    finally:
        os.chdir(here)
    path = folder / "ompl.log"
    b.saveResultsToFile(str(path))
    return path


@pytest.fixture(scope="module")
def reference(ompl_log: Path) -> sqlite3.Connection:
    db = ompl_log.with_suffix(".db")
    ot.readBenchmarkLog(str(db), [str(ompl_log)], False)
    return sqlite3.connect(db)


@pytest.fixture()
def ours(tmp_path: Path) -> Path:
    path = tmp_path / "pv.db"
    db = ResultsDb(path)
    doc = SCENE.model_dump(mode="json", exclude_none=True)
    sweep(Sweep([(SCENE.name, doc)], [Entry("rrt-connect", {"max_iterations": 3000})],
                range(2), 30.0), db)
    db.close()
    return path


def test_the_tables_and_columns_are_ompls(reference: sqlite3.Connection, ours: Path) -> None:
    conn = sqlite3.connect(ours)
    for table in ("experiments", "plannerConfigs", "enums", "progress"):
        assert columns(reference, table).items() <= columns(conn, table).items(), table
    ref_runs, our_runs = columns(reference, "runs"), columns(conn, "runs")
    shared = {"id", "experimentid", "plannerid", "time", "solved", "status", "memory",
              "solution_length", "simplified_solution_length", "solution_segments",
              "graph_states", "graph_motions", "approximate_solution", "correct_solution"}
    assert shared <= ref_runs.keys()
    assert {c: ref_runs[c] for c in shared} == {c: our_runs[c] for c in shared}
    assert {"collision_checks", "nodes", "cusps", "seed"} <= our_runs.keys()
    ref_enum = reference.execute("SELECT value, description FROM enums WHERE name = 'status' "
                                 "AND value < 8 ORDER BY value").fetchall()
    assert ref_enum == list(enumerate(STATUS_ENUM[:8]))  # OMPL names the last two 'Unknown'


def test_ompls_script_adds_its_runs_to_ours_and_ranks_both(ompl_log: Path, ours: Path) -> None:
    """OMPL's own reader appends OMPL's runs to a pathviz database; its views rank both."""
    ot.readBenchmarkLog(str(ours), [str(ompl_log)], False)
    ot.computeViews(str(ours), False)
    conn = sqlite3.connect(ours)
    names = {r[0] for r in conn.execute(
        "SELECT plannerConfigs.name FROM bestPlannerConfigs JOIN plannerConfigs "
        "ON bestPlannerConfigs.plannerid = plannerConfigs.id")}
    assert names == {"pathviz_rrt-connect", "geometric_RRTConnect"}
    assert conn.execute("SELECT COUNT(DISTINCT experimentid) FROM runs").fetchone()[0] == 2


def test_read_back_as_planner_arena_reads_it(ours: Path) -> None:
    """The queries a reader of OMPL's schema makes: runs joined with configs and status names."""
    conn = sqlite3.connect(ours)
    rows = conn.execute(
        "SELECT e.name, e.timelimit, e.runcount, p.name, r.solved, enums.description, r.time, "
        "r.simplified_solution_length, r.solution_length, r.graph_states, r.collision_checks "
        "FROM runs r JOIN experiments e ON r.experimentid = e.id "
        "JOIN plannerConfigs p ON r.plannerid = p.id "
        "JOIN enums ON enums.name = 'status' AND enums.value = r.status").fetchall()
    assert len(rows) == 2
    for exp, limit, count, planner, solved, status, t, length, raw, nodes, checks in rows:
        assert (exp, limit, count, planner) == (SCENE.name, 30.0, 2, "pathviz_rrt-connect")
        assert solved == 1 and status == "Exact solution"
        assert 0 < t < 30 and nodes >= 2 and checks > 0
        assert 0 < length <= raw + 1e-9  # shortcutting never lengthens a path
    settings = conn.execute("SELECT settings FROM plannerConfigs").fetchone()[0]
    assert "max_iterations = 3000\n;" in settings and "range = auto\n;" in settings
