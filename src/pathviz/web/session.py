"""One WebSocket connection on ``/ws/plan``: reads messages, owns the run, reports errors."""

from __future__ import annotations

import asyncio
import contextlib
import logging
from collections.abc import Awaitable, Callable
from typing import Any

from starlette.concurrency import run_in_threadpool
from starlette.types import Message
from starlette.websockets import WebSocket, WebSocketState

from pathviz.planners.prm import PRM
from pathviz.problem import Termination
from pathviz.query import query
from pathviz.run import get_planner
from pathviz.scenario import ScenarioError
from pathviz.web.compute import Compute, ProcessPump
from pathviz.web.errors import INTERNAL
from pathviz.web.gate import ComputeGate
from pathviz.web.i18n import classify, joined, lang_of, localize, translate
from pathviz.web.limits import RunLimiter, TooManyRuns
from pathviz.web.messages import (
    BadMessage,
    Control,
    PlanMessage,
    QueryMessage,
    SpeedMessage,
    StepMessage,
    parse_message,
)
from pathviz.web.metrics import Metrics
from pathviz.web.planning import InputError, prepare
from pathviz.web.playback import StreamRun
from pathviz.web.roadmaps import Kept, NoRoadmap, RoadmapKeeper, RoadmapStore
from pathviz.web.runner import EventPump, encode
from pathviz.web.settings import Settings

__all__ = ["StreamSession"]

log = logging.getLogger(__name__)
_INLINE_BYTES = 64 * 1024


