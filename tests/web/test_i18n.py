"""The server's words in Czech: every reason code and description has Czech, codes survive the
round trip through their English text, and REST and WebSocket answer in the asked language."""

from __future__ import annotations

import re
from typing import Any

import pytest
from hypothesis import given
from hypothesis import strategies as st

from pathviz.web.catalog import example_infos, model_infos, planner_infos
from pathviz.web.i18n import classify, codes, cs, cs_texts, render, translate
from pathviz.web.i18n.language import choose

SLOT = re.compile(r"\{(\w+)\}")
DIACRITICS = re.compile("[áčďéěíňóřšťúůýž]", re.IGNORECASE)


def sample(name: str) -> str:
    if name in codes.NUMBERS:
        return "42.5"
    return {"where": "params.range", "reason": "must be a finite number"}.get(name, "'rrt'")


def test_every_code_has_czech_with_no_other_values():
    assert set(cs.ERRORS) == set(codes.ERRORS)
    for code, english in codes.ERRORS.items():
        assert set(SLOT.findall(cs.ERRORS[code])) <= set(SLOT.findall(english)), code
        if code != "at.field":
            assert cs.ERRORS[code] != english, code


@pytest.mark.parametrize("code", list(codes.ERRORS))
def test_each_english_reason_reads_back_as_its_code(code):
    english = codes.ERRORS[code]
    ctx = {name: sample(name) for name in SLOT.findall(english)}
    text = SLOT.sub(lambda m: ctx[m.group(1)], english)
    assert classify(text) == (code, ctx)
    assert render(code, ctx, "en") == text
    assert "{" not in render(code, ctx, "cs").replace("{x}", "")


@given(st.floats(-1e6, 1e6, allow_nan=False), st.floats(-1e6, 1e6, allow_nan=False))
def test_bounds_carry_their_numbers_into_czech(limit, value):
    code, ctx = classify(f"must be at least {limit:g}, got {value:g}")
    assert code == "number.ge_got" and ctx == {"limit": f"{limit:g}", "value": f"{value:g}"}
    czech = render(code, ctx, "cs")
    assert czech.startswith("musí být alespoň ") and "." not in czech
    assert czech.endswith(f"zadáno {value:g}".replace(".", ","))


def test_nested_and_unknown_reasons():
    assert translate("speed: must be more than 0, got -1", "cs") == (
        "speed: musí být větší než 0, zadáno -1")
    assert classify("something no template knows") == (codes.UNKNOWN, {})
    assert translate("something no template knows", "cs") == "something no template knows"
    assert translate("must be a number, not a string", "cs") == "musí být číslo, ne řetězec"


def _descriptions() -> list[str]:
    out = [m.description for m in model_infos()] + [e.description for e in example_infos()]
    for p in planner_infos():
        out += [p.summary, *([p.description] if p.description else []),
                *(q.description for q in p.params)]
    return out


def test_every_description_and_parameter_has_czech():
    missing = [d for d in _descriptions() if d not in cs_texts.TEXTS]
    assert not missing, f"no Czech for: {missing}"
    names = {q.name for p in planner_infos() for q in p.params}
    assert names <= set(cs_texts.PARAM_LABELS), names - set(cs_texts.PARAM_LABELS)
    assert all(czech != english for english, czech in cs_texts.TEXTS.items())


def test_the_language_is_the_query_then_the_header():
    assert choose("cs", "en") == "cs" and choose(None, "cs-CZ,en;q=0.5") == "cs"
    assert choose(None, "de, en;q=0.1") == "en" and choose(None, None) == "en"
    assert choose("xx", "cs") == "cs"


def test_catalogue_endpoints_speak_czech(client):
    en = client.get("/api/planners").json()
    r = client.get("/api/planners?lang=cs")
    assert r.headers["content-language"] == "cs" and "accept-language" in r.headers["vary"].lower()
    for p_en, p_cs in zip(en, r.json(), strict=True):
        assert p_cs["summary"] == cs_texts.TEXTS[p_en["summary"]]
        assert all(q["label"] == cs_texts.PARAM_LABELS[q["name"]] for q in p_cs["params"])
        assert "label" not in p_en["params"][0]
    models = client.get("/api/models", headers={"Accept-Language": "cs"}).json()
    assert all(DIACRITICS.search(m["description"]) for m in models)
    examples = client.get("/api/examples?lang=cs").json()
    assert [e["name"] for e in examples] == [e.name for e in example_infos()]
    refused = client.get("/api/examples?lang=de")
    assert refused.status_code == 422 and refused.json()["detail"][0]["loc"] == ["query", "lang"]


