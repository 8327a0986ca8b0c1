"""The app's guard: security headers, allowed hosts and origins, and WebSockets per client.

:func:`guard` wraps the whole application, outside even the handler of unexpected errors, so every
response carries the headers: pages, the API, static files, error bodies, 404s and 500s.

The Content-Security-Policy allows only pathviz's own assets:

- ``script-src 'self'``: no inline script and no ``eval`` anywhere. The applet and the lessons are
  ES modules under ``/static``, the Swagger UI at ``/docs`` starts from a file (routes/docs.py).
- ``style-src 'self'``, without ``'unsafe-inline'``: stylesheets are files (KaTeX's included).
  Styles that scripts set through the DOM (``element.style.width = ...``, which the applet and
  KaTeX's ``render`` and auto-render use for every formula) are not inline styles to CSP and keep
  working; what is refused is ``<style>`` elements and ``style="..."`` attributes, from templates
  or from ``innerHTML``. Allowing them would buy nothing pathviz uses: KaTeX writes a style
  attribute only for ``\\fcolorbox`` and ``\\pmb`` in its hidden MathML copy and for the colour of
  a formula it cannot parse, so a lesson renders the same without it. Keep templates free of
  ``style=`` and inline ``<script>``; set styles from the page's modules.
- ``img-src 'self' data:``: the pages' empty ``data:`` favicon and Swagger UI's ``data:`` icons.
  The applet draws on a canvas and downloads scenarios as ``blob:`` links (a download is no load).
- ``connect-src 'self'`` plus the page's own ``ws://``/``wss://`` origin (browsers before Chrome 71
  and Safari 16 do not count same-origin WebSockets as ``'self'``).
- ``frame-ancestors 'self'`` (and ``X-Frame-Options: SAMEORIGIN`` for older browsers): no other site
  frames pathviz. ``object-src 'none'``, ``base-uri 'none'``, ``form-action 'self'``.

Host checking refuses requests whose ``Host`` is not localhost, 127.0.0.1, ::1, the address the
server is bound to or a name of ``PATHVIZ_ALLOWED_HOSTS``, so a page that rebinds its own name to
127.0.0.1 cannot talk to a local pathviz (its requests carry its own name). ``/ws/plan`` also
needs an ``Origin`` that is the server's own or listed in ``PATHVIZ_ALLOWED_ORIGINS`` (a missing
Origin, from a script rather than a browser, is fine): browsers let any page open WebSockets
anywhere, so without this any site a student visits could run plans on their pathviz.
"""

from __future__ import annotations

import logging
import re
from collections import Counter
from collections.abc import Iterable
from typing import TYPE_CHECKING

from starlette.datastructures import Headers, MutableHeaders
from starlette.requests import HTTPConnection
from starlette.responses import JSONResponse
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from pathviz.web.i18n import lang_of, localize

if TYPE_CHECKING:
    from pathviz.web.settings import Settings

__all__ = ["CSP_DIRECTIVES", "SECURITY_HEADERS", "LOCAL_HOSTS", "guard", "split_host",
           "split_origin", "HostPatterns", "OriginList", "SecurityHeaders", "HostCheck",
           "OriginCheck", "SocketCap"]

log = logging.getLogger(__name__)

CSP_DIRECTIVES = ("default-src 'self'", "script-src 'self'", "style-src 'self'",
                  "img-src 'self' data:", "font-src 'self'", "connect-src 'self'",
                  "object-src 'none'", "base-uri 'none'", "form-action 'self'",
                  "frame-ancestors 'self'")
LOCAL_HOSTS = ("localhost", "127.0.0.1", "::1")  # always served: no other site has these names
SECURITY_HEADERS = {"x-content-type-options": "nosniff", "x-frame-options": "SAMEORIGIN",
                    "referrer-policy": "same-origin", "cross-origin-opener-policy": "same-origin",
                    "cross-origin-resource-policy": "same-origin"}

_HOST = re.compile(r"(?:\[(?P<v6>[0-9a-f:.]+)\]|(?P<name>[a-z0-9_.-]+))(?::(?P<port>[0-9]{1,5}))?")
_ORIGIN = re.compile(r"(?P<scheme>https?)://(?P<host>[^/?#@]+)")
_PORTS = {"http": 80, "https": 443}


