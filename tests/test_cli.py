import json
import subprocess
import sys

from pathviz.cli import main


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
    out = tmp_path / "p.svg"
    assert main(["plan", "maze_diff_drive", "--planner", "prm", "--svg", str(out)]) == 0
    svg = out.read_text()
    assert svg.startswith("<svg") and svg.count("<polyline") > 50
    assert "stroke-dasharray" in svg  # the diff-drive robot reverses somewhere in the roadmap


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


def test_reeds_shepp_svg_dashes_reverse_and_rings_cusps(tmp_path, capsys):
    out = tmp_path / "park.svg"
    assert main(["plan", "parallel_parking_reeds_shepp", "--seed", "2", "--svg", str(out)]) == 0
    summary = capsys.readouterr().out
    assert "cusps" in summary
    svg = out.read_text()
    path_part = svg[svg.index('stroke="#D55E00"'):]
    assert "stroke-dasharray" in path_part      # the solution reverses
    assert 'fill="none" stroke="#000"' in svg    # and its cusps are ringed
