"""A planning query (start, goal) and the condition that ends a run (budgets and cancellation)."""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

__all__ = ["Problem", "Termination"]


@dataclass(frozen=True, slots=True)
class Problem:
    start: NDArray[np.float64]
    goal: NDArray[np.float64]


@dataclass(slots=True)
class Termination:
    """Ends a run on an iteration, node or time budget, or when ``cancel`` is set by the caller.

    The clock starts at :meth:`begin`; ``cancel`` may be set from any thread.
    """

    max_iterations: int = 100_000
    max_nodes: int = 20_000
    time_limit_s: float = 10.0
    cancel: threading.Event = field(default_factory=threading.Event)
    started: float = 0.0

    def begin(self) -> None:
        self.started = time.perf_counter()

    def elapsed(self) -> float:
        return time.perf_counter() - self.started

    def reason(self, iterations: int, nodes: int) -> str | None:
        """Why the run must stop now, or None to go on."""
        if self.cancel.is_set():
            return "stopped by request"
        if iterations >= self.max_iterations:
            return f"iteration budget of {self.max_iterations} reached"
        if nodes >= self.max_nodes:
            return f"node budget of {self.max_nodes} reached"
        if time.perf_counter() - self.started >= self.time_limit_s:
            return f"time limit of {self.time_limit_s:g} s reached"
        return None
