"""Where planner runs compute: threads of this process at its compute gate (:class:`Compute`, the
embedded default and the tests'), or worker processes (:class:`WorkerCompute`, ``pathviz serve``).

Both give a streamed run as a pump with the interface :class:`~pathviz.web.playback.StreamRun`
drives (``start``, ``get``, ``cancel``, ``abandon``, ``release_slot``) and run a REST call
``fn(*args, term=..., gate=...)`` bounded in wall-clock time, with the same results.
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable
from typing import Any

from pathviz.problem import Termination
from pathviz.scenario import Scenario
from pathviz.web.gate import ComputeGate
from pathviz.web.limits import Slot
from pathviz.web.runner import Chunk, EventPump, Failed, Item, bounded, run_bounded
from pathviz.web.workers import Worker, WorkerPool

__all__ = ["Compute", "WorkerCompute", "ProcessPump"]


class Compute:
    """Runs in threads of this process, taking turns at ``gate``."""

    def __init__(self, gate: ComputeGate) -> None:
        self.gate = gate

    def pump(self, scenario: Scenario, planner: str, params: dict[str, Any], seed: int,
             slot: Slot | None, **pumping: Any) -> EventPump | ProcessPump:
        return EventPump(scenario, planner, params, seed, slot, **pumping)

    async def call(self, fn: Callable[..., Any], *args: Any, timeout_s: float, grace_s: float,
                   slot: Slot | None = None, **kwargs: Any) -> Any:
        return await run_bounded(lambda term: fn(*args, **kwargs, term=term, gate=self.gate),
                                 Termination(), timeout_s, grace_s, slot)

    def load(self) -> dict[str, int] | None:
        """The worker pool's load, or None without one."""
        return None


class WorkerCompute(Compute):
    """Runs in the processes of ``pool``; PRM roadmaps kept for re-queries stay in-process."""

    def __init__(self, gate: ComputeGate, pool: WorkerPool) -> None:
        super().__init__(gate)
        self.pool = pool

    def pump(self, scenario: Scenario, planner: str, params: dict[str, Any], seed: int,
             slot: Slot | None, **pumping: Any) -> EventPump | ProcessPump:
        return ProcessPump(self.pool, scenario, planner, params, seed, slot, **pumping)

    async def call(self, fn: Callable[..., Any], *args: Any, timeout_s: float, grace_s: float,
                   slot: Slot | None = None, **kwargs: Any) -> Any:
        fut: asyncio.Future[Any] = asyncio.get_running_loop().create_future()
        worker, rid = self.pool.submit(_Call(fut, slot), ("call", fn, args, kwargs), plan=False)
        return await bounded(fut, lambda reason: worker.send(("stop", rid, reason)),
                             timeout_s, grace_s)

    def load(self) -> dict[str, int] | None:
        return self.pool.load()


class _Call:
    """A REST call on a worker: its answer settles ``fut``; its end frees ``slot``."""

    def __init__(self, fut: asyncio.Future[Any], slot: Slot | None) -> None:
        self.fut, self.slot = fut, slot

    def on_item(self, item: Any) -> None:
        pass

    def on_failed(self, exc: BaseException) -> None:
        if not self.fut.done():
            self.fut.set_exception(exc)

    def on_done(self, value: Any) -> None:
        if not self.fut.done():
            self.fut.set_result(value)

    def on_ended(self) -> None:
        if self.slot is not None:
            self.slot.release()


class ProcessPump:
    """The relay of one streamed run on a worker: what the worker sends, queued for the run."""

    def __init__(self, pool: WorkerPool, scenario: Scenario, planner: str, params: dict[str, Any],
                 seed: int, slot: Slot | None, gate: ComputeGate | None = None,
                 **pumping: Any) -> None:
        self.pool, self.planner, self.seed, self.slot = pool, planner, seed, slot
        self.spec = {"scenario": scenario, "planner": planner, "params": params, "seed": seed,
                     **pumping}
        self.setup = None  # the run's set-up lives in the worker
        self.queue: asyncio.Queue[Item] = asyncio.Queue()  # bounded by the worker's credit
        self.worker: Worker | None = None
        self.rid = 0
        self.abandoned = False

    def start(self) -> None:
        self.worker, self.rid = self.pool.submit(self, ("plan", self.spec), plan=True)

    def _tell(self, kind: str) -> None:
        if self.worker is not None:
            self.worker.send((kind, self.rid))

    def cancel(self) -> None:
        self._tell("cancel")

    def abandon(self) -> None:
        if not self.abandoned:
            self.abandoned = True
            self._tell("abandon")

    def release_slot(self) -> None:
        if self.slot is not None:
            self.slot.release()

    def _took(self, item: Item) -> Item:
        if isinstance(item, Chunk) and not self.abandoned:
            self._tell("credit")  # room for one more chunk
        return item

    async def get(self) -> Item:
        return self._took(await self.queue.get())

    def get_nowait(self) -> Item | None:
        try:
            return self._took(self.queue.get_nowait())
        except asyncio.QueueEmpty:
            return None

    # -- what the worker says (on the loop) ---------------------------------------------------
    def on_item(self, item: Item) -> None:
        self.queue.put_nowait(item)

    def on_failed(self, exc: BaseException) -> None:
        self.queue.put_nowait(Failed(exc))

    def on_done(self, value: Any) -> None:
        pass

    def on_ended(self) -> None:
        self.release_slot()