def _bad_plan() -> dict[str, Any]:
    return {"scenario": {"bounds": [0, 0, 10, 10], "obstacles": [[[4, 4], [6, 4], [6, 6]]],
                         "robot": {"model": "holonomic", "footprint": [[0, 0], [1, 0]]},
                         "start": [1, 1, 0], "goal": [20, 5, 0], "colour": 1},
            "planner": "rrt", "params": {"range": -1}}


def test_error_items_keep_loc_and_gain_a_type_and_czech(client):
    en = client.post("/api/plan", json=_bad_plan()).json()["detail"]
    got = client.post("/api/plan?lang=cs", json=_bad_plan())
    assert got.status_code == 422 and got.headers["content-language"] == "cs"
    czech = got.json()["detail"]
    assert [e["loc"] for e in czech] == [e["loc"] for e in en]
    assert [e["type"] for e in czech] == [e["type"] for e in en]
    assert all(e["type"] != codes.UNKNOWN and DIACRITICS.search(e["msg"]) for e in czech), czech
    assert {e["type"] for e in en} == {"polygon.few", "field.unknown_known"}


def test_validation_names_collisions_in_czech(client):
    scene = {**_bad_plan()["scenario"], "goal": [5.5, 4.5, 0]}
    scene.pop("colour")
    scene["robot"] = {"model": "holonomic", "footprint": [[0, 0], [0.5, 0], [0, 0.5]]}
    v = client.post("/api/validate?lang=cs", json=scene).json()
    assert v["goal_reason"] == "koliduje s překážkou 0"
    assert v["errors"] == [{"loc": ["goal"], "type": "pose.goal_collides", "ctx": {"n": "0"},
                            "msg": "půdorys robota v cíli koliduje s překážkou 0"}]


def test_lesson_endpoint_refusals_in_czech(client):
    r = client.post("/api/curves?lang=cs", json={"kind": "car", "start": [0, 0, 0],
                                                 "goal": [1, 1, 0], "radius": 0})
    assert r.status_code == 422
    assert [(e["loc"], e["type"]) for e in r.json()["detail"]] == [
        (["kind"], "pydantic.literal"), (["radius"], "pydantic.gt")]
    assert r.json()["detail"][0]["msg"] == "musí být 'dubins' nebo 'reeds_shepp'"


def test_websocket_errors_in_the_sockets_language(client):
    with client.websocket_connect("/ws/plan?lang=cs") as ws:
        ws.send_text('{"type": "speed", "events_per_second": -2}')
        msg = ws.receive_json()
        assert msg["type"] == "error" and msg["message_type"] == "at.field"
        assert msg["message"] == "events_per_second: musí být větší než 0"
        ws.send_json({"type": "plan", **_bad_plan()})
        msg = ws.receive_json()
        assert msg["code"] == 422 and [e["type"] for e in msg["errors"]] == [
            "polygon.few", "field.unknown_known"]
        assert msg["message"].startswith("scenario.robot.footprint: polygon potřebuje")
    with client.websocket_connect("/ws/plan") as ws:
        ws.send_text('{"type": "pause"}')
        msg = ws.receive_json()
        assert msg["message"] == "no run to pause: send a plan first"
        assert msg["message_type"] == "ws.no_run"


def test_the_host_guard_refuses_in_the_asked_language(client):
    r = client.get("/api/models", headers={"host": "evil.example", "accept-language": "cs"})
    assert r.status_code == 400 and r.headers["content-language"] == "cs"
    [item] = r.json()["detail"]
    assert item["loc"] == ["header", "host"] and item["type"] == "guard.host"
    assert item["msg"].startswith("jméno serveru 'evil.example' tu není povolené")
