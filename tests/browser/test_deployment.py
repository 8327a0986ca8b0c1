"""The applet through the deployment of docs/deployment.md: nginx in front of two pathviz
processes that share a PostgreSQL database. A student saves a scene through the proxy, the
link opens it again (whichever process answers) and a run streams through the proxy."""

from __future__ import annotations

import httpx
import pytest

from deploy import deployed
from pg import postgres  # noqa: F401  (the fixture: PostgreSQL for the session)

from .conftest import VIEWPORT, Applet
from .pages import TOUR_DONE, finish_run

pytestmark = [pytest.mark.browser, pytest.mark.timeout(300)]


@pytest.fixture(scope="module")
def deployment(postgres, tmp_path_factory):  # noqa: F811  (postgres: the imported fixture)
    with deployed(postgres.url("deploy"), tmp_path_factory.mktemp("deployment")) as addresses:
        yield addresses


def test_a_link_saved_through_the_proxy_opens_and_runs_through_it(chromium, deployment):
    proxy = f"http://{deployment['proxy']}"
    ctx = chromium.new_context(viewport=VIEWPORT)
    ctx.set_default_timeout(20_000)
    ctx.add_init_script(TOUR_DONE)
    try:
        saving = Applet(ctx.new_page(), proxy).open()
        saving.open_example("maze_holonomic")
        saving.choose_planner("rrt")
        saving.set_param("max_nodes", 2000)
        saving.command("share")
        saving.page.wait_for_selector("#share-dialog[open]")
        url = saving.page.locator("#share-url").input_value()
        assert url.startswith(f"{proxy}/s/"), url
        sid = url.rsplit("/", 1)[1]
        for host in (deployment["a"], deployment["b"]):  # the one database behind both
            assert httpx.get(f"http://{host}/api/scenarios/{sid}", timeout=10).status_code == 200

        opened = Applet(ctx.new_page(), proxy).open(f"/s/{sid}")
        opened.wait("p.scenarioId !== null")
        assert opened.get("scenario.obstacles") == saving.get("scenario.obstacles")
        assert opened.get("settings.planner") == "rrt"
        events = finish_run(opened)
        assert opened.get("result.status") == "solved", opened.get("statusText")
        assert events[-1]["type"] == "finished"
        opened.screenshot("deployment-run-through-proxy")
        assert not saving.errors and not opened.errors, saving.errors + opened.errors
    finally:
        ctx.close()
