"""A few threads that share out a list of independent jobs (numba kernels that release the GIL).

`ThreadCrew(workers).map(job, items)` runs `job(slot, item)` for every item on the calling
thread and `workers - 1` pool threads, each taking the next item when it is free, and returns
the results in item order: a job must depend on its item alone, so the results are the same
whichever thread ran it. `slot` (0 the caller) names the thread, for buffers of its own.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import TypeVar

Item = TypeVar("Item")
Result = TypeVar("Result")


class ThreadCrew:
    """The caller plus `workers - 1` threads, made on first use (and again in a forked child:
    a parent's pool has no threads there, its jobs would wait forever)."""

    def __init__(self, workers: int, name: str = "crew") -> None:
        self.workers = max(1, int(workers))
        self.name = name
        self._pool: ThreadPoolExecutor | None = None
        self._pool_pid = 0

    def map(self, job: Callable[[int, Item], Result], items: Sequence[Item]) -> list[Result]:
        """job(slot, item) for every item, results in item order."""
        threads = min(self.workers, len(items))
        if threads <= 1:
            return [job(0, item) for item in items]
        out: list[Result] = [None] * len(items)  # type: ignore[list-item]
        order = iter(range(len(items)))
        lock = threading.Lock()

        def work(slot: int) -> None:
            while True:
                with lock:
                    k = next(order, -1)
                if k < 0:
                    return
                out[k] = job(slot, items[k])

        helpers = [self.pool().submit(work, slot) for slot in range(1, threads)]
        try:
            work(0)
        finally:
            failures = [f.exception() for f in helpers]
        for failure in failures:
            if failure is not None:
                raise failure
        return out

    def pool(self) -> ThreadPoolExecutor:
        if self._pool is None or self._pool_pid != os.getpid():
            self._pool = ThreadPoolExecutor(self.workers - 1, thread_name_prefix=self.name)
            self._pool_pid = os.getpid()
        return self._pool

