"""The optimizing and projection planners' lesson-length descriptions on /api/planners, in both
languages (``pathviz planners`` prints them too: tests/test_cli.py)."""

from __future__ import annotations

import pytest

from pathviz.planners import PLANNERS
from pathviz.web.i18n import cs_texts

LESSONS = ("rrt-star", "prm-star", "kpiece")

# What each paragraph must teach: its parameters by name, and for KPIECE the projection.
MUST_NAME = {
    "rrt-star": ("rewire", "k(n)", "anytime", "range", "goal_bias", "rewire_factor",
                 "improve_iterations"),
    "prm-star": ("k(n)", "log n", "samples", "rewire_factor", "improve_iterations", "max_edge"),
    "kpiece": ("projection", "(x, y)", "cell_size", "border_fraction", "min_valid_path_fraction",
               "interior", "exterior"),
}


@pytest.mark.parametrize("name", LESSONS)
def test_the_description_is_a_paragraph_naming_what_it_teaches(name):
    text = PLANNERS[name].description
    assert len(text.split()) >= 120, len(text.split())
    assert text.count(". ") >= 4  # several sentences: what it does, when to use it, its parameters
    assert "Use it" in text
    missing = [w for w in MUST_NAME[name] if w not in text]
    assert not missing, missing
    params = {p.name for p in PLANNERS[name].params} - {
        "time_limit", "max_nodes", "max_iterations", "resolution", "shortcut", "flood_fill"}
    if name == "prm-star":
        params -= {"neighbors"}  # PRM*'s k is k(n), not a parameter
    assert all(p in text for p in params), params


def test_api_answers_the_descriptions_in_english_and_czech(client):
    en = {p["name"]: p for p in client.get("/api/planners").json()}
    cs = {p["name"]: p for p in client.get("/api/planners?lang=cs").json()}
    for name in LESSONS:
        assert en[name]["description"] == PLANNERS[name].description
        assert cs[name]["description"] == cs_texts.TEXTS[PLANNERS[name].description]
        assert cs[name]["description"] != en[name]["description"]
        assert any(ch in cs[name]["description"] for ch in "ěščřžýáíéůú")
    assert en["rrt"]["description"] == ""  # the others have none yet: the summary says it

