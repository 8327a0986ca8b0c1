"""Uniform error bodies ``{"detail": [{"loc": [...], "msg": ...}]}`` and the request size limit."""

from __future__ import annotations

import asyncio
import logging
import time
from collections.abc import Mapping
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exception_handlers import http_exception_handler
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, Response
from starlette.exceptions import HTTPException
from starlette.requests import HTTPConnection
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from pathviz.scenario import ScenarioError
from pathviz.web.i18n import lang_of, localize
from pathviz.web.limits import TooManyRuns
from pathviz.web.planning import InputError, error_items
from pathviz.web.runner import Overdue
from pathviz.web.schemas import ErrorResponse, NotFound
from pathviz.web.store import StoreUnavailable

__all__ = ["install_error_handlers", "BodyLimit", "pydantic_items", "ERROR_RESPONSES",
           "BUSY_RESPONSES", "NOT_FOUND", "INTERNAL", "ServeError"]

INTERNAL = "internal error (the server logged it); try again or report the request"
log = logging.getLogger(__name__)


class ServeError(Exception):
    """The server cannot start (a port in use, say); the message says why and what to do."""


def _documented(description: str) -> dict[str, Any]:
    return {"description": description, "model": ErrorResponse}


ERROR_RESPONSES: dict[int | str, dict[str, Any]] = {
    400: _documented("Not JSON: not UTF-8, unparseable, or nested too deeply for the parser"),
    413: _documented("Body larger than the limit, or a scenario over the size limits"),
    422: _documented("A field is missing or wrong: `loc` names it, `msg` says why"),
}
BUSY_RESPONSES: dict[int | str, dict[str, Any]] = {
    **ERROR_RESPONSES,
    429: _documented("Too many runs at once (on the server, or from this client)"),
    503: _documented("The server was too busy to finish the run in time"),
}
NOT_FOUND: dict[int | str, dict[str, Any]] = {404: {"description": "Not found", "model": NotFound}}


def pydantic_items(errors: Any, drop_body: bool = True) -> list[dict[str, Any]]:
    """pydantic's errors as ``{loc, msg}`` with locations relative to the JSON body."""
    out = []
    for e in errors:
        loc = list(e.get("loc", ()))
        if drop_body and loc and loc[0] == "body":
            loc = loc[1:] or loc  # the body itself stays ["body"]
        out.append({"loc": loc, "msg": str(e.get("msg", "invalid"))})
    return out


def _detail(conn: HTTPConnection, status: int, items: list[dict[str, Any]],
            headers: Mapping[str, str] | None = None) -> JSONResponse:
    """The error body, each item with its ``type`` code and ``msg`` in the asked language."""
    lang = lang_of(conn)
    return JSONResponse({"detail": localize(items, lang)}, status_code=status,
                        headers={**(headers or {}), "Content-Language": lang,
                                 "Vary": "Accept-Language"})


async def _on_validation(request: Request, exc: RequestValidationError) -> JSONResponse:
    errs = exc.errors()
    bad_json = [e for e in errs if e.get("type") == "json_invalid"]
    if bad_json:
        why = bad_json[0].get("ctx", {}).get("error", "")
        return _detail(request, 400,
                       [{"loc": ["body"], "msg": f"body is not valid JSON: {why}".strip()}])
    return _detail(request, 422, pydantic_items(errs))


async def _on_input(request: Request, exc: InputError) -> JSONResponse:
    return _detail(request, exc.status, exc.errors)


async def _on_scenario(request: Request, exc: ScenarioError) -> JSONResponse:
    return _detail(request, 413 if exc.too_large else 422, error_items(exc))


async def _on_busy(request: Request, exc: TooManyRuns) -> JSONResponse:
    return _detail(request, 429, [{"loc": [], "msg": str(exc)}],
                   {"Retry-After": str(exc.retry_after_s)})


async def _on_overdue(request: Request, exc: Overdue) -> JSONResponse:
    return _detail(request, 503, [{"loc": [], "msg": str(exc)}], {"Retry-After": "1"})


async def _on_store(request: Request, exc: StoreUnavailable) -> JSONResponse:
    log.warning("%s %s: saved-scene database not answering: %s", request.method,
                request.url.path, exc.__cause__)
    return _detail(request, 503, [{"loc": [], "msg": str(exc)}], {"Retry-After": "5"})


async def _on_http(request: Request, exc: HTTPException) -> Response:
    """FastAPI's own 400 (a body it could not parse) in the documented shape, on every route."""
    if exc.status_code in (400, 413) and isinstance(exc.detail, str):
        return _detail(request, exc.status_code, [{"loc": ["body"], "msg": exc.detail}],
                       exc.headers)
    if isinstance(exc.detail, list):  # BadJSON: its errors, already in the documented shape
        return _detail(request, exc.status_code, exc.detail, exc.headers)
    return await http_exception_handler(request, exc)


async def _on_bug(request: Request, exc: Exception) -> JSONResponse:
    """Anything unexpected: logged with its traceback; the client learns nothing internal."""
    log.error("%s %s failed", request.method, request.url.path, exc_info=exc)
    return _detail(request, 500, [{"loc": [], "msg": INTERNAL}])


def install_error_handlers(app: FastAPI) -> None:
    app.add_exception_handler(RequestValidationError, _on_validation)  # type: ignore[arg-type]
    app.add_exception_handler(InputError, _on_input)  # type: ignore[arg-type]
    app.add_exception_handler(ScenarioError, _on_scenario)  # type: ignore[arg-type]
    app.add_exception_handler(TooManyRuns, _on_busy)  # type: ignore[arg-type]
    app.add_exception_handler(Overdue, _on_overdue)  # type: ignore[arg-type]
    app.add_exception_handler(StoreUnavailable, _on_store)  # type: ignore[arg-type]
    app.add_exception_handler(HTTPException, _on_http)  # type: ignore[arg-type]
    app.add_exception_handler(Exception, _on_bug)


class BodyLimit:
    """ASGI middleware: 413 for HTTP bodies over ``max_bytes`` (declared or actually sent), 408
    for a body that takes longer than ``timeout_s`` to arrive."""

    def __init__(self, app: ASGIApp, max_bytes: int, timeout_s: float = 10.0) -> None:
        self.app = app
        self.max_bytes = max_bytes
        self.timeout_s = timeout_s

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        declared = dict(scope.get("headers") or []).get(b"content-length")
        if declared is not None and (not declared.isdigit() or int(declared) > self.max_bytes):
            await self._reject(scope, receive, send)
            return
        chunks: list[bytes] = []
        size = 0
        deadline = time.monotonic() + self.timeout_s
        while True:
            try:
                msg = await asyncio.wait_for(receive(), deadline - time.monotonic())
            except TimeoutError:
                await self._reject(scope, receive, send, 408,
                                   f"request body not received within {self.timeout_s:g} s")
                return
            if msg["type"] != "http.request":
                break  # disconnected
            chunks.append(msg.get("body", b""))
            size += len(chunks[-1])
            if size > self.max_bytes:
                await self._reject(scope, receive, send)
                return
            if not msg.get("more_body", False):
                break
        body = b"".join(chunks)
        sent = False

        async def replay() -> Message:
            nonlocal sent
            if not sent:
                sent = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()

        await self.app(scope, replay, send)

    async def _reject(self, scope: Scope, receive: Receive, send: Send, status: int = 413,
                      msg: str = "") -> None:
        msg = msg or f"request body larger than {self.max_bytes} bytes"
        resp = _detail(HTTPConnection(scope), status, [{"loc": ["body"], "msg": msg}])
        await resp(scope, receive, send)
