"""Admission of planner runs: at most so many at once per server and per client address."""

from __future__ import annotations

import threading
from collections import Counter
from collections.abc import Mapping
from typing import Any

from pathviz.planners import Planner
from pathviz.scenario import ScenarioError
from pathviz.web.settings import Settings

__all__ = ["RunLimiter", "TooManyRuns", "Slot", "capped_params", "param_caps"]


class TooManyRuns(Exception):
    """No slot free: the message says which limit was hit (HTTP and WS code 429)."""


class Slot:
    """A held run slot; :meth:`release` is idempotent and safe from any thread."""

    def __init__(self, limiter: RunLimiter, client: str) -> None:
        self._limiter = limiter
        self._client = client
        self._held = True

    def release(self) -> None:
        with self._limiter._lock:
            if self._held:
                self._held = False
                self._limiter._release(self._client)


class RunLimiter:
    """Counts runs in progress (thread safe; a slot lives until the run's worker thread ends)."""

    def __init__(self, max_runs: int, max_per_client: int) -> None:
        self.max_runs = max_runs
        self.max_per_client = max_per_client
        self._lock = threading.Lock()
        self._total = 0
        self._clients: Counter[str] = Counter()

    @property
    def active(self) -> int:
        return self._total

    def acquire(self, client: str) -> Slot:
        with self._lock:
            if self._total >= self.max_runs:
                raise TooManyRuns(f"too many runs on this server (at most {self.max_runs} at once)")
            if self._clients[client] >= self.max_per_client:
                raise TooManyRuns(
                    f"too many runs from this client (at most {self.max_per_client} at once)")
            self._total += 1
            self._clients[client] += 1
        return Slot(self, client)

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