class StreamSession:
    """Serves one client: at most one run at a time (a new ``plan`` cancels the current run)."""

    def __init__(self, ws: WebSocket, settings: Settings, limiter: RunLimiter, client: str,
                 gate: ComputeGate | None = None) -> None:
        self.ws, self.settings, self.limiter, self.client = ws, settings, limiter, client
        self.gate = gate
        self.compute: Compute = ws.app.state.compute  # threads here, or worker processes
        self.metrics: Metrics | None = getattr(ws.app.state, "metrics", None)
        self.lock = asyncio.Lock()
        self.run: StreamRun | None = None
        self.runs = 0
        self.roadmaps = RoadmapKeeper(settings, RoadmapStore.of(ws.app.state, settings),
                                      self._notify)
        self.notes: set[asyncio.Task[None]] = set()

    async def serve(self) -> None:
        await self.ws.accept()
        try:
            while True:
                msg = await self.ws.receive()
                if msg["type"] == "websocket.disconnect":
                    break
                try:
                    await self._handle(msg)
                except Exception as exc:  # a bug: say so and go on serving, if the socket allows
                    if not self.connected:
                        raise
                    await self.report(exc)
        except Exception as exc:
            if self.connected:  # not the client leaving: end with a close frame that says why
                log.exception("WebSocket session failed", exc_info=exc)
                with contextlib.suppress(Exception):
                    await self.ws.close(1011, "internal error")
        finally:
            self.roadmaps.drop("the connection closed", tell=False)
            if self.run is not None:
                self.run.abandon()

    @property
    def connected(self) -> bool:
        return (self.ws.client_state is WebSocketState.CONNECTED
                and self.ws.application_state is WebSocketState.CONNECTED)

    async def send(self, obj: dict[str, Any]) -> None:
        async with self.lock:
            await self.ws.send_text(encode(obj))

    async def error(self, message: str, code: int, loc: list[Any] | None = None,
                    run: int | None = None, errors: list[dict[str, Any]] | None = None,
                    **extra: Any) -> None:
        lang = lang_of(self.ws)  # ?lang=cs on the socket's URL: reasons in Czech
        items = localize(errors or [], lang)
        text = joined(items) if items else translate(message, lang)
        await self.send({"type": "error", "message": text, "loc": loc or [], "code": code,
                         "run": run, "errors": items, "message_type": classify(message)[0],
                         **extra})

    async def report(self, exc: BaseException, run: int | None = None) -> None:
        """Turn an exception from checking or running a plan into an ``error`` message; the
        message of an unexpected exception stays in the server's log."""
        if not self.connected:
            return
        if isinstance(exc, ScenarioError):
            exc = InputError.from_scenario(exc)
        if isinstance(exc, InputError):
            first = exc.errors[0] if exc.errors else {"loc": [], "msg": str(exc)}
            await self.error(str(exc), exc.status, list(first["loc"]), run, exc.errors)
        else:
            log.exception("run %s failed", run, exc_info=exc)
            await self.error(INTERNAL, 500, run=run)

    async def _handle(self, raw: Message) -> None:
        text = raw.get("text")
        if text is None:
            try:
                text = (raw.get("bytes") or b"").decode("utf-8")
            except UnicodeDecodeError:
                await self.error("messages are UTF-8 JSON text", 400)
                return
        if len(text) > self.settings.max_body_bytes or (
                len(text.encode("utf-8")) > self.settings.max_body_bytes):
            await self.error(f"message larger than {self.settings.max_body_bytes} bytes", 413)
            return
        try:
            big = len(text) > _INLINE_BYTES  # large scenes are decoded off the event loop
            msg = await run_in_threadpool(parse_message, text) if big else parse_message(text)
        except BadMessage as exc:
            await self.error(exc.message, exc.code, exc.loc)
            return
        if isinstance(msg, PlanMessage):
            await self._plan(msg)
        elif isinstance(msg, QueryMessage):
            await self._query(msg)
        elif msg.type == "ping":
            await self.send({"type": "pong"})
        else:
            await self._control(msg)

    async def _plan(self, msg: PlanMessage) -> None:
        if self.run is not None and not self.run.done:
            await self.run.stop()
        self.roadmaps.drop("a new plan on this connection replaced it", tell=False)
        try:
            job = await run_in_threadpool(prepare, msg, self.settings)  # shapely checks: off-loop
            slot = self.limiter.acquire(self.client)
        except InputError as exc:
            await self.report(exc)
            return
        except TooManyRuns as exc:
            await self.error(str(exc), 429, retry_after_s=exc.retry_after_s)
            return
        keep = issubclass(get_planner(job.planner), PRM)  # its roadmap stays in this process
        make = EventPump if keep else self.compute.pump
        self._start(msg, make(job.scenario, job.planner, job.params, job.seed, slot,
                              **self._pumping()), on_done=self._keep if keep else None)

    def _pumping(self) -> dict[str, Any]:
        """The streaming settings of the next run's :class:`EventPump`."""
        s = self.settings
        return {"chunk_events": s.chunk_events, "chunk_seconds": s.compute_slice_s,
                "depth": s.queue_chunks, "gate": self.gate, "client": self.client,
                "name": f"pathviz-run-{id(self):x}-{self.runs + 1}"}

    def _start(self, msg: PlanMessage | QueryMessage, pump: EventPump | ProcessPump,
               started: dict[str, Any] | None = None,
               on_done: Callable[[StreamRun], Awaitable[None]] | None = None) -> None:
        self.runs += 1
        self.run = StreamRun(self.runs, pump, pump.planner, pump.seed, self.lock,
                             self.ws.send_text, self.settings, self.report, speed=msg.speed,
                             paused=msg.paused, started=started, on_done=on_done,
                             on_sent=self.metrics.events.inc if self.metrics else None)
        self.run.start()

    async def _keep(self, run: StreamRun) -> None:
        """A PRM (or PRM*) run ended: keep its roadmap for queries (within the limits), say so."""
        s = run.pump.setup
        if run.overdue or s is None or not isinstance(s.planner, PRM):
            return
        stats = dict((run.finished or {}).get("stats") or {})
        await self.send(self._told(self.roadmaps.keep(Kept(run.k, s, run.seed, stats))))

    async def _query(self, msg: QueryMessage) -> None:
        if self.run is not None and not self.run.done:
            await self.run.stop()
        try:
            kept = self.roadmaps.take()
        except NoRoadmap as exc:
            await self.error(str(exc), 409, ["type"])
            return
        robot = kept.setup.scenario.robot
        for name in ("start", "goal"):
            if len(pose := getattr(msg, name)) != robot.pose_dim:
                await self.error(f"{name}: a pose of the {robot.model} robot has "
                                 f"{robot.pose_dim} numbers, not {len(pose)}", 422, [name])
                return
        term = Termination()
        try:
            events = await run_in_threadpool(query, kept.setup, msg.start, msg.goal, term)
            slot = self.limiter.acquire(self.client)
        except ScenarioError as exc:
            await self.report(InputError.from_scenario(exc, ()))
            return
        except TooManyRuns as exc:
            await self.error(str(exc), 429, retry_after_s=exc.retry_after_s)
            return
        pump = EventPump(kept.setup.scenario, kept.prm.name, kept.prm.p, kept.seed, slot, term=term,
                         events=events, **self._pumping())

        async def done(run: StreamRun) -> None:
            if run.overdue:  # its thread may still use the roadmap
                self.roadmaps.drop("a query on it did not stop in time")
            elif self.roadmaps.kept is kept:
                await self.send(self._told({**self.roadmaps.refresh(), "run": run.k}))

        self._start(msg, pump, {"query": {"start": msg.start, "goal": msg.goal,
                                          **kept.describe()}}, done)

    def _told(self, msg: dict[str, Any]) -> dict[str, Any]:
        """A ``roadmap`` message with its reason in the socket's language."""
        if "reason" in msg:
            msg["reason"] = translate(msg["reason"], lang_of(self.ws))
        return msg

    def _notify(self, msg: dict[str, Any]) -> None:
        """Tell the client (later, from the event loop) that its roadmap went."""
        if self.connected:
            task = asyncio.ensure_future(self.send(self._told({**msg, "run": self.runs})))
            self.notes.add(task)
            task.add_done_callback(self.notes.discard)

    async def _control(self, msg: StepMessage | SpeedMessage | Control) -> None:
        run = self.run
        if run is None:
            await self.error(f"no run to {msg.type}: send a plan first", 400, ["type"])
            return
        if run.done:
            await self.send(run.state_message())
            return
        if isinstance(msg, StepMessage):
            run.step(msg.count)  # the run reports "paused" after the stepped events
            return
        if isinstance(msg, SpeedMessage):
            run.set_speed(msg.events_per_second)
        elif msg.type == "pause":
            run.pause()
        elif msg.type == "resume":
            run.resume()
        elif msg.type == "cancel":
            run.cancel()  # the run sends its result and "done"
            return
        await self.send(run.state_message())
