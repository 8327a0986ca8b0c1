import json
import socket
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from pathviz.cli import main
from pathviz.planners import PLANNERS


def test_plan_prints_a_summary_and_exits_0(capsys):
    assert main(["plan", "open_holonomic", "--seed", "1"]) == 0
    out = capsys.readouterr().out
    assert "open_holonomic: solved" in out and "collision checks" in out and "length" in out


def test_plan_json_has_the_path(capsys):
    assert main(["plan", "maze_diff_drive", "--planner", "rrt", "--json", "--set", "range=3"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["status"] == "solved" and doc["params"]["range"] == 3.0
    assert doc["solution"]["segments"][0]["start"] == [3.0, 3.0, 1.570796]
    assert len(doc["solution"]["poses"]) > 10


def test_svg_is_written(tmp_path, capsys):
    """The picture is well-formed SVG of the scene (what it draws: tests/test_svg.py)."""
    out = tmp_path / "p.svg"
    assert main(["plan", "maze_diff_drive", "--planner", "prm", "--svg", str(out)]) == 0
    assert f"picture written to {out}" in capsys.readouterr().out
    root = ET.fromstring(out.read_text(encoding="utf-8"))
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    assert root.findtext("{http://www.w3.org/2000/svg}title", "").startswith("maze_diff_drive: ")


def test_no_path_exits_1(tmp_path, capsys):
    f = tmp_path / "s.json"
    f.write_text(json.dumps({
        "bounds": [0, 0, 10, 10], "obstacles": [[[6, 6], [10, 6], [10, 6.5], [6, 6.5]],
                                               [[6, 6.5], [6.5, 6.5], [6.5, 10], [6, 10]]],
        "robot": {"model": "holonomic", "footprint": [[-0.3, -0.3], [0.3, -0.3], [0.3, 0.3]]},
        "start": [1, 1, 0], "goal": [8.5, 8.5, 0]}))
    assert main(["plan", str(f), "--set", "max_nodes=200"]) == 1
    assert "no_path" in capsys.readouterr().out


def test_bad_input_exits_2_with_the_field(tmp_path, capsys):
    f = tmp_path / "s.json"
    f.write_text(json.dumps({"bounds": [0, 0, 10, 10], "robot": {"model": "dubins", "footprint":
                 [[0, 0], [1, 0], [0, 1]]}, "start": [1, 1, 0], "goal": [2, 2, 0]}))
    assert main(["plan", str(f)]) == 2
    assert "robot: turning_radius is required" in capsys.readouterr().err
    assert main(["plan", "open_holonomic", "--set", "range=-3"]) == 2
    assert "params.range" in capsys.readouterr().err
    assert main(["plan", str(tmp_path / "missing.json")]) == 2


def test_planners_lists_parameters(capsys):
    assert main(["planners", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    names = {p["name"] for p in doc}
    assert {"rrt", "rrt-connect", "est", "prm"} <= names
    rrt = next(p for p in doc if p["name"] == "rrt")
    goal_bias = next(p for p in rrt["params"] if p["name"] == "goal_bias")
    assert goal_bias == {"name": "goal_bias", "type": "float", "default": 0.05, "min": 0.0,
                         "max": 1.0, "description": goal_bias["description"], "unit": ""}


def test_console_script_runs():
    r = subprocess.run([sys.executable, "-m", "pathviz", "examples"], capture_output=True,
                       text=True, check=True)
    assert "maze_holonomic: holonomic, solvable" in r.stdout


def test_the_summary_counts_the_cusps_of_the_path(capsys):
    """Counted from the segments' directions (spins on the spot aside), across local paths."""
    for name, seed in (("parallel_parking_reeds_shepp", 2), ("maze_diff_drive", 1)):
        assert main(["plan", name, "--planner", "rrt", "--seed", str(seed), "--json"]) == 0
        segments = json.loads(capsys.readouterr().out)["solution"]["segments"]
        dirs = [s["direction"] for p in segments for s in p["segments"] if s["length"] > 0]
        cusps = sum(1 for a, b in zip(dirs, dirs[1:], strict=False) if a != b)
        assert cusps >= 1
        assert main(["plan", name, "--planner", "rrt", "--seed", str(seed)]) == 0
        assert f" {cusps} cusps, " in capsys.readouterr().out
    assert main(["plan", "open_dubins", "--seed", "1"]) == 0
    assert "cusps" not in capsys.readouterr().out  # forward only: nothing to count


def _sqlite(path, *statements):  # type: ignore[no-untyped-def]
    import sqlite3
    from contextlib import closing

    with closing(sqlite3.connect(path)) as db:
        for sql in statements:
            db.execute(sql)
        db.commit()
    return path


def _corrupt(path):  # type: ignore[no-untyped-def]
    _sqlite(path, "CREATE TABLE scenarios (id TEXT PRIMARY KEY, body TEXT NOT NULL, "
                  "created REAL NOT NULL)", "INSERT INTO scenarios VALUES ('a', '{}', 0)")
    data = bytearray(path.read_bytes())
    data[100:] = b"\xa5" * (len(data) - 100)  # the header survives, the pages do not
    path.write_bytes(bytes(data))
    return path


BAD_DATABASES = {
    "a folder": (lambda d: d, "folder"),
    "under a file": (lambda d: (d / "f").write_text("x") and d / "f" / "p.db", "is a file"),
    "not SQLite": (lambda d: (d / "p.db").write_text("hello") and d / "p.db", "not an SQLite"),
    "corrupt": (lambda d: _corrupt(d / "p.db"), "SQLite"),
    "foreign": (lambda d: _sqlite(d / "p.db", "CREATE TABLE users (name TEXT)"),
                "another program"),
    "foreign id": (lambda d: _sqlite(d / "p.db", "PRAGMA application_id = 42"),
                   "another program"),
    "wrong tables": (lambda d: _sqlite(d / "p.db", "CREATE TABLE scenarios (id INTEGER, x TEXT)"),
                     "not pathviz's"),
}


@pytest.mark.parametrize("case", sorted(BAD_DATABASES))
def test_serve_refuses_an_unusable_database_in_one_line(tmp_path, capsys, case):
    make, why = BAD_DATABASES[case]
    path = make(tmp_path)
    assert main(["serve", "--port", "0", "--db", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert f"database {path}" in err and why in err and "--db" in err


def test_serve_says_when_the_port_is_taken(tmp_path, capsys):
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        assert main(["serve", "--port", str(port), "--db", str(tmp_path / "p.db")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"port {port} is already in use" in err and "--port" in err


def test_a_pathviz_database_is_still_accepted(tmp_path):
    from pathviz.web.store import ScenarioStore

    path = tmp_path / "p.db"
    sid = ScenarioStore(path).save({"a": 1})
    assert ScenarioStore(path).load(sid) == {"a": 1}  # opened again: ours
    old = _sqlite(tmp_path / "old.db", "CREATE TABLE scenarios (id TEXT PRIMARY KEY, "
                                       "body TEXT NOT NULL, created REAL NOT NULL)")
    assert ScenarioStore(old).count() == 0  # made by an earlier pathviz, before the id


def test_cli_prints_each_description_under_its_planner(capsys):
    """The paragraph after the summary line, wrapped; the words are the planner's own."""
    assert main(["planners"]) == 0
    out = capsys.readouterr().out
    for name in ("rrt-star", "prm-star", "kpiece"):
        block = out.split(f"\n{name}: ", 1)[1].split("\n    ", 1)[0]  # up to its first parameter
        lines = block.splitlines()[1:]
        models = [ln for ln in lines if ln.startswith("  robot models: ")]
        words = " ".join(ln.strip() for ln in lines if ln not in models)
        assert words == PLANNERS[name].description
        assert len(models) == 1  # they join poses exactly: not for the trailer, which says why
        assert models[0].split(" only")[0].endswith("dubins, reeds_shepp") and "hitch" in models[0]
    assert main(["planners", "--json"]) == 0
    doc = {p["name"]: p for p in json.loads(capsys.readouterr().out)}
    assert all(doc[n]["description"] == PLANNERS[n].description
               for n in ("rrt-star", "prm-star", "kpiece"))
