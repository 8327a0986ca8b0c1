"""The server's load for an admin, in the Prometheus text exposition format (``GET /metrics``).

Counted as they happen: events delivered to WebSocket clients, how long each run held its slot
(REST and WebSocket alike, a histogram) and the runs refused with 429 (by the limit hit). Read
when scraped: runs running and queued (waiting for their turn at a compute gate, in this
process or in a worker), clients with a run, and the worker processes busy (with a run) and
idle. Each app has its own registry (:class:`Metrics`), so tests and embedded apps do not mix.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from prometheus_client import CollectorRegistry, Counter, Histogram, generate_latest
from prometheus_client.core import GaugeMetricFamily
from prometheus_client.registry import Collector

__all__ = ["Metrics", "DURATION_BUCKETS"]

DURATION_BUCKETS = (0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0, 60.0, 120.0)
"""Upper bounds of the run duration histogram, s (a run's time budget is capped at 30 s by
default; a comparison may take twice that)."""


class _Load(Collector):
    """Gauges read from the app's limiter, compute gate and worker pool at each scrape."""

    def __init__(self, state: Any) -> None:
        self.state = state

    def collect(self) -> Iterator[GaugeMetricFamily]:
        limiter, gate = self.state.limiter, self.state.gate
        load = self.state.compute.load() or {"busy": 0, "idle": 0, "waiting": 0}
        queued = gate.waiting + load["waiting"]
        yield from (
            GaugeMetricFamily("pathviz_runs_running", "Runs holding a slot and not waiting for "
                              "their turn to compute", value=max(0, limiter.active - queued)),
            GaugeMetricFamily("pathviz_runs_queued", "Runs waiting for their turn at a compute "
                              "gate (fair between clients)", value=queued),
            GaugeMetricFamily("pathviz_clients_running", "Clients (addresses) with a run now",
                              value=limiter.clients),
            GaugeMetricFamily("pathviz_workers_busy", "Worker processes with at least one run",
                              value=load["busy"]),
            GaugeMetricFamily("pathviz_workers_idle", "Worker processes with no run",
                              value=load["idle"]),
        )


class Metrics:
    """The metrics of one app; :meth:`bind` hooks them to its limiter."""

    def __init__(self) -> None:
        self.registry = CollectorRegistry()
        self.events = Counter("pathviz_events_delivered", "Planner events sent to WebSocket "
                              "clients", registry=self.registry)
        self.durations = Histogram("pathviz_run_duration_seconds", "Wall-clock time a run "
                                   "held its slot, s", buckets=DURATION_BUCKETS,
                                   registry=self.registry)
        self.rejected = Counter("pathviz_rejected_requests", "Runs refused with 429, by the "
                                "limit hit (server or client)", ["limit"], registry=self.registry)
        for limit in ("server", "client"):
            self.rejected.labels(limit)  # both series exist from the start, at 0

    def bind(self, state: Any) -> Metrics:
        """Count the runs of ``state.limiter`` and read the load of ``state`` when scraped."""
        state.limiter.on_release = self.durations.observe
        state.limiter.on_refuse = lambda limit: self.rejected.labels(limit).inc()
        self.registry.register(_Load(state))
        return self

    def text(self) -> bytes:
        return generate_latest(self.registry)