def split_host(value: str) -> tuple[str, int | None] | None:
    """A ``Host`` header as (name in lower case without brackets, port), or None if malformed.

    >>> split_host("[::1]:8000"), split_host("LocalHost."), split_host("a b"), split_host("x:99999")
    (('::1', 8000), ('localhost', None), None, None)
    """
    m = _HOST.fullmatch(value.strip().lower())
    if m is None or (m["port"] is not None and int(m["port"]) > 65535):
        return None
    return (m["v6"] or m["name"]).rstrip("."), int(m["port"]) if m["port"] else None


def split_origin(value: str) -> tuple[str, str, int] | None:
    """An origin as (scheme, host, port with the scheme's default), or None if it is not one.

    >>> split_origin("HTTP://Lecture.lan"), split_origin("null")
    (('http', 'lecture.lan', 80), None)
    """
    m = _ORIGIN.fullmatch(value.strip().lower())
    host = split_host(m["host"]) if m else None
    if m is None or host is None:
        return None
    return m["scheme"], host[0], host[1] if host[1] is not None else _PORTS[m["scheme"]]


def _http_scheme(scope: Scope) -> str:
    return "https" if scope.get("scheme") in ("https", "wss") else "http"


async def _refuse(scope: Scope, receive: Receive, send: Send, status: int, loc: list[str],
                  msg: str) -> None:
    """A ``{"detail": [{loc, msg}]}`` answer; a WebSocket is refused before it is accepted."""
    if scope["type"] == "websocket":
        await receive()  # websocket.connect
        if "websocket.http.response" not in scope.get("extensions", {}):
            await send({"type": "websocket.close", "code": 1008, "reason": msg[:120]})
            return
    lang = lang_of(HTTPConnection(scope))
    await JSONResponse({"detail": localize([{"loc": loc, "msg": msg}], lang)}, status,
                       headers={"Content-Language": lang})(scope, receive, send)


