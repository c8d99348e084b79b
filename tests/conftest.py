"""Test order for the parallel run: the long tests start first, one worker each.

The suite runs on pytest-xdist with ``--dist worksteal`` (pyproject's addopts): each worker
first receives an equal contiguous share of the collected tests, and a worker that runs out
takes the second half of the longest remaining queue. A long test left near the end of a
share would run alone while the other workers idle, so the tests marked
``@pytest.mark.slow(cost=seconds)`` (a rough single-core run time) are dealt to the shares
longest first, each to the share with the least cost so far, and put at its head; the other
tests keep their collection order (module by module, so that module fixtures are set up
once per share). Without xdist the order is unchanged.

With two or more workers, each worker (and every process a test starts) runs numba's
parallel kernels on one thread: the workers already fill the cores, and two processes whose
OpenMP threads wait by spinning take the cores from each other. Two sizing trend tests side
by side took 120 s each with two threads per process and 40 s each with one
(docs/performance.md). The kernels' results do not depend on their thread count.

Before the workers start, the controller compiles the numba kernels into numba's cache
(tests/helpers/warm_kernels.py, two processes side by side: the README's check, and a share
of its kernels followed by the interaction kernel): with a cold cache every worker and every
process a test starts would otherwise compile them itself.
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

WARM = Path(__file__).resolve().parent / "helpers" / "warm_kernels.py"


def _warm_kernels() -> None:
    """Run tests/helpers/warm_kernels.py in two processes at once (the README's check; the
    free vibration's chunks, then the interaction kernel; the first waits for the second's
    chunks through a marker file, which the controller makes itself if the second ends
    without it) and wait for both, ten minutes at most in all: a warm-up that hangs is
    stopped (and so is any left when the controller is interrupted), and the tests then
    compile what they need. A failure is left to the tests that use the kernel to report."""
    deadline = time.monotonic() + 600.0
    with tempfile.TemporaryDirectory() as tmp:
        marker = Path(tmp) / "chunks-compiled"
        procs = [
            subprocess.Popen(
                [sys.executable, str(WARM), part, str(marker)],
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
            for part in ("moving_force", "chunks")
        ]
        try:
            while any(p.poll() is None for p in procs) and time.monotonic() < deadline:
                if procs[1].poll() is not None and not marker.exists():
                    marker.touch()  # the chunks' process died: the check need not wait
                time.sleep(0.1)
        finally:
            for proc in procs:
                if proc.poll() is None:
                    proc.kill()
                    proc.wait()


def pytest_configure(config: pytest.Config) -> None:
    workerinput = getattr(config, "workerinput", None)
    if workerinput is None:
        # the controller of a parallel run, before its workers start
        n = getattr(config.option, "numprocesses", None)
        if isinstance(n, int) and n >= 2:
            _warm_kernels()
        return
    if int(workerinput["workercount"]) < 2:
        return
    os.environ["NUMBA_NUM_THREADS"] = "1"  # for the processes the tests start
    import numba

    numba.set_num_threads(1)


def _cost(item: pytest.Item) -> float:
    mark = item.get_closest_marker("slow")
    assert mark is not None
    return float(mark.kwargs.get("cost", 1.0))


def _share_sizes(n_items: int, n_workers: int) -> list[int]:
    """The contiguous shares worksteal deals out first: ``remaining // workers left``."""
    sizes = []
    remaining = n_items
    for i in range(n_workers):
        size = remaining // (n_workers - i)
        sizes.append(size)
        remaining -= size
    return sizes


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    workerinput = getattr(config, "workerinput", None)
    if workerinput is None:
        return
    n = int(workerinput["workercount"])
    slow = sorted((it for it in items if it.get_closest_marker("slow")), key=_cost, reverse=True)
    if n < 2 or not slow:
        return
    sizes = _share_sizes(len(items), n)
    heads: list[list[pytest.Item]] = [[] for _ in range(n)]
    load = [0.0] * n
    for it in slow:
        k = min((k for k in range(n) if len(heads[k]) < sizes[k]), key=lambda k: (load[k], k))
        heads[k].append(it)
        load[k] += _cost(it)
    chosen = {id(it) for it in slow}
    rest = iter([it for it in items if id(it) not in chosen])
    ordered: list[pytest.Item] = []
    for k in range(n):
        ordered += heads[k]
        ordered += [next(rest) for _ in range(sizes[k] - len(heads[k]))]
    assert len(ordered) == len(items)
    items[:] = ordered
