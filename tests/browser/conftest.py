"""Browser fixtures: Debian's Chromium driven by Playwright, and the app served by uvicorn.

A missing Chromium skips these tests on a workstation and fails them when ``CI`` is set, so that
CI can never pass without having run them.
"""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
VIEWPORT = {"width": 1280, "height": 720}
RESULTS = Path(__file__).resolve().parents[2] / "test-results"


@pytest.fixture(scope="session")
def chromium_path() -> str:
    if not os.access(CHROMIUM, os.X_OK):
        message = f"Chromium is not installed at {CHROMIUM} (apt-get install -y chromium)"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    return CHROMIUM


@pytest.fixture(scope="session")
def chromium(chromium_path: str) -> Iterator[Any]:
    """One headless Chromium for the whole session."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=chromium_path, args=CHROMIUM_ARGS)
        yield browser
        browser.close()


def run_server(app: Any, lifespan: str = "off", start_s: float = 15.0) -> Iterator[str]:
    """Serve ``app`` on 127.0.0.1 at a free port, in a thread; yields its base URL (with
    ``lifespan`` "on", once the app's start-up has run)."""
    import uvicorn

    config = uvicorn.Config(app, host="127.0.0.1", port=0, log_level="warning",
                            lifespan=lifespan)
    server = uvicorn.Server(config)
    thread = threading.Thread(target=server.run, name="live-server", daemon=True)
    thread.start()
    deadline = time.monotonic() + start_s
    while not server.started:
        if not thread.is_alive() or time.monotonic() > deadline:
            pytest.fail("the live server did not start")
        time.sleep(0.02)
    port = server.servers[0].sockets[0].getsockname()[1]
    yield f"http://127.0.0.1:{port}"
    server.should_exit = True
    thread.join(timeout=10)


@pytest.fixture(scope="session")
def live_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """The app on 127.0.0.1 at a free port, in a thread; yields its base URL."""
    from pathviz.web.app import create_app
    from pathviz.web.settings import Settings

    db = tmp_path_factory.mktemp("db") / "pathviz.db"
    yield from run_server(create_app(Settings(db_path=db)))


@pytest.fixture()
def browser_context(chromium: Any) -> Iterator[Any]:
    """A fresh browser context (empty localStorage) at 1280x720."""
    ctx = chromium.new_context(viewport=VIEWPORT)
    ctx.set_default_timeout(15_000)
    yield ctx
    ctx.close()


class Applet:
    """A page showing the applet, with helpers that act through the UI like a person would."""

    def __init__(self, page: Any, base: str) -> None:
        self.page = page
        self.base = base
        self.errors: list[str] = []
        page.on("pageerror", lambda e: self.errors.append(str(e)))

    def open(self, path: str = "/") -> Applet:
        self.page.goto(self.base + path)
        self.page.wait_for_selector("#applet[data-ready=true]")
        return self

    def get(self, expr: str) -> Any:
        return self.page.evaluate(f"() => window.pathviz.{expr}")

    def wait(self, condition: str, timeout: float = 15_000) -> None:
        """Wait until the JS ``condition`` on ``p`` (the page's pathviz handle) holds."""
        try:
            self.page.wait_for_function(
                f"() => {{ const p = window.pathviz; return {condition}; }}", timeout=timeout)
        except Exception as exc:
            state = self.snapshot()
            raise AssertionError(f"timed out waiting for {condition}; page: {state}") from exc

    def snapshot(self) -> dict[str, Any]:
        return self.page.evaluate("""() => { const p = window.pathviz; return p && {
            mode: p.mode, message: p.message, status: p.statusText, received: p.received,
            applied: p.applied, runState: p.runState, validationError: p.validationError,
            startFree: p.startFree, goalFree: p.goalFree, obstacles: p.obstacleCount}; }""")

    def xy(self, x: float, y: float) -> tuple[float, float]:
        pt = self.page.evaluate(f"() => window.pathviz.toClient({x}, {y})")
        return pt["x"], pt["y"]

    def click_world(self, x: float, y: float) -> None:
        self.page.mouse.click(*self.xy(x, y))

    def drag_world(self, a: tuple[float, float], b: tuple[float, float], steps: int = 8) -> None:
        m = self.page.mouse
        m.move(*self.xy(*a))
        m.down()
        m.move(*self.xy(*b), steps=steps)
        m.up()

    def command(self, name: str) -> None:
        self.page.click(f"[data-command={name}]")

    def open_example(self, name: str) -> None:
        before = self.get("message && window.pathviz.message.t")
        self.page.select_option("#example", name)
        self.command("openExample")
        self.wait(f"p.message && p.message.t !== {before or 0} && "
                  f"p.message.text === 'example {name} opened' && p.validation !== null")

    def new_scene(self) -> None:
        self.command("newScene")
        self.wait("p.obstacleCount === 0 && p.validation !== null")

    def set_speed(self, speed: int | None) -> None:
        values = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, None]
        self.page.locator("#speed").fill(str(values.index(speed)))

    def choose_planner(self, name: str) -> None:
        self.page.select_option("#planner-form select[name=planner]", name)
        self.wait(f"p.settings.planner === {name!r}")

    def set_param(self, name: str, value: Any) -> None:
        field = self.page.locator(f"#planner-form input[name={name}]")
        field.fill(str(value))
        field.press("Tab")

    def screenshot(self, name: str) -> Path:
        RESULTS.mkdir(exist_ok=True)
        path = RESULTS / f"{name}.png"
        self.page.screenshot(path=str(path))
        return path


@pytest.fixture()
def applet(browser_context: Any, live_server: str) -> Iterator[Applet]:
    page = browser_context.new_page()
    a = Applet(page, live_server).open()
    yield a
    assert not a.errors, f"errors in the page: {a.errors}"
