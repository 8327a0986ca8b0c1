"""Results in OMPL's benchmark database schema (the one ``ompl_benchmark_statistics.py`` writes).

Tables ``experiments`` (one per scenario of a sweep), ``plannerConfigs`` (a planner with its
resolved parameters), ``runs`` (one per seed, with OMPL's run property names: ``time``,
``solved``, ``status``, ``memory``, ``solution_length``, ``graph_states`` ... and pathviz's own
``collision_checks``, ``nodes``, ``cusps``, ``seed``, ``reason``), ``progress`` (an anytime
planner's best cost over time) and ``enums`` (the ``status`` names). Column names and types are
OMPL's, so Planner Arena and OMPL's scripts read the file as one of their own.
"""

from __future__ import annotations

import json
import platform
import socket
import sqlite3
from collections.abc import Mapping
from datetime import datetime
from importlib.metadata import version
from pathlib import Path
from typing import Any

from pathviz.bench.jobs import STATUS_ENUM, RunRecord
from pathviz.scenario_error import ScenarioError

__all__ = ["ResultsDb", "RUN_COLUMNS", "PROGRESS_COLUMNS", "settings_text"]

SCHEMA = """
CREATE TABLE IF NOT EXISTS experiments
  (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512), totaltime REAL, timelimit REAL,
   memorylimit REAL, runcount INTEGER, version VARCHAR(128), hostname VARCHAR(1024),
   cpuinfo TEXT, date DATETIME, seed VARCHAR(24), setup TEXT);
CREATE TABLE IF NOT EXISTS plannerConfigs
  (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512) NOT NULL, settings TEXT);
CREATE TABLE IF NOT EXISTS enums
  (name VARCHAR(512), value INTEGER, description TEXT, PRIMARY KEY (name, value));
CREATE TABLE IF NOT EXISTS runs
  (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
   FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
   FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
CREATE TABLE IF NOT EXISTS progress
  (runid INTEGER, time REAL, PRIMARY KEY (runid, time),
   FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);
"""

RUN_COLUMNS: tuple[tuple[str, str], ...] = (
    ("time", "REAL"), ("solved", "BOOLEAN"), ("approximate_solution", "BOOLEAN"),
    ("correct_solution", "BOOLEAN"), ("solution_length", "REAL"),
    ("simplified_solution_length", "REAL"), ("solution_segments", "INTEGER"),
    ("status", "ENUM"), ("memory", "REAL"), ("graph_states", "INTEGER"),
    ("graph_motions", "INTEGER"), ("iterations", "INTEGER"), ("collision_checks", "INTEGER"),
    ("nodes", "INTEGER"), ("cusps", "INTEGER"), ("seed", "INTEGER"), ("reason", "TEXT"))
"""The ``runs`` properties after ``experimentid`` and ``plannerid``: OMPL's, then pathviz's."""

PROGRESS_COLUMNS: tuple[tuple[str, str], ...] = (("best_cost", "REAL"),
                                                 ("iterations", "INTEGER"))


REQUIRED = {"experiments": {"id", "name", "setup"}, "plannerConfigs": {"id", "name", "settings"},
            "runs": {"id", "experimentid", "plannerid"}, "progress": {"runid", "time"},
            "enums": {"name", "value", "description"}}


def settings_text(params: Mapping[str, Any]) -> str:
    """A planner configuration as OMPL writes one: ``name = value`` lines, each ended by ``;``.

    A parameter chosen for each scenario's robot (RRT-Connect's range) reads ``auto``."""
    return "".join(f"{k} = {'auto' if params[k] is None else json.dumps(params[k])}\n;"
                   for k in sorted(params))


def _cpuinfo() -> str:
    try:
        lines = Path("/proc/cpuinfo").read_text().splitlines()
    except OSError:
        return platform.processor()
    models = [ln.split(":", 1)[1].strip() for ln in lines if ln.startswith("model name")]
    return f"{len(models)} x {models[0]}" if models else platform.processor()


def _row(r: RunRecord) -> tuple[Any, ...]:
    return (r.time, r.solved, False, r.solved, r.solution_length, r.simplified_solution_length,
            r.solution_segments, r.status, r.memory, r.graph_states, r.graph_motions,
            r.iterations, r.collision_checks, r.graph_states, r.cusps, r.job.seed, r.reason)


