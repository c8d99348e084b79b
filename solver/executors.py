"""Where the cases of a study run: in this process, on local processes, or on a Dask cluster.

An executor maps a function over independent items and yields ``(item, result)`` pairs as
they complete, in any order. The function given to an executor must not raise (the study
runner wraps every case so that an error becomes part of its result), and must be a
module-level function so that it can be sent to another process.

- :class:`SerialExecutor`: one case after the other in this process (debugging, profiling).
- :class:`LocalExecutor` (the default): a pool of local processes, all cores by default.
- :class:`DaskExecutor`: the workers of a ``dask.distributed`` scheduler, e.g.
  ``tcp://host:8786``; every worker needs ttbi installed. ``distributed`` is an optional
  dependency (``pip install 'ttbi[dask]'``).

Every case is self-contained (its own seed, its own model), so the same study gives the same
numbers on every executor.
"""

from __future__ import annotations

import itertools
import multiprocessing
import os
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from contextlib import contextmanager
from typing import Any, Protocol, TypeVar

__all__ = [
    "EXECUTORS",
    "DaskExecutor",
    "Executor",
    "LocalExecutor",
    "SerialExecutor",
    "make_executor",
]

T = TypeVar("T")
R = TypeVar("R")

EXECUTORS = ("serial", "local", "dask")


class Executor(Protocol):
    """Runs ``fn`` over items, yielding ``(item, fn(item))`` as each completes."""

    name: str
    workers: int

    def map_unordered(self, fn: Callable[[T], R], items: Sequence[T]) -> Iterator[tuple[T, R]]:
        """Yield ``(item, fn(item))`` for every item, in completion order."""
        ...

    def close(self) -> None:
        """Release the workers."""
        ...


class SerialExecutor:
    """Every case in this process, in order."""

    name = "serial"
    workers = 1

    def map_unordered(self, fn: Callable[[T], R], items: Sequence[T]) -> Iterator[tuple[T, R]]:
        for item in items:
            yield item, fn(item)

    def close(self) -> None:
        pass

    def __enter__(self) -> SerialExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class LocalExecutor:
    """A pool of local processes.

    Parameters
    ----------
    workers : int
        Number of processes; 0 (default) = all cores.

    Notes
    -----
    The processes are started by a fork server (a clean process; fresh interpreters on
    Windows), so the pool works from a process that has already run threaded kernels.
    Items are submitted in order and handed out one at a time, so neighbouring cases (the
    study sorts them by bridge and speed) run close together and each process reuses its
    cached bridge model and time-step operator. At most ``2 × workers`` cases are in flight,
    so an interrupted run loses little work.
    """

    name = "local"

    def __init__(self, workers: int = 0) -> None:
        if isinstance(workers, bool) or not isinstance(workers, int) or workers < 0:
            raise ValueError(f"workers = {workers!r}: expected 0 (all cores) or a positive integer")
        self.workers = workers or os.cpu_count() or 1
        self._pool: ProcessPoolExecutor | None = None

    def _get_pool(self) -> ProcessPoolExecutor:
        if self._pool is None:
            # not fork: a process that has run an OpenMP-threaded (numba parallel) kernel
            # cannot be forked safely. A fork server where there is one (Linux, macOS),
            # fresh interpreters elsewhere (Windows)
            ctx: multiprocessing.context.BaseContext
            if "forkserver" in multiprocessing.get_all_start_methods():
                server = multiprocessing.get_context("forkserver")
                server.set_forkserver_preload(["solver.studies.parametric"])
                ctx = server
            else:  # pragma: no cover - Windows
                ctx = multiprocessing.get_context("spawn")
            # every worker computes one case on one core: BLAS and OpenMP single-threaded
            # (two workers each starting two BLAS threads on two cores run about 15 %
            # slower, docs/performance.md); set while the workers start, they inherit it
            with _environment(_ONE_THREAD_ENV):
                pool = ProcessPoolExecutor(max_workers=self.workers, mp_context=ctx)
                for f in [pool.submit(os.getpid) for _ in range(self.workers)]:
                    f.result()
            self._pool = pool
        return self._pool

    def map_unordered(self, fn: Callable[[T], R], items: Sequence[T]) -> Iterator[tuple[T, R]]:
        pool = self._get_pool()
        return _windowed(
            lambda item: pool.submit(fn, item),
            lambda fs: wait(fs, return_when=FIRST_COMPLETED).done,
            items,
            2 * self.workers,
        )

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None

    def __enter__(self) -> LocalExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


