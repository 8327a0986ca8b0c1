"""Input the server cannot keep is refused naming the field; what it accepts it keeps exactly."""

from __future__ import annotations

import json
from typing import Any

import pytest
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

pytestmark = pytest.mark.timeout(120)

JSON = {"content-type": "application/json"}


def nested(depth: int, inner: Any = 1) -> Any:
    for _ in range(depth):
        inner = [inner]
    return inner


def post_text(client: TestClient, path: str, text: str | bytes):  # type: ignore[no-untyped-def]
    body = text.encode("utf-8", "surrogatepass") if isinstance(text, str) else text
    return client.post(path, content=body, headers=JSON)


def field_errors(r) -> list[dict[str, Any]]:  # type: ignore[no-untyped-def]
    """The documented error shape: a non-empty list of {loc, msg} with a non-empty loc."""
    detail = r.json()["detail"]
    assert isinstance(detail, list) and detail, r.text
    for item in detail:
        assert set(item) == {"loc", "msg", "type", "ctx"} and item["loc"] and isinstance(
            item["msg"], str)
        assert item["type"] != "unknown", item  # every reason has a stable code
    return detail


# -- saved scenarios round-trip --------------------------------------------------------------

@pytest.mark.parametrize("where, value, loc", [
    ("planner", "\udc00", ["planner"]),
    ("params", {"\udc00": 1}, ["params", "\\udc00"]),
    ("scenario.name", "a\udc00b", ["scenario", "name"]),
    ("scenario.description", nested(256), ["scenario", "description", *[0] * 30]),
])
def test_unstorable_saves_are_422_naming_the_field(client, open_scene, where, value, loc):
    body: dict[str, Any] = {"scenario": open_scene}
    head, _, tail = where.partition(".")
    if tail:
        body[head][tail] = value
    else:
        body[head] = value
    r = post_text(client, "/api/scenarios", json.dumps(body))  # escapes: \\udc00
    assert r.status_code == 422, r.text
    assert field_errors(r)[0]["loc"] == loc


def test_a_scenario_nested_too_deeply_for_the_parser_is_a_400_in_the_documented_shape(client):
    r = post_text(client, "/api/scenarios", '{"scenario": ' + "[" * 5000 + "]" * 5000 + "}")
    assert r.status_code == 400 and field_errors(r)[0]["loc"] == ["body"]


@pytest.mark.parametrize("body", [
    b"\xff\xfe{}",  # not UTF-8
    b'{"scenario": ' + b"[" * 5000 + b"]" * 5000 + b"}",  # deeper than the parser goes
    b'{"scenario": {"bounds": [0, 0, 10, 10]',  # cut short
])
@pytest.mark.parametrize("path", ["/api/plan", "/api/validate", "/api/scenarios"])
def test_every_400_has_the_documented_shape(client, path, body):
    r = client.post(path, content=body, headers=JSON)
    assert r.status_code == 400 and field_errors(r)[0]["loc"] == ["body"]


@pytest.mark.parametrize("path, prefix", [("/api/plan", ["scenario"]), ("/api/validate", [])])
def test_a_4500_digit_integer_is_422_at_its_field(client, open_scene, path, prefix):
    scene = json.dumps(open_scene).replace('"bounds": [0,', '"bounds": [' + "7" * 4500 + ",")
    text = scene if not prefix else '{"scenario": ' + scene + "}"
    r = post_text(client, path, text)
    assert r.status_code == 422 and field_errors(r)[0]["loc"] == [*prefix, "bounds", 0]


def test_non_finite_numbers_are_422_at_their_field(client, open_scene):
    text = json.dumps({"scenario": open_scene, "seed": 1}).replace('"seed": 1', '"seed": NaN')
    r = post_text(client, "/api/plan", text)
    assert r.status_code == 422 and field_errors(r)[0]["loc"] == ["seed"]


def test_saves_over_the_server_caps_are_refused(client, open_scene):
    r = client.post("/api/scenarios", json={"scenario": open_scene, "params": {"time_limit": 60}})
    assert r.status_code == 422
    item = field_errors(r)[0]
    assert item["loc"] == ["params", "time_limit"] and "30" in item["msg"]


