"""`pathviz bench --db` that cannot hold the results (a folder, a missing folder, a file that is
not a database, another program's `runs` table) exits 2 naming --db, changing nothing."""

from __future__ import annotations

import sqlite3

import pytest

from pathviz.cli import main


@pytest.mark.parametrize("make", ["dir", "missing_dir", "text", "other_table"])
def test_a_bad_database_is_exit_2(tmp_path, make, capsys):
    db = {"dir": tmp_path, "missing_dir": tmp_path / "no" / "x.db",
          "text": tmp_path / "t.db", "other_table": tmp_path / "o.db"}[make]
    if make == "text":
        db.write_text("hello")
    if make == "other_table":
        with sqlite3.connect(db) as c:
            c.execute("create table runs(x int)")
    assert main(["bench", "open_holonomic", "--planners", "rrt", "--seeds", "1",
                 "--db", str(db), "--no-plots"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("pathviz: error:") and "--db" in err and "Traceback" not in err
    if make == "other_table":
        with sqlite3.connect(db) as c:  # left as it was
            assert [r[1] for r in c.execute("PRAGMA table_info(runs)")] == ["x"]