_END = object()


def _windowed(
    submit: Callable[[Any], Any],
    wait_any: Callable[[list[Any]], Iterable[Any]],
    items: Sequence[T],
    window: int,
) -> Iterator[tuple[T, Any]]:
    """Keep at most ``window`` items in flight; yield ``(item, result)`` as each completes.

    ``submit(item)`` returns a future, ``wait_any(futures)`` those that are done (at least
    one). Futures still pending when the caller stops are cancelled.
    """
    pending: dict[Any, T] = {}
    it = iter(items)
    try:
        for item in itertools.islice(it, window):
            pending[submit(item)] = item
        while pending:
            for f in wait_any(list(pending)):
                item = pending.pop(f)
                yield item, f.result()
                nxt: Any = next(it, _END)
                if nxt is not _END:
                    pending[submit(nxt)] = nxt
    finally:
        for f in pending:
            f.cancel()


_ONE_THREAD_ENV = {
    "OMP_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "NUMBA_NUM_THREADS": "1",
}
"""Environment of the worker processes: one thread for BLAS, OpenMP and numba."""


@contextmanager
def _environment(values: dict[str, str]) -> Iterator[None]:
    """Set environment variables for the duration (those the user set are kept)."""
    saved = {k: os.environ.get(k) for k in values}
    for k, v in values.items():
        if saved[k] is None:
            os.environ[k] = v
    try:
        yield
    finally:
        for k, old in saved.items():
            if old is None:
                os.environ.pop(k, None)


class DaskExecutor:
    """The workers of a Dask distributed scheduler.

    Parameters
    ----------
    address : str, optional
        Scheduler address, e.g. ``"tcp://10.0.0.5:8786"``.
    client : distributed.Client, optional
        An existing client (the address is then ignored).
    timeout : float
        How long to wait for the scheduler to answer [s].

    Notes
    -----
    At most ``2 × workers`` cases are in flight (never fewer than 4), so an interrupted
    run loses little work and the scheduler always has a queue to hand out.
    """

    name = "dask"

    def __init__(
        self, address: str | None = None, client: Any = None, timeout: float = 20.0
    ) -> None:
        try:
            import distributed
        except ImportError as exc:  # pragma: no cover - depends on the installation
            raise RuntimeError(
                "the Dask executor needs the 'distributed' package: pip install 'ttbi[dask]'"
            ) from exc
        self._own = client is None
        if client is None:
            if not address:
                raise ValueError(
                    "scheduler = '': expected a Dask scheduler address such as 'tcp://host:8786'"
                )
            try:
                client = distributed.Client(address, timeout=f"{timeout}s")
            except (OSError, TimeoutError) as exc:
                raise RuntimeError(
                    f"scheduler = {address!r}: no Dask scheduler answered there ({exc})"
                ) from exc
        self._client = client
        self._distributed = distributed
        n = len(client.scheduler_info().get("workers", {}))
        self.workers = max(1, n)

    def map_unordered(self, fn: Callable[[T], R], items: Sequence[T]) -> Iterator[tuple[T, R]]:
        wait_any = self._distributed.wait
        return _windowed(
            lambda item: self._client.submit(fn, item, pure=False),
            lambda fs: wait_any(fs, return_when="FIRST_COMPLETED").done,
            items,
            max(4, 2 * self.workers),
        )

    def close(self) -> None:
        if self._own:
            self._client.close()

    def __enter__(self) -> DaskExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def make_executor(
    name: str = "local", workers: int = 0, scheduler: str | None = None
) -> SerialExecutor | LocalExecutor | DaskExecutor:
    """The executor called ``name`` ("serial", "local" or "dask")."""
    if name == "serial":
        return SerialExecutor()
    if name == "local":
        return LocalExecutor(workers)
    if name == "dask":
        return DaskExecutor(scheduler)
    raise ValueError(f"executor = {name!r}: expected one of {', '.join(EXECUTORS)}")
