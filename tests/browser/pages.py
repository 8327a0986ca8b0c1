"""A page shared by the tests of one module: one browser context (downloads allowed) and one
applet page, closed with a check that the page raised no errors."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from .conftest import VIEWPORT, Applet

TOUR_DONE = "localStorage.setItem('pathviz.tour.v1', 'done');"  # no guided start in the way


def finish_run(page: Applet, timeout: float = 60_000) -> list[dict[str, Any]]:
    """Run at full speed until the run is over and its layer drawn; the run's events."""
    page.set_speed(None)
    page.command("run")
    page.wait("p.mode === 'done' && p.layerComplete", timeout=timeout)
    events: list[dict[str, Any]] = page.get("events")
    return events


def module_applet(chromium: Any, live_server: str, init_script: str = "") -> Iterator[Applet]:
    ctx = chromium.new_context(viewport=VIEWPORT, accept_downloads=True)
    ctx.set_default_timeout(15_000)
    if init_script:
        ctx.add_init_script(init_script)
    a = Applet(ctx.new_page(), live_server).open()
    yield a
    ctx.close()
    assert not a.errors, f"errors in the page: {a.errors}"


def flat(pts: list[list[float]]) -> list[float]:
    """[[x, y], ...] as [x, y, ...], for pytest.approx."""
    return [v for p in pts for v in p]
