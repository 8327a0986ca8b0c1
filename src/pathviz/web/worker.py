"""The inside of a planner worker process: it runs the plans and calls the server hands it.

Each plan runs in a thread as in the server (:class:`~pathviz.web.runner.EventPump`), taking
turns at the process's own compute gate (fair between clients), and its chunks of JSON-encoded
events go back over the pipe, at most ``depth`` chunks ahead of what the server has taken (one
``credit`` per chunk taken), so a slow client slows its planner here as it would in-process.
The collision set-ups of the runs a worker served stay in its own set-up cache.

Messages from the server come in lists (all that were waiting at once): ``("plan", rid,
spec)``, ``("call", rid, fn, args, kwargs)``, ``("credit", rid)``, ``("cancel", rid)``,
``("stop", rid, reason)``, ``("abandon", rid)``; ``None`` ends. To the server, one at a time:
``("ready", pid)``, ``("item", rid, Started | Chunk)``, ``("failed", rid, status, errors)``,
``("done", rid, value)``, ``("ended", rid)`` once a plan's thread has ended, and
``("load", waiting)`` when the number of runs waiting for a turn changes.
"""

from __future__ import annotations

import logging
import os
import signal
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from multiprocessing.connection import Connection
from typing import Any

from pathviz.problem import Termination
from pathviz.run import warm_up
from pathviz.scenario import ScenarioError
from pathviz.web.gate import ComputeGate
from pathviz.web.planning import InputError
from pathviz.web.runner import Chunk, EventPump, Failed, Item

__all__ = ["main", "failure"]

log = logging.getLogger(__name__)
_POLL_S = 0.1


def failure(exc: BaseException) -> tuple[int, list[dict[str, Any]] | None]:
    """``(status, errors)`` of a failed run: bad input keeps its errors, a bug is logged here."""
    if isinstance(exc, ScenarioError):
        exc = InputError.from_scenario(exc)
    if isinstance(exc, InputError):
        return exc.status, exc.errors
    log.error("a run failed in worker %d", os.getpid(), exc_info=exc)
    return 500, None


class _Outbox:
    """The pipe to the server, shared by the worker's threads."""

    def __init__(self, conn: Connection) -> None:
        self.conn = conn
        self.lock = threading.Lock()

    def send(self, msg: Any) -> bool:
        with self.lock:
            try:
                self.conn.send(msg)
                return True
            except (OSError, ValueError):  # the server is gone
                return False


@dataclass(slots=True)
class _Feed(EventPump):
    """An :class:`EventPump` whose items go down the pipe instead of into an asyncio queue."""

    rid: int = 0
    outbox: _Outbox | None = None
    runs: dict[int, Any] = field(default_factory=dict)
    credit: threading.Semaphore = field(init=False)

    def __post_init__(self) -> None:
        self.credit = threading.Semaphore(self.depth)
        self.thread = threading.Thread(target=self._work, name=self.name, daemon=True)

    def _put(self, item: Item) -> bool:
        assert self.outbox is not None
        if isinstance(item, Chunk):
            while not self.credit.acquire(timeout=_POLL_S):
                if self._abandoned.is_set():
                    return False
        if isinstance(item, Failed):
            return self.outbox.send(("failed", self.rid, *failure(item.error)))
        return self.outbox.send(("item", self.rid, item))

    def release_slot(self) -> None:  # the thread ends: the server frees the run's slot
        self.runs.pop(self.rid, None)
        if self.outbox is not None:
            self.outbox.send(("ended", self.rid))


def _call(rid: int, fn: Callable[..., Any], args: tuple[Any, ...], kwargs: dict[str, Any],
          term: Termination, gate: ComputeGate, outbox: _Outbox, runs: dict[int, Any]) -> None:
    try:
        value = fn(*args, **kwargs, term=term, gate=gate)
    except Exception as exc:
        outbox.send(("failed", rid, *failure(exc)))
    else:
        outbox.send(("done", rid, value))
    finally:
        runs.pop(rid, None)


def _control(runs: dict[int, Any], msg: tuple[Any, ...]) -> None:
    kind, run = msg[0], runs.get(msg[1])
    if run is None:
        return  # it ended meanwhile
    term: Termination = run if isinstance(run, Termination) else run.term
    if kind == "credit":
        run.credit.release()
    elif kind == "stop":
        term.stop(msg[2])
    elif kind == "abandon" and isinstance(run, _Feed):
        run.abandon()
    else:  # cancel
        term.cancel.set()


def _take(msg: tuple[Any, ...], runs: dict[int, Any], gate: ComputeGate,
          outbox: _Outbox) -> None:
    if msg[0] == "plan":
        feed = _Feed(**msg[2], gate=gate, rid=msg[1], outbox=outbox, runs=runs)
        runs[msg[1]] = feed
        feed.start()
    elif msg[0] == "call":
        runs[msg[1]] = term = Termination()
        threading.Thread(target=_call, args=(*msg[1:], term, gate, outbox, runs),
                         daemon=True, name=f"pathviz-call-{msg[1]}").start()
    else:
        _control(runs, msg)


def _warm_up() -> None:
    """Load the planners' kernels (a run's own robot model would be warmed before its clock
    starts in any case: :func:`pathviz.run.setup`)."""
    try:
        warm_up()
    except Exception as exc:  # the kernels then compile on first use
        log.error("worker %d could not warm up", os.getpid(), exc_info=exc)


def main(conn: Connection, slots: int = 1) -> None:
    """The worker's loop: read the server's messages until ``None`` or the pipe closes."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl+C stops the server, which stops us
    gate = ComputeGate(slots)
    outbox = _Outbox(conn)
    runs: dict[int, Any] = {}
    _warm_up()  # before "ready": a server says it is ready once its kernels are
    outbox.send(("ready", os.getpid()))
    waiting = 0
    while True:
        if gate.waiting != waiting:
            waiting = gate.waiting
            outbox.send(("load", waiting))
        try:
            if not conn.poll(0.25):
                continue
            batch = conn.recv()
        except (EOFError, OSError):
            break
        if batch is None:
            break
        for msg in batch:
            _take(msg, runs, gate, outbox)
    for run in list(runs.values()):  # the server is gone: stop everything
        (run if isinstance(run, Termination) else run.term).cancel.set()
    for thread in threading.enumerate():
        if thread is not threading.current_thread() and thread.name.startswith("pathviz-"):
            thread.join(1.0)
    logging.shutdown()
    os._exit(0)  # not the interpreter's finalisation, with compiled code in daemon threads
