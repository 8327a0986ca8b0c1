"""A pool of planner worker processes (:mod:`pathviz.web.worker`), so a server plans on every core.

The event loop only relays: each worker has a pipe, a sender thread (a send never blocks the
loop, even to a worker still starting) and a reader thread that hands what arrives to the loop.
A run goes to the ready worker with the fewest runs. A worker that dies fails each of its runs
with :class:`WorkerLost` (their clients get an error with their run, not a hang) and is started
again; the pool counts what the metrics show (busy and idle workers, runs waiting for a turn).
"""

from __future__ import annotations

import asyncio
import itertools
import logging
import multiprocessing as mp
import queue
import threading
from typing import Any, Protocol

from pathviz.web import worker as worker_main
from pathviz.web.planning import InputError

__all__ = ["WorkerPool", "Worker", "WorkerLost", "Sink"]

log = logging.getLogger(__name__)
_RESTART_S = 1.0
_BATCH = 256  # messages at most in one crossing of the loop or the pipe


class WorkerLost(InputError):
    """The worker process of a run stopped (killed, out of memory): HTTP and WS code 503."""

    def __init__(self, exitcode: int | None) -> None:
        super().__init__([{"loc": [], "msg": "the worker process planning this run stopped "
                           f"unexpectedly (exit code {exitcode}); try again"}], 503)


class Sink(Protocol):
    """What a run on a worker is told, on the event loop."""

    def on_item(self, item: Any) -> None: ...
    def on_failed(self, exc: BaseException) -> None: ...
    def on_done(self, value: Any) -> None: ...
    def on_ended(self) -> None: ...


class Worker:
    """One worker process, its pipe and the runs it has (on the loop: ``runs``, ``ready``)."""

    def __init__(self, pool: WorkerPool, index: int) -> None:
        self.pool, self.index = pool, index
        self.runs: dict[int, Sink] = {}
        self.ready = self.dead = False
        self.waiting = 0  # its runs waiting for a turn at its compute gate
        self.pid: int | None = None
        self._outbox: queue.SimpleQueue[Any] = queue.SimpleQueue()
        ctx = mp.get_context("spawn")  # a fresh interpreter: no copy of the server's threads
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=worker_main.main, args=(child, pool.slots), daemon=True,
                                name=f"pathviz-worker-{index}")
        self.proc.start()
        child.close()
        threading.Thread(target=self._send_all, daemon=True, name=self.proc.name + "-out").start()
        threading.Thread(target=self._read_all, daemon=True, name=self.proc.name + "-in").start()

    def send(self, msg: Any) -> None:
        self._outbox.put(msg)

    def _send_all(self) -> None:
        """Send what is queued, as lists of the messages waiting at once (one write for the
        credits of many runs), then ``None``."""
        while True:
            batch = [self._outbox.get()]
            while batch[-1] is not None and len(batch) < _BATCH and not self._outbox.empty():
                batch.append(self._outbox.get())
            end = batch[-1] is None
            try:
                self.conn.send(batch[:-1] if end else batch)
                if end:
                    self.conn.send(None)
                    return
            except (OSError, ValueError):
                return  # the worker is gone: the reader reports it

    def _read_all(self) -> None:
        """Hand what the worker sends to the loop, all that has arrived at once in one call."""
        while True:
            try:
                batch = [self.conn.recv()]
                while len(batch) < _BATCH and self.conn.poll():
                    batch.append(self.conn.recv())
            except (EOFError, OSError):
                break
            if not self.pool.post(self._take_all, batch):
                return
        self.proc.join(5)
        self.pool.post(self._lost)

    def _take_all(self, batch: list[tuple[Any, ...]]) -> None:
        for msg in batch:
            self._take(msg)

    def _take(self, msg: tuple[Any, ...]) -> None:
        kind = msg[0]
        if kind == "ready":
            self.ready, self.pid = True, msg[1]
            self.pool.ready.set()
            return
        if kind == "load":
            self.waiting = msg[1]
            return
        sink = self.runs.get(msg[1])
        if sink is None:
            return
        if kind == "item":
            sink.on_item(msg[2])
        elif kind == "failed":
            status, errors = msg[2], msg[3]
            sink.on_failed(InputError(errors, status) if errors is not None else
                           RuntimeError(f"a run failed in worker {self.pid}"))
        elif kind == "done":
            sink.on_done(msg[2])
        if kind == "ended" or (kind in ("done", "failed") and msg[1] not in self.pool.plans):
            self.runs.pop(msg[1], None)  # a plan ends with "ended", a call with its answer
            self.pool.plans.discard(msg[1])
            sink.on_ended()

    def _lost(self) -> None:
        self.dead, self.ready = True, False
        if self.pool.closing:
            return
        log.error("planner worker %s (pid %s) stopped with exit code %s; starting another",
                  self.index, self.pid, self.proc.exitcode)
        for rid in list(self.runs):
            self.fail(rid)
        # at once, unless it died before it was ever ready (then it may do so again)
        delay = 0.0 if self.pid is not None else _RESTART_S
        self.pool.loop.call_later(delay, self.pool.restart, self.index)

    def fail(self, rid: int) -> None:
        """Run ``rid`` is lost with this worker."""
        sink = self.runs.pop(rid, None)
        self.pool.plans.discard(rid)
        if sink is not None:
            sink.on_failed(WorkerLost(self.proc.exitcode))
            sink.on_ended()

    def stop(self) -> None:
        self.send(None)


