"""One run streamed over a WebSocket: pause, step, speed and cancel; events batched into frames.

States (``state`` messages)::

    running --pause--> paused --resume--> running
    paused  --step N--> (N events) --> paused          any --finished/cancel--> done

Frames go out at most every ``frame_interval_s`` and hold at most ``max_events_per_frame``
events; with a ``speed`` a token bucket spreads the events over time; a step's events go out in
as few frames as the frame size allows. Every send is awaited before more events are taken, and
the worker's queue is bounded, so nothing piles up in memory when the client reads slowly.
"""

from __future__ import annotations

import asyncio
import contextlib
import time
from collections import deque
from collections.abc import Awaitable, Callable
from enum import StrEnum
from typing import TYPE_CHECKING, Any

from pathviz.web.runner import Chunk, EventPump, Failed, Item, Started, encode
from pathviz.web.settings import Settings

if TYPE_CHECKING:
    from pathviz.web.compute import ProcessPump

__all__ = ["StreamRun", "RunState"]

SendText = Callable[[str], Awaitable[None]]


class RunState(StrEnum):
    RUNNING = "running"
    PAUSED = "paused"
    DONE = "done"


class StreamRun:
    """Run number ``k`` of a connection; ``start()`` it and drive it with the control methods."""

    def __init__(self, k: int, pump: EventPump | ProcessPump, planner: str, seed: int,
                 lock: asyncio.Lock, send_text: SendText, settings: Settings,
                 on_error: Callable[..., Awaitable[None]],
                 speed: float | None = None, paused: bool = False,
                 started: dict[str, Any] | None = None,
                 on_done: Callable[[StreamRun], Awaitable[None]] | None = None,
                 on_sent: Callable[[int], object] | None = None) -> None:
        self.k, self.pump, self.planner, self.seed = k, pump, planner, seed
        self.started = started or {}  # more fields of the ``started`` message
        self.on_done = on_done  # after the run's last message, unless it failed
        self.on_sent = on_sent  # (events) after each frame: the metrics count them
        self.lock, self.send_text, self.on_error = lock, send_text, on_error
        self.interval = settings.frame_interval_s
        self.max_frame = settings.max_events_per_frame
        self.grace = settings.cancel_grace_s
        self.state = RunState.PAUSED if paused else RunState.RUNNING
        self.speed = speed
        self.step_left = 0
        self.cancelling = False
        self.overdue = False  # cancelled, but the worker did not finish within the grace time
        self.changed = asyncio.Event()
        self.pending: deque[str] = deque()
        self.finished: dict[str, Any] | None = None
        self.solution: dict[str, Any] | None = None
        self.final_text = ""
        self.failed: BaseException | None = None
        self.seq = 0
        self.delivered = 0
        self.tokens = 1.0
        self.refilled = time.perf_counter()
        self.next_frame = 0.0
        self.task: asyncio.Task[None] | None = None

    # -- controls -------------------------------------------------------------------------------
    @property
    def done(self) -> bool:
        return self.state is RunState.DONE

    def start(self) -> None:
        self.pump.start()
        self.task = asyncio.create_task(self._main(), name=f"pathviz-stream-{self.k}")

    def pause(self) -> None:
        if not self.done:
            self.state, self.step_left = RunState.PAUSED, 0
            self.changed.set()

    def resume(self) -> None:
        if not self.done:
            self.state, self.step_left = RunState.RUNNING, 0
            self.changed.set()

    def step(self, count: int) -> None:
        if not self.done:
            self.step_left += count
            self.changed.set()

    def set_speed(self, events_per_second: float | None) -> None:
        self.speed = events_per_second
        self.tokens, self.refilled = 1.0, time.perf_counter()
        self.changed.set()

    def cancel(self) -> None:
        if not self.done:
            self.cancelling = True
            self.pump.cancel()
            self.changed.set()

    def abandon(self) -> None:
        """The client is gone: stop the worker and the sender at once."""
        self.pump.abandon()
        if self.task is not None:
            self.task.cancel()

    async def stop(self) -> None:
        """Cancel and wait until the run has sent its result (or give up after the grace time)."""
        self.cancel()
        if self.task is not None and not self.task.done():
            try:
                await asyncio.wait_for(asyncio.shield(self.task), self.grace + 1.0)
            except TimeoutError:
                self.abandon()

    def state_message(self) -> dict[str, Any]:
        return {"type": "state", "run": self.k, "state": self.state.value,
                "delivered": self.delivered}

    # -- sending --------------------------------------------------------------------------------
    def _may_send(self) -> bool:
        return self.state is RunState.RUNNING or self.step_left > 0

    async def _send(self, obj: dict[str, Any]) -> None:
        async with self.lock:
            await self.send_text(encode(obj))

    async def _send_frame(self, n: int, force: bool = False) -> int:
        """Send up to ``n`` pending events; how many went (0: paused or cancelled meanwhile)."""
        async with self.lock:
            if not force and (self.cancelling or not self._may_send()):
                return 0  # paused or cancelled while waiting: keep the events
            if not force and self.step_left:
                n = min(n, self.step_left)  # a pause and a smaller step may have come meanwhile
            texts = [self.pending.popleft() for _ in range(n)]
            head = f'{{"type":"events","run":{self.k},"seq":{self.seq},"events":['
            await self.send_text(head + ",".join(texts) + "]}")
        self.seq += 1
        self.delivered += n
        if self.on_sent is not None:
            self.on_sent(n)
        self.next_frame = time.perf_counter() + self.interval
        return n

    # -- the loop -------------------------------------------------------------------------------
    async def _main(self) -> None:
        try:
            first = await self.pump.get()
            if isinstance(first, Failed):
                self.state = RunState.DONE
                self.pump.release_slot()
                await self.on_error(first.error, run=self.k)
                return
            assert isinstance(first, Started)
            await self._send({"type": "started", "run": self.k, "planner": self.planner,
                              "seed": self.seed, "params": first.params, **self.started})
            await self._send(self.state_message())
            await self._loop()
        except asyncio.CancelledError:
            self.pump.abandon()
            raise
        except Exception as exc:  # a bug, or the socket failed (then nothing more can be sent)
            self.pump.abandon()
            if not self.done:
                self.state = RunState.DONE
                with contextlib.suppress(Exception):
                    await self.on_error(exc, run=self.k)
                    await self._send(self.state_message())
        finally:
            self.state = RunState.DONE

    def _take(self, item: Item) -> None:
        if isinstance(item, Failed):
            self.failed = item.error
        elif isinstance(item, Chunk):
            self.pending.extend(item.texts)
            if item.finished is not None:
                self.finished, self.solution = item.finished, item.solution
                self.final_text = item.texts[-1]

    async def _fill(self, need: int) -> None:
        """Wait for events until ``need`` are pending, the run ends or a control message comes.

        A control message (a cancel above all) must not wait for the planner's next chunk: a
        planner that computes long without yielding would hold the cancel and its grace time.
        """
        while len(self.pending) < need and self.finished is None and self.failed is None:
            get = asyncio.ensure_future(self.pump.get())
            control = asyncio.ensure_future(self.changed.wait())
            done, _ = await asyncio.wait({get, control}, return_when=asyncio.FIRST_COMPLETED)
            control.cancel()
            if get not in done:
                get.cancel()  # the queue keeps its item: Queue.get takes it only once woken
                return
            self._take(get.result())

    def _drain(self, want: int) -> None:
        while len(self.pending) < want and self.finished is None and self.failed is None:
            item = self.pump.get_nowait()
            if item is None:
                return
            self._take(item)

    async def _nap(self, delay: float) -> bool:
        """Sleep ``delay`` seconds unless a control message comes first (then True)."""
        try:
            await asyncio.wait_for(self.changed.wait(), delay)
            return True
        except TimeoutError:
            return False

    def _allowance(self, want: int) -> int:
        if self.speed is None:
            return want
        now = time.perf_counter()
        cap = max(1.0, self.speed * 0.1)
        self.tokens = min(cap, self.tokens + (now - self.refilled) * self.speed)
        self.refilled = now
        return min(want, int(self.tokens))

    async def _loop(self) -> None:
        while True:
            self.changed.clear()
            if self.failed is not None:
                await self._fail()
                return
            if self.cancelling:
                await self._cancelled()
                return
            if not self._may_send():
                await self.changed.wait()
                continue
            want = min(self.max_frame, self.step_left) if self.step_left else self.max_frame
            await self._fill(want if self.step_left else 1)
            if self.failed is not None or self.cancelling:
                continue
            wait = self.next_frame - time.perf_counter()
            if wait > 0 and await self._nap(wait):
                continue
            allowed = self._allowance(want)
            if allowed < 1:
                await self._nap((1 - self.tokens) / (self.speed or 1.0))
                continue
            self._drain(allowed)
            n = min(allowed, len(self.pending))
            if n == 0 or not (n := await self._send_frame(n)):
                continue
            if self.speed is not None:
                self.tokens -= n
            if self.finished is not None and not self.pending:
                await self._end()
                return
            if self.step_left:
                self.step_left -= n
                if self.step_left == 0:
                    self.state = RunState.PAUSED
                    await self._send(self.state_message())

    async def _end(self) -> None:
        fin = self.finished or {}
        solution = None
        if self.solution is not None:
            solution = {k: v for k, v in self.solution.items() if k != "type"}
        self.state = RunState.DONE
        if not self.overdue:
            self.pump.release_slot()  # before the result: the client may plan again at once
        await self._send({"type": "result", "run": self.k, "status": fin.get("status"),
                          "reason": fin.get("reason"), "stats": fin.get("stats", {}),
                          "solution": solution})
        await self._send(self.state_message())
        if self.on_done is not None:
            await self.on_done(self)

    async def _cancelled(self) -> None:
        """Drop what was not sent, wait for the planner's ``finished`` and report it."""
        self.pending.clear()
        deadline = time.perf_counter() + self.grace
        while self.finished is None and self.failed is None:
            try:
                item = await asyncio.wait_for(self.pump.get(), deadline - time.perf_counter())
            except TimeoutError:  # the worker still runs: its slot is freed when it ends
                self.overdue = True
                self.pump.abandon()
                self.finished = {"type": "finished", "status": "stopped",
                                 "reason": "stopped by request", "stats": {}}
                self.final_text = encode(self.finished)
                break
            self._take(item)
            self.pending.clear()
        if self.failed is not None:
            await self._fail()
            return
        self.pending.append(self.final_text)
        await self._send_frame(1, force=True)
        await self._end()

    async def _fail(self) -> None:
        self.state = RunState.DONE
        self.pump.release_slot()
        await self.on_error(self.failed, run=self.k)
        await self._send(self.state_message())
