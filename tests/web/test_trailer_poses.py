"""A trailer pose past the jack-knife limit: refused by /api/plan and reported by /api/validate
(so the applet turns Run off), at the pose's field, with a stable code, in English and Czech."""

from __future__ import annotations

import copy

import pytest

from pathviz.web.catalog import example_json


@pytest.mark.parametrize("lang", ["en", "cs"])
@pytest.mark.parametrize("where", ["start", "goal"])
def test_a_pose_past_the_jackknife_limit_is_refused_and_reported(client, where, lang):
    sc = copy.deepcopy(example_json("trailer_loading_bay"))
    sc[where] = [28, 19, 3.14, 1.2]  # in the open, the hitch past its limit of 1.05 rad
    r = client.post(f"/api/plan?lang={lang}", json={"scenario": sc, "planner": "rrt"})
    assert r.status_code == 422
    (item,) = r.json()["detail"]
    assert item["loc"] == ["scenario", where] and item["type"] == f"pose.{where}_jackknife"
    assert ("max_hitch_angle" in item["msg"]) and (("závěsu" in item["msg"]) == (lang == "cs"))
    v = client.post(f"/api/validate?lang={lang}", json=sc).json()
    assert v["valid"] is False and v[f"{where}_free"] is False
    assert [e["type"] for e in v["errors"]] == [f"pose.{where}_jackknife"]
    sc[where][3] = 1.0  # within the limit: valid
    assert client.post("/api/validate", json=sc).json()["valid"] is True
