"""Take turns at planning: at most ``slots`` planner threads compute at once, in short slices.

Planners are pure Python and hold the GIL while they work. With twenty runs in twenty threads,
the event loop thread would queue behind all of them for the GIL and every request would wait
for many switch intervals. Through the gate, the other runs wait on a lock (without touching
the GIL) and the loop competes with only ``slots`` threads; total planning throughput stays
the same because the GIL lets only one thread run Python at a time anyway.

The line is fair between clients: a thread may say whose run it computes (``key``, the client
of :mod:`pathviz.web.deps`), and a freed slot goes to the waiter whose client was served least
recently (arrival order among equals), so a student with four runs gets a turn as often as a
student with one, not four times as often.
"""

from __future__ import annotations

import threading
import time
from collections import deque
from collections.abc import Callable, Hashable, Iterable, Iterator
from typing import TypeVar

__all__ = ["ComputeGate"]

T = TypeVar("T")


class ComputeGate:
    """A semaphore that hands slots over in arrival order (no barging: a thread that gives its
    slot back and asks again queues behind those already waiting).

    >>> gate = ComputeGate(1)
    >>> list(gate.gated(iter(range(5)), slice_s=0.001))
    [0, 1, 2, 3, 4]
    """

    def __init__(self, slots: int) -> None:
        self.slots = slots
        self._free = slots
        self._lock = threading.Lock()
        self._waiters: deque[tuple[Hashable, threading.Event]] = deque()
        self._served: dict[Hashable, int] = {}  # key -> when it last got a slot
        self._turns = 0

    @property
    def waiting(self) -> int:
        """Threads waiting in line now."""
        return len(self._waiters)

    def acquire(self, stop: Callable[[], bool] | None = None, poll_s: float = 0.1,
                key: Hashable = None) -> bool:
        """Wait for a slot (in ``key``'s fair turn); False (without one) once ``stop()`` is true."""
        with self._lock:
            if self._free > 0 and not self._waiters:
                self._free -= 1
                self._serve(key)
                return True
            turn = threading.Event()
            self._waiters.append((key, turn))
        while not turn.wait(poll_s):
            if stop is not None and stop():
                with self._lock:
                    if not turn.is_set():
                        self._waiters.remove((key, turn))
                        return False
                self.release()  # the slot came just now: pass it on
                return False
        return True

    def _serve(self, key: Hashable) -> None:
        self._turns += 1
        self._served[key] = self._turns
        if len(self._served) > 4 * len(self._waiters) + 64:  # forget clients no longer waiting
            keep = {k for k, _ in self._waiters} | {key}
            self._served = {k: v for k, v in self._served.items() if k in keep}

    def release(self) -> None:
        with self._lock:
            if not self._waiters:
                self._free += 1
                return
            # hand the slot straight to the waiter whose key was served least recently
            best = min(range(len(self._waiters)),
                       key=lambda i: self._served.get(self._waiters[i][0], 0))
            key, turn = self._waiters[best]
            del self._waiters[best]
            self._serve(key)
            turn.set()

    def gated(self, items: Iterator[T], slice_s: float = 0.005,
              stop: Callable[[], bool] | None = None, key: Hashable = None) -> Iterable[T]:
        """Pull ``items`` holding a slot for at most ``slice_s`` at a time, yielding outside it.

        Once ``stop()`` is true the items are pulled without waiting for a slot (a stopped run
        only has to finish).
        """
        while True:
            batch: list[T] = []
            held = self.acquire(stop, key=key)
            try:
                end = time.perf_counter() + slice_s
                for item in items:
                    batch.append(item)
                    if time.perf_counter() >= end:
                        break
                else:
                    end = -1.0
            finally:
                if held:
                    self.release()
            yield from batch
            if end < 0:
                return