class ResultsDb:
    """A sweep's database: created with OMPL's tables, reopened to resume a sweep."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        try:
            if self.path.is_dir() or not self.path.parent.is_dir():
                raise sqlite3.OperationalError("not a file in an existing folder")
            self.conn = sqlite3.connect(self.path)
            self.conn.execute("PRAGMA foreign_keys = ON")
            self._refuse_foreign_tables()
            self.conn.executescript(SCHEMA)
        except sqlite3.Error as exc:
            raise ScenarioError.at(["db"], f"--db {self.path} cannot hold the results: {exc}") \
                from None
        self._add_columns("runs", RUN_COLUMNS)
        self._add_columns("progress", PROGRESS_COLUMNS)
        for value, text in enumerate(STATUS_ENUM):
            self.conn.execute("INSERT OR IGNORE INTO enums VALUES (?, ?, ?)",
                              ("status", value, text))
        self.conn.commit()

    def _refuse_foreign_tables(self) -> None:
        """An existing table of OMPL's names must have OMPL's key columns (else it is another
        program's, and nothing is changed in it)."""
        for table, needed in REQUIRED.items():
            have = {row[1] for row in self.conn.execute(f"PRAGMA table_info({table})")}
            if have and not needed <= have:
                raise sqlite3.DatabaseError(f"its table {table} is not OMPL's (columns: "
                                            f"{', '.join(sorted(have))})")

    def _add_columns(self, table: str, columns: tuple[tuple[str, str], ...]) -> None:
        have = {row[1] for row in self.conn.execute(f"PRAGMA table_info({table})")}
        for name, kind in columns:
            if name not in have:
                self.conn.execute(f"ALTER TABLE {table} ADD {name} {kind}")

    def experiment(self, name: str, scenario: Mapping[str, Any], time_limit: float,
                   seeds: range) -> int:
        """The experiment of this scenario (same name and document), made if new."""
        doc = json.dumps(scenario, sort_keys=True)
        row = self.conn.execute("SELECT id FROM experiments WHERE name = ? AND setup = ?",
                                (name, doc)).fetchone()
        if row is not None:
            return int(row[0])
        cur = self.conn.execute(
            "INSERT INTO experiments (name, totaltime, timelimit, memorylimit, runcount, "
            "version, hostname, cpuinfo, date, seed, setup) VALUES (?,?,?,?,?,?,?,?,?,?,?)",
            (name, 0.0, time_limit, 0.0, len(seeds), f"pathviz {version('pathviz')}",
             socket.gethostname(), _cpuinfo(), datetime.now().strftime("%Y-%m-%d %H:%M:%S"),
             f"{seeds.start}-{seeds.stop - 1}", doc))
        self.conn.commit()
        return int(cur.lastrowid or 0)

    def planner(self, name: str, params: Mapping[str, Any]) -> int:
        """The configuration ``pathviz_<name>`` with these resolved parameters, made if new."""
        full, text = f"pathviz_{name}", settings_text(params)
        row = self.conn.execute("SELECT id FROM plannerConfigs WHERE name = ? AND settings = ?",
                                (full, text)).fetchone()
        if row is not None:
            return int(row[0])
        cur = self.conn.execute("INSERT INTO plannerConfigs (name, settings) VALUES (?, ?)",
                                (full, text))
        self.conn.commit()
        return int(cur.lastrowid or 0)

    def done_seeds(self, experiment: int, planner: int) -> set[int]:
        rows = self.conn.execute("SELECT seed FROM runs WHERE experimentid = ? AND plannerid = ?",
                                 (experiment, planner))
        return {int(r[0]) for r in rows}

    def add_run(self, experiment: int, planner: int, r: RunRecord) -> None:
        """Store one run and its progress in one transaction (a stopped sweep loses no run)."""
        names = ", ".join(n for n, _ in RUN_COLUMNS)
        marks = ", ".join("?" * (len(RUN_COLUMNS) + 2))
        with self.conn:
            cur = self.conn.execute(f"INSERT INTO runs (experimentid, plannerid, {names}) "
                                    f"VALUES ({marks})", (experiment, planner, *_row(r)))
            self.conn.executemany(
                "INSERT OR IGNORE INTO progress (runid, time, best_cost, iterations) "
                "VALUES (?, ?, ?, ?)", [(cur.lastrowid, t, c, i) for t, c, i in r.progress])

    def add_time(self, experiment: int, seconds: float) -> None:
        with self.conn:
            self.conn.execute("UPDATE experiments SET totaltime = totaltime + ? WHERE id = ?",
                              (seconds, experiment))

    def close(self) -> None:
        self.conn.close()
