"""How playback lets go of a run and holds back its planner.

A new plan on a connection stops the old run: it waits for it at most the grace time and a
second, then drops it (a run that never ends must not hold the connection or raise). And the
sender takes from the worker's bounded queue only the events it is about to send.
"""

from __future__ import annotations

import asyncio
import contextlib
import time
from collections import deque
from concurrent.futures import ThreadPoolExecutor
from types import SimpleNamespace

from pathviz.web.playback import StreamRun
from pathviz.web.settings import Settings


def test_stop_gives_up_on_a_run_that_does_not_end_and_abandons_it():
    calls: list[str] = []

    async def go() -> tuple[float, bool, bool]:
        never = asyncio.Event()

        async def blocked(*_args: object) -> None:
            await never.wait()  # a planner that does not start, a client that does not read

        async def on_error(*_args: object, **_kw: object) -> None:
            calls.append("error")

        pump = SimpleNamespace(start=lambda: calls.append("start"),
                               cancel=lambda: calls.append("cancel"),
                               abandon=lambda: calls.append("abandon"),
                               get=blocked, release_slot=lambda: None)
        run = StreamRun(1, pump, "rrt", 0, asyncio.Lock(), blocked,  # type: ignore[arg-type]
                        Settings(cancel_grace_s=0.05), on_error)
        run.start()
        t0 = time.perf_counter()
        await run.stop()
        took = time.perf_counter() - t0
        assert run.task is not None
        with contextlib.suppress(asyncio.CancelledError):
            await run.task
        return took, run.task.cancelled(), run.done

    # in a thread of its own: other tests (the browser ones) may leave a loop running in this one
    with ThreadPoolExecutor(1) as pool:
        took, cancelled, done = pool.submit(lambda: asyncio.run(go())).result()
    assert calls[:2] == ["start", "cancel"] and "abandon" in calls and "error" not in calls
    assert cancelled and done
    assert took < 30.0                             # the grace time and a second, not forever


def test_draining_takes_only_the_events_a_frame_wants():
    """The queue's bound holds the planner back only if the sender leaves what it cannot send."""
    queue = list(range(10))
    run = SimpleNamespace(pending=[], finished=None, failed=None,
                          pump=SimpleNamespace(get_nowait=lambda: queue.pop(0) if queue else None))
    run._take = run.pending.append
    StreamRun._drain(run, 3)                       # type: ignore[arg-type]
    assert run.pending == [0, 1, 2] and queue == list(range(3, 10))
    run.finished = {"type": "finished"}            # the last item came: nothing more is taken
    StreamRun._drain(run, 8)                       # type: ignore[arg-type]
    assert run.pending == [0, 1, 2] and len(queue) == 7


def test_a_frame_refused_by_a_pause_reports_no_events_sent():
    """Paused (or cancelled) while it waited for the socket, a frame sends nothing and says so:
    the loop counts the events sent against a step and the speed's tokens."""
    sent: list[str] = []

    async def go() -> int:
        async def send_text(text: str) -> None:
            sent.append(text)

        run = SimpleNamespace(lock=asyncio.Lock(), cancelling=False, step_left=0,
                              pending=deque(["{}", "{}"]), send_text=send_text)
        run._may_send = lambda: False              # a pause came meanwhile
        return await StreamRun._send_frame(run, 2)  # type: ignore[arg-type]

    with ThreadPoolExecutor(1) as pool:
        assert pool.submit(lambda: asyncio.run(go())).result() == 0
    assert sent == []
