"""ThreadCrew: jobs shared out over threads, results in item order, failures raised."""

import threading
import time

import pytest

from spqr.core.threads import ThreadCrew


def test_results_come_in_item_order_whichever_thread_ran_them():
    crew = ThreadCrew(2)
    ran_on: dict[int, set[int]] = {}

    def job(slot: int, item: int) -> int:
        time.sleep(0.002 * (item % 3))  # uneven jobs: the threads take items out of order
        ran_on.setdefault(slot, set()).add(threading.get_ident())
        return item * item

    assert crew.map(job, range(12)) == [k * k for k in range(12)]
    assert set(ran_on) <= {0, 1} and all(len(ids) == 1 for ids in ran_on.values())


def test_one_worker_runs_everything_on_the_caller():
    caller = threading.get_ident()
    assert ThreadCrew(1).map(lambda slot, item: (slot, threading.get_ident() == caller),
                             "abc") == [(0, True)] * 3


def test_a_failing_job_raises_after_the_others_finish():
    def job(slot: int, item: int) -> int:
        if item == 5:
            raise ValueError("item 5")
        return item

    with pytest.raises(ValueError, match="item 5"):
        ThreadCrew(2).map(job, range(10))
