"""A plain page shared by the tests of one module (lessons and pages that are not the applet's
test fixture), closed with a check that the page raised no errors."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any


def module_page(chromium: Any, live_server: str) -> Iterator[Any]:
    """One context and page at 1280x720; ``page.base`` is the live server's URL."""
    ctx = chromium.new_context(viewport={"width": 1280, "height": 720})
    ctx.set_default_timeout(20_000)
    page = ctx.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.base = live_server
    yield page
    ctx.close()
    assert not errors, errors