any_text = st.text(st.characters(categories=("L", "N", "P", "S", "Zs", "Cs", "Cc")), max_size=12)


@settings(max_examples=60, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(name=any_text, description=any_text, seed=st.integers(0, 2**63 - 1))
def test_every_accepted_save_reads_back_equal(client, open_scene, name, description, seed):
    """Any text, lone surrogates (category Cs) included: saved only if it reads back equal."""
    body = {"scenario": {**open_scene, "name": name, "description": description},
            "planner": "rrt", "params": {"range": 2.0}, "seed": seed}
    r = post_text(client, "/api/scenarios", json.dumps(body))
    if r.status_code != 201:
        assert r.status_code == 422 and field_errors(r)[0]["loc"][0] == "scenario", r.text
        return
    got = client.get(f"/api/scenarios/{r.json()['id']}")
    assert got.status_code == 200 and got.json() == body
    assert json.dumps(got.json(), sort_keys=True) == json.dumps(body, sort_keys=True)


# -- the WebSocket ---------------------------------------------------------------------------

def test_infinite_speed_in_a_plan_is_an_error_naming_it(client, open_scene, talk):
    with client.websocket_connect("/ws/plan") as ws:
        scene = json.dumps(open_scene)
        ws.send_text(f'{{"type": "plan", "speed": Infinity, "scenario": {scene}}}')
        err = talk(ws).recv()
        assert err["type"] == "error" and err["code"] == 422 and err["loc"] == ["speed"]
        assert "speed" in err["message"] and err["run"] is None


def test_infinite_speed_mid_run_is_an_error_and_the_run_still_ends(client, open_scene, talk):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=open_scene, paused=True, params={"max_nodes": 300})
        t.until_type("state", state="paused")
        ws.send_text('{"type": "speed", "events_per_second": Infinity}')
        err = t.recv()
        assert err["type"] == "error" and err["loc"] == ["events_per_second"]
        t.send(type="resume")
        ends = [m for m in t.run_to_end() if m["type"] in ("result", "error")]
        assert [m["type"] for m in ends] == ["result"]


def test_a_message_nested_1100_levels_is_an_error_and_the_socket_stays(client, talk):
    with client.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        ws.send_text('{"type": "ping", "x": ' + "[" * 1100 + "]" * 1100 + "}")
        err = t.recv()
        assert err["type"] == "error" and err["code"] == 400 and "nested" in err["message"]
        t.quiet()


def test_a_lone_surrogate_over_the_socket_is_an_error_naming_the_field(client, open_scene, talk):
    with client.websocket_connect("/ws/plan") as ws:
        scene = json.dumps(open_scene)
        ws.send_text(f'{{"type": "plan", "params": {{"\\udc00": 1}}, "scenario": {scene}}}')
        err = talk(ws).recv()
        assert err["type"] == "error" and err["code"] == 422 and err["loc"] == ["params", "\\udc00"]


def test_an_unexpected_failure_is_reported_without_internals(make_app, open_scene, talk,
                                                              monkeypatch):
    import pathviz.web.session as session

    def broken(*_: Any) -> Any:
        raise KeyError("/secret/internal/path")

    monkeypatch.setattr(session, "prepare", broken)
    with TestClient(make_app()) as c, c.websocket_connect("/ws/plan") as ws:
        t = talk(ws)
        t.send(type="plan", scenario=open_scene)
        err = t.recv()
        assert err["type"] == "error" and err["code"] == 500
        assert "secret" not in json.dumps(err) and "KeyError" not in json.dumps(err)
        t.quiet()  # the socket still serves


def test_an_unexpected_rest_failure_is_a_500_without_internals(make_app, open_scene, monkeypatch):
    import pathviz.web.routes.api as api

    def broken(*_: Any) -> Any:
        raise KeyError("/secret/internal/path")

    monkeypatch.setattr(api, "validate", broken)
    with TestClient(make_app(), raise_server_exceptions=False) as c:
        r = c.post("/api/validate", json=open_scene)
    assert r.status_code == 500 and "secret" not in r.text
    assert r.json()["detail"][0]["msg"].startswith("internal error")
