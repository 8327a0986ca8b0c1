"""The compute gate: slots, arrival order, giving up, and slices."""

from __future__ import annotations

import threading
import time

from pathviz.web.gate import ComputeGate


def test_at_most_slots_holders_at_once():
    gate = ComputeGate(2)
    inside, peak, lock = 0, 0, threading.Lock()

    def work() -> None:
        nonlocal inside, peak
        for _ in range(20):
            gate.acquire()
            with lock:
                inside += 1
                peak = max(peak, inside)
            time.sleep(0.001)
            with lock:
                inside -= 1
            gate.release()

    threads = [threading.Thread(target=work) for _ in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(10)
    assert peak == 2


def test_slots_go_in_arrival_order_without_barging():
    gate = ComputeGate(1)
    gate.acquire()
    order: list[int] = []

    def waiter(k: int) -> None:
        gate.acquire()
        order.append(k)
        gate.release()

    threads = []
    for k in range(5):
        threads.append(threading.Thread(target=waiter, args=(k,)))
        threads[-1].start()
        time.sleep(0.02)  # queue up one by one
    gate.release()
    for t in threads:
        t.join(5)
    assert order == list(range(5))


def test_acquire_gives_up_when_told_to_stop():
    gate = ComputeGate(1)
    gate.acquire()
    stop = threading.Event()
    threading.Timer(0.05, stop.set).start()
    t0 = time.perf_counter()
    assert gate.acquire(stop.is_set, poll_s=0.01) is False
    assert time.perf_counter() - t0 < 1.0
    gate.release()
    assert gate.acquire() is True  # the slot was not lost


def test_gated_yields_everything_and_shares_slices():
    gate = ComputeGate(1)

    def slow(n: int):
        for i in range(n):
            time.sleep(0.001)
            yield i

    got: dict[str, list[int]] = {"a": [], "b": []}
    stamps: list[str] = []

    def consume(name: str) -> None:
        for x in gate.gated(slow(60), slice_s=0.005):
            got[name].append(x)
            stamps.append(name)

    threads = [threading.Thread(target=consume, args=(n,)) for n in "ab"]
    for t in threads:
        t.start()
    for t in threads:
        t.join(10)
    assert got == {"a": list(range(60)), "b": list(range(60))}
    switches = sum(1 for x, y in zip(stamps, stamps[1:], strict=False) if x != y)
    assert switches >= 4  # the two took turns instead of one running to the end first
