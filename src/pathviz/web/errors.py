"""Uniform error bodies ``{"detail": [{"loc": [...], "msg": ...}]}`` and the request size limit."""

from __future__ import annotations

import asyncio
import time
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from pathviz.scenario import ScenarioError
from pathviz.web.limits import TooManyRuns
from pathviz.web.planning import InputError, error_items

__all__ = ["install_error_handlers", "BodyLimit", "pydantic_items", "ERROR_RESPONSES"]

ERROR_RESPONSES: dict[int | str, dict[str, Any]] = {
    400: {"description": "Unparseable JSON"},
    413: {"description": "Body larger than the limit, or a scenario over the size limits"},
    422: {"description": "A field is missing or wrong: `loc` names it, `msg` says why"},
}


def pydantic_items(errors: Any, drop_body: bool = True) -> list[dict[str, Any]]:
    """pydantic's errors as ``{loc, msg}`` with locations relative to the JSON body."""
    out = []
    for e in errors:
        loc = list(e.get("loc", ()))
        if drop_body and loc and loc[0] == "body":
            loc = loc[1:]
        out.append({"loc": loc, "msg": str(e.get("msg", "invalid"))})
    return out


def _detail(status: int, items: list[dict[str, Any]]) -> JSONResponse:
    return JSONResponse({"detail": items}, status_code=status)


async def _on_validation(_: Request, exc: RequestValidationError) -> JSONResponse:
    errs = exc.errors()
    bad_json = [e for e in errs if e.get("type") == "json_invalid"]
    if bad_json:
        why = bad_json[0].get("ctx", {}).get("error", "")
        return _detail(400, [{"loc": ["body"], "msg": f"body is not valid JSON: {why}".strip()}])
    return _detail(422, pydantic_items(errs))


async def _on_input(_: Request, exc: InputError) -> JSONResponse:
    return _detail(exc.status, exc.errors)


async def _on_scenario(_: Request, exc: ScenarioError) -> JSONResponse:
    return _detail(413 if exc.too_large else 422, error_items(exc))


async def _on_busy(_: Request, exc: TooManyRuns) -> JSONResponse:
    return JSONResponse({"detail": str(exc)}, status_code=429, headers={"Retry-After": "1"})


def install_error_handlers(app: FastAPI) -> None:
    app.add_exception_handler(RequestValidationError, _on_validation)  # type: ignore[arg-type]
    app.add_exception_handler(InputError, _on_input)  # type: ignore[arg-type]
    app.add_exception_handler(ScenarioError, _on_scenario)  # type: ignore[arg-type]
    app.add_exception_handler(TooManyRuns, _on_busy)  # type: ignore[arg-type]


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
        resp = JSONResponse({"detail": [{"loc": ["body"], "msg": msg}]}, status_code=status)
        await resp(scope, receive, send)
