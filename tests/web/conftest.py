"""Fixtures for the web tests: an app on temporary folders, scenes, and a WebSocket helper."""

from __future__ import annotations

import json
import shutil
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
from fastapi import FastAPI
from fastapi.testclient import TestClient

from pathviz.web.app import create_app
from pathviz.web.assets import asset_dir
from pathviz.web.catalog import example_json
from pathviz.web.settings import Settings
from pg import db_target, postgres  # noqa: F401  (fixtures: PostgreSQL, a database per backend)

SQUARE = [[0.3, -0.3], [0.3, 0.3], [-0.3, 0.3], [-0.3, -0.3]]
FAST = {"max_nodes": 300, "time_limit": 5.0}
LONG = {"max_nodes": 50_000, "time_limit": 30.0, "goal_bias": 0.0, "flood_fill": False}


def example(name: str) -> dict[str, Any]:
    """A bundled example's JSON, exactly as in its file."""
    data = example_json(name)
    assert data is not None, name
    return data


def walled() -> dict[str, Any]:
    """An open square whose goal is walled in: the flood fill proves it at once; with
    ``flood_fill`` off, planners grow until a budget stops them."""
    walls = [[[13, 13], [17, 13], [17, 13.5], [13, 13.5]],
             [[13, 16.5], [17, 16.5], [17, 17], [13, 17]],
             [[13, 13], [13.5, 13], [13.5, 17], [13, 17]],
             [[16.5, 13], [17, 13], [17, 17], [16.5, 17]]]
    return {"name": "walled", "bounds": [0, 0, 20, 20], "obstacles": walls,
            "robot": {"model": "holonomic", "footprint": SQUARE},
            "start": [2, 2, 0], "goal": [15, 15, 0], "solvable": False}


@pytest.fixture
def open_scene() -> dict[str, Any]:
    return example("open_holonomic")


@pytest.fixture
def maze_scene() -> dict[str, Any]:
    return example("maze_holonomic")


@pytest.fixture
def walled_scene() -> dict[str, Any]:
    return walled()


@pytest.fixture
def templates_dir(tmp_path: Path) -> Path:
    """The real templates, plus a stand-in applet.html while the real one does not exist yet."""
    out = tmp_path / "templates"
    shutil.copytree(asset_dir("templates"), out)
    applet = out / "applet.html"
    if not applet.exists():
        applet.write_text('{% extends "base.html" %}{% block content %}'
                          '<main id="applet" data-scenario="{{ scenario_id or \'\' }}"></main>'
                          '{% endblock %}', encoding="utf-8")
    return out


@pytest.fixture
def static_dir(tmp_path: Path) -> Path:
    out = tmp_path / "static"
    (out / "js").mkdir(parents=True)
    (out / "js" / "hello.js").write_text("export const hello = 1;\n", encoding="utf-8")
    return out


@pytest.fixture
def make_app(tmp_path: Path, templates_dir: Path, static_dir: Path) -> Callable[..., FastAPI]:
    def make(**overrides: Any) -> FastAPI:
        # "testserver" is the Host of FastAPI's TestClient (not allowed by default)
        values: dict[str, Any] = {"db_path": tmp_path / "pathviz.db",
                                  "templates_dir": templates_dir, "static_dir": static_dir,
                                  "allowed_hosts": ("testserver",)}
        values.update(overrides)
        return create_app(Settings(**values))

    return make


@pytest.fixture
def client(make_app: Callable[..., FastAPI]) -> Iterator[TestClient]:
    with TestClient(make_app()) as c:
        yield c


class Talk:
    """A WebSocket conversation: send messages, read until a condition, check what came."""

    def __init__(self, ws: Any) -> None:
        self.ws = ws
        self.seen: list[dict[str, Any]] = []

    def send(self, **msg: Any) -> None:
        self.ws.send_text(json.dumps(msg))

    def recv(self) -> dict[str, Any]:
        msg = self.ws.receive_json()
        self.seen.append(msg)
        return msg

    def until(self, pred: Callable[[dict[str, Any]], bool], limit: int = 100_000) -> list[dict]:
        """Messages up to and including the first one matching ``pred``."""
        got = []
        for _ in range(limit):
            got.append(self.recv())
            if pred(got[-1]):
                return got
        raise AssertionError(f"no matching message in {limit}")

    def until_type(self, kind: str, **fields: Any) -> list[dict[str, Any]]:
        return self.until(
            lambda m: m["type"] == kind and all(m.get(k) == v for k, v in fields.items()))

    def run_to_end(self) -> list[dict[str, Any]]:
        return self.until(lambda m: m["type"] == "state" and m["state"] == "done")

    def quiet(self) -> None:
        """Assert nothing is pending: a ping's pong is the very next message."""
        self.send(type="ping")
        assert self.recv() == {"type": "pong"}


def events_of(messages: list[dict[str, Any]], run: int | None = None) -> list[dict[str, Any]]:
    return [e for m in messages if m["type"] == "events" and (run is None or m["run"] == run)
            for e in m["events"]]


def reference(scene: dict[str, Any], planner: str, params: dict[str, Any],
              seed: int) -> list[dict[str, Any]]:
    """The library's events for a run, as dicts; the time limit is lifted (to the most a planner
    allows) so that a first run, which compiles the numba kernels, ends on the same budget as
    the run it is compared with."""
    from pathviz.run import plan
    from pathviz.scenario import parse_scenario

    lifted = {**params, "time_limit": 120.0}
    return [e.to_dict() for e in plan(parse_scenario(scene), planner, lifted, seed)]


def strip_times(events: list[dict[str, Any]]) -> list[dict[str, Any]]:
    out = []
    for e in events:
        if e["type"] == "finished":
            e = {**e, "stats": {k: v for k, v in e["stats"].items() if k != "elapsed_s"}}
        elif e["type"] == "improved":
            e = {k: v for k, v in e.items() if k != "elapsed_s"}
        out.append(e)
    return out


def wait_for(pred: Callable[[], bool], timeout: float = 2.0) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if pred():
            return True
        time.sleep(0.01)
    return pred()


@pytest.fixture
def talk() -> Callable[[Any], Talk]:
    return Talk


@pytest.fixture
def helpers() -> Any:
    class H:
        events_of = staticmethod(events_of)
        strip_times = staticmethod(strip_times)
        reference = staticmethod(reference)
        wait_for = staticmethod(wait_for)
        example = staticmethod(example)
        walled = staticmethod(walled)
        FAST = globals()["FAST"]
        LONG = globals()["LONG"]

    return H
