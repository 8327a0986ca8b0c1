"""The FastAPI application: ``create_app(settings)`` builds it, ``serve()`` runs it with uvicorn."""

from __future__ import annotations

import errno
import os
import socket
import sys
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from pathlib import Path

from fastapi import FastAPI
from fastapi.staticfiles import StaticFiles
from fastapi.templating import Jinja2Templates
from starlette.concurrency import run_in_threadpool
from starlette.types import ASGIApp

from pathviz.run import warm_up
from pathviz.web.assets import asset_dir
from pathviz.web.compute import Compute, WorkerCompute
from pathviz.web.errors import BodyLimit, ServeError, install_error_handlers
from pathviz.web.gate import ComputeGate
from pathviz.web.limits import RunLimiter
from pathviz.web.metrics import Metrics
from pathviz.web.routes import api, compare, docs, metrics, pages, scenarios, stream, teach
from pathviz.web.routes import structures as structure_routes
from pathviz.web.security import guard
from pathviz.web.server import hosts_hint, server_config, with_bound_host
from pathviz.web.settings import Settings
from pathviz.web.store import ScenarioStore, is_postgres_url
from pathviz.web.workers import WorkerPool

__all__ = ["create_app", "app_from_env", "serve", "url_for_host", "ServeError"]

DESCRIPTION = """Plan paths for nonholonomic robots with sampling-based planners.

REST endpoints return JSON; errors are `{"detail": [{"loc": [...], "msg": "..."}]}` with `loc`
relative to the request body (422 for a bad field, 413 for a body or scenario over the limits,
400 for unparseable JSON, 429 when too many runs are going on). The WebSocket `/ws/plan` streams
a run's events as they happen: see docs/protocol.md.
"""


class _App(FastAPI):
    """FastAPI behind pathviz's guard, which sits outside even the 500 handler (web/security.py)."""

    def build_middleware_stack(self) -> ASGIApp:
        return guard(super().build_middleware_stack(), self.state.settings)


@asynccontextmanager
async def _lifespan(app: FastAPI) -> AsyncIterator[None]:
    """Start-up: the planners' compiled kernels are made ready before the first request, and the
    worker processes (setting ``workers``) have started; at shut-down they stop."""
    await run_in_threadpool(warm_up)
    workers = app.state.settings.workers
    if not workers:
        _ready(app)
        yield
        return
    pool = WorkerPool(workers, app.state.settings.compute_slots)
    await pool.start()
    app.state.compute = WorkerCompute(app.state.gate, pool)
    _ready(app)
    try:
        yield
    finally:
        app.state.compute = Compute(app.state.gate)
        await pool.close()


def _ready(app: FastAPI) -> None:
    """Say so (``serve()``'s line with the URL), now that the kernels and workers are ready."""
    announce = getattr(app.state, "announce", None)
    if announce is not None:
        announce()


def create_app(settings: Settings | None = None) -> FastAPI:
    """A new application; each has its own settings, scenario store and run limits."""
    settings = settings if settings is not None else Settings()
    static_dir = asset_dir("static", settings.static_dir)
    templates_dir = asset_dir("templates", settings.templates_dir)
    app = _App(title="pathviz", version="0.1.0", description=DESCRIPTION, docs_url=None,
               redoc_url=None)
    app.router.lifespan_context = _lifespan
    app.state.settings = settings
    app.state.store = ScenarioStore(settings.store_target())
    app.state.limiter = RunLimiter(settings.max_runs, settings.max_runs_per_client)
    app.state.gate = ComputeGate(settings.compute_slots)
    app.state.compute = Compute(app.state.gate)  # worker processes from start-up (_lifespan)
    app.state.metrics = Metrics().bind(app.state)
    app.state.templates_dir = templates_dir
    templates = Jinja2Templates(directory=templates_dir)
    templates.env.globals["has_static"] = lambda path: (static_dir / path).is_file()
    app.state.templates = templates
    app.add_middleware(BodyLimit, max_bytes=settings.max_body_bytes,
                       timeout_s=settings.request_timeout_s)
    install_error_handlers(app)
    app.mount("/static", StaticFiles(directory=static_dir, check_dir=False), name="static")
    docs.mount_assets(app)
    app.include_router(structure_routes.router)
    for module in (api, compare, scenarios, stream, teach, docs, metrics, pages):
        app.include_router(module.router)
    return app


def app_from_env() -> FastAPI:
    """Factory for ``uvicorn --factory pathviz.web.app:app_from_env`` (settings from PATHVIZ_*)."""
    return create_app(Settings())


def default_workers(settings: Settings, workers: int | None) -> int:
    """The worker processes ``pathviz serve`` starts: ``workers`` if given (0: none, plan in
    threads), else ``PATHVIZ_WORKERS`` if set, else one per core this process may use."""
    if workers is not None:
        if not 0 <= workers <= 256:
            raise ServeError(f"--workers must be 0 to 256, not {workers}")
        return workers
    if "workers" in settings.model_fields_set:
        return settings.workers
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


def url_for_host(host: str, port: int) -> str:
    """The address to open in a browser for a server bound to ``host``.

    >>> url_for_host("0.0.0.0", 8000), url_for_host("::1", 80)
    ('http://127.0.0.1:8000/', 'http://[::1]:80/')
    """
    shown = {"0.0.0.0": "127.0.0.1", "::": "::1", "": "127.0.0.1"}.get(host, host)
    if ":" in shown:
        shown = f"[{shown}]"
    return f"http://{shown}:{port}/"


def _bind(host: str, port: int) -> socket.socket:
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((host, port))
    except (OSError, OverflowError) as exc:  # OverflowError: a port above 65535
        sock.close()
        code = getattr(exc, "errno", None)
        if code == errno.EADDRINUSE:
            why = f"port {port} is already in use on {host}; pick another with --port (0: any free)"
        elif code == errno.EACCES:
            why = f"port {port} needs more rights on {host}; pick one above 1023 with --port"
        else:
            why = (f"cannot listen on {host} port {port} ({getattr(exc, 'strerror', None) or exc});"
                   " check --host and --port")
        raise ServeError(why) from None
    sock.set_inheritable(True)
    return sock


def serve(host: str = "127.0.0.1", port: int = 8000, db: str | None = None,
          workers: int | None = None) -> None:
    """Run the server until interrupted; writes the URL to open on stdout once it is ready.

    ``port`` 0 picks a free port; ``db`` is the SQLite file for saved scenarios (default in the
    user's data directory) or a ``postgresql://`` URL of a database several servers share. The
    server answers to localhost, 127.0.0.1, ::1, ``host`` and the names of
    ``PATHVIZ_ALLOWED_HOSTS``; bound to all interfaces it says so on stdout.
    """
    import uvicorn

    if db and is_postgres_url(db):
        settings = Settings(database_url=db)
    else:
        settings = Settings(db_path=Path(db), database_url=None) if db else Settings()
    settings = with_bound_host(settings, host)
    settings = settings.model_copy(update={"workers": default_workers(settings, workers)})
    app = create_app(settings)
    sock = _bind(host, port)
    warm_up()  # compile (or load) the planners' kernels before saying the server is ready
    config = server_config(app, settings)

    def announce() -> None:  # from the app's start-up, once its worker processes are ready
        sys.stdout.write(f"pathviz is running at {url_for_host(host, sock.getsockname()[1])}\n")
        sys.stdout.write(hosts_hint(host, settings))
        sys.stdout.flush()

    app.state.announce = announce
    try:
        uvicorn.Server(config).run(sockets=[sock])
    finally:
        app.state.store.close()  # a PostgreSQL pool's connections end cleanly