class WorkerPool:
    """``size`` worker processes, each computing ``slots`` runs at once; start on the loop."""

    def __init__(self, size: int, slots: int = 1) -> None:
        self.size, self.slots = size, slots
        self.workers: list[Worker] = []
        self.plans: set[int] = set()  # ids of plans (not calls) in progress
        self.closing = False
        self._ids = itertools.count(1)
        self.ready = asyncio.Event()
        self.loop = asyncio.get_running_loop()

    async def start(self, timeout_s: float = 120.0) -> None:
        """Start the workers; return once every one has loaded its kernels."""
        self.workers = [Worker(self, i) for i in range(self.size)]
        deadline = self.loop.time() + timeout_s
        while not all(w.ready for w in self.workers) and self.loop.time() < deadline:
            self.ready.clear()
            await asyncio.wait([asyncio.ensure_future(self.ready.wait())], timeout=0.5)

    def restart(self, index: int) -> None:
        if not self.closing:
            self.workers[index] = Worker(self, index)

    def post(self, fn: Any, *args: Any) -> bool:
        """Call ``fn(*args)`` on the loop (from a reader thread); False once the loop is closed."""
        try:
            self.loop.call_soon_threadsafe(fn, *args)
            return True
        except RuntimeError:
            return False

    def submit(self, sink: Sink, msg: tuple[Any, ...], plan: bool) -> tuple[Worker, int]:
        """Hand ``msg`` (with its run id filled in) to the least loaded ready worker."""
        live = ([w for w in self.workers if w.ready] or [w for w in self.workers if not w.dead]
                or self.workers)  # ready, else starting, else (all died at start) fail
        chosen = min(live, key=lambda w: (len(w.runs), w.index))
        rid = next(self._ids)
        chosen.runs[rid] = sink
        if plan:
            self.plans.add(rid)
        if chosen.dead:
            self.loop.call_soon(chosen.fail, rid)
        else:
            chosen.send((msg[0], rid, *msg[1:]))
        return chosen, rid

    def load(self) -> dict[str, int]:
        """Busy and idle workers (busy: some run on it), runs on them, runs waiting for a turn."""
        busy = sum(1 for w in self.workers if w.runs)
        return {"busy": busy, "idle": len(self.workers) - busy,
                "runs": sum(len(w.runs) for w in self.workers),
                "waiting": sum(w.waiting for w in self.workers if w.runs)}

    async def close(self) -> None:
        self.closing = True
        for w in self.workers:
            w.stop()
        for w in self.workers:
            await asyncio.to_thread(w.proc.join, 5)
            if w.proc.is_alive():
                w.proc.kill()