class SecurityHeaders:
    """ASGI middleware: the CSP and the other security headers on every response."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app
        self.csp = "; ".join(CSP_DIRECTIVES)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        csp = self._policy(scope)

        async def send_with_headers(message: Message) -> None:
            if message["type"] in ("http.response.start", "websocket.http.response.start"):
                headers = MutableHeaders(scope=message)
                headers.setdefault("content-security-policy", csp)
                for name, value in SECURITY_HEADERS.items():
                    headers.setdefault(name, value)
            await send(message)

        await self.app(scope, receive, send_with_headers)

    def _policy(self, scope: Scope) -> str:
        host = Headers(scope=scope).get("host", "")
        if split_host(host) is None:
            return self.csp
        ws = "wss" if _http_scheme(scope) == "https" else "ws"
        own = f"{ws}://{host.strip().lower()}"
        return self.csp.replace("connect-src 'self'", f"connect-src 'self' {own}")


class HostPatterns:
    """The hosts a server answers to; raises ValueError for a pattern that is no host.

    A pattern is a name or address (``lecture.lan``, ``192.168.1.20``, ``::1``), optionally with a
    port that must then match too; ``*.lan`` allows the names under ``lan``; ``*`` allows any.

    >>> hosts = HostPatterns(["localhost", "*.lan", "pc:8000"])
    >>> [hosts.allows(h) for h in ("localhost:1", "a.lan", "lan", "pc:8000", "pc:8001")]
    [True, True, False, True, False]
    """

    def __init__(self, patterns: Iterable[str]) -> None:
        self.any = False
        self.exact: set[tuple[str, int | None]] = set()
        self.domains: list[str] = []
        for pattern in patterns:
            if pattern == "*":
                self.any = True
            elif pattern.startswith("*.") and split_host(pattern[2:]) is not None:
                self.domains.append(pattern[1:].lower())
            else:
                bare_v6 = pattern.count(":") > 1 and not pattern.startswith("[")
                parsed = split_host(f"[{pattern}]" if bare_v6 else pattern)
                if parsed is None:
                    raise ValueError(f"{pattern!r} is not a host name or address")
                self.exact.add(parsed)

    def allows(self, host: str) -> bool:
        if self.any:
            return True
        parsed = split_host(host)
        if parsed is None:
            return False
        name, port = parsed
        return ((name, None) in self.exact or (name, port) in self.exact
                or any(name.endswith(d) for d in self.domains))


class OriginList:
    """The origins besides the server's own that may open WebSockets; ValueError for a bad one.

    An origin is ``scheme://host[:port]``, or ``null``; ``*`` allows any.
    """

    def __init__(self, origins: Iterable[str]) -> None:
        self.any = False
        self.origins: set[tuple[str, str, int] | str] = set()
        for origin in origins:
            parsed = split_origin(origin)
            if origin == "*":
                self.any = True
            elif origin == "null":
                self.origins.add(origin)
            elif parsed is None:
                raise ValueError(f"{origin!r} is not an origin like http://host:port")
            else:
                self.origins.add(parsed)

    def allows(self, scope: Scope, origin: str) -> bool:
        """Whether ``origin`` may open a WebSocket that arrived as ``scope``."""
        parsed = split_origin(origin)
        if self.any or (parsed or origin) in self.origins:
            return True
        host = split_host(Headers(scope=scope).get("host", ""))
        if parsed is None or host is None:
            return False
        scheme = _http_scheme(scope)
        return parsed == (scheme, host[0], host[1] if host[1] is not None else _PORTS[scheme])


class HostCheck:
    """ASGI middleware: 400 for a request (HTTP or WebSocket) whose ``Host`` is not allowed."""

    def __init__(self, app: ASGIApp, allowed: Iterable[str]) -> None:
        self.app = app
        self.hosts = HostPatterns(allowed)
        self._logged: set[str] = set()

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        host = Headers(scope=scope).get("host")
        if host is not None and self.hosts.allows(host):
            await self.app(scope, receive, send)
            return
        if host is None:
            msg = "the Host header is missing"
        else:
            msg = f"host {host[:100]!r} is not allowed here: add it to PATHVIZ_ALLOWED_HOSTS"
            if len(self._logged) < 64 and host not in self._logged:
                self._logged.add(host)
                log.warning("refused a request: %s", msg)
        await _refuse(scope, receive, send, 400, ["header", "host"], msg)


class OriginCheck:
    """ASGI middleware: a WebSocket from a foreign ``Origin`` is refused (403) before it opens.

    The server's own origin is the scheme and ``Host`` the request came with; ``allowed`` adds
    to it. A request without Origin (a script, not a browser) is let through.
    """

    def __init__(self, app: ASGIApp, allowed: Iterable[str]) -> None:
        self.app = app
        self.origins = OriginList(allowed)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        origin = Headers(scope=scope).get("origin") if scope["type"] == "websocket" else None
        if origin is None or self.origins.allows(scope, origin):
            await self.app(scope, receive, send)
            return
        await _refuse(scope, receive, send, 403, ["header", "origin"],
                      f"origin {origin[:100]!r} may not open WebSockets here: add it to "
                      "PATHVIZ_ALLOWED_ORIGINS")


class SocketCap:
    """ASGI middleware: at most ``per_client`` WebSockets open at once per client address.

    One more is accepted and closed at once with code 1013 (try again later) and a reason saying
    so, which the applet shows.
    """

    def __init__(self, app: ASGIApp, per_client: int) -> None:
        self.app = app
        self.per_client = per_client
        self.open: Counter[str] = Counter()

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "websocket":
            await self.app(scope, receive, send)
            return
        client = scope["client"][0] if scope.get("client") else "unknown"
        if self.open[client] >= self.per_client:
            await receive()  # websocket.connect
            await send({"type": "websocket.accept"})
            await send({"type": "websocket.close", "code": 1013, "reason":
                        f"too many connections from this address (at most {self.per_client})"})
            return
        self.open[client] += 1
        try:
            await self.app(scope, receive, send)
        finally:
            self.open[client] -= 1
            if self.open[client] <= 0:
                del self.open[client]


def guard(app: ASGIApp, settings: Settings) -> ASGIApp:
    """``app`` behind, outermost first: the headers, the Host check, the Origin check, the cap.

    Refused origins and hosts never count against a client's sockets.
    """
    inner: ASGIApp = SocketCap(app, settings.max_sockets_per_client)
    inner = OriginCheck(inner, settings.allowed_origins)
    inner = HostCheck(inner, (*LOCAL_HOSTS, *settings.allowed_hosts))
    return SecurityHeaders(inner)
