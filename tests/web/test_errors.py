"""The body-size and body-time limits of the ASGI middleware, driven directly."""

from __future__ import annotations

import asyncio
import json
from concurrent.futures import ThreadPoolExecutor

from pathviz.web.errors import BodyLimit


async def _echo(scope, receive, send):
    body = b""
    while True:
        msg = await receive()
        body += msg.get("body", b"")
        if not msg.get("more_body"):
            break
    await send({"type": "http.response.start", "status": 200, "headers": []})
    await send({"type": "http.response.body", "body": body})


def _call(app, messages, headers=()):
    sent = []
    queue = list(messages)

    async def receive():
        if queue:
            item = queue.pop(0)
            if item == "hang":
                await asyncio.sleep(3600)
            return item
        await asyncio.sleep(3600)

    async def send(msg):
        sent.append(msg)

    scope = {"type": "http", "method": "POST", "path": "/", "headers": list(headers)}
    # A fresh thread has no running event loop even when another test's (Playwright's) does.
    with ThreadPoolExecutor(1) as pool:
        pool.submit(asyncio.run, asyncio.wait_for(app(scope, receive, send), 5)).result()
    status = sent[0]["status"]
    body = b"".join(m.get("body", b"") for m in sent[1:])
    return status, body


def test_small_bodies_pass_through_whole():
    app = BodyLimit(_echo, max_bytes=10)
    parts = [{"type": "http.request", "body": b"abc", "more_body": True},
             {"type": "http.request", "body": b"def", "more_body": False}]
    assert _call(app, parts) == (200, b"abcdef")


def test_declared_and_counted_sizes_over_the_limit_are_413():
    app = BodyLimit(_echo, max_bytes=5)
    status, body = _call(app, [], headers=[(b"content-length", b"6")])
    assert status == 413 and json.loads(body)["detail"][0]["loc"] == ["body"]
    parts = [{"type": "http.request", "body": b"abcd", "more_body": True},
             {"type": "http.request", "body": b"ef", "more_body": True}, "hang"]
    assert _call(app, parts)[0] == 413


def test_a_body_that_never_ends_is_408():
    app = BodyLimit(_echo, max_bytes=100, timeout_s=0.2)
    parts = [{"type": "http.request", "body": b"abc", "more_body": True}, "hang"]
    status, body = _call(app, parts)
    assert status == 408 and "0.2 s" in json.loads(body)["detail"][0]["msg"]
