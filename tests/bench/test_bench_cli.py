"""``pathviz bench`` from the command line: the table, the database, the plots, bad input."""

from __future__ import annotations

import sqlite3
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from pathviz.cli import main


def test_a_sweep_prints_its_table_and_writes_db_and_plots(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    db = tmp_path / "results.db"
    args = ["bench", "open_holonomic", "--planners", "rrt-connect,rrt", "--seeds", "2",
            "--set", "max_iterations=3000", "--time-limit", "30", "--db", str(db)]
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "4 new runs written" in out
    rows = [ln.split() for ln in out.splitlines() if ln.startswith("open_holonomic")]
    assert [r[1] for r in rows] == ["rrt-connect", "rrt"] and all(r[2] == "2/2" for r in rows)
    conn = sqlite3.connect(db)
    assert conn.execute("SELECT COUNT(*) FROM runs WHERE solved = 1").fetchone()[0] == 4
    conn.close()
    png = tmp_path / "results.open_holonomic.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    svg = ET.parse(tmp_path / "results.open_holonomic.svg").getroot()
    assert svg.tag.endswith("svg")
    assert main(args) == 0  # everything is there: nothing runs again
    assert "0 new runs written" in capsys.readouterr().out


@pytest.mark.parametrize(("extra", "field"), [
    (["--planners", "rrt,nope"], "planner"),
    (["--set", "no_such_param=1"], "no_such_param"),
    (["--seeds", "0"], "seeds"),
    (["--time-limit", "-1"], "time_limit"),
])
def test_bad_input_exits_2_naming_the_field(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                            extra: list[str], field: str) -> None:
    args = ["bench", "open_holonomic", "--db", str(tmp_path / "r.db"), "--no-plots", *extra]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert err.startswith("pathviz: error:") and field in err and "Traceback" not in err


def test_an_unknown_scenario_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "no_such_scene", "--db", str(tmp_path / "r.db")]) == 2
    assert "no_such_scene" in capsys.readouterr().err
