"""A planner run in its own thread, handing JSON-encoded events to the event loop in chunks.

The worker thread builds the run, steps the planner's generator and encodes each event; it puts
chunks of encoded events into a bounded :class:`asyncio.Queue`, blocking while the queue is full
(so a slow client slows its planner down instead of filling memory). Setting ``term.cancel``
makes the planner finish with ``stopped``; :meth:`EventPump.abandon` also tells the worker that
nobody reads any more, and it ends within a fraction of a second.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import json
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any, TypeVar

import orjson

from pathviz.events import Event, Finished, SolutionFound
from pathviz.params import resolve
from pathviz.problem import Termination
from pathviz.run import Setup, get_planner, run_setup, setup
from pathviz.scenario import Scenario
from pathviz.web.gate import ComputeGate
from pathviz.web.limits import Slot

__all__ = ["EventPump", "Started", "Chunk", "Failed", "Item", "run_in_thread", "run_bounded",
           "bounded", "encode", "Overdue"]

T = TypeVar("T")
_POLL_S = 0.1


def encode(obj: Any) -> str:
    """Compact JSON text (orjson: about 8x faster than the standard library on events)."""
    try:
        return orjson.dumps(obj, option=orjson.OPT_SERIALIZE_NUMPY).decode()
    except TypeError:  # something orjson does not know: the standard library's rules
        return json.dumps(obj, separators=(",", ":"), default=str)


@dataclass(frozen=True, slots=True)
class Started:
    params: dict[str, Any]


@dataclass(frozen=True, slots=True)
class Chunk:
    texts: list[str]
    finished: dict[str, Any] | None = None  # set on the chunk that ends the run
    solution: dict[str, Any] | None = None  # with ``finished``: the solution event, if any


@dataclass(frozen=True, slots=True)
class Failed:
    error: BaseException


Item = Started | Chunk | Failed


class _Gone(Exception):
    """The client left before the run could start."""


@dataclass(slots=True)
class EventPump:
    """One run: ``start()``, then ``await get()``: Started (or Failed), then Chunks to the end."""

    scenario: Scenario
    planner: str
    params: dict[str, Any]
    seed: int
    slot: Slot | None = None
    chunk_events: int = 256
    chunk_seconds: float = 0.01
    depth: int = 4
    name: str = "pathviz-run"
    gate: ComputeGate | None = None
    client: str | None = None  # whose run: its key in the gate's fair line
    term: Termination = field(default_factory=Termination)
    events: Iterator[Event] | None = None  # a prepared stream (a PRM query) instead of a plan
    setup: Setup | None = field(init=False, default=None)  # the plan's, once it is built
    queue: asyncio.Queue[Item] = field(init=False)
    thread: threading.Thread = field(init=False)
    _loop: asyncio.AbstractEventLoop = field(init=False)
    _abandoned: threading.Event = field(init=False, default_factory=threading.Event)

    def __post_init__(self) -> None:
        self._loop = asyncio.get_running_loop()
        self.queue = asyncio.Queue(maxsize=self.depth)
        self.thread = threading.Thread(target=self._work, name=self.name, daemon=True)

    def start(self) -> None:
        self.thread.start()

    def cancel(self) -> None:
        """Ask the planner to stop; it still reports its ``finished`` event."""
        self.term.cancel.set()

    def release_slot(self) -> None:
        """The run has ended: free its slot now (else the worker frees it when it ends)."""
        if self.slot is not None:
            self.slot.release()

    def abandon(self) -> None:
        """Stop the planner and the worker; nothing more is read from the queue."""
        self.term.cancel.set()
        self._abandoned.set()

    async def get(self) -> Item:
        return await self.queue.get()

    def get_nowait(self) -> Item | None:
        try:
            return self.queue.get_nowait()
        except asyncio.QueueEmpty:
            return None

    # -- worker thread ------------------------------------------------------------------------
    def _put(self, item: Item) -> bool:
        try:
            fut = asyncio.run_coroutine_threadsafe(self.queue.put(item), self._loop)
        except RuntimeError:  # the loop is closed
            return False
        while True:
            try:
                fut.result(timeout=_POLL_S)
                return True
            except concurrent.futures.TimeoutError:
                if self._abandoned.is_set():
                    fut.cancel()
                    return False
            except concurrent.futures.CancelledError:
                return False

    def _setup(self) -> tuple[dict[str, Any], Any]:
        gate = self.gate
        if gate is not None and not gate.acquire(self._abandoned.is_set, key=self.client):
            raise _Gone
        try:
            values = resolve(get_planner(self.planner).params, self.params, self.scenario.robot)
            if self.events is not None:
                return values, self.events
            self.setup = setup(self.scenario, self.planner, self.params, self.seed, self.term)
            return values, run_setup(self.setup)
        finally:
            if self.gate is not None:
                self.gate.release()

    def _work(self) -> None:
        try:
            try:
                values, events = self._setup()
            except _Gone:
                return
            except Exception as exc:  # bad input: reported to the client
                self._put(Failed(exc))
                return
            try:
                if self._put(Started(values)) and not self._pump(events):
                    self._put(Failed(RuntimeError("the planner ended without a finished event")))
            finally:
                events.close()
        except Exception as exc:  # a bug in a planner must not kill the server
            self._put(Failed(exc))
        finally:
            self.release_slot()

    def _pump(self, events: Any) -> bool:
        """Hand all events over; False if the stream ended without a Finished event."""
        it = iter(events)
        solution: dict[str, Any] | None = None
        while not self._abandoned.is_set():
            gate = self.gate
            if gate is not None and not gate.acquire(self._abandoned.is_set, key=self.client):
                return True
            try:
                buf, end, sol = self._slice(it)
            finally:
                if self.gate is not None:
                    self.gate.release()
            solution = sol or solution
            if end is not None:
                self._put(Chunk(buf, end, solution))
                return True
            if not buf:
                return False  # the generator ran dry without a Finished event
            if not self._put(Chunk(buf)):
                return True
        return True

    def _slice(self, it: Iterator[Any]) -> tuple[list[str], dict[str, Any] | None, Any]:
        """Step the planner for one chunk: up to ``chunk_events`` events or ``chunk_seconds``."""
        buf: list[str] = []
        solution = None
        deadline = time.perf_counter() + self.chunk_seconds
        for ev in it:
            d = ev.to_dict()
            buf.append(encode(d))
            if isinstance(ev, SolutionFound):
                solution = d
            elif isinstance(ev, Finished):
                return buf, d, solution
            if len(buf) >= self.chunk_events or time.perf_counter() >= deadline:
                break
            if self._abandoned.is_set():
                break
        return buf, None, solution


async def run_in_thread(fn: Callable[[], T], name: str = "pathviz-worker") -> T:
    """Run ``fn`` in a new daemon thread and await its result without blocking the loop."""
    loop = asyncio.get_running_loop()
    fut: asyncio.Future[T] = loop.create_future()

    def settle(ok: bool, value: Any) -> None:
        if not fut.done():
            fut.set_result(value) if ok else fut.set_exception(value)

    def work() -> None:
        try:
            result: Any = fn()
            ok = True
        except BaseException as exc:
            result, ok = exc, False
        try:
            loop.call_soon_threadsafe(settle, ok, result)
        except RuntimeError:
            pass  # loop gone

    threading.Thread(target=work, name=name, daemon=True).start()
    return await fut


class Overdue(Exception):
    """A bounded run did not even stop within its grace time (HTTP 503)."""


async def run_bounded(fn: Callable[[Termination], T], term: Termination, timeout_s: float,
                      grace_s: float, slot: Slot | None = None) -> T:
    """Run ``fn(term)`` in a thread. The run's own budget counts only its compute time; this
    bounds its wall-clock time: past ``timeout_s`` (waiting for a turn at the compute gate
    included) the run is stopped, and it has ``grace_s`` more to report; else :class:`Overdue`.
    """

    def work() -> T:
        try:
            return fn(term)
        finally:
            if slot is not None:
                slot.release()

    return await bounded(asyncio.ensure_future(run_in_thread(work, "pathviz-plan")), term.stop,
                         timeout_s, grace_s)


async def bounded(fut: asyncio.Future[T], stop: Callable[[str], None], timeout_s: float,
                  grace_s: float) -> T:
    """``fut``'s result; past ``timeout_s`` ``stop(reason)`` is called and the run has
    ``grace_s`` more to report, else :class:`Overdue`."""
    try:
        return await asyncio.wait_for(asyncio.shield(fut), timeout_s)
    except TimeoutError:
        stop(f"stopped: the request took longer than the server's {timeout_s:g} s")
    try:
        return await asyncio.wait_for(fut, grace_s)
    except TimeoutError:
        raise Overdue(f"the run did not finish within {timeout_s + grace_s:g} s: the server "
                      "is busy, try again") from None
