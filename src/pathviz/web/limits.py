"""Admission of planner runs: at most so many at once per server and per client address.

A client is the address the request comes from (``conn.client.host``; behind a reverse proxy,
the address the proxy forwards when uvicorn is told to trust it, ``--forwarded-allow-ips``), so
every tab and socket of one student's browser counts together. A refusal says when to try
again: the median time recent runs held their slot, rounded up, 1 to 60 s.
"""

from __future__ import annotations

import math
import statistics
import threading
import time
from collections import Counter, deque
from collections.abc import Callable, Mapping
from typing import Any

from pathviz.planners import Planner
from pathviz.scenario import ScenarioError
from pathviz.web.settings import Settings

__all__ = ["RunLimiter", "TooManyRuns", "Slot", "capped_params", "param_caps"]


class TooManyRuns(Exception):
    """No slot free: the message says which limit was hit (HTTP and WS code 429), ``limit``
    which (``server`` or ``client``) and ``retry_after_s`` when to try again."""

    def __init__(self, message: str, limit: str = "server", retry_after_s: int = 1) -> None:
        super().__init__(message)
        self.limit, self.retry_after_s = limit, retry_after_s


class Slot:
    """A held run slot; :meth:`release` is idempotent and safe from any thread."""

    def __init__(self, limiter: RunLimiter, client: str) -> None:
        self._limiter = limiter
        self._client = client
        self._held = True
        self.since = time.perf_counter()

    def release(self) -> None:
        with self._limiter._lock:
            if not self._held:
                return
            self._held = False
            self._limiter._release(self._client)
            held_s = time.perf_counter() - self.since
            self._limiter.recent.append(held_s)
        if self._limiter.on_release is not None:
            self._limiter.on_release(held_s)


class RunLimiter:
    """Counts runs in progress (thread safe; a slot lives until the run's worker thread ends)."""

    def __init__(self, max_runs: int, max_per_client: int) -> None:
        self.max_runs = max_runs
        self.max_per_client = max_per_client
        self._lock = threading.Lock()
        self._total = 0
        self._clients: Counter[str] = Counter()
        self.recent: deque[float] = deque(maxlen=32)  # how long the last runs held a slot, s
        self.on_release: Callable[[float], None] | None = None  # (held_s): for the metrics
        self.on_refuse: Callable[[str], None] | None = None  # (limit)

    @property
    def active(self) -> int:
        return self._total

    @property
    def clients(self) -> int:
        """Clients with a run now."""
        return len(self._clients)

    def retry_after_s(self) -> int:
        """When a refused client may try again, s: the median slot time of recent runs."""
        with self._lock:
            held = statistics.median(self.recent) if self.recent else 1.0
        return min(60, max(1, math.ceil(held)))

    def acquire(self, client: str) -> Slot:
        with self._lock:
            if self._total >= self.max_runs:
                limit, most = "server", self.max_runs
            elif self._clients[client] >= self.max_per_client:
                limit, most = "client", self.max_per_client
            else:
                self._total += 1
                self._clients[client] += 1
                return Slot(self, client)
        if self.on_refuse is not None:
            self.on_refuse(limit)
        where = "on this server" if limit == "server" else "from this client"
        raise TooManyRuns(f"too many runs {where} (at most {most} at once)", limit,
                          self.retry_after_s())

    def _release(self, client: str) -> None:
        self._total -= 1
        self._clients[client] -= 1
        if self._clients[client] <= 0:
            del self._clients[client]


# (planner parameter, the Settings field capping it)
_CAPS = (("max_nodes", "max_run_nodes"), ("max_iterations", "max_run_iterations"),
         ("time_limit", "max_run_seconds"))


def param_caps(settings: Settings, max_seconds: float | None = None) -> dict[str, Any]:
    """``{parameter: largest value a run may ask for}``; ``max_seconds`` lowers the time cap."""
    out: dict[str, Any] = {name: getattr(settings, cap_name) for name, cap_name in _CAPS}
    if max_seconds is not None:
        out["time_limit"] = min(out["time_limit"], max_seconds)
    return out


def capped_params(planner: type[Planner], params: Mapping[str, Any] | None,
                  settings: Settings, max_seconds: float | None = None) -> dict[str, Any]:
    """``params`` with the budgets bounded by the server's caps.

    A budget the request leaves out gets the planner's default, lowered to the cap if needed; a
    budget asked for above the cap is refused (ScenarioError at ``params.<name>``).
    ``max_seconds`` lowers the time cap further (REST requests are bounded by their timeout).
    """
    out = dict(params or {})
    declared = {p.name: p for p in planner.params}
    for name, cap in param_caps(settings, max_seconds).items():
        if name not in declared:
            continue
        value = out.get(name)
        if name not in out:
            out[name] = min(declared[name].default, declared[name].kind(cap))
        elif isinstance(value, int | float) and not isinstance(value, bool) and value > cap:
            raise ScenarioError.at(["params", name], f"must be at most {cap:g} on this server")
    return out
